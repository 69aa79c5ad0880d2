/* FMI-version-independent instance logic (see instance.h). Every failure logs a message naming
 * the problem and returns -1 without touching the model data. */
#include "instance.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "coupled_table.h"

#define MAGIC 0x5357494du

void instance_message(Instance *c, int status, const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    if (!c || !c->log) return;
    if (status == STATUS_OK && !c->logging) return;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    c->log(c, status,
           status == STATUS_OK ? "logEvents" : status == STATUS_WARNING ? "logStatusWarning" : "logStatusError",
           msg);
}

static void model_logger(void *env, int is_error, const char *message)
{
    instance_message((Instance *)env, is_error ? STATUS_ERROR : STATUS_OK, "%s", message);
}

Instance *instance_new(const char *name, const char *token, instance_log log, void (*logger)(void), void *env,
                       int logging, int model_exchange)
{
    Instance probe, *c;
    if (!log || !logger) return NULL; /* both standards require a logger */
    memset(&probe, 0, sizeof probe);
    probe.log = log;
    probe.logger = logger;
    probe.env = env;
    snprintf(probe.name, sizeof probe.name, "%s", name && *name ? name : "?");
    if (!name || !*name) {
        instance_message(&probe, STATUS_ERROR, "Missing instance name");
        return NULL;
    }
    if (!token || strcmp(token, MODEL_GUID) != 0) {
        instance_message(&probe, STATUS_ERROR, "Expected GUID/instantiation token %s but was %s", MODEL_GUID,
                         token ? token : "(null)");
        return NULL;
    }
    c = (Instance *)calloc(1, sizeof *c);
    if (!c) return NULL;
    *c = probe;
    c->magic = MAGIC;
    c->logging = logging ? 1 : 0;
    c->model_exchange = model_exchange ? 1 : 0;
    c->state = Instantiated;
    swimmer_defaults(&c->data);
    return c;
}

void instance_free(Instance *c)
{
    if (!c || c->magic != MAGIC) return;
    c->magic = 0;
    free(c);
}

Instance *instance_begin(void *comp, int mask, const char *function)
{
    Instance *c = (Instance *)comp;
    if (!c || c->magic != MAGIC) return NULL;
    if (!(c->state & mask)) {
        instance_message(c, STATUS_ERROR, "Illegal call sequence: %s is not allowed in the current state", function);
        c->state = Failed;
        return NULL;
    }
    return c;
}

int instance_fail(Instance *c)
{
    if (c->state != Failed)
        instance_message(c, STATUS_ERROR,
                         "The instance is now in its error state: reset it, restore a saved FMU state, or free it");
    c->state = Failed;
    return -1;
}

int instance_set_logging(Instance *c, int on, size_t n, const char *const categories[])
{
    size_t i;
    if (n > 0 && !categories) return instance_fail(c);
    for (i = 0; i < n; ++i)
        if (!categories[i] || (strcmp(categories[i], "logEvents") && strcmp(categories[i], "logStatusWarning") &&
                               strcmp(categories[i], "logStatusError"))) {
            instance_message(c, STATUS_ERROR, "Unknown log category %s", categories[i] ? categories[i] : "(null)");
            return instance_fail(c);
        }
    c->logging = on ? 1 : 0;
    return 0;
}

int instance_exit_initialization(Instance *c)
{
    const char *name;
    double value, table;
    int warned;
    if (swimmer_validate(&c->data, model_logger, c) != 0) return instance_fail(c);
    if (swimmer_check_gait_work(&c->data, c->data.time, 0.0, model_logger, c) != 0) return instance_fail(c);
    if (!swimmer_coupled_design_matches(&c->data, &name, &value, &table)) {
        const int k = swimmer_coupled_table(&c->data);
        warned = 1;
        instance_message(c, STATUS_WARNING,
                         "x, y, theta, xi_* and the optimized frame are NaN: this FMU's coupled connection "
                         "(regime %d) is tabulated for %s = %g and joint_gap = %g, not %g and %g; "
                         "rebuild the FMU with the pipeline for that design",
                         c->data.regime, name, table, COUPLED_JOINT_GAP[k], value, c->data.joint_gap);
    } else if ((warned = !swimmer_frame_table_matches(&c->data, &name, &value, &table))) {
        instance_message(c, STATUS_WARNING,
                         "x_opt, y_opt, theta_opt are NaN: this FMU's optimized-frame table is for %s = %g, "
                         "not %g; rebuild the FMU with the pipeline for that value",
                         name, table, value);
    }
    swimmer_initialize(&c->data, c->data.time);
    c->state = c->model_exchange ? EventMode : StepComplete;
    return warned; /* a logged warning is reported as a warning status */
}

