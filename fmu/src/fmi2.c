/* FMI 2.0 co-simulation and model-exchange adapter of ThreeLinkSwimmer over instance.c. */
#include <math.h>
#include <stddef.h>

#include "config.h"
#include "fmi2Functions.h"
#include "instance.h"

#define BEGIN(mask, name) \
    Instance *c = instance_begin(comp, (mask), (name)); \
    if (!c) return fmi2Error
/* instance results: 0 ok, 1 ok with a logged warning, -1 error */
static fmi2Status result(int r)
{
    return r == 0 ? fmi2OK : r == 1 ? fmi2Warning : fmi2Error;
}
#define RESULT(call) result(call)

static void fmi2_log(const Instance *c, int status, const char *category, const char *message)
{
    ((fmi2CallbackLogger)c->logger)(c->env, c->name, (fmi2Status)status, category, "%s", message);
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component comp, fmi2Boolean on, size_t n, const fmi2String categories[])
{
    BEGIN(ANY_STATE, "fmi2SetDebugLogging");
    return RESULT(instance_set_logging(c, on, n, categories));
}

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String location,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible, fmi2Boolean logging)
{
    Instance *c;
    (void)location;
    (void)visible;
    if (!functions || !functions->logger) return NULL;
    c = instance_new(name, guid, fmi2_log, (void (*)(void))functions->logger, functions->componentEnvironment, logging,
                     type == fmi2ModelExchange);
    if (c && type != fmi2CoSimulation && type != fmi2ModelExchange) {
        instance_message(c, STATUS_ERROR, "Unknown fmi2Type %d", (int)type);
        instance_free(c);
        return NULL;
    }
    return c;
}

void fmi2FreeInstance(fmi2Component comp) { instance_free((Instance *)comp); }

fmi2Status fmi2SetupExperiment(fmi2Component comp, fmi2Boolean tol_defined, fmi2Real tol, fmi2Real start,
                               fmi2Boolean stop_defined, fmi2Real stop)
{
    BEGIN(Instantiated, "fmi2SetupExperiment");
    (void)tol_defined;
    (void)tol;
    if (!isfinite(start) || (stop_defined && !(stop >= start))) {
        instance_message(c, STATUS_ERROR, "Invalid experiment: start time %g, stop time %g", start, stop);
        return RESULT(instance_fail(c));
    }
    c->data.time = start;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component comp)
{
    BEGIN(MASK_EnterInitializationMode, "fmi2EnterInitializationMode");
    c->state = InitializationMode;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component comp)
{
    BEGIN(MASK_ExitInitializationMode, "fmi2ExitInitializationMode");
    return RESULT(instance_exit_initialization(c));
}

fmi2Status fmi2Terminate(fmi2Component comp)
{
    BEGIN(MASK_Terminate, "fmi2Terminate");
    c->state = Terminated;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component comp)
{
    BEGIN(ANY_STATE, "fmi2Reset");
    swimmer_defaults(&c->data);
    c->state = Instantiated;
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t n, fmi2Real value[])
{
    BEGIN(MASK_fmi2Get, "fmi2GetReal");
    return RESULT(instance_get_real(c, vr, n, value));
}

fmi2Status fmi2GetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t n, fmi2Integer value[])
{
    BEGIN(MASK_fmi2Get, "fmi2GetInteger");
    return RESULT(instance_get_integer(c, vr, n, value));
}

fmi2Status fmi2GetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t n, fmi2Boolean value[])
{
    BEGIN(MASK_fmi2Get, "fmi2GetBoolean");
    (void)value;
    return RESULT(instance_unknown(c, "Boolean", vr, n));
}

fmi2Status fmi2GetString(fmi2Component comp, const fmi2ValueReference vr[], size_t n, fmi2String value[])
{
    BEGIN(MASK_fmi2Get, "fmi2GetString");
    (void)value;
    return RESULT(instance_unknown(c, "String", vr, n));
}

fmi2Status fmi2SetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t n, const fmi2Real value[])
{
    BEGIN(MASK_SetInput, "fmi2SetReal");
    return RESULT(instance_set_real(c, vr, n, value));
}

