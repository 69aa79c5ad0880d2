/* FMI 2.0 co-simulation interface of ThreeLinkSwimmer. Call order is checked with one state
 * bitmask per function (as in the Modelica Reference FMUs); every failure logs and returns
 * fmi2Error without touching the model data. No globals: all state lives in the instance. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "fmi2Functions.h"
#include "swimmer.h"

typedef enum {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    StepComplete = 1 << 2,
    Terminated = 1 << 3,
    Failed = 1 << 4,
} State;

#define ANY (Instantiated | InitializationMode | StepComplete | Terminated | Failed)
#define MASK_Get ANY
#define MASK_SetParameter (Instantiated | InitializationMode)
#define MASK_SetInput (Instantiated | InitializationMode | StepComplete)
#define MASK_SetupExperiment Instantiated
#define MASK_EnterInitializationMode Instantiated
#define MASK_ExitInitializationMode InitializationMode
#define MASK_DoStep StepComplete
#define MASK_Terminate (StepComplete | Failed)
#define MASK_Reset ANY
#define MASK_FMUstate ANY
#define MAGIC 0x5357494du

typedef struct {
    unsigned magic;
    fmi2CallbackLogger logger;
    fmi2ComponentEnvironment env;
    char name[128];
    int logging;
    State state;
    SwimmerData data;
} Instance;

typedef struct {
    unsigned magic;
    State state;
    SwimmerData data;
} Snapshot;

static void log_message(Instance *c, fmi2Status status, const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    if (!c || !c->logger) return;
    if (status == fmi2OK && !c->logging) return;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    c->logger(c->env, c->name, status, status == fmi2OK ? "logEvents" : "logStatusError", "%s", msg);
}

static void model_logger(void *env, int is_error, const char *message)
{
    log_message((Instance *)env, is_error ? fmi2Error : fmi2OK, "%s", message);
}

/* Returns the instance if the call is allowed in its current state, else NULL (and logs). */
static Instance *begin(fmi2Component comp, int mask, const char *function)
{
    Instance *c = (Instance *)comp;
    if (!c || c->magic != MAGIC) return NULL;
    if (!(c->state & mask)) {
        log_message(c, fmi2Error, "Illegal call sequence: %s is not allowed in the current state", function);
        c->state = Failed;
        return NULL;
    }
    return c;
}

static fmi2Status fail(Instance *c)
{
    c->state = Failed;
    return fmi2Error;
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component comp, fmi2Boolean on, size_t n, const fmi2String categories[])
{
    Instance *c = begin(comp, ANY, "fmi2SetDebugLogging");
    size_t i;
    if (!c) return fmi2Error;
    if (n > 0 && !categories) return fail(c);
    for (i = 0; i < n; ++i)
        if (!categories[i] || (strcmp(categories[i], "logEvents") && strcmp(categories[i], "logStatusError"))) {
            log_message(c, fmi2Error, "Unknown log category %s", categories[i] ? categories[i] : "(null)");
            return fail(c);
        }
    c->logging = on ? 1 : 0;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String location,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible, fmi2Boolean logging)
{
    Instance *c;
    (void)location;
    (void)visible;
    if (!functions || !functions->logger) return NULL; /* the standard requires a logger */
    if (!name || !*name) {
        functions->logger(functions->componentEnvironment, "?", fmi2Error, "logStatusError", "Missing instance name");
        return NULL;
    }
    if (type != fmi2CoSimulation) {
        functions->logger(functions->componentEnvironment, name, fmi2Error, "logStatusError",
                          "ThreeLinkSwimmer supports co-simulation only");
        return NULL;
    }
    if (!guid || strcmp(guid, MODEL_GUID) != 0) {
        functions->logger(functions->componentEnvironment, name, fmi2Error, "logStatusError",
                          "Expected GUID %s but was %s", MODEL_GUID, guid ? guid : "(null)");
        return NULL;
    }
    c = (Instance *)calloc(1, sizeof *c);
    if (!c) return NULL;
    c->magic = MAGIC;
    c->logger = functions->logger;
    c->env = functions->componentEnvironment;
    snprintf(c->name, sizeof c->name, "%s", name);
    c->logging = logging ? 1 : 0;
    c->state = Instantiated;
    swimmer_defaults(&c->data);
    return c;
}

void fmi2FreeInstance(fmi2Component comp)
{
    Instance *c = (Instance *)comp;
    if (!c || c->magic != MAGIC) return;
    c->magic = 0;
    free(c);
}

