/* swing_ctrl.c - the runtime controller (swing_ctrl.h): init-time derivation of the segment
 * polynomials, the planned stop or the hold at t_f, and the per-tick computed torque + LQR law.
 * No malloc, no stdio, bounded loops only; type-dependent arithmetic via swing_arith.h. */
#include <stddef.h>
#include "swing_ctrl.h"
#include "swing_arith.h"

#define SWING_CTRL_MAGIC 0x5357434Cu /* "SWCL" */

/* The 20 reals of a parameter set after traj, in declaration order (model[7], K[2][4],
 * tau_max_Nm[2], err_max_rad, meas_q_max_rad, meas_qd_max_rad_s): one block, so the checksum,
 * the finiteness and sign checks and the range proof read them in one loop each. The typedef
 * fails to compile if the struct ever gains padding or a field inside the block. */
#define SWING_CTRL_NPV 20
#define SWING_CTRL_PV_LIMITS 15 /* tau_max_Nm[0]: the first of the five positive limits */
typedef char swing_ctrl_pv_block_is_contiguous
    [offsetof(swing_params, meas_qd_max_rad_s) - offsetof(swing_params, model) ==
             (SWING_CTRL_NPV - 1) * sizeof(swing_pval) ? 1 : -1];
static const swing_pval *swing_ctrl_pv(const swing_params *p)
{
    return (const swing_pval *)(const void *)((const char *)p + offsetof(swing_params, model));
}

/* The tick's helpers are inlined into swing_ctrl_step (no call overhead, values stay in
 * registers); plain static inline elsewhere. */
#if defined(__GNUC__)
#define SWING_CTRL_TICK static inline __attribute__((always_inline))
#else
#define SWING_CTRL_TICK static inline
#endif

static uint32_t swing_ctrl_npts(uint32_t n)
{
    return n <= SWING_PARAMS_MAX_CTRL ? n : SWING_PARAMS_MAX_CTRL;
}

/* traj[] values: 2 n_ctrl + 1, then 2 stop.n_ctrl + 1 when the stop has points */
static uint32_t swing_ctrl_ntraj(const swing_params *p)
{
    uint32_t ns = swing_ctrl_npts(p->stop.n_ctrl);
    return 2u * swing_ctrl_npts(p->n_ctrl) + 1u + (ns ? 2u * ns + 1u : 0u);
}

/* FNV-1a over n stored values; *nonfinite counts the NaN / infinite ones (float, double; init
 * checks them in the same pass) */
static uint32_t swing_ctrl_fnv_pv(uint32_t h, const swing_pval *v, uint32_t n,
                                  uint32_t *nonfinite)
{
    uint32_t i;
    for (i = 0; i < n; ++i) {
        h = swing_pval_fnv1a(h, v[i]);
        *nonfinite += (uint32_t)!swing_r_isfinite(v[i]);
    }
    return h;
}

/* The checksum; *nonfinite: how many of the values init checks (traj, the parameter block,
 * stop.model) are NaN or infinite. */
static uint32_t swing_ctrl_hash(const swing_params *p, uint32_t *nonfinite)
{
    uint32_t h = 2166136261u, est = 0;
    h = swing_fnv1a_u32(h, p->format);
    h = swing_fnv1a_u32(h, p->n_ctrl);
    h = swing_fnv1a_u32(h, p->tick_hz);
    h = swing_fnv1a_u32(h, p->ticks_per_seg);
    if (p->traj)
        h = swing_ctrl_fnv_pv(h, p->traj, swing_ctrl_ntraj(p), nonfinite);
    h = swing_ctrl_fnv_pv(h, swing_ctrl_pv(p), SWING_CTRL_NPV, nonfinite);
    /* format v2: the sections, every field in declaration order */
    h = swing_fnv1a_u32(h, p->sections);
    h = swing_fnv1a_u32(h, p->stop.n_ctrl);
    h = swing_fnv1a_u32(h, p->stop.ticks_per_seg);
    h = swing_ctrl_fnv_pv(h, p->stop.model, 7u, nonfinite);
    h = swing_fnv1a_u32(h, p->est.counts_per_turn);
    h = swing_fnv1a_u32(h, p->est.counter_bits);
    h = swing_fnv1a_u32(h, p->est.glitch_counts);
    h = swing_ctrl_fnv_pv(h, &p->est.L[0][0], 6u, &est); /* swing_est_init checks these */
    return swing_ctrl_fnv_pv(h, &p->est.L_hold[0][0], 6u, &est);
}

uint32_t swing_params_checksum(const swing_params *p)
{
    uint32_t nonfinite = 0;
    return swing_ctrl_hash(p, &nonfinite);
}

/* One joint's form on spline segment s from its control points P[0..3] (exact in q16). */
SWING_CTRL_TICK void swing_ctrl_form_points(swing_ctrl_form *f, const swing_pval *P)
{
    swing_real p12 = swing_r_sub_fit(P[1], P[2]);
    swing_real b = swing_r_add_fit(swing_r_sub_fit(P[0], P[1]), swing_r_sub_fit(P[2], P[1]));
    f->base = P[1];
    f->b = b;
    f->a = swing_r_add_fit(swing_r_sub_fit(P[3], P[0]), swing_r_scale_fit(p12, 3));
    f->cd = swing_r_sub_fit(P[2], P[0]);
}

/* Evaluate a form at u (see swing_ctrl_form): ref = {S, qd, qdd}, S = 6 (q - base) (q itself is
 * swing_ctrl_form_q: the tick forms the position error from S, at 1/6 lsb in q16). At u = 1
 * (SWING_U_ONE, init: the end of a piece) the products by u are exact, so that is the tick's
 * value there bit for bit. */
SWING_SCALAR_TICK2 void swing_ctrl_form_eval(const swing_ctrl_form *f, swing_u u,
                                             swing_real k1, swing_real k2, swing_real ref[3])
{
    swing_real a = f->a, b = f->b, cd = f->cd;
    swing_real au = swing_r_mulu(a, u);
    swing_real y = swing_r_mulu(swing_r_add_fit(au, swing_r_scale_fit(b, 3)), u);
    swing_real yd = swing_r_mulu(swing_r_add_fit(au, swing_r_scale_fit(b, 2)), u);
    y = swing_r_mulu(swing_r_add_fit(y, swing_r_scale_fit(cd, 3)), u);
    ref[0] = swing_r_add_fit(y, b);
    ref[1] = swing_r_mul_fit(swing_r_add_fit(yd, cd), k1);
    ref[2] = swing_r_mul_fit(swing_r_add_fit(au, b), k2);
}

/* q = base + S / 6 of a form's S (swing_ctrl_form_eval) */
static swing_real swing_ctrl_form_q(const swing_ctrl_form *f, swing_real S)
{
    return swing_r_add_fit(f->base, swing_r_div6_fit(S));
}

/* Out-of-line copies for init and segment entry (one body each instead of one per caller). */
#if defined(__GNUC__)
#define SWING_CTRL_COLD static __attribute__((noinline))
#else
#define SWING_CTRL_COLD static
#endif
SWING_CTRL_COLD void swing_ctrl_form_at(swing_ctrl_form *f, const swing_pval *P)
{
    swing_ctrl_form_points(f, P);
}
/* The stop's control points (SWING_PARAMS_SEC_STOP): after the main ones and t_f. */
static const swing_pval *swing_ctrl_stop_pts(const swing_params *p)
{
    return p->traj + 2u * p->n_ctrl + 1u;
}

