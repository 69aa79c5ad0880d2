/* FMI 3.0 co-simulation and model-exchange adapter of ThreeLinkSwimmer over instance.c.
 * Scheduled execution is not provided (its instantiate function returns NULL). */
#include <math.h>
#include <stddef.h>

#include "config.h"
/* Export the standard names even when a build passes FMI3_FUNCTION_PREFIX (fmpy does). */
#define FMI3_OVERRIDE_FUNCTION_PREFIX
#include "fmi3Functions.h"
#include "instance.h"

#define BEGIN(mask, name) \
    Instance *c = instance_begin(instance, (mask), (name)); \
    if (!c) return fmi3Error
/* instance results: 0 ok, 1 ok with a logged warning, -1 error */
static fmi3Status result(int r)
{
    return r == 0 ? fmi3OK : r == 1 ? fmi3Warning : fmi3Error;
}
#define RESULT(call) result(call)

static void fmi3_log(const Instance *c, int status, const char *category, const char *message)
{
    ((fmi3LogMessageCallback)c->logger)(c->env, (fmi3Status)status, category, message);
}

static int scalar_count(Instance *c, size_t nvr, size_t nvalues)
{
    if (nvr == nvalues) return 0;
    instance_message(c, STATUS_ERROR, "Expected nValues = %u (all variables are scalars) but was %u", (unsigned)nvr,
                     (unsigned)nvalues);
    return instance_fail(c);
}

const char *fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean on, size_t n, const fmi3String categories[])
{
    BEGIN(ANY_STATE, "fmi3SetDebugLogging");
    return RESULT(instance_set_logging(c, on, n, categories));
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String name, fmi3String token, fmi3String resources, fmi3Boolean visible,
                                          fmi3Boolean logging, fmi3InstanceEnvironment env, fmi3LogMessageCallback log)
{
    (void)resources, (void)visible;
    if (!log) return NULL;
    return instance_new(name, token, fmi3_log, (void (*)(void))log, env, logging, 1);
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String name, fmi3String token, fmi3String resources, fmi3Boolean visible,
                                         fmi3Boolean logging, fmi3Boolean event_mode, fmi3Boolean early_return,
                                         const fmi3ValueReference required[], size_t n_required,
                                         fmi3InstanceEnvironment env, fmi3LogMessageCallback log,
                                         fmi3IntermediateUpdateCallback intermediate)
{
    Instance *c;
    (void)resources, (void)visible, (void)early_return, (void)required, (void)intermediate;
    if (!log) return NULL;
    c = instance_new(name, token, fmi3_log, (void (*)(void))log, env, logging, 0);
    if (c && (event_mode || n_required > 0)) {
        instance_message(c, STATUS_ERROR, "Event mode and intermediate variables are not supported");
        instance_free(c);
        return NULL;
    }
    return c;
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String name, fmi3String token, fmi3String resources,
                                               fmi3Boolean visible, fmi3Boolean logging, fmi3InstanceEnvironment env,
                                               fmi3LogMessageCallback log, fmi3ClockUpdateCallback clock,
                                               fmi3LockPreemptionCallback lock, fmi3UnlockPreemptionCallback unlock)
{
    (void)name, (void)token, (void)resources, (void)visible, (void)logging, (void)clock, (void)lock, (void)unlock;
    if (log) log(env, fmi3Error, "logStatusError", "ThreeLinkSwimmer supports co-simulation and model exchange only");
    return NULL;
}

void fmi3FreeInstance(fmi3Instance instance) { instance_free((Instance *)instance); }

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean tol_defined, fmi3Float64 tol,
                                       fmi3Float64 start, fmi3Boolean stop_defined, fmi3Float64 stop)
{
    BEGIN(MASK_EnterInitializationMode, "fmi3EnterInitializationMode");
    (void)tol_defined, (void)tol;
    if (!isfinite(start) || (stop_defined && !(stop >= start))) {
        instance_message(c, STATUS_ERROR, "Invalid experiment: start time %g, stop time %g", start, stop);
        return RESULT(instance_fail(c));
    }
    c->data.time = start;
    c->state = InitializationMode;
    return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance)
{
    BEGIN(MASK_ExitInitializationMode, "fmi3ExitInitializationMode");
    return RESULT(instance_exit_initialization(c));
}

