/* swing_ctrl.c - the runtime controller (swing_ctrl.h): init-time derivation of the segment
 * polynomials and braking tail, and the per-tick computed torque + LQR law.
 * No malloc, no stdio, bounded loops only; type-dependent arithmetic via swing_scalar.h. */
#include "swing_ctrl.h"

#define SWING_CTRL_MAGIC 0x5357434Cu /* "SWCL" */

uint32_t swing_params_checksum(const swing_params *p)
{
    uint32_t h = 2166136261u;
    uint32_t n, i, j;
    h = swing_fnv1a_u32(h, p->format);
    h = swing_fnv1a_u32(h, p->n_ctrl);
    h = swing_fnv1a_u32(h, p->tick_hz);
    h = swing_fnv1a_u32(h, p->ticks_per_seg);
    n = p->n_ctrl <= SWING_PARAMS_MAX_CTRL ? p->n_ctrl : SWING_PARAMS_MAX_CTRL;
    if (p->traj)
        for (i = 0; i < 2u * n + 1u; ++i)
            h = swing_pval_fnv1a(h, p->traj[i]);
    for (i = 0; i < 7u; ++i)
        h = swing_pval_fnv1a(h, p->model[i]);
    for (i = 0; i < 2u; ++i)
        for (j = 0; j < 4u; ++j)
            h = swing_pval_fnv1a(h, p->K[i][j]);
    h = swing_pval_fnv1a(h, p->tau_max_Nm[0]);
    h = swing_pval_fnv1a(h, p->tau_max_Nm[1]);
    h = swing_pval_fnv1a(h, p->err_max_rad);
    h = swing_pval_fnv1a(h, p->meas_q_max_rad);
    h = swing_pval_fnv1a(h, p->meas_qd_max_rad_s);
    return h;
}

/* Evaluate segment polynomials at u[j] per joint. Any output may be NULL. */
static void swing_ctrl_seg_eval(const swing_ctrl_seg *sg, const swing_real u[2], swing_real q[2],
                                swing_real qd[2], swing_real qdd[2], uint32_t *ov)
{
    int j;
    for (j = 0; j < 2; ++j) {
        const swing_real *a = sg->q[j], *b = sg->qd[j], *c = sg->qdd[j];
        swing_real uj = u[j];
        if (q) {
            swing_real y = swing_r_add(swing_r_mulu(a[3], uj, ov), a[2], ov);
            y = swing_r_add(swing_r_mulu(y, uj, ov), a[1], ov);
            q[j] = swing_r_add(swing_r_mulu(y, uj, ov), a[0], ov);
        }
        if (qd) {
            swing_real y = swing_r_add(swing_r_mulu(b[2], uj, ov), b[1], ov);
            qd[j] = swing_r_add(swing_r_mulu(y, uj, ov), b[0], ov);
        }
        if (qdd)
            qdd[j] = swing_r_add(swing_r_mulu(c[1], uj, ov), c[0], ov);
    }
}

/* Desired state at phase (seg, r). Returns 1 when t >= t_f. */
static int swing_ctrl_ref_at(const swing_ctrl_const *c, uint32_t seg, uint32_t r, swing_real q[2],
                             swing_real qd[2], swing_real qdd[2], uint32_t *ov)
{
    swing_real u[2];
    int j;
    if (seg < c->n_seg) {
        u[0] = u[1] = swing_u_at(r, c->seg_uinv);
        swing_ctrl_seg_eval(&c->seg[seg], u, q, qd, qdd, ov);
        return 0;
    }
    if (seg == c->n_seg) {
        u[0] = u[1] = swing_u_at(r, c->tail_uinv);
        swing_ctrl_seg_eval(&c->seg[seg], u, q, qd, qdd, ov);
        return 1;
    }
    for (j = 0; j < 2; ++j) {
        if (q)
            q[j] = c->hold_q_rad[j];
        if (qd)
            qd[j] = SWING_R_ZERO;
        if (qdd)
            qdd[j] = SWING_R_ZERO;
    }
    return 1;
}