/* The model after t_f: the stop's (SWING_PARAMS_SEC_STOP, e.g. without the released
 * payload), else the motion's. */
static const swing_pval *swing_ctrl_model_after(const swing_params *p)
{
    return (p->sections & SWING_PARAMS_SEC_STOP) ? p->stop.model : p->model;
}

/* The piece for segment seg (< n_seg spline; then n_after pieces after t_f: the stop's
 * segments, none without a stop; beyond: the final hold). */
static void swing_ctrl_piece_at(const swing_ctrl_const *c, uint32_t seg, swing_ctrl_piece *pc)
{
    const swing_params *p = c->p;
    const swing_pval *P = 0;
    uint32_t stride = c->n_ctrl, a = seg - c->n_seg;
    int j;
    pc->model = seg < c->n_seg ? p->model : swing_ctrl_model_after(p);
    if (seg < c->n_seg) {
        P = p->traj + seg;
        pc->len = c->seg_ticks;
        pc->uinv = c->seg_uinv;
        pc->k1 = c->k1[0];
        pc->k2 = c->k2[0];
    } else {
        pc->len = a < c->n_after ? c->tail_ticks : 0u;
        pc->uinv = c->tail_uinv;
        pc->k1 = c->k1[1];
        pc->k2 = c->k2[1];
        if (pc->len && (p->sections & SWING_PARAMS_SEC_STOP)) {
            P = swing_ctrl_stop_pts(p) + a;
            stride = p->stop.n_ctrl;
        }
    }
    if (P) {
        swing_ctrl_form_at(&pc->form[0], P);
        swing_ctrl_form_at(&pc->form[1], P + stride);
        return;
    }
    for (j = 0; j < 2; ++j) { /* the hold */
        pc->form[j].base = c->hold_q_rad[j];
        pc->form[j].a = pc->form[j].b = pc->form[j].cd = SWING_R_ZERO;
    }
}

/* Desired state at tick r of a piece. */
SWING_CTRL_TICK void swing_ctrl_piece_eval(const swing_ctrl_piece *pc, uint32_t r,
                                           swing_real ref[2][3])
{
    swing_u u = swing_u_at(r, pc->uinv);
    swing_ctrl_form_eval(&pc->form[0], u, pc->k1, pc->k2, ref[0]);
    swing_ctrl_form_eval(&pc->form[1], u, pc->k1, pc->k2, ref[1]);
}

/* Put the clock at the start of segment seg. */
static void swing_ctrl_enter(swing_ctrl *ctl, uint32_t seg)
{
    ctl->s.seg = seg;
    ctl->s.r = 0;
    swing_ctrl_piece_at(&ctl->c, seg, &ctl->s.cur);
}

int swing_ctrl_reference(const swing_ctrl *ctl, uint32_t k, swing_real q_rad[2],
                         swing_real qd_rad_s[2], swing_real qdd_rad_s2[2])
{
    const swing_ctrl_const *c;
    swing_ctrl_piece pc;
    swing_real ref[2][3];
    uint32_t seg, r;
    int j;
    if (!ctl || ctl->s.magic != SWING_CTRL_MAGIC)
        return SWING_STATUS_EINVAL;
    c = &ctl->c;
    seg = k / c->seg_ticks;
    r = k % c->seg_ticks;
    if (seg >= c->n_seg) {
        uint32_t kt = k - c->n_seg * c->seg_ticks;
        seg = c->n_seg + kt / c->tail_ticks;
        r = kt % c->tail_ticks;
        if (seg >= c->n_seg + c->n_after) {
            seg = c->n_seg + c->n_after;
            r = 0;
        }
    }
    swing_ctrl_piece_at(c, seg, &pc);
    swing_ctrl_piece_eval(&pc, r, ref);
    for (j = 0; j < 2; ++j) {
        if (q_rad)
            q_rad[j] = swing_ctrl_form_q(&pc.form[j], ref[j][0]);
        if (qd_rad_s)
            qd_rad_s[j] = ref[j][1];
        if (qdd_rad_s2)
            qdd_rad_s2[j] = ref[j][2];
    }
    return seg >= c->n_seg ? SWING_STATUS_DONE : SWING_STATUS_OK;
}

uint32_t swing_ctrl_motion_ticks(const swing_ctrl *ctl)
{
    if (!ctl || ctl->s.magic != SWING_CTRL_MAGIC)
        return 0;
    return ctl->c.n_seg * ctl->c.seg_ticks + ctl->c.n_after * ctl->c.tail_ticks;
}

/* A spline's duration tf must be the clock's exact time N (n - 3) / hz, to 1e-6 relative plus
 * one storage step (tf, tf_exact > 0: their difference cannot overflow). 1 if it is. */
SWING_CTRL_COLD int swing_ctrl_tf_ok(swing_real tf, uint32_t N, uint32_t n, uint32_t hz)
{
    uint32_t ov = 0;
    swing_real tf_exact = swing_r_muldiv(SWING_R_ONE, N * (n - 3u), hz, &ov);
    swing_real tol = swing_r_badd(swing_r_muldiv(tf_exact, 1u, 1000000u, &ov),
                                  SWING_R_LIT(3.1e-5));
    if (!(tf > SWING_R_ZERO) || ov)
        return 0;
    return (tf > tf_exact ? swing_r_sub_fit(tf, tf_exact) : swing_r_sub_fit(tf_exact, tf)) <= tol;
}

/* M positive definite for every theta2: alpha, delta > 0 and
 * det = alpha delta - delta^2 - beta^2 c2^2 >= alpha delta - delta^2 - beta^2 > 0, i.e.
 * alpha delta > delta^2 + beta^2 (bounds: a clipped left side is refused, a clipped right
 * side cannot be exceeded). 1 if it is. */
SWING_CTRL_COLD int swing_ctrl_pd_ok(const swing_pval *m)
{
    swing_real al = m[0], be = swing_r_abs(m[1]), de = m[2];
    swing_real lhs;
    if (!(al > SWING_R_ZERO) || !(de > SWING_R_ZERO))
        return 0;
    lhs = swing_r_bmul(al, de);
    return lhs > swing_r_badd(swing_r_bmul(de, de), swing_r_bmul(be, be)) &&
           lhs < SWING_R_TICK_MAX;
}

