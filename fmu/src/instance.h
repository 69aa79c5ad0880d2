/* FMI-version-independent instance of ThreeLinkSwimmer: call-order state machine (one bitmask
 * per API call, as in the Modelica Reference FMUs), get/set by value reference, FMU states,
 * and the model-exchange view (states, derivatives, time events). fmi2.c and fmi3.c are thin
 * adapters over these functions; no globals. */
#ifndef SWIMGEOM_INSTANCE_H
#define SWIMGEOM_INSTANCE_H

#include <stddef.h>

#include "swimmer.h"

typedef enum {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    StepComplete = 1 << 2, /* co-simulation after initialization */
    Terminated = 1 << 3,
    Failed = 1 << 4,
    EventMode = 1 << 5, /* model exchange after initialization */
    ContinuousTimeMode = 1 << 6,
} State;

#define INITIALIZED (StepComplete | EventMode | ContinuousTimeMode)
#define ANY_STATE (Instantiated | InitializationMode | INITIALIZED | Terminated | Failed)
/* getters: FMI 2.0's state tables exclude Instantiated (nothing is computed before
 * initialization); FMI 3.0 allows it, as the 3.0 Reference FMUs do */
#define MASK_fmi2Get (InitializationMode | INITIALIZED | Terminated | Failed)
#define MASK_fmi3Get ANY_STATE
#define MASK_SetParameter (Instantiated | InitializationMode)
#define MASK_SetInput (Instantiated | InitializationMode | INITIALIZED)
#define MASK_EnterInitializationMode Instantiated
#define MASK_ExitInitializationMode InitializationMode
#define MASK_DoStep StepComplete
#define MASK_Terminate (INITIALIZED | Failed)
#define MASK_FMUState ANY_STATE
#define MASK_SetTime (EventMode | ContinuousTimeMode)
#define MASK_SetContinuousStates ContinuousTimeMode
#define MASK_GetContinuousStates (EventMode | ContinuousTimeMode | Terminated)
#define MASK_GetNominals (Instantiated | EventMode | ContinuousTimeMode | Terminated)
#define MASK_EnterEventMode (EventMode | ContinuousTimeMode)
#define MASK_NewDiscreteStates EventMode
#define MASK_EnterContinuousTimeMode EventMode
#define MASK_CompletedIntegratorStep ContinuousTimeMode

/* status: 0 ok, 1 warning, 3 error (FMI 2 and 3 share these codes) */
struct Instance;
typedef void (*instance_log)(const struct Instance *c, int status, const char *category, const char *message);

typedef struct Instance {
    unsigned magic;
    instance_log log;   /* version adapter (fmi2.c / fmi3.c) ... */
    void (*logger)(void); /* ... calling this FMI logger callback, cast back to its type */
    void *env;
    char name[128];
    int logging;
    int model_exchange; /* instantiated for model exchange (else co-simulation) */
    State state;
    SwimmerData data;
} Instance;

typedef struct {
    unsigned magic;
    int model_exchange;
    State state;
    SwimmerData data;
} Snapshot;

enum { STATUS_OK = 0, STATUS_WARNING = 1, STATUS_ERROR = 3 };

Instance *instance_new(const char *name, const char *token, instance_log log, void (*logger)(void), void *env,
                       int logging, int model_exchange);
void instance_free(Instance *c);
void instance_message(Instance *c, int status, const char *fmt, ...);
/* The instance if the call is allowed in its current state, else NULL (logged, state Failed). */
Instance *instance_begin(void *comp, int mask, const char *function);
int instance_fail(Instance *c);
int instance_set_logging(Instance *c, int on, size_t n, const char *const categories[]);
/* 0, or 1 when it logged a warning (the optimized-frame table is for other parameters), or -1 */
int instance_exit_initialization(Instance *c);
int instance_do_step(Instance *c, double t, double h);
int instance_get_real(Instance *c, const unsigned vr[], size_t n, double value[]);
int instance_get_integer(Instance *c, const unsigned vr[], size_t n, int value[]);
int instance_set_real(Instance *c, const unsigned vr[], size_t n, const double value[]);
int instance_set_integer(Instance *c, const unsigned vr[], size_t n, const int value[]);
int instance_unknown(Instance *c, const char *type, const unsigned vr[], size_t n);
int instance_get_state(Instance *c, void **state);
int instance_set_state(Instance *c, const void *state);
int instance_free_state(Instance *c, void **state);
int instance_serialize(Instance *c, const void *state, unsigned char bytes[], size_t size);
int instance_deserialize(Instance *c, const unsigned char bytes[], size_t size, void **state);
int instance_unsupported(Instance *c, const char *what);
/* Model exchange: the continuous states are [alpha1, alpha2, x, y, theta] (SWIMMER_STATES). */
int instance_set_time(Instance *c, double t);
int instance_set_states(Instance *c, const double x[], size_t n);
int instance_get_states(Instance *c, double x[], size_t n);
int instance_get_derivatives(Instance *c, double dx[], size_t n);
int instance_get_nominals(Instance *c, double x[], size_t n);
/* Event update at the current time; *changed: the states were reset, *next: next time event. */
int instance_new_discrete_states(Instance *c, int *changed, int *next_defined, double *next);

#endif