int swing_ctrl_reference(const swing_ctrl *ctl, uint32_t k, swing_real q_rad[2],
                         swing_real qd_rad_s[2], swing_real qdd_rad_s2[2])
{
    const swing_ctrl_const *c;
    uint32_t seg, r, ov = 0;
    if (!ctl || ctl->s.magic != SWING_CTRL_MAGIC)
        return SWING_STATUS_EINVAL;
    c = &ctl->c;
    seg = k / c->seg_ticks;
    r = k % c->seg_ticks;
    if (seg >= c->n_seg) {
        uint32_t kt = k - c->n_seg * c->seg_ticks;
        seg = c->n_seg;
        r = kt;
        if (kt >= c->tail_ticks)
            seg = c->n_seg + 1u;
    }
    return swing_ctrl_ref_at(c, seg, r, q_rad, qd_rad_s, qdd_rad_s2, &ov) ? SWING_STATUS_DONE
                                                                          : SWING_STATUS_OK;
}

/* Spline segment s (report eq. 1.20, 1.21) from its four control points per joint:
 * q = [u^3 u^2 u 1] (1/6) M_B P, qd = (1/h) dq/du, qdd = (1/h^2) d2q/du2, 1/h = hz / N. */
static void swing_ctrl_seg_from_points(swing_ctrl_seg *sg, int j, const swing_pval *P,
                                       uint32_t hz, uint32_t n, uint32_t *ov)
{
    /* third difference, second difference, central difference, 1-4-1 sum: exact in q16 */
    swing_real p12 = swing_r_sub(P[1], P[2], ov);
    swing_real a = swing_r_add(swing_r_sub(P[3], P[0], ov),
                               swing_r_add(swing_r_add(p12, p12, ov), p12, ov), ov);
    swing_real b = swing_r_sub(swing_r_add(P[0], P[2], ov), swing_r_add(P[1], P[1], ov), ov);
    swing_real cd = swing_r_sub(P[2], P[0], ov);
    swing_real p1x4 = swing_r_add(swing_r_add(P[1], P[1], ov), swing_r_add(P[1], P[1], ov), ov);
    swing_real d = swing_r_add(swing_r_add(P[0], P[2], ov), p1x4, ov);
    swing_real a_h = swing_r_muldiv(a, hz, n, ov);
    swing_real b_h = swing_r_muldiv(b, hz, n, ov);
    sg->q[j][0] = swing_r_muldiv(d, 1u, 6u, ov);
    sg->q[j][1] = swing_r_muldiv(cd, 1u, 2u, ov);
    sg->q[j][2] = swing_r_muldiv(b, 1u, 2u, ov);
    sg->q[j][3] = swing_r_muldiv(a, 1u, 6u, ov);
    sg->qd[j][0] = swing_r_muldiv(cd, hz, 2u * n, ov);
    sg->qd[j][1] = b_h;
    sg->qd[j][2] = swing_r_muldiv(a, hz, 2u * n, ov);
    sg->qdd[j][0] = swing_r_muldiv(b_h, hz, n, ov);
    sg->qdd[j][1] = swing_r_muldiv(a_h, hz, n, ov);
}