fmi3Status fmi3Terminate(fmi3Instance instance)
{
    BEGIN(MASK_Terminate, "fmi3Terminate");
    c->state = Terminated;
    return fmi3OK;
}

fmi3Status fmi3Reset(fmi3Instance instance)
{
    BEGIN(ANY_STATE, "fmi3Reset");
    swimmer_defaults(&c->data);
    c->state = Instantiated;
    return fmi3OK;
}

fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t n, fmi3Float64 values[],
                          size_t nv)
{
    BEGIN(MASK_fmi3Get, "fmi3GetFloat64");
    if (scalar_count(c, n, nv) != 0) return fmi3Error;
    return RESULT(instance_get_real(c, vr, n, values));
}

fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t n, const fmi3Float64 values[],
                          size_t nv)
{
    BEGIN(MASK_SetInput, "fmi3SetFloat64");
    if (scalar_count(c, n, nv) != 0) return fmi3Error;
    return RESULT(instance_set_real(c, vr, n, values));
}

fmi3Status fmi3GetInt32(fmi3Instance instance, const fmi3ValueReference vr[], size_t n, fmi3Int32 values[], size_t nv)
{
    BEGIN(MASK_fmi3Get, "fmi3GetInt32");
    if (scalar_count(c, n, nv) != 0) return fmi3Error;
    return RESULT(instance_get_integer(c, vr, n, values));
}

fmi3Status fmi3SetInt32(fmi3Instance instance, const fmi3ValueReference vr[], size_t n, const fmi3Int32 values[],
                        size_t nv)
{
    BEGIN(MASK_SetParameter, "fmi3SetInt32");
    if (scalar_count(c, n, nv) != 0) return fmi3Error;
    return RESULT(instance_set_integer(c, vr, n, values));
}

/* Types this FMU has no variables of: any value reference is unknown. */
#define NO_VARIABLES(Type, CType)                                                                                     \
    fmi3Status fmi3Get##Type(fmi3Instance instance, const fmi3ValueReference vr[], size_t n, CType values[],         \
                             size_t nv)                                                                               \
    {                                                                                                                 \
        BEGIN(MASK_fmi3Get, "fmi3Get" #Type);                                                                             \
        (void)values, (void)nv;                                                                                       \
        return RESULT(instance_unknown(c, #Type, vr, n));                                                             \
    }                                                                                                                 \
    fmi3Status fmi3Set##Type(fmi3Instance instance, const fmi3ValueReference vr[], size_t n, const CType values[],   \
                             size_t nv)                                                                               \
    {                                                                                                                 \
        BEGIN(MASK_SetInput, "fmi3Set" #Type);                                                                        \
        (void)values, (void)nv;                                                                                       \
        return RESULT(instance_unknown(c, #Type, vr, n));                                                             \
    }
NO_VARIABLES(Float32, fmi3Float32)
NO_VARIABLES(Int8, fmi3Int8)
NO_VARIABLES(UInt8, fmi3UInt8)
NO_VARIABLES(Int16, fmi3Int16)
NO_VARIABLES(UInt16, fmi3UInt16)
NO_VARIABLES(UInt32, fmi3UInt32)
NO_VARIABLES(Int64, fmi3Int64)
NO_VARIABLES(UInt64, fmi3UInt64)
NO_VARIABLES(Boolean, fmi3Boolean)
NO_VARIABLES(String, fmi3String)

fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t n, size_t sizes[],
                         fmi3Binary values[], size_t nv)
{
    BEGIN(MASK_fmi3Get, "fmi3GetBinary");
    (void)sizes, (void)values, (void)nv;
    return RESULT(instance_unknown(c, "Binary", vr, n));
}

fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t n, const size_t sizes[],
                         const fmi3Binary values[], size_t nv)
{
    BEGIN(MASK_SetInput, "fmi3SetBinary");
    (void)sizes, (void)values, (void)nv;
    return RESULT(instance_unknown(c, "Binary", vr, n));
}

fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t n, fmi3Clock values[])
{
    BEGIN(MASK_fmi3Get, "fmi3GetClock");
    (void)values;
    return RESULT(instance_unknown(c, "Clock", vr, n));
}

fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t n, const fmi3Clock values[])
{
    BEGIN(MASK_SetInput, "fmi3SetClock");
    (void)values;
    return RESULT(instance_unknown(c, "Clock", vr, n));
}

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance, fmi3ValueReference vr, size_t *n)
{
    BEGIN(ANY_STATE, "fmi3GetNumberOfVariableDependencies");
    (void)vr, (void)n;
    return RESULT(instance_unsupported(c, "fmi3GetNumberOfVariableDependencies"));
}

