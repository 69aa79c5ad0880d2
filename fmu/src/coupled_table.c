/* The coupled high-Re connection (regime 3): barycentric interpolation on the model stage's
 * Chebyshev-Lobatto grid (coupled_table.h, from connection_table.npz). Spectrally accurate:
 * the interpolation error the model stage measured is COUPLED_INTERPOLATION_ERROR. */
#include <math.h>

#define SWIMGEOM_COUPLED_DATA
#include "coupled_table.h"

/* Normalised barycentric weights of the n nodes at x (w_j = (-1)^j, halved at the ends). */
static void weights(double x, double w[COUPLED_N])
{
    double sum = 0.0;
    int j;
    for (j = 0; j < COUPLED_N; ++j) {
        const double d = x - COUPLED_NODES[j];
        if (d == 0.0) { /* on a node: its value */
            int k;
            for (k = 0; k < COUPLED_N; ++k) w[k] = k == j;
            return;
        }
        w[j] = ((j % 2) ? -1.0 : 1.0) * ((j == 0 || j == COUPLED_N - 1) ? 0.5 : 1.0) / d;
        sum += w[j];
    }
    for (j = 0; j < COUPLED_N; ++j) w[j] /= sum;
}

int coupled_table_eval(double a1, double a2, double A[6])
{
    const double limit = COUPLED_HALF_WIDTH * (1.0 + 1e-12);
    double w1[COUPLED_N], w2[COUPLED_N];
    int i, j, k;
    if (!(fabs(a1) <= limit && fabs(a2) <= limit)) return -1;
    weights(a1, w1);
    weights(a2, w2);
    for (k = 0; k < 6; ++k) A[k] = 0.0;
    for (i = 0; i < COUPLED_N; ++i) { /* rows: alpha2 */
        double row[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
        for (j = 0; j < COUPLED_N; ++j) {
            const double *node = COUPLED_A + 6 * (i * COUPLED_N + j);
            for (k = 0; k < 6; ++k) row[k] += w1[j] * node[k];
        }
        for (k = 0; k < 6; ++k) A[k] += w2[i] * row[k];
    }
    return 0;
}