static int swing_ctrl_check(const swing_params *p)
{
    const swing_params_stop *sp = &p->stop;
    uint32_t i, n, ns = sp->n_ctrl, stop = p->sections & SWING_PARAMS_SEC_STOP;
    if (p->format != SWING_PARAMS_FORMAT ||
        (p->sections & ~(SWING_PARAMS_SEC_STOP | SWING_PARAMS_SEC_EST)))
        return SWING_STATUS_EFORMAT;
    n = p->n_ctrl;
    if (n < SWING_PARAMS_MIN_CTRL || n > SWING_CTRL_MAX_CTRL)
        return SWING_STATUS_ERANGE;
    /* the stop's sizes before the checksum reads its points; absent, it is all zero */
    if (stop ? ns < SWING_PARAMS_MIN_CTRL || ns > SWING_CTRL_MAX_CTRL || sp->ticks_per_seg < 1u ||
                   sp->ticks_per_seg > SWING_CTRL_MAX_SEG_TICKS
             : ns || sp->ticks_per_seg)
        return SWING_STATUS_ERANGE;
    i = 0; /* the values that are NaN or infinite, counted while hashing */
    if (p->checksum != swing_ctrl_hash(p, &i))
        return SWING_STATUS_ECHECKSUM;
    if (i)
        return SWING_STATUS_ENONFINITE;
    for (i = 0; i < 7u; ++i)
        if (!stop && sp->model[i] != SWING_R_ZERO)
            return SWING_STATUS_ERANGE;
    if (p->tick_hz < 1u || p->tick_hz > SWING_CTRL_MAX_TICK_HZ || p->ticks_per_seg < 1u ||
        p->ticks_per_seg > SWING_CTRL_MAX_SEG_TICKS)
        return SWING_STATUS_ERANGE;
    for (i = SWING_CTRL_PV_LIMITS; i < SWING_CTRL_NPV; ++i) /* every limit > 0 */
        if (!(swing_ctrl_pv(p)[i] > SWING_R_ZERO))
            return SWING_STATUS_ERANGE;
    /* every angle the tick passes to sin/cos is a sane reading, |q| <= meas_q_max_rad: within
     * the range swing_r_sincos is proven for (float: 1000 rad; q16 and double: any) */
    if (!(p->meas_q_max_rad <= SWING_R_SINCOS_MAX))
        return SWING_STATUS_ERANGE;
    if (!swing_ctrl_tf_ok(p->traj[2u * n], p->ticks_per_seg, n, p->tick_hz) ||
        !swing_ctrl_pd_ok(p->model))
        return SWING_STATUS_ERANGE;
    if (stop) {
        /* the stop: its exact duration, at rest at its end (last three points equal per
         * joint: qd = qdd = 0 there, the hold), a positive definite model after t_f */
        const swing_pval *P = swing_ctrl_stop_pts(p);
        if (!swing_ctrl_tf_ok(P[2u * ns], sp->ticks_per_seg, ns, p->tick_hz) ||
            !swing_ctrl_pd_ok(sp->model))
            return SWING_STATUS_ERANGE;
        for (i = 0; i < 2u; ++i, P += ns)
            if (P[ns - 1u] != P[ns - 2u] || P[ns - 2u] != P[ns - 3u])
                return SWING_STATUS_ERANGE;
    }
    return SWING_STATUS_OK;
}

/* k1 = 1 / (2 h), k2 = 1 / h^2 for a piece of N ticks: slot 0 the spline, 1 after t_f. */
static void swing_ctrl_rates(swing_ctrl_const *c, int slot, uint32_t N, uint32_t *ov)
{
    uint32_t hz = c->p->tick_hz;
    swing_real kh = swing_r_muldiv(SWING_R_ONE, hz, N, ov); /* 1 / h */
    c->k1[slot] = swing_r_muldiv(SWING_R_ONE, hz, 2u * N, ov);
    c->k2[slot] = swing_r_muldiv(kh, hz, N, ov);
}

/* Without a stop section: the motion must end at rest (qd(t_f) = (P3 - P1) / 2h = 0 exactly,
 * P1..P3 its last three points; 0 otherwise: a header sure to fault, refused), and the hold is
 * q(t_f) = P1 + (P3 + 4 P2 - 5 P1) / 6 in closed form (the last segment's form at u = 1, bit
 * for bit; exact sums: the points are <= 2048 by the range proof, or refused). Then qd_d =
 * qdd_d = 0 from t_f on (the feed-forward steps by M qdd_d(t_f-)). */
static int swing_ctrl_hold_at_tf(swing_ctrl_const *c)
{
    int j;
    for (j = 0; j < 2; ++j) {
        const swing_pval *P = c->p->traj + (uint32_t)j * c->n_ctrl + c->n_ctrl - 3u;
        if (P[2] != P[0])
            return 0;
        c->hold_q_rad[j] = swing_r_add_fit(P[0], swing_r_div6_fit(swing_r_add_fit(
                               swing_r_sub_fit(P[2], swing_r_scale_fit(P[0], 5)),
                               swing_r_scale_fit(P[1], 4))));
    }
    return 1;
}

/* Largest |x| of a form's q, qd, qdd over u in [0, 1] into bd[0..2] (triangle inequality on
 * each Horner step). Every partial sum of the evaluation is <= s6 <= the |q| bound, so the
 * range proof's check of Q + Qm covers them. Bound arithmetic (swing_r_badd/bmul: plain in
 * float, clipped in q16). */
static void swing_ctrl_bd_max(swing_real *bd, swing_real x)
{
    if (x > *bd)
        *bd = x;
}

static void swing_ctrl_form_bound(const swing_ctrl_form *f, swing_real k1, swing_real k2,
                                  swing_real bd[3])
{
    /* each bound goes into bd at once: fewer live values (a smaller frame on a Cortex-M0+) */
    swing_real a = swing_r_abs(f->a), b = swing_r_abs(f->b), cd = swing_r_abs(f->cd), b3, s6;
    swing_ctrl_bd_max(&bd[2], swing_r_bmul(swing_r_badd(a, b), k2));
    swing_ctrl_bd_max(&bd[1], swing_r_bmul(swing_r_badd(swing_r_badd(a, swing_r_badd(b, b)), cd),
                                           k1));
    b3 = swing_r_badd(swing_r_badd(b, b), b);
    s6 = swing_r_badd(swing_r_badd(swing_r_badd(a, b3), swing_r_badd(b3, b3)),
                      swing_r_badd(b, swing_r_badd(swing_r_badd(cd, cd), cd))); /* b: the c0 */
    swing_ctrl_bd_max(&bd[0], swing_r_badd(swing_r_abs(f->base), s6)); /* >= |base| + s6 / 6 */
}

/* The range proof behind the tick's unsaturated arithmetic (swing_arith.h, "tick
 * arithmetic"): bound every value and partial sum of a tick from the parameters and the
 * measurement limits; refuse (ERANGE) unless all are <= SWING_R_TICK_MAX. First every control
 * point |P| <= SWING_R_TICK_MAX / 8, so the segment sums (|a| <= 8 max |P|) are exact. With the
 * reference bounds Q, QD, QDD (forms above), W = meas_qd_max, Qm = meas_q_max:
 *   |q_d - q| <= Q + Qm, and the tick's 6 (q_d - q) = 6 (base - q) + S <= 6 (Q + Qm) (Q >=
 *   |base| + |S|); while tracking |e_q| <= err_max, |e_qd| <= QD + W (safe: 0 and W);
 *   |v_i| <= QDD + sum_k |K_ik| E_k = V_i (each partial sum too; the position terms are
 *   kq6 (6 e_q) with |kq6| <= |K| / 6 + 2^-17, i.e. |K| E_q + 3 E_q 2^-16 <= |K| E_q + 1/8
 *   because E_q <= (Q + Qm) <= TICK_MAX / 6: rounding, like every product's, far inside the
 *   headroom below);
 *   |c|, |s| <= 1, |M11| <= alpha + 2 |beta|, |M12| <= delta + |beta|;
 *   |tau1| <= |g1| + |g2| + M11 V1 + M12 V2 + |beta| W 3W + |b1| W,
 *   |tau2| <= |g2| + M12 V1 + delta V2 + |beta| W W + |b2| W, and so every partial sum.
 * In bound arithmetic every value is >= 0 and monotone in its inputs, so a bound clipped at
 * the top of the q16 range stays above the limit and the set is refused.
 * The bounds after the forms' are a straight-line program over named registers (the table
 * below, one loop: smaller than the code it replaces); every register it writes must pass.
 * tests/rt_oracle.c checks the proof: swing_ctrl.c built with every unchecked tick operation
 * replaced by a saturating, counting one, over adversarial sets at the edge of acceptance. */
