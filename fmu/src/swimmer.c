/* The three-link swimmer model behind the FMU (see swimmer.h). Physics comes from the C code
 * SymPy generated (swimgeom_low_re.c, swimgeom_high_re.c) and the optimized-frame tables the
 * model stage wrote (beta_tables.c); this file adds gaits, the ODE and its integrator. */
#include "swimmer.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "beta_tables.h"
#include "config.h"
#include "swimgeom_high_re.h"
#include "swimgeom_low_re.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

void swimmer_defaults(SwimmerData *d)
{
    memset(d, 0, sizeof *d);
#define X(name, value) d->name = (value);
    SWIMGEOM_START_VALUES(X)
#undef X
}

static int bad(swimmer_logger log, void *env, const char *name, double value, const char *why)
{
    char msg[256];
    snprintf(msg, sizeof msg, "Invalid parameter %s = %g: %s", name, value, why);
    if (log) log(env, 1, msg);
    return -1;
}

int swimmer_validate(const SwimmerData *d, swimmer_logger log, void *env)
{
    const struct { const char *name; double value; } all[] = {
#define X(name) {#name, d->name},
        SWIMGEOM_REAL_PARAMETERS(X) SWIMGEOM_REAL_INPUTS(X)
#undef X
    };
    size_t i;
    for (i = 0; i < sizeof all / sizeof all[0]; ++i)
        if (!isfinite(all[i].value)) return bad(log, env, all[i].name, all[i].value, "must be finite");
    if (d->regime != 1 && d->regime != 2) return bad(log, env, "regime", d->regime, "must be 1 (low Re) or 2 (high Re)");
    if (d->added_mass != 1 && d->added_mass != 2) return bad(log, env, "added_mass", d->added_mass, "must be 1 (paper) or 2 (potential flow)");
    if (d->gait < 0 || d->gait > 2) return bad(log, env, "gait", d->gait, "must be 0 (external), 1 (Purcell) or 2 (ellipse)");
    if (!(d->length > 0)) return bad(log, env, "length", d->length, "must be > 0");
    if (!(d->drag_ratio > 0)) return bad(log, env, "drag_ratio", d->drag_ratio, "must be > 0");
    if (!(d->aspect_ratio > 1)) return bad(log, env, "aspect_ratio", d->aspect_ratio, "must be > 1");
    if (!(d->fluid_density > 0)) return bad(log, env, "fluid_density", d->fluid_density, "must be > 0");
    if (!(d->gait_period > 0)) return bad(log, env, "gait_period", d->gait_period, "must be > 0");
    if (!(d->tolerance > 0 && d->tolerance < 1e-2)) return bad(log, env, "tolerance", d->tolerance, "must be in (0, 0.01)");
    return 0;
}

/* Shape and shape velocity at time t (relative to the experiment start, stored in state). */
static void shape_at(const SwimmerData *d, double t, const double y[5], double r[2], double rdot[2])
{
    if (d->gait == 1) {
        const double a = d->gait_amplitude, T = d->gait_period;
        const double v[5][2] = {{a, a}, {a, -a}, {-a, -a}, {-a, a}, {a, a}};
        double s = fmod(t, T) / T, edge;
        int k;
        if (!isfinite(s)) s = 0.0; /* invalid period or time: outputs become NaN, never UB */
        if (s < 0) s += 1.0;
        edge = floor(4.0 * s);
        k = edge >= 3.0 ? 3 : edge <= 0.0 ? 0 : (int)edge;
        r[0] = v[k][0] + (4.0 * s - k) * (v[k + 1][0] - v[k][0]);
        r[1] = v[k][1] + (4.0 * s - k) * (v[k + 1][1] - v[k][1]);
        rdot[0] = 4.0 / T * (v[k + 1][0] - v[k][0]);
        rdot[1] = 4.0 / T * (v[k + 1][1] - v[k][1]);
    } else if (d->gait == 2) {
        const double w = 2.0 * M_PI / d->gait_period;
        r[0] = d->ellipse_amplitude1 * cos(w * t);
        r[1] = d->ellipse_amplitude2 * cos(w * t - d->ellipse_phase);
        rdot[0] = -w * d->ellipse_amplitude1 * sin(w * t);
        rdot[1] = -w * d->ellipse_amplitude2 * sin(w * t - d->ellipse_phase);
    } else {
        r[0] = y[0];
        r[1] = y[1];
        rdot[0] = d->alpha1_dot;
        rdot[1] = d->alpha2_dot;
    }
}

