/* swing_plant.c - the SIL plant (swing_plant.h): classical RK4 of eq. A.6 with friction and a
 * disturbance torque, zero-order hold on the actuator torque over each control tick. */
#include <math.h>
#include <string.h>
#include "swing_plant.h"
#include "swing_status.h"

void swing_plant_opts_default(swing_plant_opts *o, const swing_model *mdl)
{
    memset(o, 0, sizeof(*o));
    o->model = *mdl;
    o->fric_eps_rad_s = 1e-2;
}

void swing_plant_model_scale(const swing_model *base, const double m_scale[2],
                             const double I_scale[2], const double r_scale[2], swing_model *out)
{
    int i;
    *out = *base;
    for (i = 0; i < 2; i++) {
        out->m_kg[i] = base->m_kg[i] * m_scale[i];
        out->I_kgm2[i] = base->I_kgm2[i] * I_scale[i];
        out->r_m[i] = base->r_m[i] * r_scale[i];
    }
}

static int finite4(const double x[4])
{
    return isfinite(x[0]) && isfinite(x[1]) && isfinite(x[2]) && isfinite(x[3]);
}

int swing_plant_init(swing_plant *pl, const swing_plant_opts *o, const double x0[4])
{
    if (!pl || !o || !x0)
        return SWING_STATUS_EINVAL;
    if (!(o->tau_c_Nm[0] >= 0.0) || !(o->tau_c_Nm[1] >= 0.0) || !(o->fric_eps_rad_s > 0.0))
        return SWING_STATUS_EINVAL;
    if (!finite4(x0))
        return SWING_STATUS_ENONFINITE;
    memset(pl, 0, sizeof(*pl));
    pl->o = *o;
    memcpy(pl->x, x0, sizeof(pl->x));
    return SWING_STATUS_OK;
}

int swing_plant_accel(const swing_plant *pl, double t_s, const double x[4], const double tau_Nm[2],
                      double qdd_rad_s2[2])
{
    const swing_plant_opts *o = &pl->o;
    double tau[2], d[2] = {0.0, 0.0};
    int i;
    if (o->disturb)
        o->disturb(o->disturb_ctx, t_s, x, d);
    for (i = 0; i < 2; i++) {
        /* Coulomb friction smoothed by tanh: continuous (RK4 needs a smooth right-hand side),
         * within 4 % of tau_c beyond |qd| = 2 eps; the model's b_Nms gives the viscous part */
        double fric = o->tau_c_Nm[i] * tanh(x[2 + i] / o->fric_eps_rad_s);
        tau[i] = tau_Nm[i] + d[i] - fric;
    }
    return swing_model_forward(&o->model, x, x + 2, tau, qdd_rad_s2);
}

/* dx/dt = [qd; qdd(t, x, tau)] */
static int deriv(const swing_plant *pl, double t_s, const double x[4], const double tau[2],
                 double dx[4])
{
    dx[0] = x[2];
    dx[1] = x[3];
    return swing_plant_accel(pl, t_s, x, tau, dx + 2);
}

int swing_plant_step(swing_plant *pl, const double tau_Nm[2], double dt_s, int substeps)
{
    double x[4], k1[4], k2[4], k3[4], k4[4], xs[4], h, t0;
    int s, i, st = SWING_STATUS_OK;
    if (!pl || !tau_Nm || !(dt_s > 0.0) || substeps < 1)
        return SWING_STATUS_EINVAL;
    if (!isfinite(tau_Nm[0]) || !isfinite(tau_Nm[1])) {
        pl->n_fail++;
        return SWING_STATUS_ENONFINITE;
    }
    memcpy(x, pl->x, sizeof(x));
    h = dt_s / substeps;
    t0 = pl->t_s;
    for (s = 0; s < substeps && st == SWING_STATUS_OK; s++) {
        /* stage times from the substep index, not by accumulation */
        double ts = t0 + h * s;
        st = deriv(pl, ts, x, tau_Nm, k1);
        for (i = 0; i < 4 && st == SWING_STATUS_OK; i++)
            xs[i] = x[i] + 0.5 * h * k1[i];
        if (st == SWING_STATUS_OK)
            st = deriv(pl, ts + 0.5 * h, xs, tau_Nm, k2);
        for (i = 0; i < 4 && st == SWING_STATUS_OK; i++)
            xs[i] = x[i] + 0.5 * h * k2[i];
        if (st == SWING_STATUS_OK)
            st = deriv(pl, ts + 0.5 * h, xs, tau_Nm, k3);
        for (i = 0; i < 4 && st == SWING_STATUS_OK; i++)
            xs[i] = x[i] + h * k3[i];
        if (st == SWING_STATUS_OK)
            st = deriv(pl, ts + h, xs, tau_Nm, k4);
        for (i = 0; i < 4 && st == SWING_STATUS_OK; i++)
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    if (st == SWING_STATUS_OK && !finite4(x))
        st = SWING_STATUS_ENONFINITE;
    if (st != SWING_STATUS_OK) {
        pl->n_fail++;
        return st;
    }
    memcpy(pl->x, x, sizeof(x));
    pl->t_s = t0 + dt_s;
    pl->steps++;
    return SWING_STATUS_OK;
}

double swing_plant_energy(const swing_plant *pl)
{
    return swing_model_energy(&pl->o.model, pl->x, pl->x + 2);
}