enum swing_ctrl_breg {
    /* inputs: the absolute values of the parameter block (swing_ctrl_pv order) */
    SWING_CTRL_BR_ALPHA, SWING_CTRL_BR_BETA, SWING_CTRL_BR_DELTA, /* |model[0..2]| [kg m^2] */
    SWING_CTRL_BR_G1, SWING_CTRL_BR_G2, SWING_CTRL_BR_B1, SWING_CTRL_BR_B2, /* |model[3..6]| */
    SWING_CTRL_BR_K1Q1, SWING_CTRL_BR_K1Q2, SWING_CTRL_BR_K1V1, SWING_CTRL_BR_K1V2, /* |K[0][]| */
    SWING_CTRL_BR_K2Q1, SWING_CTRL_BR_K2Q2, SWING_CTRL_BR_K2V1, SWING_CTRL_BR_K2V2, /* |K[1][]| */
    SWING_CTRL_BR_TAUMAX1, SWING_CTRL_BR_TAUMAX2, /* tau_max_Nm[] (unused by the program) */
    SWING_CTRL_BR_ERR,  /* err_max_rad */
    SWING_CTRL_BR_QM,   /* Qm = meas_q_max_rad */
    SWING_CTRL_BR_W,    /* W = meas_qd_max_rad_s */
    /* inputs: the reference bounds of every piece's form (swing_ctrl_form_bound), and 0 */
    SWING_CTRL_BR_Q,    /* Q >= |q_d| and every partial sum of its evaluation */
    SWING_CTRL_BR_QD,   /* QD >= |qd_d| */
    SWING_CTRL_BR_QDD,  /* QDD >= |qdd_d| */
    SWING_CTRL_BR_ZERO,
    SWING_CTRL_BR_SIX,  /* the constant 6 */
    /* written by the program, each one checked <= SWING_R_TICK_MAX */
    SWING_CTRL_BR_EQM,  /* Q + Qm >= |base - q|, |q_d - q| */
    SWING_CTRL_BR_EQM6, /* 6 (Q + Qm) >= |6 (base - q) + S| (e[0], e[1] before the watchdog) */
    SWING_CTRL_BR_EQ,   /* E_q = min(Q + Qm, err_max) >= |e_q| in the law */
    SWING_CTRL_BR_EQD,  /* E_qd = QD + W >= |e_qd| (tracking), >= |qd| (brake) */
    SWING_CTRL_BR_W2,   /* 2W >= |2 qd1| */
    SWING_CTRL_BR_W3,   /* 3W >= |2 qd1 + qd2| */
    SWING_CTRL_BR_V1,   /* V1 >= |v1| = |qdd_d1 + K[0] e| and its partial sums */
    SWING_CTRL_BR_V2,   /* V2 >= |v2| */
    SWING_CTRL_BR_BETA2, /* 2 |beta| >= |beta2| = |2 beta| */
    SWING_CTRL_BR_M11,  /* alpha + 2 |beta| >= |M11| */
    SWING_CTRL_BR_M12,  /* delta + |beta| >= |M12| */
    SWING_CTRL_BR_BW,   /* |beta| W >= |beta s2 qd| */
    SWING_CTRL_BR_TAU1, /* >= |tau1| and its partial sums */
    SWING_CTRL_BR_TAU2, /* >= |tau2| and its partial sums */
    SWING_CTRL_BR_N
};
#define SWING_CTRL_B_IN SWING_CTRL_BR_Q       /* first register not read from the block */
#define SWING_CTRL_B_OUT SWING_CTRL_BR_EQM    /* first register the program writes */
typedef char swing_ctrl_breg_block_first[SWING_CTRL_B_IN == SWING_CTRL_NPV ? 1 : -1];
/* operations: d = a + b, d = d + a b, d = min(a, b); {op | d, a, b} */
#define SWING_CTRL_B_ADD 0x00u
#define SWING_CTRL_B_MAC 0x40u
#define SWING_CTRL_B_MIN 0x80u
static const uint8_t swing_ctrl_bprog[][3] = {
#define B_(op, d, a, b)                                                                    \
    {SWING_CTRL_B_##op | SWING_CTRL_BR_##d, SWING_CTRL_BR_##a, SWING_CTRL_BR_##b}
    B_(ADD, EQM, Q, QM),       /* |base - q|, |q_d - q| <= Q + Qm */
    B_(ADD, EQM6, ZERO, ZERO), /* |6 (base - q) + S| */
    B_(MAC, EQM6, EQM, SIX),   /*    <= 6 (Q + Qm) (Q >= |base| + |S|) */
    B_(MIN, EQ, EQM, ERR),     /* |e_q| <= min(Q + Qm, err_max) */
    B_(ADD, EQD, QD, W),       /* |e_qd| <= QD + W */
    B_(ADD, W2, W, W),         /* |2 qd1| <= 2W */
    B_(ADD, W3, W2, W),        /* |2 qd1 + qd2| <= 3W */
    B_(ADD, V1, QDD, ZERO),    /* v1 = qdd_d1 (sums in any order: every term >= 0) */
    B_(MAC, V1, K1Q1, EQ),     /*    + K11 e_q1 (kq6 e[0], see swing_ctrl_law) */
    B_(MAC, V1, K1Q2, EQ),     /*    + K12 e_q2 */
    B_(MAC, V1, K1V1, EQD),    /*    + K13 e_qd1 */
    B_(MAC, V1, K1V2, EQD),    /*    + K14 e_qd2 */
    B_(ADD, V2, QDD, ZERO),    /* v2 = qdd_d2 */
    B_(MAC, V2, K2Q1, EQ),     /*    + K21 e_q1 */
    B_(MAC, V2, K2Q2, EQ),     /*    + K22 e_q2 */
    B_(MAC, V2, K2V1, EQD),    /*    + K23 e_qd1 */
    B_(MAC, V2, K2V2, EQD),    /*    + K24 e_qd2 */
    B_(ADD, BETA2, BETA, BETA), /* |2 beta| */
    B_(ADD, M11, ALPHA, BETA2), /* |M11| = |alpha + 2 beta c2| */
    B_(ADD, M12, DELTA, BETA), /* |M12| = |delta + beta c2| */
    B_(ADD, BW, ZERO, ZERO),   /* |beta s2 qd|: */
    B_(MAC, BW, BETA, W),      /*    <= |beta| W */
    B_(ADD, TAU1, G1, G2),     /* tau1 = g1 c1 + g2 c12 */
    B_(MAC, TAU1, M11, V1),    /*    + M11 v1 */
    B_(MAC, TAU1, M12, V2),    /*    + M12 v2 */
    B_(MAC, TAU1, BW, W3),     /*    - beta s2 qd2 (2 qd1 + qd2) */
    B_(MAC, TAU1, B1, W),      /*    + b1 qd1 */
    B_(ADD, TAU2, G2, ZERO),   /* tau2 = g2 c12 */
    B_(MAC, TAU2, M12, V1),    /*    + M12 v1 */
    B_(MAC, TAU2, DELTA, V2),  /*    + delta v2 */
    B_(MAC, TAU2, BW, W),      /*    + beta s2 qd1 qd1 */
    B_(MAC, TAU2, B2, W),      /*    + b2 qd2 */
#undef B_
};

/* Register x of the bound program: |model constant| (of the model m it is run for), |another
 * parameter of the block|, or a register. */
static swing_real swing_ctrl_breg(const swing_pval *m, const swing_pval *pv, const swing_real *rg,
                                  uint32_t x)
{
    if (x < 7u)
        return swing_r_abs(m[x]);
    return x < SWING_CTRL_B_IN ? swing_r_abs(pv[x]) : rg[x - SWING_CTRL_B_IN];
}

/* Float and double (SWING_R_RANGE_PROOF 0): instead of the program, every stored model
 * constant (both models), gain, control point (the motion's and the stop's) and the sensor
 * bounds Qm, W are refused beyond B = SWING_R_STORE_MAX (2^20 float, 2^30 double); t_f, the
 * stop's duration (checked against the clock), tau_max and err_max are not bounded (the tick
 * only compares with them: E_q = min(Q + Qm, err_max) <= Q + Qm). Soundness, with hz <= 1e5,
 * N >= 1 ticks per segment (B >= 1):
 *   spline forms (swing_ctrl_form_bound): |a| <= 8B, |b|, |cd| <= 4B, k1 = hz / 2N <= 5e4,
 *   k2 = (hz / N)^2 <= 1e10: Q <= |base| + a + 10 b + 3 cd <= 61B, QD <= 20B k1 <= 1e6 B,
 *   QDD <= 12B k2 <= 1.2e11 B (the stop's forms the same; the hold: |q(t_f)| <= 2B, 0, 0);
 *   errors: |6 (q_d - q)| <= 6 (Q + Qm) <= 372 B, E_q <= Q + Qm, E_qd <= QD + W <= 1.1e6 B;
 *   |v_i| <= QDD + B (2 E_q + 2 E_qd) <= 1.2e11 B + 2.3e6 B^2 = V;
 *   |tau| <= |g1| + |g2| + M11 V + M12 V + |beta| W 3W + |b| W <= 5 B V + 4 B^3;
 * and every partial sum below these (all terms bounded the same way). Float, B = 2^20: V <=
 * 2.7e18, |tau| <= 1.5e25; double, B = 2^30: V <= 2.7e24, |tau| <= 1.5e34: far below FLT_MAX
 * 3.4e38 / DBL_MAX, so no tick value overflows (no inf, hence no NaN), and V stays below
 * SWING_R_TICK_MAX = 1e30 (swing_est's acceleration input). Returns 1 if all are within B. */
static int swing_ctrl_within(const swing_pval *v, uint32_t n)
{
    uint32_t i;
    for (i = 0; i < n; ++i)
        if (!(swing_r_abs(v[i]) <= SWING_R_STORE_MAX))
            return 0;
    return 1;
}

static int swing_ctrl_bounded(const swing_params *p)
{
    const swing_pval *pv = swing_ctrl_pv(p);
    return swing_ctrl_within(p->traj, 2u * p->n_ctrl) &&
           swing_ctrl_within(swing_ctrl_stop_pts(p), 2u * p->stop.n_ctrl) && /* 0 if absent */
           swing_ctrl_within(pv, SWING_CTRL_PV_LIMITS) &&         /* model[7], K[2][4] */
           swing_ctrl_within(pv + SWING_CTRL_NPV - 2u, 2u) &&     /* Qm, W */
           swing_ctrl_within(p->stop.model, 7u);                  /* 0 if absent */
}

static int swing_ctrl_range_ok(const swing_ctrl_const *c)
{
    const swing_params *p = c->p;
    /* registers from SWING_CTRL_B_IN on; the first three (Q, QD, QDD) collect the forms' bounds */
    swing_real rg[SWING_CTRL_BR_N - SWING_CTRL_B_IN], *bd;
    const swing_pval *pv;
    uint32_t s;
    int i, sp;
    if (!SWING_R_RANGE_PROOF) /* float, double: the bound B instead of the program */
        return swing_ctrl_bounded(p);
    bd = rg;
    pv = swing_ctrl_pv(p);
    bd[0] = bd[1] = bd[2] = SWING_R_ZERO;
    /* the main spline (sp = 0), then the stop's (sp = 1): every control point |P| <= TICK_MAX
     * / 8 (so the segment sums are exact), every form's bounds into bd */
    for (sp = 0; sp < 2; ++sp) {
        const swing_pval *P = p->traj;
        uint32_t n = c->n_ctrl;
        if (sp) {
            if (!(p->sections & SWING_PARAMS_SEC_STOP))
                break; /* the hold at q(t_f) only (below) */
            P = swing_ctrl_stop_pts(p);
            n = p->stop.n_ctrl;
        }
        for (s = 0; s < 2u * n; ++s)
            if (!(swing_r_abs(P[s]) <= SWING_R_STORE_MAX)) /* TICK_MAX / 8 */
                return 0;
        for (s = 0; s + 3u < n; ++s)
            for (i = 0; i < 2; ++i) {
                swing_ctrl_form f;
                swing_ctrl_form_at(&f, P + (uint32_t)i * n + s);
                swing_ctrl_form_bound(&f, c->k1[sp], c->k2[sp], bd);
            }
    }
    for (i = 0; i < 2; ++i)
        if (swing_r_abs(c->hold_q_rad[i]) > bd[0]) /* the hold form: base only */
            bd[0] = swing_r_abs(c->hold_q_rad[i]);
    /* the program under both models (the motion's and the one after t_f), with the reference
     * bounds of all pieces: a bound for every tick under each, so also for each model's own */
    for (sp = 0; sp < 2; ++sp) {
        const swing_pval *m = sp ? swing_ctrl_model_after(p) : p->model;
        rg[SWING_CTRL_BR_ZERO - SWING_CTRL_B_IN] = SWING_R_ZERO; /* the program writes only
                                                                    registers after these */
        rg[SWING_CTRL_BR_SIX - SWING_CTRL_B_IN] = SWING_R_LIT(6.0);
        for (s = 0; s < sizeof swing_ctrl_bprog / sizeof swing_ctrl_bprog[0]; ++s) {
            const uint8_t *o = swing_ctrl_bprog[s];
            swing_real *d = &rg[(o[0] & 0x3Fu) - SWING_CTRL_B_IN];
            swing_real x = swing_ctrl_breg(m, pv, rg, o[1]);
            swing_real y = swing_ctrl_breg(m, pv, rg, o[2]);
            if (o[0] & SWING_CTRL_B_MAC)
                *d = swing_r_badd(*d, swing_r_bmul(x, y));
            else if (o[0] & SWING_CTRL_B_MIN)
                *d = y < x ? y : x;
            else
                *d = swing_r_badd(x, y);
        }
        for (i = SWING_CTRL_B_OUT - SWING_CTRL_B_IN; i < SWING_CTRL_BR_N - SWING_CTRL_B_IN; ++i)
            if (!(rg[i] <= SWING_R_TICK_MAX))
                return 0; /* Q, QD, QDD themselves: Q + Qm, QD + W and V_i pass only if they do */
    }
    return 1;
}

/* The planned stop starts at the motion's end state: q, qd, qdd of the main spline at t_f and
 * of the stop at its start, per joint, within the storage's resolution. From the last three
 * points P1..P3 of the motion and the first three S0..S2 of the stop (report eq. 1.20, 1.21,
 * the weights table): 6 q = P1 + 4 P2 + P3, 2 h qd = P3 - P1, h^2 qdd = P1 - 2 P2 + P3, h =
 * N / tick_hz, so continuity is D_s = D_m (Ns / Nm)^k for the k-th derivative (exact integer
 * sums of stored points in q16; each scaling rounded to R/2). R = swing_r_res(M), M = max |P|
 * of the six: each stored point is off by <= R/2, so D is off by <= 3 R, R, 2 R (k = 0, 1, 2)
 * per spline; the check allows four times that: |dD| <= c (1 + (Ns/Nm)^k) R, c = 12, 4, 8,
 * i.e. 4 R in q, 4 R (k1m + k1s) in qd, 8 R (k2m + k2s) in qdd (q16, R = 2^-16: the throw's
 * stop 6e-5 rad, 7e-4 rad/s, 1.6e-2 rad/s^2). A scaled D that saturates (q16) is far above
 * any stored |D_s| <= 4 max |P|: refused, rightly. Float and double: R relative, covering the
 * producer's own tolerance (swing_r_res). After the range proof (|P| <= 2048). 1 if continuous.
 * Inlined into init: its locals share init's frame (out of line, the M0+ init stack was 280 B). */
SWING_CTRL_TICK int swing_ctrl_stop_continues(const swing_ctrl_const *c)
{
    static const int8_t w[3][4] = {{1, 4, 1, 12}, {-1, 0, 1, 4}, {1, -2, 1, 8}}; /* weights, c */
    const swing_params *p = c->p;
    const swing_pval *Pm = p->traj + c->n_ctrl - 3u, *Ps = swing_ctrl_stop_pts(p);
    uint32_t nm = p->ticks_per_seg, ns = p->stop.ticks_per_seg, j, k, i, ov = 0;
    for (j = 0; j < 2u; ++j, Pm += c->n_ctrl, Ps += p->stop.n_ctrl) {
        swing_real m = SWING_R_ZERO, r;
        for (i = 0; i < 3u; ++i) {
            if (swing_r_abs(Pm[i]) > m)
                m = swing_r_abs(Pm[i]);
            if (swing_r_abs(Ps[i]) > m)
                m = swing_r_abs(Ps[i]);
        }
        r = swing_r_res(m);
        for (k = 0; k < 3u; ++k) {
            swing_real dm = SWING_R_ZERO, ds = SWING_R_ZERO, e, em;
            for (i = 0; i < 3u; ++i) {
                dm = swing_r_add_fit(dm, swing_r_scale_fit(Pm[i], w[k][i]));
                ds = swing_r_add_fit(ds, swing_r_scale_fit(Ps[i], w[k][i]));
            }
            e = em = swing_r_muldiv(r, (uint32_t)w[k][3], 1u, &ov);
            for (i = 0; i < k; ++i) {
                dm = swing_r_muldiv(dm, ns, nm, &ov);
                em = swing_r_muldiv(em, ns, nm, &ov);
            }
            if (!(swing_r_abs(swing_r_sub_fit(dm, ds)) <= swing_r_badd(e, em)))
                return 0;
        }
    }
    return 1;
}

int swing_ctrl_reset(swing_ctrl *ctl)
{
    if (!ctl || ctl->s.magic != SWING_CTRL_MAGIC)
        return SWING_STATUS_EINVAL;
    swing_ctrl_enter(ctl, 0);
    ctl->s.latched = 0;
    ctl->d.ticks = 0;
    ctl->d.sat_ticks = 0;
    ctl->d.fixov_count = 0;
    ctl->d.faults = 0;
    ctl->d.fault_tick = 0;
    ctl->d.err_peak_rad = SWING_R_ZERO;
    /* a key no reading can have below its limit: the first tick cannot count as unchanged */
    ctl->s.q_last[0] = ctl->s.q_last[1] = swing_r_unseen();
    ctl->s.stale_n[0] = ctl->s.stale_n[1] = 0;
    ctl->s.sto = 0; /* brake_n is zeroed when a fault latches */
    ctl->s.qdd_cmd[0] = ctl->s.qdd_cmd[1] = ctl->s.tau_law[0] = ctl->s.tau_law[1] = SWING_R_ZERO;
    return SWING_STATUS_OK;
}

int swing_ctrl_init(swing_ctrl *ctl, const swing_params *p)
{
    swing_ctrl_const *c;
    uint32_t ov = 0, n, hz, N;
    int st;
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
    hz = p->tick_hz;
    N = p->ticks_per_seg;
    c->p = p;
    c->n_ctrl = (uint16_t)n;
    c->n_seg = n - 3u;
    c->seg_ticks = N;
    c->seg_uinv = swing_uinv_make(N);
    c->q_max_m = swing_r_mag(p->meas_q_max_rad);
    c->qd_max_m = swing_r_mag(p->meas_qd_max_rad_s);
    {
        /* the watchdog compares 6 |q_d - q| (swing_ctrl_step): the key of 6 err_max; in q16 a
         * product beyond the range is clipped, above every 6 |q_d - q| the range proof allows */
        uint32_t ov2 = 0;
        int i, j;
        c->err_max_m = swing_r_mag(swing_r_muldiv(p->err_max_rad, 6u, 1u, &ov2));
        for (i = 0; i < 2; ++i)
            for (j = 0; j < 2; ++j)
                c->kq6[i][j] = swing_r_muldiv(p->K[i][j], 1u, 6u, &ov2);
    }
    c->tau_max_m[0] = swing_r_mag(p->tau_max_Nm[0]);
    c->tau_max_m[1] = swing_r_mag(p->tau_max_Nm[1]);
    {
        /* stale rule: V = meas_qd_max / 64, W = round(8 err_max hz / meas_qd_max) in [2, 65535]
         * (its own overflow flag: a W beyond the range is clipped, not refused) */
        uint32_t ov2 = 0, w;
        c->stale_qd_m = swing_r_mag(swing_r_muldiv(p->meas_qd_max_rad_s, 1u, 64u, &ov2));
        w = swing_r_ceil_u32(swing_r_sub_fit(swing_r_muldiv(swing_r_div(p->err_max_rad,
                                                                        p->meas_qd_max_rad_s,
                                                                        &ov2), 8u * hz, 1u, &ov2),
                                             SWING_R_LIT(0.5)), 65535u);
        c->stale_ticks = (uint16_t)(w < 2u ? 2u : w);
        c->brake_ticks = (uint16_t)((hz + 1u) / 2u);
    }
    swing_ctrl_rates(c, 0, N, &ov);
    if (p->sections & SWING_PARAMS_SEC_STOP) {
        /* the planned stop: its segments after t_f, then hold its last point (exactly where
         * its last segment ends: the last three points are equal) */
        const swing_pval *P = swing_ctrl_stop_pts(p);
        uint32_t ns = p->stop.n_ctrl;
        c->n_after = (uint16_t)(ns - 3u);
        c->tail_ticks = p->stop.ticks_per_seg;
        c->tail_uinv = swing_uinv_make(c->tail_ticks);
        swing_ctrl_rates(c, 1, c->tail_ticks, &ov);
        c->hold_q_rad[0] = P[ns - 1u];
        c->hold_q_rad[1] = P[2u * ns - 1u];
    } else {
        /* no stop: the hold at q(t_f) from t_f on (no piece after t_f), if at rest there */
        c->n_after = 0u;
        c->tail_ticks = 1u; /* no piece has it (the clock enters the hold at t_f); nonzero:
                               swing_ctrl_reference divides by it */
        c->tail_uinv = swing_uinv_make(1u);
        c->k1[1] = c->k2[1] = SWING_R_ZERO;
        if (!swing_ctrl_hold_at_tf(c))
            return SWING_STATUS_EINVAL; /* ends in motion without a stop: sure to fault */
    }
    if (ov || !swing_ctrl_range_ok(c))
        return SWING_STATUS_ERANGE; /* a derived value or a tick value beyond the q16 range */
    if ((p->sections & SWING_PARAMS_SEC_STOP) && !swing_ctrl_stop_continues(c))
        return SWING_STATUS_ERANGE; /* the stop does not start where the motion ends */
    ctl->s.magic = SWING_CTRL_MAGIC;
    return swing_ctrl_reset(ctl);
}

/* tau = M(q) v + C(q, qd) qd + B qd + G(q), v = qdd_ref + K e (eq. 2.10, A.6), with e =
 * {6 e_q1, 6 e_q2, e_qd1, e_qd2} (see swing_ctrl_step). Ranges: see swing_ctrl_range_ok. */
/* The joint values come as scalars, not arrays: inlined, they stay in registers, and no
 * array crosses a call (cppcheck's cross-function analysis misread the former qd[2]). */
SWING_CTRL_TICK void swing_ctrl_law(const swing_params *p, const swing_real kq6[2][2],
                                    const swing_pval *m, swing_real q0,
                                    swing_real q1, swing_real qd0, swing_real qd1,
                                    const swing_real e[4], const swing_real qdd_ref[2],
                                    swing_real tau[2], swing_real v_out[2])
{
    /* m: alpha beta delta g1 g2 b1 b2, the model of this tick (swing_ctrl_step) */
    swing_real v[2], s1, c1, s2, c2, c12, m11, m12, bs2, t1, t2, g2c12;
    int i;
    /* e[0], e[1] are 6 (q_d - q) (swing_ctrl_step): K e_q = (K / 6) e[0..1] */
    for (i = 0; i < 2; ++i) {
        swing_real a = qdd_ref[i];
        a = swing_r_add_fit(a, swing_r_mul_fit(kq6[i][0], e[0]));
        a = swing_r_add_fit(a, swing_r_mul_fit(kq6[i][1], e[1]));
        a = swing_r_add_fit(a, swing_r_mul_fit(p->K[i][2], e[2]));
        v[i] = swing_r_add_fit(a, swing_r_mul_fit(p->K[i][3], e[3]));
    }
    swing_r_sincos(q0, &s1, &c1);
    swing_r_sincos(q1, &s2, &c2);
    c12 = swing_r_sub_fit(swing_r_mul_fit(c1, c2), swing_r_mul_fit(s1, s2));
    m12 = swing_r_add_fit(m[2], swing_r_mul_fit(m[1], c2));
    m11 = swing_r_add_fit(m[0], swing_r_mul_fit(swing_r_add_fit(m[1], m[1]), c2)); /* 2 beta */
    bs2 = swing_r_mul_fit(m[1], s2);
    g2c12 = swing_r_mul_fit(m[4], c12);
    /* joint 1: M11 v1 + M12 v2 - beta s2 qd2 (2 qd1 + qd2) + b1 qd1 + g1 c1 + g2 c12 */
    t1 = swing_r_add_fit(swing_r_mul_fit(m11, v[0]), swing_r_mul_fit(m12, v[1]));
    t1 = swing_r_sub_fit(t1, swing_r_mul_fit(swing_r_mul_fit(bs2, qd1),
                                             swing_r_add_fit(swing_r_scale_fit(qd0, 2), qd1)));
    t1 = swing_r_add_fit(t1, swing_r_mul_fit(m[5], qd0));
    t1 = swing_r_add_fit(t1, swing_r_add_fit(swing_r_mul_fit(m[3], c1), g2c12));
    /* joint 2: M12 v1 + delta v2 + beta s2 qd1^2 + b2 qd2 + g2 c12 */
    t2 = swing_r_add_fit(swing_r_mul_fit(m12, v[0]), swing_r_mul_fit(m[2], v[1]));
    t2 = swing_r_add_fit(t2, swing_r_mul_fit(swing_r_mul_fit(bs2, qd0), qd0));
    t2 = swing_r_add_fit(t2, swing_r_mul_fit(m[6], qd1));
    tau[0] = t1;
    tau[1] = swing_r_add_fit(t2, g2c12);
    v_out[0] = v[0];
    v_out[1] = v[1];
}

/* The stale rule (swing_ctrl.h): per joint, the q reading unchanged while it had to move, on
 * stale_ticks consecutive ticks. Returns SWING_CTRL_FAULT_STALE or 0. Called only on a tick
 * whose reading repeats on some joint (rare while the arm moves): on every other tick both
 * counts are 0 and the step stores the readings itself, which is what this would do. */
SWING_CTRL_COLD uint32_t swing_ctrl_stale(swing_ctrl *ctl, const swing_real q[2], swing_real qd0,
                                          swing_real qd1, swing_real qdr0, swing_real qdr1)
{
    /* latched: the arm is braked or released, the reference no longer says it must move */
    swing_rmag v = ctl->c.stale_qd_m, vr = ctl->s.latched ? SWING_R_MAG_NEVER : v;
    swing_real qd[2], qdr[2];
    uint32_t w = ctl->c.stale_ticks, bad = 0;
    int j;
    qd[0] = qd0;
    qd[1] = qd1;
    qdr[0] = qdr0;
    qdr[1] = qdr1;
    for (j = 0; j < 2; ++j) {
        uint32_t n = 0;
        if (swing_r_same(q[j], ctl->s.q_last[j]) &&
            (swing_r_mag(qd[j]) >= v || swing_r_mag(qdr[j]) >= vr)) {
            n = ctl->s.stale_n[j] + 1u;
            if (n >= w) {
                bad = SWING_CTRL_FAULT_STALE;
                n = w;
            }
        }
        ctl->s.stale_n[j] = (uint16_t)n;
        ctl->s.q_last[j] = q[j];
    }
    return bad;
}

/* A latched fault or a fault this tick (bad: SWING_CTRL_FAULT_* bits): latch the first one,
 * collect the bits, apply the safe-torque-off rule. Returns the latched status. Out of line:
 * never on a healthy tick. */
SWING_CTRL_COLD int32_t swing_ctrl_latch(swing_ctrl *ctl, uint32_t bad, uint32_t ticks)
{
    int32_t latched = ctl->s.latched;
    if (latched == 0) { /* bad != 0: called only for a fault or a latched state */
        latched = (bad & SWING_CTRL_FAULT_TRACKING) ? SWING_STATUS_ETRACKING
                                                    : SWING_STATUS_EFAULT;
        ctl->s.latched = latched;
        ctl->d.fault_tick = ticks;
        ctl->s.brake_n = 0;
    } else {
        /* latched ticks after the latching one: the brake's own counter, because diag.ticks
         * stops at UINT32_MAX and a brake must still end. It may wrap after 65535 ticks: by
         * then sto is set, and only reset/init clear it. */
        ++ctl->s.brake_n;
    }
    ctl->d.faults |= bad;
    /* safe torque off once the sensor is known stale or the tracking brake has run its time */
    if ((ctl->d.faults & SWING_CTRL_FAULT_STALE) ||
        (latched == SWING_STATUS_ETRACKING && ctl->s.brake_n >= ctl->c.brake_ticks))
        ctl->s.sto = 1;
    return latched;
}

int swing_ctrl_step(swing_ctrl *ctl, const swing_meas *meas, swing_cmd *cmd)
{
    const swing_ctrl_const *c;
    const swing_params *p;
    swing_real ref[2][3], qddr[2], e[4], tau[2], q[2], qd[2];
    swing_rmag ea0, ea1;
    uint32_t flags = 0, bad = 0, seg, ticks;
    int32_t latched;
    int done, st, sat = 0, off = 0;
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
    seg = ctl->s.seg;
    latched = ctl->s.latched;
    ticks = ctl->d.ticks;
    done = seg >= c->n_seg;
    swing_ctrl_piece_eval(&ctl->s.cur, ctl->s.r, ref);
    q[0] = meas->q_rad[0];
    q[1] = meas->q_rad[1];
    qd[0] = meas->qd_rad_s[0];
    qd[1] = meas->qd_rad_s[1];
    /* key(x) <= key(limit) is false for NaN and +-inf too */
    if (!(swing_r_mag(q[0]) <= c->q_max_m) || !(swing_r_mag(q[1]) <= c->q_max_m)) {
        bad = SWING_CTRL_FAULT_MEAS_Q;
        q[0] = q[1] = SWING_R_ZERO; /* torque is zeroed below; keep the arithmetic finite */
    }
    if (!(swing_r_mag(qd[0]) <= c->qd_max_m) || !(swing_r_mag(qd[1]) <= c->qd_max_m)) {
        bad |= SWING_CTRL_FAULT_MEAS_QD;
        qd[0] = qd[1] = SWING_R_ZERO; /* the brake law takes qd = 0 */
    }
    if (swing_r_same(meas->q_rad[0], ctl->s.q_last[0]) ||
        swing_r_same(meas->q_rad[1], ctl->s.q_last[1])) {
        bad |= swing_ctrl_stale(ctl, meas->q_rad, qd[0], qd[1], ref[0][1], ref[1][1]);
    } else {
        ctl->s.q_last[0] = meas->q_rad[0];
        ctl->s.q_last[1] = meas->q_rad[1];
        ctl->s.stale_n[0] = ctl->s.stale_n[1] = 0;
    }
    /* the position error as E = 6 (q_d - q) = 6 (base - q) + S (swing_ctrl_form_eval): q16
     * keeps S's 1/6 lsb instead of rounding q_d to the lsb first (that rounding jittered the
     * command by up to Kp M11 lsb / 2 from tick to tick: tests/rt_sil_rate.c) */
    e[0] = swing_r_add_fit(swing_r_scale_fit(swing_r_sub_fit(ctl->s.cur.form[0].base, q[0]), 6),
                           ref[0][0]);
    e[1] = swing_r_add_fit(swing_r_scale_fit(swing_r_sub_fit(ctl->s.cur.form[1].base, q[1]), 6),
                           ref[1][0]);
    e[2] = swing_r_sub_fit(ref[0][1], qd[0]);
    e[3] = swing_r_sub_fit(ref[1][1], qd[1]);
    qddr[0] = ref[0][2];
    qddr[1] = ref[1][2];
    if ((bad | (uint32_t)latched) == 0) {
        /* the watchdog on 6 |q_d - q| against 6 err_max; the peak so far is <= err_max (it
         * stops at the first fault) */
        ea0 = swing_r_mag(e[0]);
        ea1 = swing_r_mag(e[1]);
        if (ea1 > ea0)
            ea0 = ea1;
        if (ea0 > swing_r_mag(swing_r_scale_fit(ctl->d.err_peak_rad, 6)))
            ctl->d.err_peak_rad = swing_r_div6_fit(swing_r_of_mag(ea0));
        if (ea0 > c->err_max_m)
            bad = SWING_CTRL_FAULT_TRACKING;
    }
    if (bad | (uint32_t)latched) {
        /* brake: q_d = q, qd_d = 0, qdd_d = 0 (qd is 0 already if it was not sane) */
        latched = swing_ctrl_latch(ctl, bad, ticks);
        flags = SWING_CTRL_FLAG_SAFE;
        if (ctl->s.sto)
            flags |= SWING_CTRL_FLAG_STO;
        /* zero torque: safe torque off, or this tick's q is not sane */
        off = ctl->s.sto || (bad & SWING_CTRL_FAULT_MEAS_Q);
        e[0] = e[1] = qddr[0] = qddr[1] = SWING_R_ZERO;
        e[2] = swing_r_sub_fit(SWING_R_ZERO, qd[0]);
        e[3] = swing_r_sub_fit(SWING_R_ZERO, qd[1]);
    }
    /* the piece's model: it switches at t_f to the one after the payload's release */
    swing_ctrl_law(p, c->kq6, ctl->s.cur.model, q[0], q[1], qd[0], qd[1], e, qddr, tau, ctl->s.qdd_cmd);
    ctl->s.tau_law[0] = tau[0]; /* for swing_est: the command's acceleration, clip included */
    ctl->s.tau_law[1] = tau[1];
    if (off)
        tau[0] = tau[1] = SWING_R_ZERO;
    tau[0] = swing_r_clip(tau[0], p->tau_max_Nm[0], c->tau_max_m[0], &sat);
    tau[1] = swing_r_clip(tau[1], p->tau_max_Nm[1], c->tau_max_m[1], &sat);
    if (sat) {
        flags |= SWING_CTRL_FLAG_SATURATED;
        ++ctl->d.sat_ticks;
    }
    if (done)
        flags |= SWING_CTRL_FLAG_DONE;
    {
        /* 0 in every real build (the range proof); the oracle test build counts (swing_arith.h) */
        uint32_t ov = SWING_ARITH_OV_TAKE();
        /* cppcheck-suppress knownConditionTrueFalse ; the constant 0 of every real build */
        if (ov) {
            ctl->d.fixov_count += ov;
            flags |= SWING_CTRL_FLAG_FIXOV;
        }
    }
    /* advance the integer clock: exact, no accumulated time */
    if (ctl->s.cur.len) {
        uint32_t r = ctl->s.r + 1u;
        if (r >= ctl->s.cur.len)
            swing_ctrl_enter(ctl, seg + 1u); /* the next piece's sums: bounded, once per piece */
        else
            ctl->s.r = r;
    }
    if (ticks != UINT32_MAX)
        ctl->d.ticks = ticks + 1u;
    if (latched)
        st = latched;
    else if (sat)
        st = SWING_STATUS_SATURATED;
    else
        st = done ? SWING_STATUS_DONE : SWING_STATUS_OK;
    cmd->tau_Nm[0] = tau[0];
    cmd->tau_Nm[1] = tau[1];
    cmd->status = st;
    cmd->flags = flags;
    return st;
}