static int swing_ctrl_check(const swing_params *p)
{
    uint32_t i, j, n;
    swing_real tf, tf_exact, tol;
    uint32_t ov = 0;
    if (p->format != SWING_PARAMS_FORMAT)
        return SWING_STATUS_EFORMAT;
    n = p->n_ctrl;
    if (n < SWING_PARAMS_MIN_CTRL || n > SWING_CTRL_MAX_CTRL)
        return SWING_STATUS_ERANGE;
    if (p->checksum != swing_params_checksum(p))
        return SWING_STATUS_ECHECKSUM;
    for (i = 0; i < 2u * n + 1u; ++i)
        if (!swing_r_isfinite(p->traj[i]))
            return SWING_STATUS_ENONFINITE;
    for (i = 0; i < 7u; ++i)
        if (!swing_r_isfinite(p->model[i]))
            return SWING_STATUS_ENONFINITE;
    for (i = 0; i < 2u; ++i)
        for (j = 0; j < 4u; ++j)
            if (!swing_r_isfinite(p->K[i][j]))
                return SWING_STATUS_ENONFINITE;
    if (!swing_r_isfinite(p->tau_max_Nm[0]) || !swing_r_isfinite(p->tau_max_Nm[1]) ||
        !swing_r_isfinite(p->err_max_rad) || !swing_r_isfinite(p->meas_q_max_rad) ||
        !swing_r_isfinite(p->meas_qd_max_rad_s))
        return SWING_STATUS_ENONFINITE;
    if (p->tick_hz < 1u || p->tick_hz > SWING_CTRL_MAX_TICK_HZ || p->ticks_per_seg < 1u ||
        p->ticks_per_seg > SWING_CTRL_MAX_SEG_TICKS)
        return SWING_STATUS_ERANGE;
    if (!(p->tau_max_Nm[0] > SWING_R_ZERO) || !(p->tau_max_Nm[1] > SWING_R_ZERO) ||
        !(p->err_max_rad > SWING_R_ZERO) || !(p->meas_q_max_rad > SWING_R_ZERO) ||
        !(p->meas_qd_max_rad_s > SWING_R_ZERO))
        return SWING_STATUS_ERANGE;
    /* t_f must be the clock's exact motion time, to 1e-6 relative plus one storage step */
    tf = p->traj[2u * n];
    tf_exact = swing_r_muldiv(SWING_R_ONE, p->ticks_per_seg * (n - 3u), p->tick_hz, &ov);
    tol = swing_r_add(swing_r_muldiv(tf_exact, 1u, 1000000u, &ov), SWING_R_LIT(3.1e-5), &ov);
    if (!(tf > SWING_R_ZERO) || !(swing_r_abs(swing_r_sub(tf, tf_exact, &ov)) <= tol) || ov)
        return SWING_STATUS_ERANGE;
    /* M positive definite for every theta2: alpha, delta > 0 and
     * det = alpha delta - delta^2 - beta^2 c2^2 >= alpha delta - delta^2 - beta^2 > 0 */
    {
        swing_real al = p->model[0], be = p->model[1], de = p->model[2];
        swing_real det = swing_r_sub(swing_r_mul(al, de, &ov),
                                     swing_r_add(swing_r_mul(de, de, &ov),
                                                 swing_r_mul(be, be, &ov), &ov), &ov);
        if (!(al > SWING_R_ZERO) || !(de > SWING_R_ZERO) || !(det > SWING_R_ZERO) || ov)
            return SWING_STATUS_ERANGE;
    }
    return SWING_STATUS_OK;
}