static int connection(const SwimmerData *d, const double r[2], double A[6])
{
    const double L = d->length / 6.0;
    if (d->regime == 1) {
        const swimgeom_low_re_params p = {.L = L, .k = 2.0, .r = d->drag_ratio};
        return swimgeom_low_re_connection(&p, r[0], r[1], A);
    } else {
        const swimgeom_high_re_params p = {
            .L = L, .b = L / d->aspect_ratio, .rho = d->fluid_density, .rho_b = d->fluid_density,
            .kappa = d->added_mass == 1 ? 1.0 : M_PI / 8.0};
        return swimgeom_high_re_connection(&p, r[0], r[1], A);
    }
}

/* dy/dt at (t, y); also the body velocity xi. Returns -1 where A is singular or not finite. */
static int rhs(const SwimmerData *d, double t, const double y[5], double dy[5], double xi[3])
{
    double r[2], rdot[2], A[6];
    int i;
    shape_at(d, t, y, r, rdot);
    if (connection(d, r, A) != 0) return -1;
    for (i = 0; i < 3; ++i) xi[i] = -(A[2 * i] * rdot[0] + A[2 * i + 1] * rdot[1]);
    dy[0] = rdot[0];
    dy[1] = rdot[1];
    dy[2] = cos(y[4]) * xi[0] - sin(y[4]) * xi[1];
    dy[3] = sin(y[4]) * xi[0] + cos(y[4]) * xi[1];
    dy[4] = xi[2];
    return 0;
}

void swimmer_initialize(SwimmerData *d, double start_time)
{
    double r[2], rdot[2];
    const double y0[5] = {d->alpha1_start, d->alpha2_start, 0, 0, 0};
    d->time = start_time;
    d->step_size = 0.0;
    shape_at(d, 0.0, y0, r, rdot);
    d->state[0] = r[0];
    d->state[1] = r[1];
    d->state[2] = d->x_start;
    d->state[3] = d->y_start;
    d->state[4] = d->theta_start;
}

/* Dormand–Prince 5(4) over [t, t_end] with a smooth right-hand side (no gait corner inside).
 * *h_next carries the controller's step size between calls (0: start afresh); FSAL reuses the
 * last stage of an accepted step as the first of the next. */