int instance_do_step(Instance *c, double t, double h)
{
    if (!isfinite(t) || fabs(t - c->data.time) > 1e-9 * (1.0 + fabs(t))) {
        instance_message(c, STATUS_ERROR, "Expected currentCommunicationPoint = %.17g but was %.17g", c->data.time, t);
        return instance_fail(c);
    }
    if (swimmer_step(&c->data, h, model_logger, c) != 0) return instance_fail(c);
    return 0;
}

static int get_real(Instance *c, unsigned vr, double *v)
{
    const SwimmerData *d = &c->data;
    double xi[3], opt[3], dx[SWIMMER_STATES];
    switch (vr) {
#define X(name) \
    case vr_##name: *v = d->name; return 0;
        SWIMGEOM_REAL_PARAMETERS(X) SWIMGEOM_REAL_INPUTS(X)
#undef X
    case vr_time: *v = d->time; return 0;
    case vr_alpha1: *v = d->state[0]; return 0;
    case vr_alpha2: *v = d->state[1]; return 0;
    case vr_x: *v = d->state[2]; return 0;
    case vr_y: *v = d->state[3]; return 0;
    case vr_theta: *v = d->state[4]; return 0;
    case vr_xi_x: case vr_xi_y: case vr_xi_theta: case vr_x_opt: case vr_y_opt: case vr_theta_opt:
        if (c->state & (Instantiated | InitializationMode)) {
            *v = 0.0; /* outputs are calculated from exitInitializationMode on */
            return 0;
        }
        swimmer_outputs(d, xi, opt);
        *v = vr == vr_xi_x ? xi[0] : vr == vr_xi_y ? xi[1] : vr == vr_xi_theta ? xi[2]
           : vr == vr_x_opt ? opt[0] : vr == vr_y_opt ? opt[1] : opt[2];
        return 0;
    case vr_der_alpha1: case vr_der_alpha2: case vr_der_x: case vr_der_y: case vr_der_theta:
        if (c->state & (Instantiated | InitializationMode)) {
            *v = 0.0;
            return 0;
        }
        if (swimmer_derivatives(d, dx) != 0) dx[0] = dx[1] = dx[2] = dx[3] = dx[4] = NAN;
        *v = dx[vr - vr_der_alpha1];
        return 0;
    default:
        instance_message(c, STATUS_ERROR, "Unknown Real/Float64 value reference %u", vr);
        return -1;
    }
}

int instance_get_real(Instance *c, const unsigned vr[], size_t n, double value[])
{
    size_t i;
    if (n > 0 && (!vr || !value)) return instance_fail(c);
    for (i = 0; i < n; ++i)
        if (get_real(c, vr[i], &value[i]) != 0) return instance_fail(c);
    return 0;
}

int instance_get_integer(Instance *c, const unsigned vr[], size_t n, int value[])
{
    size_t i;
    if (n > 0 && (!vr || !value)) return instance_fail(c);
    for (i = 0; i < n; ++i) {
        switch (vr[i]) {
#define X(name) \
    case vr_##name: value[i] = c->data.name; break;
            SWIMGEOM_INTEGER_PARAMETERS(X)
#undef X
        default:
            instance_message(c, STATUS_ERROR, "Unknown Integer/Int32 value reference %u", vr[i]);
            return instance_fail(c);
        }
    }
    return 0;
}