/* Braking tail (see swing_ctrl.h): per joint, q = q_f + v T (u - u^2 + u^3 / 3), u = tau / T. */
static void swing_ctrl_make_tail(swing_ctrl_const *c, uint32_t *ov)
{
    const swing_params *p = c->p;
    swing_ctrl_seg *tl = &c->seg[c->n_seg];
    swing_real one[2] = {SWING_R_ONE, SWING_R_ONE};
    swing_real qf[2], vf[2], mjj[2], q_end[2];
    uint32_t hz = p->tick_hz, nt = 1u;
    int j;
    swing_ctrl_seg_eval(&c->seg[c->n_seg - 1u], one, qf, vf, 0, ov);
    mjj[0] = swing_r_add(p->model[0], swing_r_add(swing_r_abs(p->model[1]),
                                                  swing_r_abs(p->model[1]), ov), ov);
    mjj[1] = p->model[2];
    for (j = 0; j < 2; ++j) {
        swing_real t_s = swing_r_div(swing_r_muldiv(swing_r_mul(swing_r_abs(vf[j]), mjj[j], ov),
                                                    4u, 1u, ov),
                                     p->tau_max_Nm[j], ov);
        uint32_t n = swing_r_ceil_u32(swing_r_muldiv(t_s, hz, 1u, ov), SWING_CTRL_MAX_SEG_TICKS);
        if (n > nt)
            nt = n;
    }
    c->tail_ticks = nt;
    c->tail_uinv = swing_uinv_make(nt);
    for (j = 0; j < 2; ++j) {
        swing_real v = vf[j], vt = swing_r_muldiv(vf[j], nt, hz, ov); /* v T */
        swing_real e = swing_r_muldiv(swing_r_add(v, v, ov), hz, nt, ov); /* 2 v / T */
        tl->q[j][0] = qf[j];
        tl->q[j][1] = vt;
        tl->q[j][2] = swing_r_sub(SWING_R_ZERO, vt, ov);
        tl->q[j][3] = swing_r_muldiv(vt, 1u, 3u, ov);
        tl->qd[j][0] = v;
        tl->qd[j][1] = swing_r_sub(SWING_R_ZERO, swing_r_add(v, v, ov), ov);
        tl->qd[j][2] = v;
        tl->qdd[j][0] = swing_r_sub(SWING_R_ZERO, e, ov);
        tl->qdd[j][1] = e;
    }
    /* the hold point is exactly where the tail evaluates at u = 1 */
    swing_ctrl_seg_eval(tl, one, q_end, 0, 0, ov);
    c->hold_q_rad[0] = q_end[0];
    c->hold_q_rad[1] = q_end[1];
}

int swing_ctrl_reset(swing_ctrl *ctl)
{
    if (!ctl || ctl->s.magic != SWING_CTRL_MAGIC)
        return SWING_STATUS_EINVAL;
    ctl->s.seg = 0;
    ctl->s.r = 0;
    ctl->s.latched = 0;
    ctl->d.ticks = 0;
    ctl->d.sat_ticks = 0;
    ctl->d.fixov_count = 0;
    ctl->d.faults = 0;
    ctl->d.fault_tick = 0;
    ctl->d.err_peak_rad = SWING_R_ZERO;
    return SWING_STATUS_OK;
}

int swing_ctrl_init(swing_ctrl *ctl, const swing_params *p)
{
    swing_ctrl_const *c;
    uint32_t ov = 0, s, n;
    int j, st;
    if (!ctl)
        return SWING_STATUS_EINVAL;
    ctl->s.magic = 0;
    if (!p || !p->traj)
        return SWING_STATUS_EINVAL;
    st = swing_ctrl_check(p);
    if (st != SWING_STATUS_OK)
        return st;
    c = &ctl->c;
    n = p->n_ctrl;
    c->p = p;
    c->n_seg = n - 3u;
    c->seg_ticks = p->ticks_per_seg;
    c->seg_uinv = swing_uinv_make(p->ticks_per_seg);
    c->beta2 = swing_r_add(p->model[1], p->model[1], &ov);
    for (s = 0; s < c->n_seg; ++s)
        for (j = 0; j < 2; ++j)
            swing_ctrl_seg_from_points(&c->seg[s], j, &p->traj[(uint32_t)j * n + s], p->tick_hz,
                                       p->ticks_per_seg, &ov);
    swing_ctrl_make_tail(c, &ov);
    if (ov)
        return SWING_STATUS_ERANGE; /* a derived value left the q16 range */
    ctl->s.magic = SWING_CTRL_MAGIC;
    return swing_ctrl_reset(ctl);
}