fmi2Status fmi2SetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t n, const fmi2Integer value[])
{
    BEGIN(MASK_SetParameter, "fmi2SetInteger");
    return RESULT(instance_set_integer(c, vr, n, value));
}

fmi2Status fmi2SetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t n, const fmi2Boolean value[])
{
    BEGIN(MASK_SetInput, "fmi2SetBoolean");
    (void)value;
    return RESULT(instance_unknown(c, "Boolean", vr, n));
}

fmi2Status fmi2SetString(fmi2Component comp, const fmi2ValueReference vr[], size_t n, const fmi2String value[])
{
    BEGIN(MASK_SetInput, "fmi2SetString");
    (void)value;
    return RESULT(instance_unknown(c, "String", vr, n));
}

fmi2Status fmi2GetFMUstate(fmi2Component comp, fmi2FMUstate *state)
{
    BEGIN(MASK_FMUState, "fmi2GetFMUstate");
    return RESULT(instance_get_state(c, state));
}

fmi2Status fmi2SetFMUstate(fmi2Component comp, fmi2FMUstate state)
{
    BEGIN(MASK_FMUState, "fmi2SetFMUstate");
    return RESULT(instance_set_state(c, state));
}

fmi2Status fmi2FreeFMUstate(fmi2Component comp, fmi2FMUstate *state)
{
    BEGIN(MASK_FMUState, "fmi2FreeFMUstate");
    return RESULT(instance_free_state(c, state));
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component comp, fmi2FMUstate state, size_t *size)
{
    BEGIN(MASK_FMUState, "fmi2SerializedFMUstateSize");
    if (!state || !size) return RESULT(instance_fail(c));
    *size = sizeof(Snapshot);
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component comp, fmi2FMUstate state, fmi2Byte bytes[], size_t size)
{
    BEGIN(MASK_FMUState, "fmi2SerializeFMUstate");
    return RESULT(instance_serialize(c, state, (unsigned char *)bytes, size));
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component comp, const fmi2Byte bytes[], size_t size, fmi2FMUstate *state)
{
    BEGIN(MASK_FMUState, "fmi2DeSerializeFMUstate");
    return RESULT(instance_deserialize(c, (const unsigned char *)bytes, size, state));
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component comp, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference z[], size_t nz, const fmi2Real du[], fmi2Real dz[])
{
    BEGIN(ANY_STATE, "fmi2GetDirectionalDerivative");
    (void)u, (void)nu, (void)z, (void)nz, (void)du, (void)dz;
    return RESULT(instance_unsupported(c, "fmi2GetDirectionalDerivative"));
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component comp, const fmi2ValueReference vr[], size_t n,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    BEGIN(ANY_STATE, "fmi2SetRealInputDerivatives");
    (void)vr, (void)n, (void)order, (void)value;
    return RESULT(instance_unsupported(c, "fmi2SetRealInputDerivatives (canInterpolateInputs=false)"));
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component comp, const fmi2ValueReference vr[], size_t n,
                                        const fmi2Integer order[], fmi2Real value[])
{
    BEGIN(ANY_STATE, "fmi2GetRealOutputDerivatives");
    (void)vr, (void)n, (void)order, (void)value;
    return RESULT(instance_unsupported(c, "fmi2GetRealOutputDerivatives (maxOutputDerivativeOrder=0)"));
}

fmi2Status fmi2DoStep(fmi2Component comp, fmi2Real t, fmi2Real h, fmi2Boolean no_prior)
{
    BEGIN(MASK_DoStep, "fmi2DoStep");
    (void)no_prior;
    return RESULT(instance_do_step(c, t, h));
}

fmi2Status fmi2CancelStep(fmi2Component comp)
{
    BEGIN(ANY_STATE, "fmi2CancelStep");
    return RESULT(instance_unsupported(c, "fmi2CancelStep (steps are synchronous)"));
}

fmi2Status fmi2GetStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Status *value)
{
    BEGIN(MASK_fmi2Get, "fmi2GetStatus");
    (void)s, (void)value;
    return fmi2Discard;
}