int instance_set_real(Instance *c, const unsigned vr[], size_t n, const double value[])
{
    SwimmerData d;
    size_t i;
    if (n > 0 && (!vr || !value)) return instance_fail(c);
    d = c->data; /* all or nothing: commit only if every value is accepted */
    for (i = 0; i < n; ++i) {
        switch (vr[i]) {
#define X(name) \
    case vr_##name: \
        if (c->state & INITIALIZED) { \
            instance_message(c, STATUS_ERROR, "Parameter %s cannot be set after initialization", #name); \
            return instance_fail(c); \
        } \
        d.name = value[i]; \
        break;
            SWIMGEOM_REAL_PARAMETERS(X)
#undef X
#define X(name) \
    case vr_##name: \
        if (!isfinite(value[i])) { \
            instance_message(c, STATUS_ERROR, "Input %s = %g is not finite; rejected (the model state is unchanged)", #name, value[i]); \
            return instance_fail(c); \
        } \
        d.name = value[i]; \
        break;
            SWIMGEOM_REAL_INPUTS(X)
#undef X
        default:
            instance_message(c, STATUS_ERROR, "Real/Float64 value reference %u is unknown or not settable", vr[i]);
            return instance_fail(c);
        }
    }
    c->data = d;
    return 0;
}

int instance_set_integer(Instance *c, const unsigned vr[], size_t n, const int value[])
{
    SwimmerData d;
    size_t i;
    if (n > 0 && (!vr || !value)) return instance_fail(c);
    d = c->data;
    for (i = 0; i < n; ++i) {
        switch (vr[i]) {
#define X(name) \
    case vr_##name: d.name = value[i]; break;
            SWIMGEOM_INTEGER_PARAMETERS(X)
#undef X
        default:
            instance_message(c, STATUS_ERROR, "Integer/Int32 value reference %u is unknown or not settable", vr[i]);
            return instance_fail(c);
        }
    }
    c->data = d;
    return 0;
}

int instance_unknown(Instance *c, const char *type, const unsigned vr[], size_t n)
{
    if (n == 0) return 0;
    instance_message(c, STATUS_ERROR, "Unknown %s value reference %u", type, vr ? vr[0] : 0u);
    return instance_fail(c);
}

int instance_get_state(Instance *c, void **state)
{
    Snapshot *s;
    if (!state) return instance_fail(c);
    s = (Snapshot *)*state;
    if (!s) {
        s = (Snapshot *)calloc(1, sizeof *s);
        if (!s) return instance_fail(c);
        *state = s;
    } else if (s->magic != MAGIC) {
        instance_message(c, STATUS_ERROR, "GetFMUState: not a ThreeLinkSwimmer state");
        return instance_fail(c);
    }
    s->magic = MAGIC;
    s->model_exchange = c->model_exchange;
    s->state = c->state;
    s->data = c->data;
    return 0;
}

/* Every field of a snapshot checked as initialization checks parameters (a deserialized one
 * may come from anywhere): one state bit, the instance kind, finite time and states, and,
 * once initialized, every parameter and the gait's resolvability. Logs the field; 0 or -1. */
static int snapshot_check(Instance *c, const Snapshot *s, const char *function)
{
    const SwimmerData *d;
    unsigned bits;
    int i;
    if (!s || s->magic != MAGIC) {
        instance_message(c, STATUS_ERROR, "%s: not a ThreeLinkSwimmer state", function);
        return -1;
    }
    d = &s->data;
    bits = (unsigned)s->state;
    if (!bits || (bits & (bits - 1)) || (bits & ~(unsigned)ANY_STATE)) {
        instance_message(c, STATUS_ERROR, "%s: invalid instance state field 0x%X", function, bits);
        return -1;
    }
    if (s->model_exchange != 0 && s->model_exchange != 1) {
        instance_message(c, STATUS_ERROR, "%s: invalid model_exchange field %d", function, s->model_exchange);
        return -1;
    }
    if (s->model_exchange != c->model_exchange) {
        instance_message(c, STATUS_ERROR, "%s: the state is from a %s instance", function,
                         s->model_exchange ? "model-exchange" : "co-simulation");
        return -1;
    }
    if (!isfinite(d->time) || !(d->step_size >= 0) || !isfinite(d->step_size)) {
        instance_message(c, STATUS_ERROR, "%s: invalid time %g or step size %g", function, d->time, d->step_size);
        return -1;
    }
    for (i = 0; i < SWIMMER_STATES; ++i)
        if (!isfinite(d->state[i])) {
            instance_message(c, STATUS_ERROR, "%s: continuous state %d = %g is not finite", function, i, d->state[i]);
            return -1;
        }
    if (bits & (INITIALIZED | Terminated)) { /* before that, ExitInitializationMode validates */
        if (swimmer_validate(d, model_logger, c) != 0) return -1;
        if (swimmer_check_gait_work(d, d->time, 0.0, model_logger, c) != 0) return -1;
    }
    return 0;
}

int instance_set_state(Instance *c, const void *state)
{
    const Snapshot *s = (const Snapshot *)state;
    if (snapshot_check(c, s, "SetFMUState") != 0) return instance_fail(c);
    c->state = s->state;
    c->data = s->data;
    swimmer_prepare(&c->data); /* coefficients follow from the checked parameters */
    return 0;
}

int instance_free_state(Instance *c, void **state)
{
    if (!state) return instance_fail(c);
    if (*state) {
        ((Snapshot *)*state)->magic = 0;
        free(*state);
        *state = NULL;
    }
    return 0;
}

int instance_serialize(Instance *c, const void *state, unsigned char bytes[], size_t size)
{
    if (!state || !bytes || size < sizeof(Snapshot) || ((const Snapshot *)state)->magic != MAGIC) {
        instance_message(c, STATUS_ERROR, "SerializeFMUState: invalid state or buffer of %u bytes", (unsigned)size);
        return instance_fail(c);
    }
    memcpy(bytes, state, sizeof(Snapshot));
    return 0;
}

int instance_deserialize(Instance *c, const unsigned char bytes[], size_t size, void **state)
{
    Snapshot s;
    if (!bytes || !state || size != sizeof(Snapshot)) {
        instance_message(c, STATUS_ERROR, "DeserializeFMUState: expected %u bytes", (unsigned)sizeof(Snapshot));
        return instance_fail(c);
    }
    memcpy(&s, bytes, sizeof s);
    if (snapshot_check(c, &s, "DeserializeFMUState") != 0) return instance_fail(c);
    if (!*state) {
        *state = calloc(1, sizeof(Snapshot));
        if (!*state) return instance_fail(c);
    }
    memcpy(*state, &s, sizeof s);
    return 0;
}

int instance_unsupported(Instance *c, const char *what)
{
    instance_message(c, STATUS_ERROR, "%s is not supported by ThreeLinkSwimmer", what);
    return instance_fail(c);
}

static int state_count(Instance *c, const char *what, const void *array, size_t n)
{
    if (array && n == SWIMMER_STATES) return 0;
    instance_message(c, STATUS_ERROR, "%s: expected %d continuous states (alpha1, alpha2, x, y, theta), got %u%s",
                     what, SWIMMER_STATES, (unsigned)n, array ? "" : " and a NULL array");
    return instance_fail(c);
}

int instance_set_time(Instance *c, double t)
{
    if (!isfinite(t)) {
        instance_message(c, STATUS_ERROR, "SetTime: time %g is not finite", t);
        return instance_fail(c);
    }
    c->data.time = t;
    return 0;
}

int instance_set_states(Instance *c, const double x[], size_t n)
{
    size_t i;
    if (state_count(c, "SetContinuousStates", x, n) != 0) return -1;
    for (i = 0; i < n; ++i)
        if (!isfinite(x[i])) {
            instance_message(c, STATUS_ERROR, "SetContinuousStates: state %u = %g is not finite; rejected (the model state is unchanged)",
                             (unsigned)i, x[i]);
            return instance_fail(c);
        }
    memcpy(c->data.state, x, sizeof c->data.state);
    return 0;
}

int instance_get_states(Instance *c, double x[], size_t n)
{
    if (state_count(c, "GetContinuousStates", x, n) != 0) return -1;
    memcpy(x, c->data.state, sizeof c->data.state);
    return 0;
}

int instance_get_derivatives(Instance *c, double dx[], size_t n)
{
    if (state_count(c, "GetDerivatives", dx, n) != 0) return -1;
    if (swimmer_check_gait_work(&c->data, c->data.time, 0.0, model_logger, c) != 0) return instance_fail(c);
    if (swimmer_derivatives(&c->data, dx) != 0) {
        const int k = swimmer_coupled_table(&c->data);
        if (k >= 0) /* the external gait's shape left the table (built-in gaits are checked) */
            instance_message(c, STATUS_ERROR,
                             "GetDerivatives: alpha = (%g, %g) is outside regime %d's coupled table "
                             "(|alpha| <= %.6g rad)", c->data.state[0], c->data.state[1], c->data.regime,
                             COUPLED_HALF_WIDTH[k]);
        else
            instance_message(c, STATUS_ERROR, "GetDerivatives: the connection is singular at alpha = (%g, %g)",
                             c->data.state[0], c->data.state[1]);
        return instance_fail(c);
    }
    return 0;
}

int instance_get_nominals(Instance *c, double x[], size_t n)
{
    size_t i;
    if (state_count(c, "GetNominalsOfContinuousStates", x, n) != 0) return -1;
    for (i = 0; i < n; ++i) x[i] = 1.0;
    return 0;
}

int instance_new_discrete_states(Instance *c, int *changed, int *next_defined, double *next)
{
    const int moved = swimmer_event(&c->data, next_defined, next, model_logger, c);
    if (moved < 0) return instance_fail(c);
    *changed = moved;
    return 0;
}
