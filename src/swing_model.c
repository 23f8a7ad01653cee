/* swing_model.c - double-pendulum dynamics in double (report appendix A, eq. A.4-A.6).
 * The reference implementation: the SIL plant and the optimiser use it; runtime/ has its own. */
#include <math.h>
#include "swing_model.h"
#include "swing_status.h"

void swing_model_default(swing_model *mdl)
{
    int i;
    for (i = 0; i < 2; i++) {
        mdl->m_kg[i] = 0.5;      /* Table 3.1 */
        mdl->l_m[i] = 0.5;
        mdl->r_m[i] = 0.25;
        mdl->I_kgm2[i] = 0.01;   /* Table 3.1's value; its footnote formula disagrees */
        mdl->b_Nms[i] = 0.0;
    }
    mdl->g_m_s2 = 9.81;
}

void swing_model_add_tip_mass(const swing_model *arm, double mass_kg, swing_model *out)
{
    const double m2 = arm->m_kg[1], r2 = arm->r_m[1], l2 = arm->l_m[1];
    double mt, rt;
    *out = *arm;
    if (!(mass_kg > 0.0))
        return;
    mt = m2 + mass_kg;
    rt = (m2 * r2 + mass_kg * l2) / mt;
    out->m_kg[1] = mt;
    out->r_m[1] = rt;
    out->I_kgm2[1] = arm->I_kgm2[1] + m2 * (r2 - rt) * (r2 - rt) + mass_kg * (l2 - rt) * (l2 - rt);
}

void swing_model_consts_get(const swing_model *mdl, swing_model_consts *c)
{
    const double m1 = mdl->m_kg[0], m2 = mdl->m_kg[1], l1 = mdl->l_m[0];
    const double r1 = mdl->r_m[0], r2 = mdl->r_m[1];
    /* eq. A.4 */
    c->alpha = mdl->I_kgm2[0] + mdl->I_kgm2[1] + m1 * r1 * r1 + m2 * (l1 * l1 + r2 * r2);
    c->beta = m2 * l1 * r2;
    c->delta = mdl->I_kgm2[1] + m2 * r2 * r2;
    /* eq. A.5 differentiated: G = [g1 c1 + g2 c12; g2 c12] */
    c->g1 = (m1 * r1 + m2 * l1) * mdl->g_m_s2;
    c->g2 = m2 * r2 * mdl->g_m_s2;
}

void swing_model_mass(const swing_model *mdl, const double q_rad[2], double M[2][2])
{
    swing_model_consts c;
    double c2 = cos(q_rad[1]);
    swing_model_consts_get(mdl, &c);
    M[0][0] = c.alpha + 2.0 * c.beta * c2;
    M[0][1] = c.delta + c.beta * c2;
    M[1][0] = M[0][1];
    M[1][1] = c.delta;
}

void swing_model_bias(const swing_model *mdl, const double q_rad[2], const double qd_rad_s[2],
                      double n_Nm[2])
{
    double zero[2] = {0.0, 0.0};
    swing_model_inverse(mdl, q_rad, qd_rad_s, zero, n_Nm);
}

void swing_model_inverse_jac(const swing_model *mdl, const double q_rad[2],
                             const double qd_rad_s[2], const double qdd_rad_s2[2],
                             double tau_Nm[2], double dtau_dq[2][2], double dtau_dqd[2][2],
                             double dtau_dqdd[2][2])
{
    swing_model_consts c;
    const double s1 = sin(q_rad[0]), c1 = cos(q_rad[0]);
    const double s2 = sin(q_rad[1]), c2 = cos(q_rad[1]);
    /* angle addition instead of a third sin/cos pair */
    const double s12 = s1 * c2 + c1 * s2, c12 = c1 * c2 - s1 * s2;
    const double w1 = qd_rad_s[0], w2 = qd_rad_s[1];
    const double a1 = qdd_rad_s2[0], a2 = qdd_rad_s2[1];
    double m11, m12, m22;

    swing_model_consts_get(mdl, &c);
    m11 = c.alpha + 2.0 * c.beta * c2;
    m12 = c.delta + c.beta * c2;
    m22 = c.delta;
    if (tau_Nm) {
        /* eq. A.6: M qdd + C qd + B qd + G; C qd from the report's C matrix */
        tau_Nm[0] = m11 * a1 + m12 * a2 - c.beta * s2 * (2.0 * w1 * w2 + w2 * w2)
                    + mdl->b_Nms[0] * w1 + c.g1 * c1 + c.g2 * c12;
        tau_Nm[1] = m12 * a1 + m22 * a2 + c.beta * s2 * w1 * w1 + mdl->b_Nms[1] * w2
                    + c.g2 * c12;
    }
    if (dtau_dq) {
        dtau_dq[0][0] = -c.g1 * s1 - c.g2 * s12;
        dtau_dq[1][0] = -c.g2 * s12;
        dtau_dq[0][1] = -c.beta * s2 * (2.0 * a1 + a2) - c.beta * c2 * (2.0 * w1 * w2 + w2 * w2)
                        - c.g2 * s12;
        dtau_dq[1][1] = -c.beta * s2 * a1 + c.beta * c2 * w1 * w1 - c.g2 * s12;
    }
    if (dtau_dqd) {
        dtau_dqd[0][0] = -2.0 * c.beta * s2 * w2 + mdl->b_Nms[0];
        dtau_dqd[0][1] = -2.0 * c.beta * s2 * (w1 + w2);
        dtau_dqd[1][0] = 2.0 * c.beta * s2 * w1;
        dtau_dqd[1][1] = mdl->b_Nms[1];
    }
    if (dtau_dqdd) {
        dtau_dqdd[0][0] = m11;
        dtau_dqdd[0][1] = m12;
        dtau_dqdd[1][0] = m12;
        dtau_dqdd[1][1] = m22;
    }
}

