/* header_check.c - compile-test of a generated header: built once per scalar type
 * (-DSWING_SCALAR_DOUBLE / _FLOAT / _Q16) with the project's strict flags by
 * "make header-compile-test", it recomputes the checksum over the struct fields as
 * swing_params.h defines it and checks that every SWING_PVAL literal in the header text,
 * read back with strtod and stored the way this build stores it, equals the compiled value.
 * Usage: header_check <path of swing_gen_sample.h> */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "swing_gen_sample.h"

#define N_VALS (SWING_PARAMS_MAX_TRAJ + 20 + 19) /* traj[] with a stop, the v1 and v2 reals */

static uint32_t fnv_byte(uint32_t h, unsigned b)
{
    return (h ^ (b & 0xffu)) * 0x01000193u;
}

static uint32_t fnv_u32(uint32_t h, uint32_t v)
{
    int k;
    for (k = 0; k < 4; k++)
        h = fnv_byte(h, (unsigned)(v >> (8 * k)));
    return h;
}

/* A stored value as its storage bits, little-endian: copied into an unsigned integer of the
 * same size, whose shifts give the byte order swing_params.h defines on any host. */
static uint32_t fnv_pval(uint32_t h, swing_pval v)
{
    uint64_t bits;
    size_t k;
    if (sizeof v == 8) {
        memcpy(&bits, &v, 8);
    } else {
        uint32_t b32;
        memcpy(&b32, &v, 4);
        bits = b32;
    }
    for (k = 0; k < sizeof v; k++)
        h = fnv_byte(h, (unsigned)(bits >> (8 * k)));
    return h;
}

/* The field values in declaration order. */
static int struct_values(const swing_params *p, swing_pval *v)
{
    int n = 0, i, j;
    int nt = 2 * (int)p->n_ctrl + 1 + (p->stop.n_ctrl ? 2 * (int)p->stop.n_ctrl + 1 : 0);
    for (i = 0; i < nt; i++)
        v[n++] = p->traj[i];
    for (i = 0; i < 7; i++)
        v[n++] = p->model[i];
    for (j = 0; j < 2; j++)
        for (i = 0; i < 4; i++)
            v[n++] = p->K[j][i];
    v[n++] = p->tau_max_Nm[0];
    v[n++] = p->tau_max_Nm[1];
    v[n++] = p->err_max_rad;
    v[n++] = p->meas_q_max_rad;
    v[n++] = p->meas_qd_max_rad_s;
    /* format v2 sections: the stop's model after t_f, the estimator gains */
    for (i = 0; i < 7; i++)
        v[n++] = p->stop.model[i];
    for (j = 0; j < 2; j++)
        for (i = 0; i < 3; i++)
            v[n++] = p->est.L[j][i];
    for (j = 0; j < 2; j++)
        for (i = 0; i < 3; i++)
            v[n++] = p->est.L_hold[j][i];
    return n;
}

/* What this build's SWING_PVAL makes of a double, computed at run time. */
static swing_pval store(double x)
{
#if defined(SWING_SCALAR_Q16)
    return (int32_t)(x * 65536.0 + (x >= 0 ? 0.5 : -0.5));
#elif defined(SWING_SCALAR_FLOAT)
    return (float)x;
#else
    return x;
#endif
}

int main(int argc, char **argv)
{
    const swing_params *p = &swing_gen_sample;
    swing_pval v[N_VALS];
    uint32_t h = 0x811c9dc5u;
    int n, i, k = 0, fails = 0;
    static char text[1 << 16];
    size_t len;
    const char *s;
    FILE *fp;

    if (argc != 2 || (fp = fopen(argv[1], "rb")) == NULL) {
        printf("usage: header_check <generated header>\n");
        return 2;
    }
    len = fread(text, 1, sizeof text - 1, fp);
    fclose(fp);
    text[len] = '\0';

    if (p->format != SWING_PARAMS_FORMAT || p->n_ctrl != SWING_GEN_SAMPLE_N_CTRL) {
        printf("FAIL: format 0x%08lx, n_ctrl %lu\n", (unsigned long)p->format,
               (unsigned long)p->n_ctrl);
        fails++;
    }
    n = struct_values(p, v);
    h = fnv_u32(h, p->format);
    h = fnv_u32(h, p->n_ctrl);
    h = fnv_u32(h, p->tick_hz);
    h = fnv_u32(h, p->ticks_per_seg);
    for (i = 0; i < n - 19; i++) /* traj[] and the v1 reals */
        h = fnv_pval(h, v[i]);
    h = fnv_u32(h, p->sections); /* then the sections in declaration order */
    h = fnv_u32(h, p->stop.n_ctrl);
    h = fnv_u32(h, p->stop.ticks_per_seg);
    for (; i < n - 12; i++)
        h = fnv_pval(h, v[i]);
    h = fnv_u32(h, p->est.counts_per_turn);
    h = fnv_u32(h, p->est.counter_bits);
    h = fnv_u32(h, p->est.glitch_counts);
    for (; i < n; i++)
        h = fnv_pval(h, v[i]);
    if (h != p->checksum) {
        printf("FAIL: checksum in header 0x%08lx, recomputed 0x%08lx\n",
               (unsigned long)p->checksum, (unsigned long)h);
        fails++;
    }
    for (s = text; (s = strstr(s, "SWING_PVAL(")) != NULL;) {
        char *end;
        double x;
        swing_pval want;
        s += 11;
        if (*s == ')')
            continue;   /* the banner's mention of SWING_PVAL() */
        x = strtod(s, &end);
        want = store(x);
        if (*end != ')' || k >= n || memcmp(&want, &v[k], sizeof want) != 0) {
            printf("FAIL: value %d '%.30s' is not what the %s build stored\n", k, s,
                   SWING_SCALAR_NAME);
            fails++;
        }
        k++;
    }
    if (k != n) {
        printf("FAIL: %d SWING_PVAL literals in the text, %d values in the struct\n", k, n);
        fails++;
    }
    printf("%s: header_check %s: %d values, checksum 0x%08lx\n", fails ? "FAIL" : "ok",
           SWING_SCALAR_NAME, n, (unsigned long)p->checksum);
    return fails ? 1 : 0;
}
