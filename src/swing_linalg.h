/* swing_linalg.h - small dense linear algebra for the host library and the optimiser (double).
 * Matrices are row-major, n x n with leading dimension n unless stated. No allocation. */
#ifndef SWING_LINALG_H
#define SWING_LINALG_H

/* In-place Cholesky A = L L^T (lower triangle overwritten). Returns 0 or -1 if not SPD. */
int swing_chol_factor(double *A, int n);
/* Solve L L^T x = b in place (b overwritten by x) with the factor from swing_chol_factor. */
void swing_chol_solve(const double *L, int n, double *b);

/* LU with partial pivoting, in place; piv[n]. Returns 0 or -1 if singular. */
int swing_lu_factor(double *A, int n, int *piv);
/* Solve A x = b in place with the LU factors. */
void swing_lu_solve(const double *LU, int n, const int *piv, double *b);
/* Inverse of A (n <= 16) into Ainv using LU; returns 0 or -1 if singular. */
int swing_mat_inverse(const double *A, int n, double *Ainv);

/* Symmetric eigen-decomposition by cyclic Jacobi: A (destroyed) = V diag(evals) V^T,
 * V column j is eigenvector j. Returns 0, or -1 if it did not converge in 100 sweeps. */
int swing_sym_eig(double *A, int n, double *evals, double *V);

#endif
