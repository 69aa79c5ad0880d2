/* Bicubic Hermite interpolation of the optimized-frame tables beta(alpha) = (bx, by, btheta).
 * Node values and derivatives (f, f_a1, f_a2, f_a1a2) come from the model stage's bicubic
 * spline, written by swimgeom.fmu.tables into beta_tables.h (total swimmer length 1), each table
 * on its own square grid. */
#include <math.h>

#define SWIMGEOM_BETA_DATA
#include "beta_tables.h"

static void hermite(double u, double h, double w[4])
{
    const double u2 = u * u, u3 = u2 * u;
    w[0] = 2 * u3 - 3 * u2 + 1;
    w[1] = (u3 - 2 * u2 + u) * h;
    w[2] = -2 * u3 + 3 * u2;
    w[3] = (u3 - u2) * h;
}

int beta_table_eval(int table, double a1, double a2, double beta[3])
{
    const int n = BETA_N;
    double lo, h, u, v, wu[4], wv[4];
    int i, j, c;
    if (table < 0 || table >= BETA_TABLES || !isfinite(a1) || !isfinite(a2)) return -1;
    lo = BETA_LO[table];
    h = BETA_STEP[table];
    u = (a1 - lo) / h;
    v = (a2 - lo) / h;
    if (u < -1e-9 || v < -1e-9 || u > n - 1 + 1e-9 || v > n - 1 + 1e-9) return -1;
    i = (int)floor(u);
    j = (int)floor(v);
    if (i > n - 2) i = n - 2;
    if (j > n - 2) j = n - 2;
    if (i < 0) i = 0;
    if (j < 0) j = 0;
    hermite(u - i, h, wu);
    hermite(v - j, h, wv);
    for (c = 0; c < 3; ++c) {
        const double *t = BETA_DATA[table][c];
        double s = 0.0;
        int p, q;
        for (p = 0; p < 2; ++p)
            for (q = 0; q < 2; ++q) {
                const double *node = t + 4 * ((j + q) * n + (i + p));
                /* node = [f, f_a1, f_a2, f_a1a2]; weights: value (0, 2), slope (1, 3) */
                s += node[0] * wu[2 * p] * wv[2 * q] + node[1] * wu[2 * p + 1] * wv[2 * q]
                   + node[2] * wu[2 * p] * wv[2 * q + 1] + node[3] * wu[2 * p + 1] * wv[2 * q + 1];
            }
        beta[c] = s;
    }
    return 0;
}
