/* The three-link swimmer model behind the FMU: parameters, state, integration.
 * Conventions: body frame on the middle link; link 1 at -alpha1, link 3 at +alpha2;
 * xi = -A(alpha) alpha_dot; pose (x, y, theta) of the middle link in the world. */
#ifndef SWIMGEOM_SWIMMER_H
#define SWIMGEOM_SWIMMER_H

#include <stddef.h>

#include "swimgeom_high_re.h"
#include "swimgeom_low_re.h"

typedef void (*swimmer_logger)(void *env, int is_error, const char *message);

typedef struct {
    /* integer parameters */
    int regime, added_mass, gait;
    /* real parameters, inputs (names as in modelDescription.xml) */
    double length, link_ratio, drag_ratio, aspect_ratio, spheroid_aspect_ratio, fluid_density, joint_gap;
    double alpha1_start, alpha2_start, x_start, y_start, theta_start;
    double gait_amplitude, gait_period, ellipse_amplitude1, ellipse_amplitude2, ellipse_phase;
    double tolerance;
    double alpha1_dot, alpha2_dot;
    /* continuous state [alpha1, alpha2, x, y, theta] at time */
    double time;
    double state[5];
    double step_size; /* the integrator's step-size controller, carried between doSteps */
    /* the regime's parameter-only coefficients, from swimmer_prepare (never taken from a
     * restored FMU state: recomputed from the parameters) */
    union {
        swimgeom_low_re_coefficients low;
        swimgeom_high_re_coefficients high;
    } coefficients;
} SwimmerData;

/* The most gait pieces (Purcell corners or ellipse cycles) one step may span. (The tolerance
 * range and parameter bounds come from the Python model's table, in config.h.) */
#define SWIMMER_MAX_GAIT_PIECES 100000

/* The coupled regimes (3: high Re, 4: low Re) are tabulated, one table each (coupled_table.h):
 * the table of the regime (-1 for the closed-form regimes 1, 2). */
int swimmer_coupled_table(const SwimmerData *d);
/* A coupled regime holds for one design, the tabulated one: 1 if link_ratio is 1 and its aspect
 * ratio (aspect_ratio, regime 3; spheroid_aspect_ratio, regime 4) and joint_gap are the table's
 * (always 1 in the other regimes); else the pose is NaN. *name, *value, *table_value (each may
 * be NULL) say which parameter it is (link_ratio or the aspect ratio), its value here and the
 * table's. */
int swimmer_coupled_design_matches(const SwimmerData *d, const char **name, double *value, double *table_value);

/* Set parameter and input defaults (from the variable table). */
void swimmer_defaults(SwimmerData *d);
/* Check every parameter; on failure log "<name> = <value>: <why>" and return -1. */
int swimmer_validate(const SwimmerData *d, swimmer_logger log, void *env);
/* The connection's parameter-only coefficients for the current (validated) parameters. */
void swimmer_prepare(SwimmerData *d);
/* Coefficients prepared, initial state from the start parameters (or the built-in gait); the
 * pose is NaN for a coupled design its table does not hold. */
void swimmer_initialize(SwimmerData *d, double start_time);
/* Advance to time + h, landing exactly on it. On error (non-finite input, singular shape,
 * step-size underflow) logs, leaves d unchanged and returns -1. */
int swimmer_step(SwimmerData *d, double h, swimmer_logger log, void *env);
#define SWIMMER_STATES 5

/* d/dt of state [alpha1, alpha2, x, y, theta] at (time, state) (model exchange). Returns 0/-1. */
int swimmer_derivatives(const SwimmerData *d, double dx[SWIMMER_STATES]);
/* Model-exchange event at d->time: put the shape of a built-in gait back on its curve (returns
 * 1 if that changed the state) and give the next time event (the square's next corner).
 * Returns -1 (logged) if the gait period is too short to resolve at this time. */
int swimmer_event(SwimmerData *d, int *next_defined, double *next, swimmer_logger log, void *env);
/* 0 if a built-in gait's pieces over [t, t + h] are resolvable and few enough for one step,
 * else logs a message naming gait_period and returns -1. */
int swimmer_check_gait_work(const SwimmerData *d, double t, double h, swimmer_logger log, void *env);
/* Outputs at the current state: xi[3] (NaN where the connection is not defined), and the
 * optimized frame pose opt[3], NaN when the embedded optimized-frame table is for another
 * swimmer (see below). */
void swimmer_outputs(const SwimmerData *d, double xi[3], double opt[3]);
/* 1 if the optimized-frame table of the regime was computed for this link ratio and drag ratio
 * (regime 1) or aspect ratio (2; 3, 4: their coupled design); *name, *value and *table_value
 * (each may be NULL) say which parameter, its value here and the value the table is for. */
int swimmer_frame_table_matches(const SwimmerData *d, const char **name, double *value, double *table_value);

#endif