/* tau = M(q) v + C(q, qd) qd + B qd + G(q), v = qdd_ref + K e (eq. 2.10, A.6). */
static void swing_ctrl_law(const swing_params *p, swing_real beta2, const swing_real q[2],
                           const swing_real qd[2], const swing_real e[4],
                           const swing_real qdd_ref[2], swing_real tau[2], uint32_t *ov)
{
    const swing_pval *m = p->model; /* alpha beta delta g1 g2 b1 b2 */
    swing_real v[2], s1, c1, s2, c2, c12, m11, m12, bs2, t1, t2, g2c12;
    int i;
    for (i = 0; i < 2; ++i) {
        swing_real a = qdd_ref[i];
        a = swing_r_add(a, swing_r_mul(p->K[i][0], e[0], ov), ov);
        a = swing_r_add(a, swing_r_mul(p->K[i][1], e[1], ov), ov);
        a = swing_r_add(a, swing_r_mul(p->K[i][2], e[2], ov), ov);
        v[i] = swing_r_add(a, swing_r_mul(p->K[i][3], e[3], ov), ov);
    }
    swing_r_sincos(q[0], &s1, &c1);
    swing_r_sincos(q[1], &s2, &c2);
    c12 = swing_r_sub(swing_r_mul(c1, c2, ov), swing_r_mul(s1, s2, ov), ov);
    m12 = swing_r_add(m[2], swing_r_mul(m[1], c2, ov), ov);
    m11 = swing_r_add(m[0], swing_r_mul(beta2, c2, ov), ov);
    bs2 = swing_r_mul(m[1], s2, ov);
    g2c12 = swing_r_mul(m[4], c12, ov);
    /* joint 1: M11 v1 + M12 v2 - beta s2 qd2 (2 qd1 + qd2) + b1 qd1 + g1 c1 + g2 c12 */
    t1 = swing_r_add(swing_r_mul(m11, v[0], ov), swing_r_mul(m12, v[1], ov), ov);
    t1 = swing_r_sub(t1, swing_r_mul(swing_r_mul(bs2, qd[1], ov),
                                     swing_r_add(swing_r_add(qd[0], qd[0], ov), qd[1], ov), ov),
                     ov);
    t1 = swing_r_add(t1, swing_r_mul(m[5], qd[0], ov), ov);
    t1 = swing_r_add(t1, swing_r_add(swing_r_mul(m[3], c1, ov), g2c12, ov), ov);
    /* joint 2: M12 v1 + delta v2 + beta s2 qd1^2 + b2 qd2 + g2 c12 */
    t2 = swing_r_add(swing_r_mul(m12, v[0], ov), swing_r_mul(m[2], v[1], ov), ov);
    t2 = swing_r_add(t2, swing_r_mul(swing_r_mul(bs2, qd[0], ov), qd[0], ov), ov);
    t2 = swing_r_add(t2, swing_r_mul(m[6], qd[1], ov), ov);
    tau[0] = t1;
    tau[1] = swing_r_add(t2, g2c12, ov);
}

static int swing_ctrl_clip(swing_real *tau, swing_real lim)
{
    if (*tau > lim) {
        *tau = lim;
        return 1;
    }
    if (*tau < -lim) {
        *tau = -lim;
        return 1;
    }
    if (!swing_r_isfinite(*tau)) { /* cannot happen with sane inputs; never pass a NaN on */
        *tau = SWING_R_ZERO;
        return 1;
    }
    return 0;
}