fmi2Status fmi2GetRealStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Real *value)
{
    BEGIN(MASK_fmi2Get, "fmi2GetRealStatus");
    if (s != fmi2LastSuccessfulTime || !value) return fmi2Discard;
    *value = c->data.time;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Integer *value)
{
    BEGIN(MASK_fmi2Get, "fmi2GetIntegerStatus");
    (void)c, (void)s, (void)value;
    return fmi2Discard;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Boolean *value)
{
    BEGIN(MASK_fmi2Get, "fmi2GetBooleanStatus");
    (void)c, (void)s, (void)value;
    return fmi2Discard;
}

fmi2Status fmi2GetStringStatus(fmi2Component comp, const fmi2StatusKind s, fmi2String *value)
{
    BEGIN(MASK_fmi2Get, "fmi2GetStringStatus");
    (void)c, (void)s, (void)value;
    return fmi2Discard;
}

/* Model exchange: states [alpha1, alpha2, x, y, theta]; time events at the Purcell square's
 * corners; no state events. */

fmi2Status fmi2EnterEventMode(fmi2Component comp)
{
    BEGIN(MASK_EnterEventMode, "fmi2EnterEventMode");
    c->state = EventMode;
    return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component comp, fmi2EventInfo *info)
{
    int changed, next_defined;
    double next;
    BEGIN(MASK_NewDiscreteStates, "fmi2NewDiscreteStates");
    if (!info) return RESULT(instance_fail(c));
    instance_new_discrete_states(c, &changed, &next_defined, &next);
    info->newDiscreteStatesNeeded = fmi2False;
    info->terminateSimulation = fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    info->valuesOfContinuousStatesChanged = changed ? fmi2True : fmi2False;
    info->nextEventTimeDefined = next_defined ? fmi2True : fmi2False;
    info->nextEventTime = next;
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component comp)
{
    BEGIN(MASK_EnterContinuousTimeMode, "fmi2EnterContinuousTimeMode");
    c->state = ContinuousTimeMode;
    return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component comp, fmi2Boolean no_prior, fmi2Boolean *enter_event_mode,
                                       fmi2Boolean *terminate)
{
    BEGIN(MASK_CompletedIntegratorStep, "fmi2CompletedIntegratorStep");
    (void)no_prior;
    if (!enter_event_mode || !terminate) return RESULT(instance_fail(c));
    *enter_event_mode = fmi2False;
    *terminate = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component comp, fmi2Real t)
{
    BEGIN(MASK_SetTime, "fmi2SetTime");
    return RESULT(instance_set_time(c, t));
}

fmi2Status fmi2SetContinuousStates(fmi2Component comp, const fmi2Real x[], size_t n)
{
    BEGIN(MASK_SetContinuousStates, "fmi2SetContinuousStates");
    return RESULT(instance_set_states(c, x, n));
}

fmi2Status fmi2GetDerivatives(fmi2Component comp, fmi2Real dx[], size_t n)
{
    BEGIN(MASK_GetContinuousStates, "fmi2GetDerivatives");
    return RESULT(instance_get_derivatives(c, dx, n));
}

fmi2Status fmi2GetEventIndicators(fmi2Component comp, fmi2Real indicators[], size_t n)
{
    BEGIN(MASK_GetContinuousStates, "fmi2GetEventIndicators");
    (void)indicators;
    if (n == 0) return fmi2OK;
    instance_message(c, STATUS_ERROR, "fmi2GetEventIndicators: there are no event indicators, got n = %u", (unsigned)n);
    return RESULT(instance_fail(c));
}

fmi2Status fmi2GetContinuousStates(fmi2Component comp, fmi2Real x[], size_t n)
{
    BEGIN(MASK_GetContinuousStates, "fmi2GetContinuousStates");
    return RESULT(instance_get_states(c, x, n));
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component comp, fmi2Real x[], size_t n)
{
    BEGIN(MASK_GetNominals, "fmi2GetNominalsOfContinuousStates");
    return RESULT(instance_get_nominals(c, x, n));
}
