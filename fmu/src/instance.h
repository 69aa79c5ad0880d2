/* FMI-version-independent instance of ThreeLinkSwimmer: call-order state machine (one bitmask
 * per API call, as in the Modelica Reference FMUs), get/set by value reference, FMU states.
 * fmi2.c and fmi3.c are thin adapters over these functions; no globals. */
#ifndef SWIMGEOM_INSTANCE_H
#define SWIMGEOM_INSTANCE_H

#include <stddef.h>

#include "swimmer.h"

typedef enum {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    StepComplete = 1 << 2,
    Terminated = 1 << 3,
    Failed = 1 << 4,
} State;

#define ANY_STATE (Instantiated | InitializationMode | StepComplete | Terminated | Failed)
#define MASK_Get ANY_STATE
#define MASK_SetParameter (Instantiated | InitializationMode)
#define MASK_SetInput (Instantiated | InitializationMode | StepComplete)
#define MASK_EnterInitializationMode Instantiated
#define MASK_ExitInitializationMode InitializationMode
#define MASK_DoStep StepComplete
#define MASK_Terminate (StepComplete | Failed)
#define MASK_FMUState ANY_STATE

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
    State state;
    SwimmerData data;
} Instance;

typedef struct {
    unsigned magic;
    State state;
    SwimmerData data;
} Snapshot;

enum { STATUS_OK = 0, STATUS_WARNING = 1, STATUS_ERROR = 3 };

Instance *instance_new(const char *name, const char *token, instance_log log, void (*logger)(void), void *env,
                       int logging);
void instance_free(Instance *c);
void instance_message(Instance *c, int status, const char *fmt, ...);
/* The instance if the call is allowed in its current state, else NULL (logged, state Failed). */
Instance *instance_begin(void *comp, int mask, const char *function);
int instance_fail(Instance *c);
int instance_set_logging(Instance *c, int on, size_t n, const char *const categories[]);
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

#endif
