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
    for (k = 0; k < n; k++) {
        if (piv[k] != k) {
            double t = b[k];
            b[k] = b[piv[k]];
            b[piv[k]] = t;
        }
        for (i = k + 1; i < n; i++)
            b[i] -= LU[i * n + k] * b[k];
    }
    for (i = n - 1; i >= 0; i--) {
        double s = b[i];
        for (k = i + 1; k < n; k++)
            s -= LU[i * n + k] * b[k];
        b[i] = s / LU[i * n + i];
    }
}

int swing_mat_inverse(const double *A, int n, double *Ainv)
{
    double LU[256], col[16];
    int piv[16], i, j;
    if (n > 16)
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