fmi2Status fmi2SetupExperiment(fmi2Component comp, fmi2Boolean tol_defined, fmi2Real tol, fmi2Real start,
                               fmi2Boolean stop_defined, fmi2Real stop)
{
    Instance *c = begin(comp, MASK_SetupExperiment, "fmi2SetupExperiment");
    (void)tol_defined;
    (void)tol;
    if (!c) return fmi2Error;
    if (!isfinite(start) || (stop_defined && !(stop >= start))) {
        log_message(c, fmi2Error, "Invalid experiment: start time %g, stop time %g", start, stop);
        return fail(c);
    }
    c->data.time = start;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component comp)
{
    Instance *c = begin(comp, MASK_EnterInitializationMode, "fmi2EnterInitializationMode");
    if (!c) return fmi2Error;
    c->state = InitializationMode;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component comp)
{
    Instance *c = begin(comp, MASK_ExitInitializationMode, "fmi2ExitInitializationMode");
    if (!c) return fmi2Error;
    if (swimmer_validate(&c->data, model_logger, c) != 0) return fail(c);
    swimmer_initialize(&c->data, c->data.time);
    c->state = StepComplete;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component comp)
{
    Instance *c = begin(comp, MASK_Terminate, "fmi2Terminate");
    if (!c) return fmi2Error;
    c->state = Terminated;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component comp)
{
    Instance *c = begin(comp, MASK_Reset, "fmi2Reset");
    if (!c) return fmi2Error;
    swimmer_defaults(&c->data);
    c->state = Instantiated;
    return fmi2OK;
}

static int get_real(Instance *c, fmi2ValueReference vr, double *v)
{
    const SwimmerData *d = &c->data;
    double xi[3], opt[3];
    switch (vr) {
#define X(name) \
    case vr_##name: *v = d->name; return 0;
        SWIMGEOM_REAL_PARAMETERS(X) SWIMGEOM_REAL_INPUTS(X)
#undef X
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
    default:
        log_message(c, fmi2Error, "Unknown Real value reference %u", vr);
        return -1;
    }
}

fmi2Status fmi2GetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t n, fmi2Real value[])
{
    Instance *c = begin(comp, MASK_Get, "fmi2GetReal");
    size_t i;
    if (!c) return fmi2Error;
    if (n > 0 && (!vr || !value)) return fail(c);
    for (i = 0; i < n; ++i)
        if (get_real(c, vr[i], &value[i]) != 0) return fail(c);
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t n, fmi2Integer value[])
{
    Instance *c = begin(comp, MASK_Get, "fmi2GetInteger");
    size_t i;
    if (!c) return fmi2Error;
    if (n > 0 && (!vr || !value)) return fail(c);
    for (i = 0; i < n; ++i) {
        switch (vr[i]) {
#define X(name) \
    case vr_##name: value[i] = c->data.name; break;
            SWIMGEOM_INTEGER_PARAMETERS(X)
#undef X
        default:
            log_message(c, fmi2Error, "Unknown Integer value reference %u", vr[i]);
            return fail(c);
        }
    }
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t n, fmi2Boolean value[])
{
    Instance *c = begin(comp, MASK_Get, "fmi2GetBoolean");
    (void)value;
    if (!c) return fmi2Error;
    if (n == 0) return fmi2OK;
    log_message(c, fmi2Error, "Unknown Boolean value reference %u", vr ? vr[0] : 0u);
    return fail(c);
}

fmi2Status fmi2GetString(fmi2Component comp, const fmi2ValueReference vr[], size_t n, fmi2String value[])
{
    Instance *c = begin(comp, MASK_Get, "fmi2GetString");
    (void)value;
    if (!c) return fmi2Error;
    if (n == 0) return fmi2OK;
    log_message(c, fmi2Error, "Unknown String value reference %u", vr ? vr[0] : 0u);
    return fail(c);
}

