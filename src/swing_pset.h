/* swing_pset.h - the runtime's parameter set (swing_params.h) from the double values a generated
 * header holds (swing_header_input): what compiling that header would give, without writing it.
 * One builder for the offline tool's closed-loop run (offline/swing_report.c), the SIL harness
 * (tests/sil_harness.h) and the runtime tests' fixtures (tests/rt_fixture.h).
 * Header only, and the one exception to "one .h + one .c": it must compile in the includer's
 * scalar type (SWING_SCALAR_*: swing_params differs per type), while libswing.a is built in
 * double once. Not for firmware: it needs the host library (swing_header_checksums). */
#ifndef SWING_PSET_H
#define SWING_PSET_H

#include <stdint.h>
#include <string.h>
#include "swing_ctrl.h"
#include "swing_header.h"
#include "swing_status.h"

/* The format v2 sections of in into *p (swing_params.h): sections, the stop section and its
 * points after the main ones in traj (SWING_PARAMS_MAX_TRAJ values), the est section. Absent
 * sections stay as they are (zero after a memset). The caller seals the checksum. */
static inline void swing_pset_sections(const swing_header_input *in, swing_pval *traj,
                                       swing_params *p)
{
    int i, j, n = in->n_ctrl, ns = in->stop.n_ctrl;
    p->sections = in->sections & (SWING_PARAMS_SEC_STOP | SWING_PARAMS_SEC_EST);
    if (in->sections & SWING_PARAMS_SEC_STOP) {
        swing_pval *P = traj + 2 * n + 1;
        for (j = 0; j < 2; j++)
            for (i = 0; i < ns; i++)
                P[j * ns + i] = SWING_R_FROM_DOUBLE(in->stop.ctrl[j][i]);
        P[2 * ns] = SWING_R_FROM_DOUBLE(in->stop.tf_s);
        p->stop.n_ctrl = (uint32_t)ns;
        p->stop.ticks_per_seg = in->stop.ticks_per_seg;
        for (i = 0; i < 7; i++)
            p->stop.model[i] = SWING_R_FROM_DOUBLE(in->stop.model[i]);
    }
    if (in->sections & SWING_PARAMS_SEC_EST) {
        p->est.counts_per_turn = in->est.counts_per_turn;
        p->est.counter_bits = in->est.counter_bits;
        p->est.glitch_counts = in->est.glitch_counts;
        for (j = 0; j < 2; j++)
            for (i = 0; i < 3; i++) {
                p->est.L[j][i] = SWING_R_FROM_DOUBLE(in->est.L[j][i]);
                p->est.L_hold[j][i] = SWING_R_FROM_DOUBLE(in->est.L_hold[j][i]);
            }
    }
}

/* Fill *p from in for this build's scalar type: every real through SWING_R_FROM_DOUBLE,
 * traj[0 .. 2 n_ctrl] = joint-1 points, joint-2 points, t_f (p->traj points at traj: keep the
 * array alive as long as p, do not copy p away from it), checksum by swing_params_checksum over
 * the stored bits. Returns OK; or, when the header writer would refuse in, the status of
 * swing_header_checksums (ERANGE: n_ctrl or a value outside the Q16.16 range, ENONFINITE, EINVAL:
 * name not a C identifier or t_f not ticks_per_seg (n_ctrl - 3) / tick_hz), *p then zeroed. */
static inline int swing_pset_build(const swing_header_input *in,
                                   swing_pval traj[SWING_PARAMS_MAX_TRAJ],
                                   swing_params *p)
{
    uint32_t sums[3];
    int i, j, n, st;
    memset(p, 0, sizeof(*p));
    st = swing_header_checksums(in, sums, 0, 0);
    if (st != SWING_STATUS_OK)
        return st;
    n = in->n_ctrl;
    for (j = 0; j < 2; j++)
        for (i = 0; i < n; i++)
            traj[j * n + i] = SWING_R_FROM_DOUBLE(in->ctrl[j][i]);
    traj[2 * n] = SWING_R_FROM_DOUBLE(in->tf_s);
    p->format = SWING_PARAMS_FORMAT;
    p->n_ctrl = (uint32_t)n;
    p->tick_hz = in->tick_hz;
    p->ticks_per_seg = in->ticks_per_seg;
    p->traj = traj;
    for (i = 0; i < 7; i++)
        p->model[i] = SWING_R_FROM_DOUBLE(in->model[i]);
    for (j = 0; j < 2; j++)
        for (i = 0; i < 4; i++)
            p->K[j][i] = SWING_R_FROM_DOUBLE(in->K[j][i]);
    p->tau_max_Nm[0] = SWING_R_FROM_DOUBLE(in->tau_max_Nm[0]);
    p->tau_max_Nm[1] = SWING_R_FROM_DOUBLE(in->tau_max_Nm[1]);
    p->err_max_rad = SWING_R_FROM_DOUBLE(in->err_max_rad);
    p->meas_q_max_rad = SWING_R_FROM_DOUBLE(in->meas_q_max_rad);
    p->meas_qd_max_rad_s = SWING_R_FROM_DOUBLE(in->meas_qd_max_rad_s);
    swing_pset_sections(in, traj, p);
    p->checksum = swing_params_checksum(p);
    return SWING_STATUS_OK;
}

#endif