fmi3Status fmi3GetVariableDependencies(fmi3Instance instance, fmi3ValueReference dependent, size_t ei_dep[],
                                       fmi3ValueReference independents[], size_t ei_ind[],
                                       fmi3DependencyKind kinds[], size_t n)
{
    BEGIN(ANY_STATE, "fmi3GetVariableDependencies");
    (void)dependent, (void)ei_dep, (void)independents, (void)ei_ind, (void)kinds, (void)n;
    return RESULT(instance_unsupported(c, "fmi3GetVariableDependencies"));
}

fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState *state)
{
    BEGIN(MASK_FMUState, "fmi3GetFMUState");
    return RESULT(instance_get_state(c, state));
}

fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState state)
{
    BEGIN(MASK_FMUState, "fmi3SetFMUState");
    return RESULT(instance_set_state(c, state));
}

fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState *state)
{
    BEGIN(MASK_FMUState, "fmi3FreeFMUState");
    return RESULT(instance_free_state(c, state));
}

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState state, size_t *size)
{
    BEGIN(MASK_FMUState, "fmi3SerializedFMUStateSize");
    if (!state || !size) return RESULT(instance_fail(c));
    *size = sizeof(Snapshot);
    return fmi3OK;
}

fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState state, fmi3Byte bytes[], size_t size)
{
    BEGIN(MASK_FMUState, "fmi3SerializeFMUState");
    return RESULT(instance_serialize(c, state, bytes, size));
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte bytes[], size_t size, fmi3FMUState *state)
{
    BEGIN(MASK_FMUState, "fmi3DeserializeFMUState");
    return RESULT(instance_deserialize(c, bytes, size, state));
}

