/* swing_plant.h - the simulated arm for software-in-the-loop tests: fixed-step RK4 of the
 * double-pendulum dynamics (report eq. A.6, swing_model.h) with a zero-order hold on the torque,
 * its own model (so the controller's model can be wrong), Coulomb friction and a disturbance hook.
 * Conventions as swing_model.h: theta1 from the horizontal x axis, theta2 relative to link 1,
 * gravity along -y, SI units. Double precision; no printing, no allocation. */
#ifndef SWING_PLANT_H
#define SWING_PLANT_H

#include <stdint.h>
#include "swing_model.h"

/* Disturbance torque hook: called at every RK4 stage with the stage time t_s and state
 * x = [q1 q2 qd1 qd2]; writes tau_Nm[2], a torque added to the actuator torque at the joints.
 * Must be a pure function of its arguments (RK4 evaluates it at intermediate times). */
typedef void (*swing_plant_disturb_fn)(void *ctx, double t_s, const double x[4],
                                       double tau_Nm[2]);

typedef struct swing_plant_opts {
    swing_model model;          /* the plant's dynamics, including its viscous b_Nms */
    double tau_c_Nm[2];         /* Coulomb friction level per joint (>= 0) */
    double fric_eps_rad_s;      /* smoothing velocity of the friction model (> 0) */
    swing_plant_disturb_fn disturb; /* NULL: none */
    void *disturb_ctx;
} swing_plant_opts;

typedef struct swing_plant {
    swing_plant_opts o;
    double x[4];                /* state: q1, q2 [rad], qd1, qd2 [rad/s] */
    double t_s;                 /* plant time: sum of the dt_s of all steps */
    uint32_t steps;             /* successful swing_plant_step calls */
    uint32_t n_fail;            /* steps refused (singular M or a non-finite state) */
} swing_plant;

/* Options with the given model, no friction (fric_eps = 1e-2 rad/s), no disturbance. */
void swing_plant_opts_default(swing_plant_opts *o, const swing_model *mdl);

/* Scale a model for a mismatch study: link masses and centre-of-mass inertias by m_scale[i],
 * I_scale[i], the joint-to-centre-of-mass offsets r_m by r_scale[i]; lengths, b and g unchanged. */
void swing_plant_model_scale(const swing_model *base, const double m_scale[2],
                             const double I_scale[2], const double r_scale[2], swing_model *out);

/* Start at state x0 = [q1 q2 qd1 qd2], t = 0. Returns OK, or EINVAL (NULL argument, negative
 * friction, fric_eps <= 0) or ENONFINITE (x0). */
int swing_plant_init(swing_plant *pl, const swing_plant_opts *o, const double x0[4]);

/* Generalised acceleration of the plant at (t, x) under actuator torque tau_Nm[2]:
 *   M(q) qdd = tau + tau_dist(t, x) - C(q, qd) qd - B qd - G(q) - tau_c tanh(qd / eps)
 * (eq. A.6 plus the friction term). Returns OK or ENUMERIC (M singular). */
int swing_plant_accel(const swing_plant *pl, double t_s, const double x[4], const double tau_Nm[2],
                      double qdd_rad_s2[2]);

/* Advance by dt_s holding tau_Nm constant (zero-order hold), in `substeps` classical RK4 steps
 * of dt_s / substeps. On failure the state is left as it was before the call.
 * Returns OK, EINVAL (NULL, dt_s <= 0, substeps < 1), ENONFINITE (torque or resulting state
 * not finite) or ENUMERIC (M singular); failures are counted in n_fail. */
int swing_plant_step(swing_plant *pl, const double tau_Nm[2], double dt_s, int substeps);

/* Mechanical energy of the plant's state (swing_model_energy of its own model). */
double swing_plant_energy(const swing_plant *pl);

#endif
