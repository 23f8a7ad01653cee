/* test_qp.c - the two QP methods agree with each other and with the KKT conditions. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "swing_test.h"
#include "swing_qp.h"

static double rnd(unsigned *s)
{
    *s = *s * 1103515245u + 12345u;
    return ((*s >> 8) & 0xFFFF) / 65535.0 * 2.0 - 1.0;
}

/* Random strictly convex QPs with many inequality rows, some of them active. */
static void qp_active_set_should_match_interior_point(void)
{
    enum { N = 9, M = 120 };
    static double H[N * N], g[N], G[M * N], h[M], x1[N], x2[N], l1[M], l2[M], B[N * N];
    static double work[8 * (N * N + 5 * N + 8 * M + 2 * N * N + 7 * N + 2 + M)];
    unsigned seed = 12345u;
    int trial, i, j, k, it1, it2;
    for (trial = 0; trial < 50; trial++) {
        double gl, worst = 0.0;
        for (i = 0; i < N * N; i++)
            B[i] = rnd(&seed);
        for (i = 0; i < N; i++)
            for (j = 0; j < N; j++) {
                double s = (i == j) ? 0.1 : 0.0;
                for (k = 0; k < N; k++)
                    s += B[k * N + i] * B[k * N + j];
                H[i * N + j] = s;
            }
        for (i = 0; i < N; i++)
            g[i] = 3.0 * rnd(&seed);
        for (i = 0; i < M * N; i++)
            G[i] = rnd(&seed);
        for (i = 0; i < M; i++)
            h[i] = 0.8 + 0.7 * rnd(&seed); /* x = 0 strictly feasible: the QP has a solution */
        CHECK_INT(swing_qp_solve(N, M, H, g, G, h, x1, l1, work, &it1), SWING_QP_SOLVED);
        /* the interior-point method is the independent cross-check; it may stop at its
         * iteration cap a little short of 1e-9, hence the looser agreement */
        CHECK(swing_qp_solve_ipm(N, M, H, g, G, h, x2, l2, work, &it2) != SWING_QP_NUMERIC);
        for (i = 0; i < N; i++)
            CHECK_NEAR(x1[i], x2[i], 1e-5);
        /* KKT of the active-set solution: stationarity, feasibility, complementarity */
        for (i = 0; i < N; i++) {
            gl = g[i];
            for (j = 0; j < N; j++)
                gl += H[i * N + j] * x1[j];
            for (k = 0; k < M; k++)
                gl += G[k * N + i] * l1[k];
            if (fabs(gl) > worst)
                worst = fabs(gl);
        }
        CHECK(worst < 1e-9);
        for (k = 0; k < M; k++) {
            double s = h[k];
            for (j = 0; j < N; j++)
                s -= G[k * N + j] * x1[j];
            CHECK(s > -1e-9);
            CHECK(l1[k] >= 0.0);
            CHECK(l1[k] * fabs(s) < 1e-8);
        }
    }
}

/* Rows in the SQP's pairs: c_r + a_r d <= t and -c_r - a_r d <= t (the two sides of a bound
 * beside the elastic slack t, the last variable): the active-set scan evaluates such a pair with
 * one dot product. KKT to 1e-9, and the same x as with the pairs broken (one row of each pair
 * scaled by 1 + 2^-20: the scan's unpaired path). */
static void qp_paired_rows_should_meet_kkt_and_match_unpaired(void)
{
    enum { N = 9, P = 60, M = 2 * P + 1 };
    static double H[N * N], g[N], G[M * N], h[M], x1[N], x2[N], l1[M], l2[M], B[N * N];
    static double work[8 * (N * N + 5 * N + 8 * M + 3 * N * N + 7 * N + 2 + 3 * M)];
    unsigned seed = 777u;
    int trial, i, j, k, it1, it2, nact = 0;
    for (trial = 0; trial < 50; trial++) {
        double gl, worst = 0.0;
        for (i = 0; i < N * N; i++)
            B[i] = rnd(&seed);
        for (i = 0; i < N; i++)
            for (j = 0; j < N; j++) {
                double s = (i == j) ? 0.1 : 0.0;
                for (k = 0; k < N; k++)
                    s += B[k * N + i] * B[k * N + j];
                H[i * N + j] = s;
            }
        for (i = 0; i < N; i++)
            g[i] = 3.0 * rnd(&seed);
        g[N - 1] = 2.0 + rnd(&seed); /* the slack's price */
        memset(G, 0, sizeof(G));
        for (k = 0; k < P; k++) {
            const double c = 0.6 * rnd(&seed) - 0.5; /* |c| < 1.1: some pairs violated at 0 */
            for (j = 0; j < N - 1; j++) {
                /* sparse rows like the torque rows: about half the columns */
                const double a = (rnd(&seed) > 0.0) ? rnd(&seed) : 0.0;
                G[(2 * k) * N + j] = a;
                G[(2 * k + 1) * N + j] = -a;
            }
            G[(2 * k) * N + N - 1] = G[(2 * k + 1) * N + N - 1] = -1.0;
            h[2 * k] = 1.0 - c;
            h[2 * k + 1] = 1.0 + c;
        }
        G[(M - 1) * N + N - 1] = -1.0; /* t >= 0 */
        h[M - 1] = 0.0;
        /* the KKT conditions below prove x1 the optimum (strictly convex); the interior-point
         * method stops short on this degenerate structure (its iteration cap), so no cross-check */
        CHECK_INT(swing_qp_solve(N, M, H, g, G, h, x1, l1, work, &it1), SWING_QP_SOLVED);
        for (i = 0; i < N; i++) {
            gl = g[i];
            for (j = 0; j < N; j++)
                gl += H[i * N + j] * x1[j];
            for (k = 0; k < M; k++)
                gl += G[k * N + i] * l1[k];
            if (fabs(gl) > worst)
                worst = fabs(gl);
        }
        CHECK(worst < 1e-9);
        for (k = 0; k < M; k++) {
            double s = h[k];
            for (j = 0; j < N; j++)
                s -= G[k * N + j] * x1[j];
            CHECK(s > -1e-9);
            CHECK(l1[k] >= 0.0);
            CHECK(l1[k] * fabs(s) < 1e-8);
            nact += l1[k] > 0.0;
        }
        /* break every pair (scale the second row and its bound): the same QP, unpaired */
        for (k = 0; k < P; k++) {
            for (j = 0; j < N; j++)
                G[(2 * k + 1) * N + j] *= 1.0 + 0x1p-20;
            h[2 * k + 1] *= 1.0 + 0x1p-20;
        }
        CHECK_INT(swing_qp_solve(N, M, H, g, G, h, x2, l2, work, &it2), SWING_QP_SOLVED);
        for (i = 0; i < N; i++)
            CHECK_NEAR(x1[i], x2[i], 1e-9);
    }
    CHECK(nact > 50); /* the pairs were active, not just present */
}

static void qp_should_report_infeasible(void)
{
    /* x <= -1 and -x <= -1 (x >= 1): no solution */
    const double H[1] = {1.0}, g[1] = {0.0}, G[2] = {1.0, -1.0}, h[2] = {-1.0, -1.0};
    double x[1], lam[2], work[64];
    int it;
    CHECK_INT(swing_qp_solve(1, 2, H, g, G, h, x, lam, work, &it), SWING_QP_INFEASIBLE);
}

int main(void)
{
    RUN(qp_active_set_should_match_interior_point);
    RUN(qp_paired_rows_should_meet_kkt_and_match_unpaired);
    RUN(qp_should_report_infeasible);
    return TEST_SUMMARY();
}
