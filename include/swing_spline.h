/* swing_spline.h - uniform cubic B-spline trajectories (report section 1.3.3, eq. 1.19-1.22, 2.5-2.8).
 * A joint trajectory has n = m+1 control points p_0..p_m over [0, t_f] with m-2 fully defined
 * segments of length h = t_f/(m-2). Segment s (0 <= s <= m-3) covers [s h, (s+1) h] and uses
 * p_s..p_{s+3}; with u = t/h - s in [0,1] (eq. 1.19),
 *   q(u)   = [u^3 u^2 u 1] (1/6) M_B [p_s p_{s+1} p_{s+2} p_{s+3}]^T        (eq. 1.20)
 *   qd     = (1/h)  dq/du,   qdd = (1/h^2) d2q/du2                          (eq. 1.21)
 * so q(0) = (p_0 + 4 p_1 + p_2)/6 and qd(0) = (p_2 - p_0)/(2h) (eq. 2.5, 2.6), likewise at t_f. */
#ifndef SWING_SPLINE_H
#define SWING_SPLINE_H

#define SWING_SPLINE_MIN_CTRL 5     /* fewer leaves no free control point once the BCs hold */
#define SWING_SPLINE_MAX_CTRL 64

/* Basis weights at u in [0,1]: b[a] multiplies p_{s+a}; db = d/du, ddb = d2/du2. */
void swing_spline_basis(double u, double b[4], double db[4], double ddb[4]);

/* Segment index and local parameter for time t (clamped to [0, t_f]). */
void swing_spline_locate(int n_ctrl, double tf_s, double t_s, int *seg, double *u);

/* Evaluate one joint at t: q, qd, qdd (any output may be NULL). p has n_ctrl entries. */
void swing_spline_eval(int n_ctrl, const double *p, double tf_s, double t_s,
                       double *q, double *qd, double *qdd);

/* Boundary elimination (eq. 2.5-2.8). The free points of a joint are p_2..p_{m-2} (n_ctrl-4 of
 * them); p_0, p_1, p_{m-1}, p_m follow from the boundary state exactly:
 *   p_0 = p_2 - 2h w0,  p_1 = (6 th0 - p_0 - p_2)/4,  p_m = p_{m-2} + 2h wf,  p_{m-1} = ...
 * bc = {theta0, omega0, thetaf, omegaf} for this joint. Writes all n_ctrl points to p. */
void swing_spline_expand(int n_ctrl, double tf_s, const double bc[4], const double *free_pts,
                         double *p);

/* General boundary conditions (the report's eq. 2.5-2.8 generalised): at each end of a joint's
 * spline, each of q, qd, qdd is fixed or free. With h = t_f/(m-2), the end functionals of the
 * three end points (a, b, c) = (p_0, p_1, p_2) at the start, (p_m, p_{m-1}, p_{m-2}) at the end, are
 *   a + 4b + c = 6 q,   c - a = +-2 h qd (+ start, - end),   a - 2b + c = h^2 qdd,
 * and every fixed value eliminates one point, outermost first: k fixed values eliminate
 * a (k >= 1), b (k >= 2), c (k = 3); the remaining points are free decision variables.
 * An eliminated point is p = e0 + sum_k c_k p_{f_k} + e1 h + e2 h^2 (e2 != 0 only with a
 * fixed non-zero qdd). Mask SWING_BC_Q | SWING_BC_QD is eq. 2.5-2.8 (swing_spline_expand). */
#define SWING_BC_Q 1u
#define SWING_BC_QD 2u
#define SWING_BC_QDD 4u
#define SWING_BC_DEFAULT (SWING_BC_Q | SWING_BC_QD)

typedef struct swing_spline_bc {
    unsigned fixed[2];       /* [0] start, [1] end: SWING_BC_* of the fixed quantities */
    double val[2][3];        /* q [rad], qd [rad/s], qdd [rad/s^2] per end (fixed ones used) */
} swing_spline_bc;

typedef struct swing_spline_dep {
    int n;                   /* number of free points it depends on (0..2); -1: point is free */
    int f[2];                /* their point indices */
    double c[2];             /* and coefficients */
    double e0, e1, e2;       /* constant, h and h^2 terms */
} swing_spline_dep;

/* A default bc (q, qd fixed at both ends) from {theta0, omega0, thetaf, omegaf}. */
void swing_spline_bc_from4(const double bc4[4], swing_spline_bc *bc);

/* Free points of a joint: p_lo..p_hi (hi - lo + 1 of them, may be 0). Returns
 * SWING_STATUS_EINVAL when the two ends' eliminations collide (too few points). */
int swing_spline_bc_layout(int n_ctrl, const swing_spline_bc *bc, int *lo, int *hi);

/* How each of the n_ctrl points follows from the free ones (dep[j].n = -1 for a free point). */
void swing_spline_bc_deps(int n_ctrl, const swing_spline_bc *bc, swing_spline_dep *dep);

/* All n_ctrl points from the free ones p_lo..p_hi (free_pts[0] is p_lo). For the default mask
 * this is swing_spline_expand, bit for bit. */
void swing_spline_expand_bc(int n_ctrl, double tf_s, const swing_spline_bc *bc,
                            const double *free_pts, double *p);

/* Derivative of the eliminated points with respect to h (they are affine in h):
 * dp_dh[0..n_ctrl-1], zero for the free points. */
void swing_spline_expand_dh(int n_ctrl, const double bc[4], double *dp_dh);

/* Control points reproducing the cubic polynomial that meets bc over [0, t_f] exactly
 * (the report's initial guess, Figure 3.2): p_j = c(t_j) - h^2/6 c''(t_j), t_j = (j-1) h. */
void swing_spline_fit_cubic(int n_ctrl, double tf_s, const double bc[4], double *p);

/* The cubic polynomial itself: q, qd, qdd at t (outputs may be NULL). */
void swing_cubic_eval(double tf_s, const double bc[4], double t_s, double *q, double *qd,
                      double *qdd);

/* Refit a spline to n_new points (least squares on a dense grid with the BCs kept exact);
 * exact whenever (n_new-3) is a multiple of (n_old-3) (knot refinement). */
int swing_spline_refit(int n_old, const double *p_old, int n_new, double tf_s, const double bc[4],
                       double *p_new);

#endif
