/* swing_model.h - double-pendulum dynamics in double precision (report appendix A, eq. A.6).
 * Conventions: theta1 is absolute, measured from the horizontal x axis; theta2 is relative to
 * link 1; gravity acts along -y; angles in rad, torques in N m, SI units throughout.
 * tau = M(q) qdd + C(q, qd) qd + B qd + G(q)   (eq. A.6 with viscous damping b_i). */
#ifndef SWING_MODEL_H
#define SWING_MODEL_H

typedef struct swing_model {
    double m_kg[2];        /* link masses */
    double l_m[2];         /* link lengths (joint to joint; l_m[1] only for kinematics) */
    double r_m[2];         /* joint to centre of mass */
    double I_kgm2[2];      /* inertia about the centre of mass, z axis */
    double b_Nms[2];       /* viscous joint damping [N m s/rad] */
    double g_m_s2;         /* gravity magnitude, acting along -y */
} swing_model;

/* Report Table 3.1 (I_z = 0.01 kg m^2), no damping, g = 9.81. */
void swing_model_default(swing_model *mdl);

/* The arm with a point mass mass_kg at the tip of link 2 (distance l2 from joint 2), folded
 * into link 2 (issue 12): m2' = m2 + mp, r2' = (m2 r2 + mp l2)/m2',
 * I2' = I2 + m2 (r2 - r2')^2 + mp (l2 - r2')^2 (parallel axes about the new centre of mass).
 * out may be arm. mass_kg = 0 leaves the model unchanged (bit for bit). */
void swing_model_add_tip_mass(const swing_model *arm, double mass_kg, swing_model *out);

/* The lumped constants of eq. A.4/A.6. */
typedef struct swing_model_consts {
    double alpha, beta, delta;  /* kg m^2: Iz1+Iz2+m1 r1^2+m2(l1^2+r2^2), m2 l1 r2, Iz2+m2 r2^2 */
    double g1, g2;              /* N m: (m1 r1 + m2 l1) g, m2 r2 g */
} swing_model_consts;
void swing_model_consts_get(const swing_model *mdl, swing_model_consts *c);

/* M[2][2] (row-major), mass matrix of eq. A.4 at q. */
void swing_model_mass(const swing_model *mdl, const double q_rad[2], double M[2][2]);

/* n = C(q,qd) qd + B qd + G(q): everything of eq. A.6 but M qdd. */
void swing_model_bias(const swing_model *mdl, const double q_rad[2], const double qd_rad_s[2],
                      double n_Nm[2]);

/* Inverse dynamics, eq. A.6. */
void swing_model_inverse(const swing_model *mdl, const double q_rad[2], const double qd_rad_s[2],
                         const double qdd_rad_s2[2], double tau_Nm[2]);

/* Analytic partials of inverse dynamics: dtau_dq[i][j] = d tau_i / d q_j (row-major 2x2),
 * likewise for qd and qdd (the latter is M). Any output pointer may be NULL. */
void swing_model_inverse_jac(const swing_model *mdl, const double q_rad[2],
                             const double qd_rad_s[2], const double qdd_rad_s2[2],
                             double tau_Nm[2], double dtau_dq[2][2], double dtau_dqd[2][2],
                             double dtau_dqdd[2][2]);

/* Second partials of inverse dynamics: S[i][a][b] = d2 tau_i / dz_a dz_b with
 * z = (q1, q2, qd1, qd2, qdd1, qdd2), symmetric 6 x 6 per torque (damping drops out). */
void swing_model_inverse_hess(const swing_model *mdl, const double q_rad[2],
                              const double qd_rad_s[2], const double qdd_rad_s2[2],
                              double S[2][6][6]);

/* Forward dynamics qdd = M^-1 (tau - n). Returns 0, or SWING_STATUS_ENUMERIC if M is singular. */
int swing_model_forward(const swing_model *mdl, const double q_rad[2], const double qd_rad_s[2],
                        const double tau_Nm[2], double qdd_rad_s2[2]);

/* Total mechanical energy T + V [J] (eq. A.4, A.5); V = 0 at y = 0. */
double swing_model_energy(const swing_model *mdl, const double q_rad[2], const double qd_rad_s[2]);

#endif
