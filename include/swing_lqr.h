/* swing_lqr.h - LQR gain from the continuous algebraic Riccati equation (report eq. 1.12-1.14):
 * A'P + PA - P B R^-1 B' P + Q = 0, K = R^-1 B' P; general small dense solver (matrix sign
 * function of the Hamiltonian, determinant scaling), double precision. */
#ifndef SWING_LQR_H
#define SWING_LQR_H

#define SWING_LQR_MAX_N 8
#define SWING_LQR_MAX_M 4

/* n states (<= 8), m inputs (<= 4); A n x n, B n x m, Q n x n (sym PSD), R m x m (sym PD),
 * all row-major. Outputs P (n x n) and K (m x n). Returns OK, EINVAL or ENUMERIC. */
int swing_lqr_care(int n, int m, const double *A, const double *B, const double *Q,
                   const double *R, double *P, double *K);

/* Frobenius norm of the Riccati residual A'P + PA - P B R^-1 B' P + Q. */
double swing_lqr_residual(int n, int m, const double *A, const double *B, const double *Q,
                          const double *R, const double *P);

/* The gain for the tracking-error dynamics of eq. 1.7 (x = [e; e_dot], A = [0 I; 0 0],
 * B = [0; I]) with Q = diag(q_diag[4]), R = diag(r_diag[2]): u = -K x, K[2][4] row-major. */
int swing_lqr_error_gain(const double q_diag[4], const double r_diag[2], double K[2][4]);

#endif
