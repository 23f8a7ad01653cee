/* swing_problem.h - the optimisation problem of report section 2.5 in the decision vector
 * x = [free points of joint 1 (p_2..p_{m-2}), free points of joint 2, t_f (if free)]:
 * boundary conditions (eq. 2.5-2.8) are eliminated exactly (swing_spline_expand); more
 * generally q, qd, qdd at each end of each joint are fixed (eliminated) or free (their points
 * stay in x), optionally boxed (swing_spline_bc, swing_problem_set_bc).
 * Objective: effort J = 1/2 int |tau|^2 dt (eq. 2.1), tau from inverse dynamics along the
 * spline (exact model, q = q_d: computed torque tracks perfectly), Gauss-Legendre quadrature
 * per segment; plus the soft torque penalty of eq. 2.17-2.18 when selected.
 * Inequalities c(x) <= 0: hard torque bounds on a grid, velocity bounds (convex hull of the
 * derivative control points, eq. 2.13-2.15 multiplied through by h, or pointwise). */
#ifndef SWING_PROBLEM_H
#define SWING_PROBLEM_H

#include "swing_model.h"
#include "swing_spline.h"
#include "swing_task.h"

#define SWING_PROBLEM_MAX_QUAD 24
#define SWING_PROBLEM_MAX_PTS 4096      /* torque-grid points (segment, u) */
#define SWING_PROBLEM_MAX_NX (2 * (SWING_SPLINE_MAX_CTRL - 4) + 1)
#define SWING_PROBLEM_MAX_BOX 24       /* 2 ends x 2 joints x 3 values x 2 sides */
#define SWING_PROBLEM_TARGET_TOL_M 1e-4  /* landing rows: |x_land - target x| <= this */
#define SWING_PROBLEM_DEFAULT_QUAD 10   /* J converged to < 1e-9 relative (tests/test_problem.c) */