fmi2Status fmi2SetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t n, const fmi2Real value[])
{
    Instance *c = begin(comp, MASK_SetInput, "fmi2SetReal");
    SwimmerData d;
    size_t i;
    if (!c) return fmi2Error;
    if (n > 0 && (!vr || !value)) return fail(c);
    d = c->data; /* all or nothing: commit only if every value is accepted */
    for (i = 0; i < n; ++i) {
        switch (vr[i]) {
#define X(name) \
    case vr_##name: \
        if (c->state == StepComplete) { \
            log_message(c, fmi2Error, "Parameter %s cannot be set after initialization", #name); \
            return fail(c); \
        } \
        d.name = value[i]; \
        break;
            SWIMGEOM_REAL_PARAMETERS(X)
#undef X
#define X(name) \
    case vr_##name: \
        if (!isfinite(value[i])) { \
            log_message(c, fmi2Error, "Input %s = %g is not finite; rejected, state kept", #name, value[i]); \
            return fail(c); \
        } \
        d.name = value[i]; \
        break;
            SWIMGEOM_REAL_INPUTS(X)
#undef X
        default:
            log_message(c, fmi2Error, "Real value reference %u is unknown or not settable", vr[i]);
            return fail(c);
        }
    }
    c->data = d;
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t n, const fmi2Integer value[])
{
    Instance *c = begin(comp, MASK_SetParameter, "fmi2SetInteger");
    SwimmerData d;
    size_t i;
    if (!c) return fmi2Error;
    if (n > 0 && (!vr || !value)) return fail(c);
    d = c->data;
    for (i = 0; i < n; ++i) {
        switch (vr[i]) {
#define X(name) \
    case vr_##name: d.name = value[i]; break;
            SWIMGEOM_INTEGER_PARAMETERS(X)
#undef X
        default:
            log_message(c, fmi2Error, "Integer value reference %u is unknown or not settable", vr[i]);
            return fail(c);
        }
    }
    c->data = d;
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t n, const fmi2Boolean value[])
{
    Instance *c = begin(comp, MASK_SetInput, "fmi2SetBoolean");
    (void)value;
    if (!c) return fmi2Error;
    if (n == 0) return fmi2OK;
    log_message(c, fmi2Error, "Unknown Boolean value reference %u", vr ? vr[0] : 0u);
    return fail(c);
}

fmi2Status fmi2SetString(fmi2Component comp, const fmi2ValueReference vr[], size_t n, const fmi2String value[])
{
    Instance *c = begin(comp, MASK_SetInput, "fmi2SetString");
    (void)value;
    if (!c) return fmi2Error;
    if (n == 0) return fmi2OK;
    log_message(c, fmi2Error, "Unknown String value reference %u", vr ? vr[0] : 0u);
    return fail(c);
}

fmi2Status fmi2GetFMUstate(fmi2Component comp, fmi2FMUstate *state)
{
    Instance *c = begin(comp, MASK_FMUstate, "fmi2GetFMUstate");
    Snapshot *s;
    if (!c) return fmi2Error;
    if (!state) return fail(c);
    s = (Snapshot *)*state;
    if (!s) {
        s = (Snapshot *)calloc(1, sizeof *s);
        if (!s) return fail(c);
        *state = s;
    } else if (s->magic != MAGIC) {
        log_message(c, fmi2Error, "fmi2GetFMUstate: not a ThreeLinkSwimmer state");
        return fail(c);
    }
    s->magic = MAGIC;
    s->state = c->state;
    s->data = c->data;
    return fmi2OK;
}

fmi2Status fmi2SetFMUstate(fmi2Component comp, fmi2FMUstate state)
{
    Instance *c = begin(comp, MASK_FMUstate, "fmi2SetFMUstate");
    const Snapshot *s = (const Snapshot *)state;
    if (!c) return fmi2Error;
    if (!s || s->magic != MAGIC) {
        log_message(c, fmi2Error, "fmi2SetFMUstate: not a ThreeLinkSwimmer state");
        return fail(c);
    }
    c->state = s->state;
    c->data = s->data;
    return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component comp, fmi2FMUstate *state)
{
    Instance *c = begin(comp, MASK_FMUstate, "fmi2FreeFMUstate");
    if (!c) return fmi2Error;
    if (!state) return fail(c);
    if (*state) {
        ((Snapshot *)*state)->magic = 0;
        free(*state);
        *state = NULL;
    }
    return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component comp, fmi2FMUstate state, size_t *size)
{
    Instance *c = begin(comp, MASK_FMUstate, "fmi2SerializedFMUstateSize");
    if (!c) return fmi2Error;
    if (!state || !size) return fail(c);
    *size = sizeof(Snapshot);
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component comp, fmi2FMUstate state, fmi2Byte bytes[], size_t size)
{
    Instance *c = begin(comp, MASK_FMUstate, "fmi2SerializeFMUstate");
    if (!c) return fmi2Error;
    if (!state || !bytes || size < sizeof(Snapshot) || ((Snapshot *)state)->magic != MAGIC) return fail(c);
    memcpy(bytes, state, sizeof(Snapshot));
    return fmi2OK;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component comp, const fmi2Byte bytes[], size_t size, fmi2FMUstate *state)
{
    Instance *c = begin(comp, MASK_FMUstate, "fmi2DeSerializeFMUstate");
    Snapshot s;
    if (!c) return fmi2Error;
    if (!bytes || !state || size != sizeof(Snapshot)) {
        log_message(c, fmi2Error, "fmi2DeSerializeFMUstate: expected %u bytes", (unsigned)sizeof(Snapshot));
        return fail(c);
    }
    memcpy(&s, bytes, sizeof s);
    if (s.magic != MAGIC) {
        log_message(c, fmi2Error, "fmi2DeSerializeFMUstate: not a ThreeLinkSwimmer state");
        return fail(c);
    }
    if (!*state) {
        *state = calloc(1, sizeof(Snapshot));
        if (!*state) return fail(c);
    }
    memcpy(*state, &s, sizeof s);
    return fmi2OK;
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component comp, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference z[], size_t nz, const fmi2Real du[], fmi2Real dz[])
{
    Instance *c = begin(comp, ANY, "fmi2GetDirectionalDerivative");
    (void)u, (void)nu, (void)z, (void)nz, (void)du, (void)dz;
    if (!c) return fmi2Error;
    log_message(c, fmi2Error, "Directional derivatives are not provided");
    return fail(c);
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component comp, const fmi2ValueReference vr[], size_t n,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    Instance *c = begin(comp, ANY, "fmi2SetRealInputDerivatives");
    (void)vr, (void)n, (void)order, (void)value;
    if (!c) return fmi2Error;
    log_message(c, fmi2Error, "Input derivatives are not supported (canInterpolateInputs=false)");
    return fail(c);
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component comp, const fmi2ValueReference vr[], size_t n,
                                        const fmi2Integer order[], fmi2Real value[])
{
    Instance *c = begin(comp, ANY, "fmi2GetRealOutputDerivatives");
    (void)vr, (void)n, (void)order, (void)value;
    if (!c) return fmi2Error;
    log_message(c, fmi2Error, "Output derivatives are not provided (maxOutputDerivativeOrder=0)");
    return fail(c);
}

fmi2Status fmi2DoStep(fmi2Component comp, fmi2Real t, fmi2Real h, fmi2Boolean no_prior)
{
    Instance *c = begin(comp, MASK_DoStep, "fmi2DoStep");
    (void)no_prior;
    if (!c) return fmi2Error;
    if (!isfinite(t) || fabs(t - c->data.time) > 1e-9 * (1.0 + fabs(t))) {
        log_message(c, fmi2Error, "Expected currentCommunicationPoint = %.17g but was %.17g", c->data.time, t);
        return fail(c);
    }
    if (swimmer_step(&c->data, h, model_logger, c) != 0) return fail(c);
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component comp)
{
    Instance *c = begin(comp, ANY, "fmi2CancelStep");
    if (!c) return fmi2Error;
    log_message(c, fmi2Error, "fmi2CancelStep: steps are synchronous");
    return fail(c);
}

fmi2Status fmi2GetStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Status *value)
{
    Instance *c = begin(comp, MASK_Get, "fmi2GetStatus");
    (void)s, (void)value;
    if (!c) return fmi2Error;
    return fmi2Discard;
}

fmi2Status fmi2GetRealStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Real *value)
{
    Instance *c = begin(comp, MASK_Get, "fmi2GetRealStatus");
    if (!c) return fmi2Error;
    if (s != fmi2LastSuccessfulTime || !value) return fmi2Discard;
    *value = c->data.time;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Integer *value)
{
    Instance *c = begin(comp, MASK_Get, "fmi2GetIntegerStatus");
    (void)s, (void)value;
    return c ? fmi2Discard : fmi2Error;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Boolean *value)
{
    Instance *c = begin(comp, MASK_Get, "fmi2GetBooleanStatus");
    (void)s, (void)value;
    return c ? fmi2Discard : fmi2Error;
}

fmi2Status fmi2GetStringStatus(fmi2Component comp, const fmi2StatusKind s, fmi2String *value)
{
    Instance *c = begin(comp, MASK_Get, "fmi2GetStringStatus");
    (void)s, (void)value;
    return c ? fmi2Discard : fmi2Error;
}
