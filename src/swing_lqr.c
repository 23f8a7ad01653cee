/* swing_lqr.c - CARE by the matrix sign function (Roberts/Byers, determinant scaling) and the
 * tracking-error LQR gain of the report (eq. 1.7, 1.13, 1.14). */
#include <math.h>
#include <string.h>
#include "swing_lqr.h"
#include "swing_linalg.h"
#include "swing_status.h"

#define NN (2 * SWING_LQR_MAX_N)

static void matmul(int r, int k, int c, const double *X, const double *Y, double *Z)
{
    int i, j, l;
    for (i = 0; i < r; i++)
        for (j = 0; j < c; j++) {
            double s = 0.0;
            for (l = 0; l < k; l++)
                s += X[i * k + l] * Y[l * c + j];
            Z[i * c + j] = s;
        }
}

/* S = B R^-1 B' (n x n). */
static int brb(int n, int m, const double *B, const double *R, double *S)
{
    double Ri[SWING_LQR_MAX_M * SWING_LQR_MAX_M], T[SWING_LQR_MAX_N * SWING_LQR_MAX_M];
    double Bt[SWING_LQR_MAX_M * SWING_LQR_MAX_N];
    int i, j;
    if (swing_mat_inverse(R, m, Ri) != 0)
        return -1;
    for (i = 0; i < n; i++)
        for (j = 0; j < m; j++)
            Bt[j * n + i] = B[i * m + j];
    matmul(n, m, m, B, Ri, T);
    matmul(n, m, n, T, Bt, S);
    return 0;
}

double swing_lqr_residual(int n, int m, const double *A, const double *B, const double *Q,
                          const double *R, const double *P)
{
    double S[SWING_LQR_MAX_N * SWING_LQR_MAX_N], PS[SWING_LQR_MAX_N * SWING_LQR_MAX_N];
    double PSP[SWING_LQR_MAX_N * SWING_LQR_MAX_N], r2 = 0.0;
    int i, j, k;
    if (brb(n, m, B, R, S) != 0)
        return HUGE_VAL;
    matmul(n, n, n, P, S, PS);
    matmul(n, n, n, PS, P, PSP);
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++) {
            double v = Q[i * n + j] - PSP[i * n + j];
            for (k = 0; k < n; k++)
                v += A[k * n + i] * P[k * n + j] + P[i * n + k] * A[k * n + j];
            r2 += v * v;
        }
    return sqrt(r2);
}

int swing_lqr_care(int n, int m, const double *A, const double *B, const double *Q,
                   const double *R, double *P, double *K)
{
    double Z[NN * NN], Zi[NN * NN], S[SWING_LQR_MAX_N * SWING_LQR_MAX_N];
    double LU[NN * NN], Mls[SWING_LQR_MAX_N * SWING_LQR_MAX_N];
    double Rl[SWING_LQR_MAX_N * SWING_LQR_MAX_N], Ri[SWING_LQR_MAX_M * SWING_LQR_MAX_M];
    double T[SWING_LQR_MAX_M * SWING_LQR_MAX_N], Bt[SWING_LQR_MAX_M * SWING_LQR_MAX_N];
    int piv[NN] = {0}, N = 2 * n, i, j, k, it;
    if (n < 1 || n > SWING_LQR_MAX_N || m < 1 || m > SWING_LQR_MAX_M)
        return SWING_STATUS_EINVAL;
    if (brb(n, m, B, R, S) != 0)
        return SWING_STATUS_ENUMERIC;
    /* Hamiltonian H = [A, -S; -Q, -A'] */
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++) {
            Z[i * N + j] = A[i * n + j];
            Z[i * N + n + j] = -S[i * n + j];
            Z[(n + i) * N + j] = -Q[i * n + j];
            Z[(n + i) * N + n + j] = -A[j * n + i];
        }
    for (it = 0; it < 100; it++) {
        double det = 1.0, c, diff = 0.0, norm = 0.0;
        memcpy(LU, Z, sizeof(double) * (size_t)(N * N));
        if (swing_lu_factor(LU, N, piv) != 0)
            return SWING_STATUS_ENUMERIC; /* eigenvalue on the imaginary axis */
        for (i = 0; i < N; i++)
            det *= fabs(LU[i * N + i]);
        c = pow(det, 1.0 / N);
        if (swing_mat_inverse(Z, N, Zi) != 0)
            return SWING_STATUS_ENUMERIC;
        for (i = 0; i < N * N; i++) {
            const double zn = 0.5 * (Z[i] / c + c * Zi[i]);
            diff += fabs(zn - Z[i]);
            norm += fabs(zn);
            Z[i] = zn;
        }
        if (diff <= 1e-13 * norm)
            break;
    }
    if (it == 100)
        return SWING_STATUS_ENUMERIC;
    /* [W12; W22 + I] P = -[W11 + I; W21], by normal equations (2n x n, full column rank) */
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++) {
            double a = 0.0, b = 0.0;
            for (k = 0; k < N; k++) {
                const double lk_i = (k < n) ? Z[k * N + n + i] : Z[k * N + n + i] + (k - n == i);
                const double lk_j = (k < n) ? Z[k * N + n + j] : Z[k * N + n + j] + (k - n == j);
                const double rk_j = (k < n) ? -(Z[k * N + j] + (k == j)) : -Z[k * N + j];
                a += lk_i * lk_j;
                b += lk_i * rk_j;
            }
            Mls[i * n + j] = a;
            Rl[i * n + j] = b;
        }
    if (swing_lu_factor(Mls, n, piv) != 0)
        return SWING_STATUS_ENUMERIC;
    for (j = 0; j < n; j++) {
        double col[SWING_LQR_MAX_N];
        for (i = 0; i < n; i++)
            col[i] = Rl[i * n + j];
        swing_lu_solve(Mls, n, piv, col);
        for (i = 0; i < n; i++)
            P[i * n + j] = col[i];
    }
    for (i = 0; i < n; i++)
        for (j = 0; j < i; j++)
            P[i * n + j] = P[j * n + i] = 0.5 * (P[i * n + j] + P[j * n + i]);
    /* K = R^-1 B' P (eq. 1.13) */
    if (swing_mat_inverse(R, m, Ri) != 0)
        return SWING_STATUS_ENUMERIC;
    for (i = 0; i < n; i++)
        for (j = 0; j < m; j++)
            Bt[j * n + i] = B[i * m + j];
    matmul(m, n, n, Bt, P, T);
    matmul(m, m, n, Ri, T, K);
    for (i = 0; i < m * n; i++)
        if (!isfinite(K[i]))
            return SWING_STATUS_ENUMERIC;
    return SWING_STATUS_OK;
}

int swing_lqr_error_gain(const double q_diag[4], const double r_diag[2], double K[2][4])
{
    double A[16] = {0}, B[8] = {0}, Q[16] = {0}, R[4] = {0}, P[16];
    int i;
    A[0 * 4 + 2] = A[1 * 4 + 3] = 1.0; /* eq. 1.7 */
    B[2 * 2 + 0] = B[3 * 2 + 1] = 1.0;
    for (i = 0; i < 4; i++)
        Q[i * 4 + i] = q_diag[i];
    R[0] = r_diag[0];
    R[3] = r_diag[1];
    return swing_lqr_care(4, 2, A, B, Q, R, P, &K[0][0]);
}