typedef struct swing_problem {
    swing_model model;
    int n_ctrl, nseg, nx;
    /* decision vector: joint j's free points p_lo[j]..p_hi[j] (nfree[j] of them) at
     * x[xoff[j]..], then t_f at x[itf] when free. Default bcs: p_2..p_{m-2}, as eq. 2.5-2.8. */
    int lo[2], hi[2], nfree[2], xoff[2], itf;
    int tf_free;                 /* 1: x[itf] is t_f; 0: t_f fixed at tf_fixed_s */
    double tf_fixed_s;
    double bc[2][4];             /* per joint: theta0, omega0, thetaf, omegaf (fixed or guess) */
    swing_spline_bc bcs[2];      /* per joint: which end quantities are fixed, their values */
    double tf_min_s, tf_max_s;
    double pt_bound_rad;         /* |free point| <= this (keeps search bounded) */
    int nquad;
    double quad_u[SWING_PROBLEM_MAX_QUAD], quad_w[SWING_PROBLEM_MAX_QUAD]; /* on [0,1] */
    swing_tau_mode tau_mode;
    double tau_max_Nm[2], tau_weight;
    swing_vel_mode vel_mode;
    double qd_max_rad_s[2];
    int npts;                    /* constraint grid: point k at segment pt_seg[k], u = pt_u[k] */
    int pt_seg[SWING_PROBLEM_MAX_PTS];
    double pt_u[SWING_PROBLEM_MAX_PTS];
    double tau_shrink_Nm;        /* hard bound imposed as tau_max - tau_shrink (>= 0) */
    double tau_shrink_base_Nm;   /* its initial value, 1e-7 tau_max (solver tolerance) */
    /* boxes on free end values: rows sign (value - bound) <= 0, value k (q, qd, qdd) of joint
     * box_j at end box_e (0: t = 0, 1: t_f); after the grid and hull rows */
    int nbox;
    int box_j[SWING_PROBLEM_MAX_BOX], box_e[SWING_PROBLEM_MAX_BOX], box_k[SWING_PROBLEM_MAX_BOX];
    double box_sign[SWING_PROBLEM_MAX_BOX], box_bound[SWING_PROBLEM_MAX_BOX];
    /* derived by swing_problem_set_bc: how each control point follows from the free ones
     * (swing_spline_bc_deps), its slope in h (dpdh = e1) and 2 e2 (d2pdh2) */
    swing_spline_dep dep[2][SWING_SPLINE_MAX_CTRL];
    double dpdh[2][SWING_SPLINE_MAX_CTRL];
    double d2pdh2[2][SWING_SPLINE_MAX_CTRL];
    int has_h2;                  /* some d2pdh2 != 0 (a fixed non-zero qdd) */
    /* throw to a target (issue 12): the payload, released at t_f from the tip (position and
     * velocity of the spline's end state), flies ballistically (no drag) and lands on y = target
     * y at x_land; rows +-(x_land - target x) - target_tol_m <= 0, after the box rows */
    int target_on;
    double target_xy_m[2], target_tol_m;
    /* target_objective = motion+stop (issue 12, swing_relstop.h): a quadratic model of the
     * planned stop's effort over the release state z = {q1, q2, qd1, qd2, qdd1, qdd2} at t_f,
     * g' (z - z0) + 1/2 (z - z0)' H (z - z0) (H 6 x 6 row-major), added to the objective f
     * (not to the effort), with exact first and second derivatives through the spline */
    int relcost_on;
    double relcost_z0[6], relcost_g[6], relcost_H[36];
    /* torque rate (issue 13): |dtau_i/dt| <= taud_max_i at the rate grid, both one-sided values
     * at every knot (the spline's jerk is piecewise constant); rows after all others */
    int taud_on;
    double taud_max_Nm_s[2];
    double taud_shrink_Nm_s;     /* bound imposed as taud_max - taud_shrink (>= 0) */
    int nrpts;                   /* rate grid: point k at segment rpt_seg[k], u = rpt_u[k] */
    int rpt_seg[SWING_PROBLEM_MAX_PTS];
    double rpt_u[SWING_PROBLEM_MAX_PTS];
    int objective;               /* swing_objective; the time term applies while t_f is free
                                    and the torque mode is not soft (the soft pre-phase and a
                                    fixed-t_f solve minimise the effort) */
    double time_weight;          /* w of J + w t_f */
} swing_problem;

/* Set up from a task with its n_ctrl (n_ctrl may be overridden: pass 0 to use the task's).
 * Torque grid: task->tau_points per segment. Returns OK or EINVAL. */
int swing_problem_init(swing_problem *pb, const swing_task *task, int n_ctrl);

/* Boundary conditions of joint j at end e (0: t = 0, 1: t = t_f): fixed = SWING_BC_* mask,
 * val = q, qd, qdd (fixed values; the others start free ones: bc[][]); lo/hi (may be NULL)
 * box the free values (-inf/+inf: none; a box on a fixed value is ignored). Re-lays out x (t_f
 * stays free or fixed). Returns EINVAL when the ends collide (too few points) or too many boxes.
 * Smooth ends (issue 13, qdd = 0 at an end): fixed |= SWING_BC_QDD with val[2] = 0. */
int swing_problem_set_bc(swing_problem *pb, int j, int e, unsigned fixed, const double val[3],
                         const double lo[3], const double hi[3]);

/* Fix t_f (removes it from x) or free it again. */
void swing_problem_fix_tf(swing_problem *pb, double tf_s);
void swing_problem_free_tf(swing_problem *pb);

/* Control points P (2 x n_ctrl, row-major, stride SWING_SPLINE_MAX_CTRL) and t_f from x. */
double swing_problem_expand(const swing_problem *pb, const double *x,
                            double P[2][SWING_SPLINE_MAX_CTRL]);
/* x from control points (free entries) and t_f. */
void swing_problem_pack(const swing_problem *pb, double P[2][SWING_SPLINE_MAX_CTRL],
                        double tf_s, double *x);