#define UNSUPPORTED(name, params, ...)                 \
    fmi3Status name params                             \
    {                                                  \
        BEGIN(ANY_STATE, #name);                       \
        __VA_ARGS__;                                   \
        return RESULT(instance_unsupported(c, #name)); \
    }

UNSUPPORTED(fmi3GetDirectionalDerivative,
            (fmi3Instance instance, const fmi3ValueReference u[], size_t nu, const fmi3ValueReference k[], size_t nk,
             const fmi3Float64 seed[], size_t ns, fmi3Float64 sens[], size_t nsens),
            (void)u, (void)nu, (void)k, (void)nk, (void)seed, (void)ns, (void)sens, (void)nsens)
UNSUPPORTED(fmi3GetAdjointDerivative,
            (fmi3Instance instance, const fmi3ValueReference u[], size_t nu, const fmi3ValueReference k[], size_t nk,
             const fmi3Float64 seed[], size_t ns, fmi3Float64 sens[], size_t nsens),
            (void)u, (void)nu, (void)k, (void)nk, (void)seed, (void)ns, (void)sens, (void)nsens)
UNSUPPORTED(fmi3EnterConfigurationMode, (fmi3Instance instance), (void)0)
UNSUPPORTED(fmi3ExitConfigurationMode, (fmi3Instance instance), (void)0)
UNSUPPORTED(fmi3GetIntervalDecimal,
            (fmi3Instance instance, const fmi3ValueReference vr[], size_t n, fmi3Float64 iv[],
             fmi3IntervalQualifier q[]),
            (void)vr, (void)n, (void)iv, (void)q)
UNSUPPORTED(fmi3GetIntervalFraction,
            (fmi3Instance instance, const fmi3ValueReference vr[], size_t n, fmi3UInt64 cnt[], fmi3UInt64 res[],
             fmi3IntervalQualifier q[]),
            (void)vr, (void)n, (void)cnt, (void)res, (void)q)
UNSUPPORTED(fmi3GetShiftDecimal, (fmi3Instance instance, const fmi3ValueReference vr[], size_t n, fmi3Float64 s[]),
            (void)vr, (void)n, (void)s)
UNSUPPORTED(fmi3GetShiftFraction,
            (fmi3Instance instance, const fmi3ValueReference vr[], size_t n, fmi3UInt64 cnt[], fmi3UInt64 res[]),
            (void)vr, (void)n, (void)cnt, (void)res)
UNSUPPORTED(fmi3SetIntervalDecimal,
            (fmi3Instance instance, const fmi3ValueReference vr[], size_t n, const fmi3Float64 iv[]), (void)vr,
            (void)n, (void)iv)
UNSUPPORTED(fmi3SetIntervalFraction,
            (fmi3Instance instance, const fmi3ValueReference vr[], size_t n, const fmi3UInt64 cnt[],
             const fmi3UInt64 res[]),
            (void)vr, (void)n, (void)cnt, (void)res)
UNSUPPORTED(fmi3SetShiftDecimal,
            (fmi3Instance instance, const fmi3ValueReference vr[], size_t n, const fmi3Float64 s[]), (void)vr,
            (void)n, (void)s)
UNSUPPORTED(fmi3SetShiftFraction,
            (fmi3Instance instance, const fmi3ValueReference vr[], size_t n, const fmi3UInt64 cnt[],
             const fmi3UInt64 res[]),
            (void)vr, (void)n, (void)cnt, (void)res)
UNSUPPORTED(fmi3EvaluateDiscreteStates, (fmi3Instance instance), (void)0)
UNSUPPORTED(fmi3GetOutputDerivatives,
            (fmi3Instance instance, const fmi3ValueReference vr[], size_t n, const fmi3Int32 o[], fmi3Float64 v[],
             size_t nv),
            (void)vr, (void)n, (void)o, (void)v, (void)nv)
UNSUPPORTED(fmi3ActivateModelPartition, (fmi3Instance instance, fmi3ValueReference clock, fmi3Float64 t),
            (void)clock, (void)t)

fmi3Status fmi3EnterStepMode(fmi3Instance instance)
{
    BEGIN(StepComplete, "fmi3EnterStepMode");
    (void)c;
    return fmi3OK;
}

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 t, fmi3Float64 h, fmi3Boolean no_prior,
                      fmi3Boolean *event_needed, fmi3Boolean *terminate, fmi3Boolean *early_return,
                      fmi3Float64 *last_time)
{
    BEGIN(MASK_DoStep, "fmi3DoStep");
    (void)no_prior;
    if (!event_needed || !terminate || !early_return || !last_time) {
        instance_message(c, STATUS_ERROR, "fmi3DoStep: output arguments must not be NULL");
        return RESULT(instance_fail(c));
    }
    *event_needed = fmi3False;
    *terminate = fmi3False;
    *early_return = fmi3False;
    if (instance_do_step(c, t, h) != 0) {
        *last_time = c->data.time;
        return fmi3Error;
    }
    *last_time = c->data.time;
    return fmi3OK;
}

/* Model exchange: states [alpha1, alpha2, x, y, theta]; time events at the Purcell square's
 * corners; no event indicators. */

fmi3Status fmi3EnterEventMode(fmi3Instance instance)
{
    BEGIN(MASK_EnterEventMode, "fmi3EnterEventMode");
    c->state = EventMode;
    return fmi3OK;
}

fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean *update_needed, fmi3Boolean *terminate,
                                    fmi3Boolean *nominals_changed, fmi3Boolean *values_changed,
                                    fmi3Boolean *next_defined, fmi3Float64 *next)
{
    int changed, defined;
    double t;
    BEGIN(MASK_NewDiscreteStates, "fmi3UpdateDiscreteStates");
    if (!update_needed || !terminate || !nominals_changed || !values_changed || !next_defined || !next) {
        instance_message(c, STATUS_ERROR, "fmi3UpdateDiscreteStates: output arguments must not be NULL");
        return RESULT(instance_fail(c));
    }
    instance_new_discrete_states(c, &changed, &defined, &t);
    *update_needed = fmi3False;
    *terminate = fmi3False;
    *nominals_changed = fmi3False;
    *values_changed = changed ? fmi3True : fmi3False;
    *next_defined = defined ? fmi3True : fmi3False;
    *next = t;
    return fmi3OK;
}

fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance)
{
    BEGIN(MASK_EnterContinuousTimeMode, "fmi3EnterContinuousTimeMode");
    c->state = ContinuousTimeMode;
    return fmi3OK;
}

fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance, fmi3Boolean no_prior, fmi3Boolean *event,
                                       fmi3Boolean *terminate)
{
    BEGIN(MASK_CompletedIntegratorStep, "fmi3CompletedIntegratorStep");
    (void)no_prior;
    if (!event || !terminate) return RESULT(instance_fail(c));
    *event = fmi3False;
    *terminate = fmi3False;
    return fmi3OK;
}

fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64 t)
{
    BEGIN(MASK_SetTime, "fmi3SetTime");
    return RESULT(instance_set_time(c, t));
}

fmi3Status fmi3SetContinuousStates(fmi3Instance instance, const fmi3Float64 x[], size_t n)
{
    BEGIN(MASK_SetContinuousStates, "fmi3SetContinuousStates");
    return RESULT(instance_set_states(c, x, n));
}

fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance, fmi3Float64 dx[], size_t n)
{
    BEGIN(MASK_GetContinuousStates, "fmi3GetContinuousStateDerivatives");
    return RESULT(instance_get_derivatives(c, dx, n));
}

fmi3Status fmi3GetEventIndicators(fmi3Instance instance, fmi3Float64 z[], size_t n)
{
    BEGIN(MASK_GetContinuousStates, "fmi3GetEventIndicators");
    (void)z;
    if (n == 0) return fmi3OK;
    instance_message(c, STATUS_ERROR, "fmi3GetEventIndicators: there are no event indicators, got n = %u", (unsigned)n);
    return RESULT(instance_fail(c));
}

fmi3Status fmi3GetContinuousStates(fmi3Instance instance, fmi3Float64 x[], size_t n)
{
    BEGIN(MASK_GetContinuousStates, "fmi3GetContinuousStates");
    return RESULT(instance_get_states(c, x, n));
}

fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance, fmi3Float64 x[], size_t n)
{
    BEGIN(MASK_GetNominals, "fmi3GetNominalsOfContinuousStates");
    return RESULT(instance_get_nominals(c, x, n));
}

fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t *n)
{
    BEGIN(ANY_STATE, "fmi3GetNumberOfEventIndicators");
    if (!n) return RESULT(instance_fail(c));
    *n = 0;
    return fmi3OK;
}

fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t *n)
{
    BEGIN(ANY_STATE, "fmi3GetNumberOfContinuousStates");
    if (!n) return RESULT(instance_fail(c));
    *n = SWIMMER_STATES;
    return fmi3OK;
}