int swing_ctrl_step(swing_ctrl *ctl, const swing_meas *meas, swing_cmd *cmd)
{
    const swing_ctrl_const *c;
    const swing_params *p;
    swing_real qr[2], qdr[2], qddr[2], e[4], tau[2], qd_use[2];
    uint32_t ov = 0, flags = 0, bad = 0;
    int done, st, j, q_ok = 1, qd_ok = 1;
    if (!ctl || ctl->s.magic != SWING_CTRL_MAGIC || !meas || !cmd) {
        if (cmd) {
            cmd->tau_Nm[0] = cmd->tau_Nm[1] = SWING_R_ZERO;
            cmd->status = SWING_STATUS_EINVAL;
            cmd->flags = SWING_CTRL_FLAG_SAFE;
        }
        return SWING_STATUS_EINVAL;
    }
    c = &ctl->c;
    p = c->p;
    done = swing_ctrl_ref_at(c, ctl->s.seg, ctl->s.r, qr, qdr, qddr, &ov);
    for (j = 0; j < 2; ++j) {
        swing_real q = meas->q_rad[j], qd = meas->qd_rad_s[j];
        if (!swing_r_isfinite(q) || !(swing_r_abs(q) <= p->meas_q_max_rad))
            q_ok = 0;
        if (!swing_r_isfinite(qd) || !(swing_r_abs(qd) <= p->meas_qd_max_rad_s))
            qd_ok = 0;
    }
    if (!q_ok)
        bad |= SWING_CTRL_FAULT_MEAS_Q;
    if (!qd_ok)
        bad |= SWING_CTRL_FAULT_MEAS_QD;
    if (bad == 0 && ctl->s.latched == 0) {
        for (j = 0; j < 2; ++j) {
            swing_real ea = swing_r_abs(swing_r_sub(qr[j], meas->q_rad[j], &ov));
            if (ea > ctl->d.err_peak_rad)
                ctl->d.err_peak_rad = ea;
            if (!(ea <= p->err_max_rad))
                bad |= SWING_CTRL_FAULT_TRACKING;
        }
    }
    if (bad) {
        if (ctl->s.latched == 0) {
            ctl->s.latched = (bad & SWING_CTRL_FAULT_TRACKING) ? SWING_STATUS_ETRACKING
                                                               : SWING_STATUS_EFAULT;
            ctl->d.fault_tick = ctl->d.ticks;
        }
        ctl->d.faults |= bad;
    }
    if (ctl->s.latched) {
        flags |= SWING_CTRL_FLAG_SAFE;
        if (q_ok) {
            static const swing_real zero2[2] = {SWING_R_ZERO, SWING_R_ZERO};
            for (j = 0; j < 2; ++j)
                qd_use[j] = qd_ok ? meas->qd_rad_s[j] : SWING_R_ZERO;
            e[0] = e[1] = SWING_R_ZERO;
            e[2] = swing_r_sub(SWING_R_ZERO, qd_use[0], &ov);
            e[3] = swing_r_sub(SWING_R_ZERO, qd_use[1], &ov);
            swing_ctrl_law(p, c->beta2, meas->q_rad, qd_use, e, zero2, tau, &ov);
        } else {
            tau[0] = tau[1] = SWING_R_ZERO;
        }
    } else {
        for (j = 0; j < 2; ++j) {
            e[j] = swing_r_sub(qr[j], meas->q_rad[j], &ov);
            e[2 + j] = swing_r_sub(qdr[j], meas->qd_rad_s[j], &ov);
        }
        swing_ctrl_law(p, c->beta2, meas->q_rad, meas->qd_rad_s, e, qddr, tau, &ov);
    }
    if (swing_ctrl_clip(&tau[0], p->tau_max_Nm[0]) | swing_ctrl_clip(&tau[1], p->tau_max_Nm[1])) {
        flags |= SWING_CTRL_FLAG_SATURATED;
        ++ctl->d.sat_ticks;
    }
    if (ov) {
        flags |= SWING_CTRL_FLAG_FIXOV;
        ctl->d.fixov_count += ov;
    }
    if (done)
        flags |= SWING_CTRL_FLAG_DONE;
    /* advance the integer clock: exact, no accumulated time */
    if (ctl->s.seg <= c->n_seg) {
        uint32_t len = ctl->s.seg < c->n_seg ? c->seg_ticks : c->tail_ticks;
        if (++ctl->s.r >= len) {
            ctl->s.r = 0;
            ++ctl->s.seg;
        }
    }
    if (ctl->d.ticks != UINT32_MAX)
        ++ctl->d.ticks;
    if (ctl->s.latched)
        st = ctl->s.latched;
    else if (flags & SWING_CTRL_FLAG_SATURATED)
        st = SWING_STATUS_SATURATED;
    else
        st = done ? SWING_STATUS_DONE : SWING_STATUS_OK;
    cmd->tau_Nm[0] = tau[0];
    cmd->tau_Nm[1] = tau[1];
    cmd->status = st;
    cmd->flags = flags;
    return st;
}