static int integrate_piece(const SwimmerData *d, double t, double t_end, double y[5], double *h_next)
{
    static const double c[7] = {0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1, 1};
    static const double a[7][6] = {
        {0},
        {1.0 / 5},
        {3.0 / 40, 9.0 / 40},
        {44.0 / 45, -56.0 / 15, 32.0 / 9},
        {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
        {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
        {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84}};
    static const double e[7] = {71.0 / 57600, 0, -71.0 / 16695, 71.0 / 1920, -17253.0 / 339200, 22.0 / 525, -1.0 / 40};
    double h = *h_next > 0 ? *h_next : fmin(t_end - t, d->gait_period / 16.0), k[7][5], xi[3];
    int steps = 0, have_first = 0;
    if (t_end - t <= 0) return 0;
    while (t < t_end) {
        double yt[5], err = 0.0, proposed = h;
        int s, i, j;
        const int last = (t + h >= t_end);
        if (last) h = t_end - t;
        for (s = 0; s < 7; ++s) {
            if (s == 0 && have_first) continue; /* k[0] = f(t, y) from the previous step */
            for (i = 0; i < 5; ++i) {
                yt[i] = y[i];
                for (j = 0; j < s; ++j) yt[i] += h * a[s][j] * k[j][i];
            }
            if (rhs(d, t + c[s] * h, yt, k[s], xi) != 0) return -1;
        }
        for (i = 0; i < 5; ++i) {
            double ei = 0.0;
            for (s = 0; s < 7; ++s) ei += h * e[s] * k[s][i];
            err = fmax(err, fabs(ei) / (d->tolerance * (1.0 + fabs(yt[i]))));
        }
        if (!isfinite(err)) return -1;
        if (err <= 1.0) {
            for (i = 0; i < 5; ++i) {
                y[i] = yt[i]; /* FSAL: stage 7 is the 5th-order solution ... */
                k[0][i] = k[6][i]; /* ... and its derivative starts the next step */
            }
            have_first = 1;
            t = last ? t_end : t + h;
        }
        /* a step shortened only to land on t_end does not shrink the controller's size */
        h = (last && err <= 1.0 ? fmax(h, proposed) : h) * fmin(5.0, fmax(0.2, 0.9 * pow(err > 0 ? err : 1e-10, -0.2)));
        *h_next = h;
        if (h < 1e-14 * fmax(1.0, fabs(t_end)) || ++steps > 10000000) return -1;
    }
    return 0;
}

int swimmer_step(SwimmerData *d, double h, swimmer_logger log, void *env)
{
    double y[5], t = d->time, t_end = d->time + h, h_next = d->step_size;
    int i;
    if (!isfinite(d->alpha1_dot) || !isfinite(d->alpha2_dot)) {
        if (log) log(env, 1, "Input alpha1_dot or alpha2_dot is not finite; the step was rejected and the state kept");
        return -1;
    }
    if (!(h >= 0) || !isfinite(h)) {
        if (log) log(env, 1, "Communication step size must be finite and >= 0");
        return -1;
    }
    memcpy(y, d->state, sizeof y);
    while (t < t_end) {
        double piece = t_end;
        if (d->gait == 1) { /* split at the square's corners, every quarter period */
            const double q = d->gait_period / 4.0;
            const double next = (floor(t / q + 1e-9) + 1.0) * q;
            if (next < t_end - 1e-12 * fmax(1.0, fabs(t_end))) piece = next;
        }
        if (integrate_piece(d, t, piece, y, &h_next) != 0) {
            if (log) log(env, 1, "Integration failed (singular shape or step-size underflow); state kept");
            return -1;
        }
        t = piece;
    }
    if (d->gait != 0) {
        double r[2], rdot[2];
        shape_at(d, t_end, y, r, rdot);
        y[0] = r[0];
        y[1] = r[1];
    }
    for (i = 0; i < 5; ++i)
        if (!isfinite(y[i])) {
            if (log) log(env, 1, "State became non-finite; the step was rejected and the state kept");
            return -1;
        }
    memcpy(d->state, y, sizeof y);
    d->time = t_end;
    d->step_size = h_next;
    return 0;
}

int swimmer_outputs(const SwimmerData *d, double xi[3], double opt[3])
{
    double dy[5], beta[3];
    const int table = d->regime == 1 ? 0 : (d->added_mass == 1 ? 1 : 2);
    int i, ok = rhs(d, d->time, d->state, dy, xi);
    if (ok != 0) xi[0] = xi[1] = xi[2] = NAN;
    if (beta_table_eval(table, d->state[0], d->state[1], beta) != 0) {
        opt[0] = opt[1] = opt[2] = NAN;
        return -1;
    }
    for (i = 0; i < 2; ++i) beta[i] *= d->length; /* tables are for total length 1 */
    opt[0] = d->state[2] + cos(d->state[4]) * beta[0] - sin(d->state[4]) * beta[1];
    opt[1] = d->state[3] + sin(d->state[4]) * beta[0] + cos(d->state[4]) * beta[1];
    opt[2] = d->state[4] + beta[2];
    return ok;
}
