/* rt_image.c - the qemu test image's body, also built for the host: runs the runtime over the
 * recorded measurements of rt_recording.h (generated into build/mcu by gen_vectors.py) and
 * reports every 25th command, a checksum of all command bits and per-tick instruction counts
 * (platform hooks in startup.c / host_main.c). */
#include "rt_image.h"
#include "rt_recording.h"

static swing_ctrl rt_ctl;

static void rt_hex(char *p, uint32_t v)
{
    int i;
    for (i = 7; i >= 0; --i) {
        uint32_t d = v & 0xFu;
        p[i] = (char)(d < 10u ? '0' + d : 'a' + d - 10u);
        v >>= 4;
    }
}

static uint32_t rt_bits(swing_real x)
{
    union {
        swing_real r;
        uint32_t u[2];
    } b;
    b.u[1] = 0;
    b.r = x;
    return b.u[0] ^ b.u[1];
}

/* FNV-1a 32 over the 4 little-endian bytes of v (the command checksum) */
static uint32_t rt_fnv(uint32_t h, uint32_t v)
{
    int i;
    for (i = 0; i < 4; ++i) {
        h ^= (v >> (8 * i)) & 0xFFu;
        h *= 16777619u;
    }
    return h;
}

static void rt_line(char tag, uint32_t a, uint32_t b, uint32_t c, uint32_t d)
{
    char s[48];
    s[0] = tag;
    s[1] = ' ';
    rt_hex(s + 2, a);
    s[10] = ' ';
    rt_hex(s + 11, b);
    s[19] = ' ';
    rt_hex(s + 20, c);
    s[28] = ' ';
    rt_hex(s + 29, d);
    s[37] = '\n';
    s[38] = 0;
    rt_plat_puts(s);
}

int rt_image_main(void)
{
    uint32_t k, h = 2166136261u, sum = 0, worst = 0, t0, t1, calib;
    int st = swing_ctrl_init(&rt_ctl, &rt_params);
    rt_line('I', (uint32_t)st, (uint32_t)sizeof(swing_ctrl), rt_plat_counts_per_kinsn(), 0);
    if (st != SWING_STATUS_OK)
        return 2;
    /* overhead of the measurement itself (two counter reads and an empty call) */
    t0 = rt_plat_count();
    rt_plat_nop();
    t1 = rt_plat_count();
    calib = (t0 - t1) & 0xFFFFFFu;
    for (k = 0; k < RT_TICKS; ++k) {
        swing_meas m;
        swing_cmd cmd;
        uint32_t dt;
        m.q_rad[0] = rt_meas[k][0];
        m.q_rad[1] = rt_meas[k][1];
        m.qd_rad_s[0] = rt_meas[k][2];
        m.qd_rad_s[1] = rt_meas[k][3];
        t0 = rt_plat_count();
        st = swing_ctrl_step(&rt_ctl, &m, &cmd);
        t1 = rt_plat_count();
        dt = ((t0 - t1) & 0xFFFFFFu) - calib; /* SysTick counts down, 24 bits */
        sum += dt;
        if (dt > worst)
            worst = dt;
        h = rt_fnv(h, rt_bits(cmd.tau_Nm[0]));
        h = rt_fnv(h, rt_bits(cmd.tau_Nm[1]));
        h = rt_fnv(h, (uint32_t)cmd.status);
        if (k % 25u == 0u || k + 1u == RT_TICKS)
            rt_line('T', k, rt_bits(cmd.tau_Nm[0]), rt_bits(cmd.tau_Nm[1]), (uint32_t)st);
    }
    rt_line('S', rt_ctl.d.sat_ticks, rt_ctl.d.fixov_count, rt_ctl.d.faults, rt_ctl.d.fault_tick);
    rt_line('C', h, RT_TICKS, 0, 0);
    /* counter units: sum and worst per tick; the host divides by counts per instruction */
    rt_line('N', sum, worst, rt_plat_counts_per_kinsn(), 0);
    return 0;
}
