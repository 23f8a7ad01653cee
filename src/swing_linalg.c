/* swing_linalg.c - Cholesky and LU for small dense systems (double, no allocation). */
#include <math.h>
#include "swing_linalg.h"

int swing_chol_factor(double *A, int n)
{
    int i, j, k;
    for (j = 0; j < n; j++) {
        double d = A[j * n + j];
        for (k = 0; k < j; k++)
            d -= A[j * n + k] * A[j * n + k];
        if (!(d > 0.0))
            return -1;
        d = sqrt(d);
        A[j * n + j] = d;
        for (i = j + 1; i < n; i++) {
            double s = A[i * n + j];
            for (k = 0; k < j; k++)
                s -= A[i * n + k] * A[j * n + k];
            A[i * n + j] = s / d;
        }
    }
    return 0;
}

void swing_chol_solve(const double *L, int n, double *b)
{
    int i, k;
    for (i = 0; i < n; i++) {
        double s = b[i];
        for (k = 0; k < i; k++)
            s -= L[i * n + k] * b[k];
        b[i] = s / L[i * n + i];
    }
    for (i = n - 1; i >= 0; i--) {
        double s = b[i];
        for (k = i + 1; k < n; k++)
            s -= L[k * n + i] * b[k];
        b[i] = s / L[i * n + i];
    }
}

int swing_lu_factor(double *A, int n, int *piv)
{
    int i, j, k;
    for (k = 0; k < n; k++) {
        int p = k;
        double big = fabs(A[k * n + k]);
        for (i = k + 1; i < n; i++)
            if (fabs(A[i * n + k]) > big) {
                big = fabs(A[i * n + k]);
                p = i;
            }
        piv[k] = p;
        if (!(big > 0.0))
            return -1;
        if (p != k)
            for (j = 0; j < n; j++) {
                double t = A[k * n + j];
                A[k * n + j] = A[p * n + j];
                A[p * n + j] = t;
            }
        for (i = k + 1; i < n; i++) {
            double f = A[i * n + k] / A[k * n + k];
            A[i * n + k] = f;
            for (j = k + 1; j < n; j++)
                A[i * n + j] -= f * A[k * n + j];
        }
    }
    return 0;
}

void swing_lu_solve(const double *LU, int n, const int *piv, double *b)
{
    int i, k;
    /* the factorisation swapped whole rows (L included): permute b first, then L y = P b */
    for (k = 0; k < n; k++)
        if (piv[k] != k) {
            double t = b[k];
            b[k] = b[piv[k]];
            b[piv[k]] = t;
        }
    for (k = 0; k < n; k++)
        for (i = k + 1; i < n; i++)
            b[i] -= LU[i * n + k] * b[k];
    for (i = n - 1; i >= 0; i--) {
        double s = b[i];
        for (k = i + 1; k < n; k++)
            s -= LU[i * n + k] * b[k];
        b[i] = s / LU[i * n + i];
    }
}

int swing_mat_inverse(const double *A, int n, double *Ainv)
{
    double LU[256] = {0}, col[16] = {0};
    int piv[16] = {0}, i, j;
    if (n < 1 || n > 16)
        return -1;
    for (i = 0; i < n * n; i++)
        LU[i] = A[i];
    if (swing_lu_factor(LU, n, piv) != 0)
        return -1;
    for (j = 0; j < n; j++) {
        for (i = 0; i < n; i++)
            col[i] = (i == j) ? 1.0 : 0.0;
        swing_lu_solve(LU, n, piv, col);
        for (i = 0; i < n; i++)
            Ainv[i * n + j] = col[i];
    }
    return 0;
}

int swing_sym_eig(double *A, int n, double *evals, double *V)
{
    int i, j, p, q, sweep;
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++)
            V[i * n + j] = (i == j) ? 1.0 : 0.0;
    for (sweep = 0; sweep < 100; sweep++) {
        double off = 0.0, tot = 0.0;
        for (p = 0; p < n; p++)
            for (q = 0; q < n; q++) {
                tot += A[p * n + q] * A[p * n + q];
                if (p != q)
                    off += A[p * n + q] * A[p * n + q];
            }
        if (off <= 1e-30 * tot || off == 0.0)
            break;
        for (p = 0; p < n - 1; p++)
            for (q = p + 1; q < n; q++) {
                double apq = A[p * n + q], theta, t, c, s;
                int k;
                if (fabs(apq) < 1e-300)
                    continue;
                theta = (A[q * n + q] - A[p * n + p]) / (2.0 * apq);
                t = (theta >= 0 ? 1.0 : -1.0) / (fabs(theta) + sqrt(theta * theta + 1.0));
                c = 1.0 / sqrt(t * t + 1.0);
                s = t * c;
                for (k = 0; k < n; k++) { /* A <- A J */
                    double akp = A[k * n + p], akq = A[k * n + q];
                    A[k * n + p] = c * akp - s * akq;
                    A[k * n + q] = s * akp + c * akq;
                }
                for (k = 0; k < n; k++) { /* A <- J' A */
                    double apk = A[p * n + k], aqk = A[q * n + k];
                    A[p * n + k] = c * apk - s * aqk;
                    A[q * n + k] = s * apk + c * aqk;
                }
                for (k = 0; k < n; k++) {
                    double vkp = V[k * n + p], vkq = V[k * n + q];
                    V[k * n + p] = c * vkp - s * vkq;
                    V[k * n + q] = s * vkp + c * vkq;
                }
            }
    }
    for (i = 0; i < n; i++)
        evals[i] = A[i * n + i];
    return sweep < 100 ? 0 : -1;
}