void swing_model_inverse(const swing_model *mdl, const double q_rad[2], const double qd_rad_s[2],
                         const double qdd_rad_s2[2], double tau_Nm[2])
{
    swing_model_inverse_jac(mdl, q_rad, qd_rad_s, qdd_rad_s2, tau_Nm, 0, 0, 0);
}

int swing_model_forward(const swing_model *mdl, const double q_rad[2], const double qd_rad_s[2],
                        const double tau_Nm[2], double qdd_rad_s2[2])
{
    double M[2][2], n[2], det, r0, r1;
    swing_model_mass(mdl, q_rad, M);
    swing_model_bias(mdl, q_rad, qd_rad_s, n);
    det = M[0][0] * M[1][1] - M[0][1] * M[1][0];
    if (!(fabs(det) > 1e-300))
        return SWING_STATUS_ENUMERIC;
    r0 = tau_Nm[0] - n[0];
    r1 = tau_Nm[1] - n[1];
    qdd_rad_s2[0] = (M[1][1] * r0 - M[0][1] * r1) / det;
    qdd_rad_s2[1] = (M[0][0] * r1 - M[1][0] * r0) / det;
    return SWING_STATUS_OK;
}

double swing_model_energy(const swing_model *mdl, const double q_rad[2], const double qd_rad_s[2])
{
    double M[2][2], T, V;
    swing_model_consts c;
    swing_model_mass(mdl, q_rad, M);
    swing_model_consts_get(mdl, &c);
    T = 0.5 * (M[0][0] * qd_rad_s[0] * qd_rad_s[0] + 2.0 * M[0][1] * qd_rad_s[0] * qd_rad_s[1]
               + M[1][1] * qd_rad_s[1] * qd_rad_s[1]);
    /* eq. A.5: V = (m1 r1 + m2 l1) g s1 + m2 r2 g s12 */
    V = c.g1 * sin(q_rad[0]) + c.g2 * sin(q_rad[0] + q_rad[1]);
    return T + V;
}

void swing_model_inverse_hess(const swing_model *mdl, const double q_rad[2],
                              const double qd_rad_s[2], const double qdd_rad_s2[2],
                              double S[2][6][6])
{
    swing_model_consts c;
    const double s1 = sin(q_rad[0]), c1 = cos(q_rad[0]);
    const double s2 = sin(q_rad[1]), c2 = cos(q_rad[1]);
    const double c12 = c1 * c2 - s1 * s2;
    const double w1 = qd_rad_s[0], w2 = qd_rad_s[1], a1 = qdd_rad_s2[0], a2 = qdd_rad_s2[1];
    double bs, bc;
    int i, j, k;
    swing_model_consts_get(mdl, &c);
    bs = c.beta * s2;
    bc = c.beta * c2;
    for (k = 0; k < 2; k++)
        for (i = 0; i < 6; i++)
            for (j = 0; j < 6; j++)
                S[k][i][j] = 0.0;
    /* z = (q1, q2, qd1, qd2, qdd1, qdd2); second partials of eq. A.6 */
    S[0][0][0] = -c.g1 * c1 - c.g2 * c12;
    S[0][0][1] = -c.g2 * c12;
    S[0][1][1] = -2.0 * bc * a1 - bc * a2 + bs * (2.0 * w1 * w2 + w2 * w2) - c.g2 * c12;
    S[0][1][2] = -2.0 * bc * w2;
    S[0][1][3] = -2.0 * bc * (w1 + w2);
    S[0][1][4] = -2.0 * bs;
    S[0][1][5] = -bs;
    S[0][2][3] = -2.0 * bs;
    S[0][3][3] = -2.0 * bs;
    S[1][0][0] = -c.g2 * c12;
    S[1][0][1] = -c.g2 * c12;
    S[1][1][1] = -bc * a1 - bs * w1 * w1 - c.g2 * c12;
    S[1][1][2] = 2.0 * bc * w1;
    S[1][1][4] = -bs;
    S[1][2][2] = 2.0 * bs;
    for (k = 0; k < 2; k++)
        for (i = 0; i < 6; i++)
            for (j = 0; j < i; j++)
                S[k][i][j] = S[k][j][i];
}