/* Objective J(x) (effort, plus soft penalty if selected). grad[nx] and the Gauss-Newton
 * Hessian H[nx*nx] (row-major; J is a sum of squares of quadrature residuals) may be NULL.
 * effort_out (may be NULL) receives the effort part alone. */
double swing_problem_objective(const swing_problem *pb, const double *x, double *grad, double *H,
                               double *effort_out);

/* Number of inequality rows c(x) <= 0 (torque grid rows, velocity rows, end-value boxes). */
int swing_problem_ncon(const swing_problem *pb);
/* c[ncon] and its Jacobian Jc[ncon*nx] (row-major, may be NULL). Rows are scaled by the bound
 * (c = tau/tau_max - 1 etc.), so c is a relative violation. */
void swing_problem_constraints(const swing_problem *pb, const double *x, double *c, double *Jc);
/* Exact Hessian of the Lagrangian f + sum lam_i c_i (lam may be NULL: objective only) into
 * H[nx*nx]: second derivatives of inverse dynamics (swing_model_inverse_hess) through the spline,
 * including the t_f terms; rows with lam_i <= thresh are skipped (linear rows add nothing). */
void swing_problem_hessian(const swing_problem *pb, const double *x, const double *lam,
                           double thresh, double *H);
/* Box bounds on x: t_f in [tf_min, tf_max], free points in +-pt_bound_rad. */
void swing_problem_bounds(const swing_problem *pb, double *lb, double *ub);

/* Desired state along the spline at t: z = {q1, q2, qd1, qd2, qdd1, qdd2}, and tau. */
void swing_problem_state(const swing_problem *pb, const double *x, double t_s, double z[6],
                         double tau_Nm[2]);

/* Dense verification of the limits: every tick at tick_hz (0 = none) and per_seg points per
 * segment. Margins are bound - |value| (negative = violated), worst over joints and points;
 * worst_* receive the worst (segment, u) for torque. Unbounded quantities give +inf. */
typedef struct swing_verify {
    double tau_margin_Nm, qd_margin_rad_s;
    double taud_margin_Nm_s;     /* taud_max - |dtau/dt|, both one-sided values at knots */
    double taud_peak_Nm_s[2];    /* peak |dtau_i/dt| (computed whether bounded or not) */
    int taud_worst_seg;
    double taud_worst_u;
    double tau_peak_Nm[2], qd_peak_rad_s[2];
    int worst_seg;
    double worst_u;
} swing_verify;
void swing_problem_verify(const swing_problem *pb, const double *x, int tick_hz, int per_seg,
                          swing_verify *v);

/* Torque rate dtau/dt = dtau/dq qd + dtau/dqd qdd + M jerk at (segment s, u) of x, with the
 * segment's (constant) jerk: at u = 0 / u = 1 it is the right / left limit at the knot. */
void swing_problem_taud(const swing_problem *pb, const double *x, int s, double u,
                        double taud_Nm_s[2]);
/* Add the worst torque-rate violation of each segment (dense grid, every tick) to the rate
 * grid. Returns the number of points added. */
int swing_problem_refine_taud(swing_problem *pb, const double *x, int tick_hz, int per_seg);
/* The active objective: 0 effort, 1 time, 2 effort + time_weight t_f. */
int swing_problem_objective_kind(const swing_problem *pb);

/* The landing point of a release from joint state z = {q1, q2, qd1, qd2} (tip of link 2, the
 * model's l1, l2 and g): x at y = y_floor on the descending branch (the apex x when the floor
 * is above the apex); t_out (may be NULL) the flight time. */
double swing_problem_landing_x(const swing_model *mdl, const double z[4], double y_floor,
                               double *t_out);

/* Gauss-Legendre nodes and weights on [0, 1]. */
void swing_gauss_legendre(int n, double *u, double *w);

#endif
