/* est_image.c - the encoder estimator's qemu test image (mk/runtime.mk mcu-test-est), also built
 * for the host: swing_est_tick over the recorded SIL inputs of est_vectors.h (counts, the
 * controller's qdd_cmd / tau_law and the applied torque), then the same ticks with the command
 * clipped (0.25 N m off the law's); reports a checksum of every output bit and the
 * instructions per tick (platform hooks in startup.c / host_main.c, as rt_image.c). */
#include "rt_image.h"
#include "swing_est.h"
#include "swing_arith.h"
#include "est_vectors.h"

static swing_est est;
static swing_params prm;  /* swing_est_init reads tick_hz, the limits, the model and the
                             estimator section (p->est) */
static swing_ctrl ctl;    /* swing_est_tick reads only s.qdd_cmd and s.tau_law */

static void est_hex(char *p, uint32_t v)
{
    int i;
    for (i = 7; i >= 0; --i) {
        uint32_t d = v & 0xFu;
        p[i] = (char)(d < 10u ? '0' + d : 'a' + d - 10u);
        v >>= 4;
    }
}

static void est_line(char tag, uint32_t a, uint32_t b, uint32_t c, uint32_t d)
{
    char s[48];
    s[0] = tag;
    s[1] = ' ';
    est_hex(s + 2, a);
    s[10] = ' ';
    est_hex(s + 11, b);
    s[19] = ' ';
    est_hex(s + 20, c);
    s[28] = ' ';
    est_hex(s + 29, d);
    s[37] = '\n';
    s[38] = 0;
    rt_plat_puts(s);
}

static uint32_t est_bits(swing_real x)
{
    union {
        swing_real r;
        uint32_t u[2];
    } b;
    b.u[1] = 0;
    b.r = x;
    return b.u[0] ^ b.u[1];
}

/* Runs ticks 1..n; clip: the applied torque 0.25 N m off the law's. Sums the instruction
 * counts of motion and hold ticks into t[0..1] (counts), n into t[2..3], worst into t[4..5]. */
static uint32_t est_run(uint32_t n, int clip, uint32_t h, uint32_t calib, uint32_t t[6])
{
    const swing_real q0[2] = {SWING_R_ZERO, SWING_R_ZERO};
    uint32_t k;
    (void)swing_est_start(&est, est_counts[0], q0);
    for (k = 1; k < n; ++k) {
        swing_meas m;
        swing_cmd last;
        uint32_t t0, t1, dt, i;
        int st;
        ctl.s.qdd_cmd[0] = est_ctl[k][0];
        ctl.s.qdd_cmd[1] = est_ctl[k][1];
        ctl.s.tau_law[0] = est_ctl[k][2];
        ctl.s.tau_law[1] = est_ctl[k][3];
        last.tau_Nm[0] = clip ? est_ctl[k][2] + SWING_PVAL(0.25) : est_ctl[k][4];
        last.tau_Nm[1] = clip ? est_ctl[k][3] - SWING_PVAL(0.25) : est_ctl[k][5];
        /* a clipped command carries SATURATED (swing_ctrl_step sets it on every clip) */
        last.flags = est_flags[k] | (clip ? SWING_CTRL_FLAG_SATURATED : 0u);
        last.status = 0;
        t0 = rt_plat_count();
        st = swing_est_tick(&est, est_counts[k], &ctl, &last, &m);
        t1 = rt_plat_count();
        dt = ((t0 - t1) & 0xFFFFFFu) - calib; /* SysTick counts down, 24 bits */
        i = (est_flags[k] & SWING_CTRL_FLAG_DONE) ? 1u : 0u;
        t[i] += dt;
        t[2 + i]++;
        if (dt > t[4 + i])
            t[4 + i] = dt;
        h = swing_fnv1a_u32(h, est_bits(m.q_rad[0]));
        h = swing_fnv1a_u32(h, est_bits(m.q_rad[1]));
        h = swing_fnv1a_u32(h, est_bits(m.qd_rad_s[0]));
        h = swing_fnv1a_u32(h, est_bits(m.qd_rad_s[1]));
        h = swing_fnv1a_u32(h, (uint32_t)st);
    }
    return h;
}

int rt_image_main(void)
{
    uint32_t h = 2166136261u, t0, t1, calib, t[6] = {0, 0, 0, 0, 0, 0};
    uint32_t tc[6] = {0, 0, 0, 0, 0, 0};
    int st;
    prm.tick_hz = EST_TICK_HZ;
    prm.err_max_rad = SWING_PVAL(0.5);
    prm.meas_q_max_rad = SWING_PVAL(100.0);
    prm.meas_qd_max_rad_s = SWING_PVAL(100.0);
    prm.model[0] = SWING_PVAL(EST_ALPHA);
    prm.model[1] = SWING_PVAL(EST_BETA);
    prm.model[2] = SWING_PVAL(EST_DELTA);
    prm.sections = SWING_PARAMS_SEC_EST;
    prm.est = est_section;
    st = swing_est_init(&est, &prm);
    est_line('I', (uint32_t)st, (uint32_t)sizeof(swing_est), rt_plat_counts_per_kinsn(), 0);
    if (st != SWING_STATUS_OK)
        return 2;
    t0 = rt_plat_count();
    rt_plat_nop();
    t1 = rt_plat_count();
    calib = (t0 - t1) & 0xFFFFFFu;
    h = est_run(EST_TICKS, 0, h, calib, t);
    est_line('D', h, 0, 0, 0); /* the checksum of the recorded ticks alone */
    h = est_run(200u, 1, h, calib, tc);
    est_line('M', t[0], t[2], t[4], 0);        /* motion: sum, ticks, worst */
    est_line('H', t[1], t[3], t[5], 0);        /* hold */
    est_line('X', tc[0] + tc[1], tc[2] + tc[3], tc[4] > tc[5] ? tc[4] : tc[5], 0); /* clipped */
    est_line('C', h, est.s.faults, (uint32_t)est.s.j[0].pos, (uint32_t)est.s.j[1].pos);
    return 0;
}
