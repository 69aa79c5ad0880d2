/* The three-link swimmer model behind the FMU (see swimmer.h). Physics comes from the C code
 * SymPy generated (swimgeom_low_re.c, swimgeom_high_re.c), the coupled connection the model
 * stage tabulated (coupled_table.h) and its optimized-frame tables (beta_tables.h); this file
 * adds gaits and the SE(2) integrator. */
#include "swimmer.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "beta_tables.h"
#include "config.h"
#include "coupled_table.h"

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
    if (d->regime < 1 || d->regime > 4)
        return bad(log, env, "regime", d->regime,
                   "must be 1 (low Re), 2 (high Re), 3 (high Re, coupled) or 4 (low Re, coupled)");
    if (d->added_mass != 1 && d->added_mass != 2) return bad(log, env, "added_mass", d->added_mass, "must be 1 (paper) or 2 (potential flow)");
    if (d->gait < 0 || d->gait > 2) return bad(log, env, "gait", d->gait, "must be 0 (external), 1 (Purcell) or 2 (ellipse)");
    if (!(d->gait_period > 0)) return bad(log, env, "gait_period", d->gait_period, "must be > 0");
    { /* the tolerance range and the bounds of the parameters the Python model shares: generated
       * from its table */
        char why[96];
        if (!(d->tolerance >= SWIMGEOM_TOLERANCE_MIN && d->tolerance < SWIMGEOM_TOLERANCE_MAX)) {
            snprintf(why, sizeof why, "must be in [%g, %g)", SWIMGEOM_TOLERANCE_MIN, SWIMGEOM_TOLERANCE_MAX);
            return bad(log, env, "tolerance", d->tolerance, why);
        }
#define X(name, exclusive, lo, hi)                                                          \
        if (!(d->name > (exclusive))) {                                                      \
            snprintf(why, sizeof why, "must be > %g", exclusive);                            \
            return bad(log, env, #name, d->name, why);                                       \
        }                                                                                    \
        if (!(d->name >= (lo) && d->name <= (hi))) {                                         \
            snprintf(why, sizeof why, "must be in [%g, %g] (representable results)", lo, hi); \
            return bad(log, env, #name, d->name, why);                                       \
        }
        SWIMGEOM_PARAMETER_SPANS(X)
#undef X
        if (swimmer_coupled_table(d) >= 0) { /* a coupled connection: tabulated on a square */
            const double w = COUPLED_HALF_WIDTH[swimmer_coupled_table(d)];
            const struct { const char *name; double value; int used; } reach[] = {
                {"gait_amplitude", d->gait_amplitude, d->gait == 1},
                {"ellipse_amplitude1", d->ellipse_amplitude1, d->gait == 2},
                {"ellipse_amplitude2", d->ellipse_amplitude2, d->gait == 2},
                {"alpha1_start", d->alpha1_start, d->gait == 0},
                {"alpha2_start", d->alpha2_start, d->gait == 0},
            };
            snprintf(why, sizeof why, "regime %d needs |value| <= %.6g rad (the coupled table)", d->regime, w);
            for (i = 0; i < sizeof reach / sizeof reach[0]; ++i)
                if (reach[i].used && !(fabs(reach[i].value) <= w)) return bad(log, env, reach[i].name, reach[i].value, why);
        }
    }
    return 0;
}

int swimmer_coupled_table(const SwimmerData *d)
{
    return d->regime >= 3 && d->regime - 3 < COUPLED_TABLES ? d->regime - 3 : -1;
}

static int same(double value, double table) { return fabs(value - table) <= 1e-12 * table; }

int swimmer_coupled_design_matches(const SwimmerData *d, const char **name, double *value, double *table_value)
{
    const int k = swimmer_coupled_table(d);
    const double aspect = d->regime == 4 ? d->spheroid_aspect_ratio : d->aspect_ratio;
    if (k >= 0 && !same(d->link_ratio, 1.0)) { /* the coupled tables are for equal links */
        if (name) *name = "link_ratio";
        if (value) *value = d->link_ratio;
        if (table_value) *table_value = 1.0;
        return 0;
    }
    if (name) *name = d->regime == 4 ? "spheroid_aspect_ratio" : "aspect_ratio";
    if (value) *value = aspect;
    if (table_value) *table_value = k < 0 ? aspect : COUPLED_ASPECT_RATIO[k];
    return k < 0 || (same(aspect, COUPLED_ASPECT_RATIO[k]) && same(d->joint_gap, COUPLED_JOINT_GAP[k]));
}

/* Pieces (quarter periods of the Purcell square, or periods of the ellipse) of a built-in gait
 * in [t, t + h]: the work one doStep may take is bounded by refusing more than
 * SWIMMER_MAX_GAIT_PIECES, and a period too short to be resolved at time t (corner times that
 * no longer advance in double precision) is refused too. Returns 0 or -1 (logged). */
int swimmer_check_gait_work(const SwimmerData *d, double t, double h, swimmer_logger log, void *env)
{
    char msg[320];
    const double piece = d->gait == 1 ? d->gait_period / 4.0 : d->gait_period;
    const double pieces = h / piece, scale = fmax(1.0, fmax(fabs(t), fabs(t + h)));
    if (d->gait == 0) return 0;
    if (!(piece > 1e-12 * scale)) {
        snprintf(msg, sizeof msg,
                 "gait_period = %g is too short to resolve at time %g (corner times would not advance); "
                 "use gait_period > %g", d->gait_period, t, (d->gait == 1 ? 4e-12 : 1e-12) * scale);
    } else if (!(pieces <= SWIMMER_MAX_GAIT_PIECES)) {
        snprintf(msg, sizeof msg,
                 "gait_period = %g is too short for a step of %g: it would take %.3g gait %s in one step "
                 "(at most %g); use a longer gait_period or shorter steps",
                 d->gait_period, h, pieces, d->gait == 1 ? "corners" : "cycles", (double)SWIMMER_MAX_GAIT_PIECES);
    } else {
        return 0;
    }
    if (log) log(env, 1, msg);
    return -1;
}

/* Shape and shape velocity at time t (relative to the experiment start, stored in state). */
static void shape_at(const SwimmerData *d, double t, const double y[5], double r[2], double rdot[2])
{
    if (d->gait == 1) {
        const double a = d->gait_amplitude, T = d->gait_period;
        const double v[5][2] = {{a, a}, {a, -a}, {-a, -a}, {-a, a}, {a, a}};
        const double u = t / T;
        double s = u - floor(u), edge; /* phase in [0, 1) (floor, not fmod: a third the cost) */
        int k;
        if (!isfinite(s)) { /* t / T overflows: no phase, so no shape (NaN, as the ellipse's cos) */
            r[0] = r[1] = rdot[0] = rdot[1] = NAN;
            return;
        }
        edge = floor(4.0 * s); /* 4 where s rounds up to 1 (t just below a multiple of T) */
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

/* The connection is evaluated nondimensionally (half-length 1, unit density or drag constant)
 * and scaled back: only the x, y rows carry a length. So A is exact at any representable
 * length; the fluid density cancels (the links are at the fluid density). */
void swimmer_prepare(SwimmerData *d)
{
    if (swimmer_coupled_table(d) >= 0) return; /* tabulated: nothing to prepare */
    if (d->regime == 1) {
        const swimgeom_low_re_params p = {.L = 1.0, .lamda = d->link_ratio, .k = 1.0, .r = d->drag_ratio};
        swimgeom_low_re_prepare(&p, &d->coefficients.low);
    } else {
        const swimgeom_high_re_params p = {
            .L = 1.0, .lamda = d->link_ratio, .a = 1.0, .b = 1.0 / d->aspect_ratio, .rho = 1.0, .rho_b = 1.0,
            .kappa = d->added_mass == 1 ? 1.0 : M_PI / 8.0};
        swimgeom_high_re_prepare(&p, &d->coefficients.high);
    }
}

/* sin and cos of the last angle seen per joint: along a Purcell edge one joint stands still, so
 * half the sincos calls of an integration piece are saved. Zero-initialize before use. */
typedef struct {
    int valid[2];
    double angle[2], s[2], c[2];
} TrigCache;

static void trig(TrigCache *cache, int j, double angle, double *s, double *c)
{
    if (cache && cache->valid[j] && cache->angle[j] == angle) {
        *s = cache->s[j];
        *c = cache->c[j];
        return;
    }
    *s = sin(angle);
    *c = cos(angle);
    if (cache) {
        cache->valid[j] = 1;
        cache->angle[j] = angle;
        cache->s[j] = *s;
        cache->c[j] = *c;
    }
}

static int connection(const SwimmerData *d, const double r[2], double A[6], TrigCache *cache)
{
    const double L = d->length / (2.0 * (1.0 + 2.0 * d->link_ratio)); /* middle link half-length */
    double s1, c1, s2, c2;
    int status, i;
    if (swimmer_coupled_table(d) >= 0) {
        status = coupled_table_eval(swimmer_coupled_table(d), r[0], r[1], A); /* callers check the design */
    } else {
        trig(cache, 0, r[0], &s1, &c1);
        trig(cache, 1, r[1], &s2, &c2);
        status = d->regime == 1 ? swimgeom_low_re_connection_trig(&d->coefficients.low, s1, c1, s2, c2, A)
                                : swimgeom_high_re_connection_trig(&d->coefficients.high, s1, c1, s2, c2, A);
    }
    for (i = 0; i < 4; ++i) A[i] *= L;
    return status;
}

/* Body velocity xi = -A(r) rdot. Returns -1 where A is singular or not finite. */
static int xi_of(const SwimmerData *d, const double r[2], const double rdot[2], double xi[3], TrigCache *cache)
{
    double A[6];
    int i;
    if (connection(d, r, A, cache) != 0) return -1;
    for (i = 0; i < 3; ++i) xi[i] = -(A[2 * i] * rdot[0] + A[2 * i + 1] * rdot[1]);
    return 0;
}

/* xi at (t, y). */
static int xi_at(const SwimmerData *d, double t, const double y[5], double xi[3], TrigCache *cache)
{
    double r[2], rdot[2];
    shape_at(d, t, y, r, rdot);
    return xi_of(d, r, rdot, xi, cache);
}

/* Put a built-in gait's shape at time t into y (external inputs: y unchanged); 1 if it moved. */
static int set_gait_shape(const SwimmerData *d, double t, double y[5])
{
    double r[2], rdot[2];
    int moved;
    if (d->gait == 0) return 0;
    shape_at(d, t, y, r, rdot);
    moved = r[0] != y[0] || r[1] != y[1];
    y[0] = r[0];
    y[1] = r[1];
    return moved;
}

/* The Purcell square's next corner after t (corners every quarter period). */
static double next_corner(const SwimmerData *d, double t)
{
    const double q = d->gait_period / 4.0;
    return (floor(t / q + 1e-9) + 1.0) * q;
}

void swimmer_initialize(SwimmerData *d, double start_time)
{
    swimmer_prepare(d);
    d->time = start_time;
    d->step_size = 0.0;
    d->state[0] = d->alpha1_start;
    d->state[1] = d->alpha2_start;
    d->state[2] = d->x_start;
    d->state[3] = d->y_start;
    d->state[4] = d->theta_start;
    set_gait_shape(d, start_time, d->state); /* built-in gaits are functions of the FMU time */
    if (!swimmer_coupled_design_matches(d, NULL, NULL, NULL)) d->state[2] = d->state[3] = d->state[4] = NAN;
}

/* Body velocity at time tau of a piece that starts at (t0, y0): built-in gaits are functions of
 * time; with external inputs the shape moves linearly, alpha = alpha(t0) + alpha_dot (tau - t0). */
static int body_velocity(const SwimmerData *d, double tau, double t0, const double y0[5], double xi[3],
                         TrigCache *cache)
{
    double y[5];
    memcpy(y, y0, sizeof y);
    y[0] += d->alpha1_dot * (tau - t0);
    y[1] += d->alpha2_dot * (tau - t0);
    return xi_at(d, tau, y, xi, cache);
}

/* se(2) bracket with the sign for right action (g' = g xi): Magnus formulas for Y' = A Y carry
 * over with every commutator reversed. */
static void rbracket(const double a[3], const double b[3], double out[3])
{
    out[0] = a[2] * b[1] - b[2] * a[1];
    out[1] = -a[2] * b[0] + b[2] * a[0];
    out[2] = 0.0;
}

/* g <- g exp(w), accurate to rounding: below |th| = 1e-8, sin th / th = 1 and
   (1 - cos th) / th = th / 2 to rounding; above, 2 sin^2(th/2) / th has no cancellation. */
static void compose_exp(double g[3], const double w[3])
{
    const double th = w[2];
    double a, b, dx, dy;
    if (fabs(th) < 1e-8) {
        a = 1;
        b = th / 2;
    } else {
        const double s = sin(th / 2);
        a = sin(th) / th;
        b = 2 * s * s / th;
    }
    dx = a * w[0] - b * w[1];
    dy = b * w[0] + a * w[1];
    g[0] += cos(g[2]) * dx - sin(g[2]) * dy;
    g[1] += sin(g[2]) * dx + cos(g[2]) * dy;
    g[2] += th;
}

/* Pose over [t, t_end] (no gait corner inside) by the sixth-order Magnus method on three
 * Gauss-Legendre nodes (Blanes, Casas & Ros 2000) with its embedded fourth-order truncation
 * as error estimate: three connection evaluations per step, exact SE(2) exponential. The
 * shape needs no integration: it is a known function of time over the piece.
 * *h_next carries the step-size controller between calls (0: start afresh). */
static int integrate_piece(const SwimmerData *d, double t, double t_end, double y[5], double *h_next)
{
    static const double c[3] = {0.5 - 0.3872983346207417, 0.5, 0.5 + 0.3872983346207417}; /* sqrt(15)/10 */
    const double t0 = t;
    double y0[5], h = *h_next > 0 ? *h_next : fmin(t_end - t, d->gait_period / 16.0);
    int steps = 0, i;
    TrigCache cache;
    memset(&cache, 0, sizeof cache);
    memcpy(y0, y, sizeof y0);
    while (t < t_end) {
        double x[3][3], a1[3], a2[3], a3[3], c1[3], c2[3], u[3], v[3], w6[3], w4[3], err = 0.0;
        const double proposed = h;
        const int last = (t + h >= t_end);
        if (last) h = t_end - t;
        for (i = 0; i < 3; ++i)
            if (body_velocity(d, t + c[i] * h, t0, y0, x[i], &cache) != 0) return -1;
        for (i = 0; i < 3; ++i) {
            a1[i] = h * x[1][i];
            a2[i] = 1.2909944487358056 * h * (x[2][i] - x[0][i]); /* sqrt(15)/3 */
            a3[i] = 10.0 / 3.0 * h * (x[2][i] - 2.0 * x[1][i] + x[0][i]);
        }
        rbracket(a1, a2, c1);
        for (i = 0; i < 3; ++i) u[i] = 2.0 * a3[i] + c1[i];
        rbracket(a1, u, c2);
        for (i = 0; i < 3; ++i) {
            c2[i] *= -1.0 / 60.0;
            u[i] = -20.0 * a1[i] - a3[i] + c1[i];
            v[i] = a2[i] + c2[i];
        }
        rbracket(u, v, w6);
        for (i = 0; i < 3; ++i) {
            w4[i] = a1[i] + a3[i] / 12.0 - c1[i] / 12.0; /* the 4th-order truncation */
            w6[i] = a1[i] + a3[i] / 12.0 + w6[i] / 240.0;
            err = fmax(err, fabs(w6[i] - w4[i]) / (d->tolerance * (1.0 + fabs(y[2 + i]))));
        }
        if (!isfinite(err)) return -1;
        if (err <= 1.0) {
            compose_exp(y + 2, w6);
            t = last ? t_end : t + h;
        }
        /* a step shortened only to land on t_end does not shrink the controller's size */
        /* growth 0.9 err^(-1/5), clamped to [0.2, 4]: below err = (0.9/4)^5 it is 4, without pow */
        h = (last && err <= 1.0 ? fmax(h, proposed) : h) *
            (err < 5.7665e-4 ? 4.0 : fmin(4.0, fmax(0.2, 0.9 * pow(err, -0.2))));
        *h_next = h;
        if (h < 1e-14 * fmax(1.0, fabs(t_end)) || ++steps > 10000000) return -1;
    }
    if (d->gait == 0) { /* the shape is linear in the inputs; built-in gaits set it in swimmer_step */
        y[0] = y0[0] + d->alpha1_dot * (t_end - t0);
        y[1] = y0[1] + d->alpha2_dot * (t_end - t0);
    }
    return 0;
}

int swimmer_step(SwimmerData *d, double h, swimmer_logger log, void *env)
{
    double y[5], t = d->time, t_end = d->time + h, h_next = d->step_size;
    int i;
    if (!isfinite(d->alpha1_dot) || !isfinite(d->alpha2_dot)) {
        if (log) log(env, 1, "Input alpha1_dot or alpha2_dot is not finite; the step was rejected");
        return -1;
    }
    if (!(h >= 0) || !isfinite(h)) {
        if (log) log(env, 1, "Communication step size must be finite and >= 0");
        return -1;
    }
    if (swimmer_check_gait_work(d, t, h, log, env) != 0) return -1;
    memcpy(y, d->state, sizeof y);
    if (!swimmer_coupled_design_matches(d, NULL, NULL, NULL)) { /* no connection for this design: NaN (warned) */
        if (d->gait == 0) {
            y[0] += d->alpha1_dot * h;
            y[1] += d->alpha2_dot * h;
        }
        set_gait_shape(d, t_end, y);
        y[2] = y[3] = y[4] = NAN;
        memcpy(d->state, y, sizeof y);
        d->time = t_end;
        return 0;
    }
    if (swimmer_coupled_table(d) >= 0 && d->gait == 0) { /* the shape moves linearly: both ends in the square */
        const double e1 = y[0] + d->alpha1_dot * h, e2 = y[1] + d->alpha2_dot * h;
        const double w = COUPLED_HALF_WIDTH[swimmer_coupled_table(d)];
        if (!(fabs(e1) <= w && fabs(e2) <= w)) {
            char msg[200];
            snprintf(msg, sizeof msg,
                     "The shape would leave the coupled connection's table |alpha| <= %.6g rad (reaching "
                     "(%g, %g) at t = %g); the step was rejected",
                     w, e1, e2, t_end);
            if (log) log(env, 1, msg);
            return -1;
        }
    }
    while (t < t_end) {
        double piece = t_end;
        if (d->gait == 1) { /* split at the square's corners */
            const double next = next_corner(d, t);
            if (next < t_end - 1e-12 * fmax(1.0, fabs(t_end))) piece = next;
        }
        if (!(piece > t)) { /* cannot happen after the check above; never spin if it does */
            if (log) log(env, 1, "Integration made no progress in time; state kept");
            return -1;
        }
        if (integrate_piece(d, t, piece, y, &h_next) != 0) {
            if (log) log(env, 1, "Integration failed (singular shape or step-size underflow); the step was rejected");
            return -1;
        }
        t = piece;
    }
    set_gait_shape(d, t_end, y);
    for (i = 0; i < 5; ++i)
        if (!isfinite(y[i])) {
            if (log) log(env, 1, "State became non-finite; the step was rejected");
            return -1;
        }
    memcpy(d->state, y, sizeof y);
    d->time = t_end;
    d->step_size = h_next;
    return 0;
}

int swimmer_derivatives(const SwimmerData *d, double dx[SWIMMER_STATES])
{
    double r[2], rdot[2], xi[3];
    const double c = cos(d->state[4]), s = sin(d->state[4]);
    shape_at(d, d->time, d->state, r, rdot);
    if (!swimmer_coupled_design_matches(d, NULL, NULL, NULL)) { /* no connection for this design (warned) */
        xi[0] = xi[1] = xi[2] = NAN;
    } else if (xi_of(d, r, rdot, xi, NULL) != 0) {
        return -1;
    }
    dx[0] = rdot[0];
    dx[1] = rdot[1];
    dx[2] = c * xi[0] - s * xi[1];
    dx[3] = s * xi[0] + c * xi[1];
    dx[4] = xi[2];
    return 0;
}

int swimmer_event(SwimmerData *d, int *next_defined, double *next, swimmer_logger log, void *env)
{
    int moved;
    if (swimmer_check_gait_work(d, d->time, 0.0, log, env) != 0) return -1;
    moved = set_gait_shape(d, d->time, d->state);
    *next = d->gait == 1 ? next_corner(d, d->time) : 0.0;
    *next_defined = d->gait == 1 && isfinite(*next);
    if (*next_defined && !(*next > d->time)) {
        if (log) log(env, 1, "gait_period is too short: the next corner of the square is not after the current time");
        return -1;
    }
    return moved;
}

int swimmer_frame_table_matches(const SwimmerData *d, const char **name, double *value, double *table_value)
{
    double here, table;
    if (swimmer_coupled_table(d) >= 0) /* made with the coupled table: for its design */
        return swimmer_coupled_design_matches(d, name, value, table_value);
    if (!same(d->link_ratio, BETA_LINK_RATIO)) {
        if (name) *name = "link_ratio";
        if (value) *value = d->link_ratio;
        if (table_value) *table_value = BETA_LINK_RATIO;
        return 0;
    }
    here = d->regime == 1 ? d->drag_ratio : d->aspect_ratio;
    table = d->regime == 1 ? BETA_DRAG_RATIO : BETA_ASPECT_RATIO;
    if (name) *name = d->regime == 1 ? "drag_ratio" : "aspect_ratio";
    if (value) *value = here;
    if (table_value) *table_value = table;
    return same(here, table);
}

void swimmer_outputs(const SwimmerData *d, double xi[3], double opt[3])
{
    double beta[3];
    /* beta tables: low Re, high Re (paper), high Re (potential flow), then one per coupled regime */
    const int table = d->regime == 1 ? 0 : d->regime >= 3 ? d->regime : (d->added_mass == 1 ? 1 : 2);
    int i;
    if (!swimmer_coupled_design_matches(d, NULL, NULL, NULL) || xi_at(d, d->time, d->state, xi, NULL) != 0)
        xi[0] = xi[1] = xi[2] = NAN;
    if (!swimmer_frame_table_matches(d, NULL, NULL, NULL) ||
        beta_table_eval(table, d->state[0], d->state[1], beta) != 0) {
        opt[0] = opt[1] = opt[2] = NAN;
        return;
    }
    for (i = 0; i < 2; ++i) beta[i] *= d->length; /* tables are for total length 1 */
    opt[0] = d->state[2] + cos(d->state[4]) * beta[0] - sin(d->state[4]) * beta[1];
    opt[1] = d->state[3] + sin(d->state[4]) * beta[0] + cos(d->state[4]) * beta[1];
    opt[2] = d->state[4] + beta[2];
}
