/* swing_loop.c - how a firmware control loop drives the swingopt runtime: a timer interrupt at
 * tick_hz, raw encoder counts read, swing_est_tick (counts -> q, qd), swing_ctrl_step, torque
 * commands written, every status handled. On the host the board is simulated (timer, the
 * encoders and hardware counters the header's estimator section describes - tasks/shoulder.task:
 * 4096 counts/turn on 16-bit counters that wrap - motor drivers, the arm itself as swing_plant
 * from the host library); on a microcontroller only the board_* functions change.
 * The estimator's gains come from the generated header (format v2 section SWING_PARAMS_SEC_EST,
 * written by swingopt when the task has encoder_counts): nothing is designed at start-up.
 *
 * Build (installed library):
 *   cc -std=c99 swing_loop.c -I<folder with swing_gen_shoulder.h> \
 *      $(pkg-config --cflags --libs swingopt) -o swing_loop
 * Other header: -DSWING_EXAMPLE_HEADER='"swing_gen_throw.h"' -DSWING_EXAMPLE_PARAMS=swing_gen_throw
 * Written for the double and float runtime builds (it converts measurements with plain casts).
 * Exit status 0 when every scenario ended as expected. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include "swing_ctrl.h"
#include "swing_est.h"
#include "swing_plant.h"
#include "swing_status.h"

#ifndef SWING_EXAMPLE_HEADER
#define SWING_EXAMPLE_HEADER "swing_gen_shoulder.h"
#define SWING_EXAMPLE_PARAMS swing_gen_shoulder
#endif
#include SWING_EXAMPLE_HEADER

#define EX_PI 3.14159265358979323846
#define HOLD_AFTER_DONE_TICKS 200u     /* keep holding this long after the motion is done */

/* ==== the board: replace these on real hardware ============================================ */

typedef enum scenario {
    SCENARIO_NOMINAL = 0,   /* the planned motion */
    SCENARIO_PUSH,          /* someone pushes the arm: torques saturate, tracking recovers */
    SCENARIO_ENCODER,       /* encoder 2 returns a garbage count: EFAULT, motors off, reset */
    SCENARIO_STALL,         /* joint 1 hits an obstacle: ETRACKING */
    SCENARIO_COUNT
} scenario;

static const char *const scenario_name[SCENARIO_COUNT] = {
    "nominal", "push (external torque)", "encoder 2 garbage reading", "joint 1 blocked"};

typedef struct board_sim {
    swing_plant arm;          /* the simulated arm, motors and load */
    double tau_applied_Nm[2]; /* what the motor drivers apply until the next write (ZOH) */
    double dt_s;
    uint32_t tick;
    scenario sc;
    uint32_t enc_cpt;         /* encoder counts per turn (the header's est.counts_per_turn) */
    uint32_t enc_mask;        /* hardware counter mask, 2^est.counter_bits - 1 */
} board_sim;

static board_sim board;
static volatile uint32_t tick_pending;   /* set by the timer interrupt, cleared by the loop */

/* The timer interrupt. On the MCU: the vector of a hardware timer programmed to tick_hz; it only
 * raises a flag (or task notification) so the control step runs in thread context. */
static void timer_isr(void)
{
    tick_pending++;
}

/* Disturbances of the simulated world (the plant's hook: joint torques added to the motors'). */
static void world_disturbance(void *ctx, double t_s, const double x[4], double tau_Nm[2])
{
    const board_sim *b = (const board_sim *)ctx;
    tau_Nm[0] = 0.0;
    tau_Nm[1] = 0.0;
    if (b->sc == SCENARIO_PUSH && t_s >= 0.8 && t_s < 0.85)
        tau_Nm[0] = 3.0;                          /* a 50 ms shove on the shoulder */
    if (b->sc == SCENARIO_STALL && t_s >= 0.6)
        tau_Nm[0] = -40.0 * x[2] - 60.0 * (x[0] - (-0.3)); /* a stiff, damped obstacle */
}

static int board_init(scenario sc, double tick_hz, const swing_params_est *enc,
                      const double x0[4])
{
    swing_plant_opts o;
    swing_model m;
    memset(&board, 0, sizeof(board));
    board.sc = sc;
    board.enc_cpt = enc->counts_per_turn;
    board.enc_mask = enc->counter_bits >= 32u ? 0xFFFFFFFFu : (1u << enc->counter_bits) - 1u;
    board.dt_s = 1.0 / tick_hz;
    swing_model_default(&m);   /* report Table 3.1: the model the shipped tasks use */
    swing_plant_opts_default(&o, &m);
    o.disturb = world_disturbance;
    o.disturb_ctx = &board;
    tick_pending = 0;
    return swing_plant_init(&board.arm, &o, x0);
}

/* Wait for the next tick. MCU: __WFI() until the timer interrupt fired. Host: one tick of
 * simulated time passes (the arm moves under the torque written last), then the "timer" fires. */
static void board_wait_for_tick(void)
{
    while (!tick_pending) {
        (void)swing_plant_step(&board.arm, board.tau_applied_Nm, board.dt_s, 4);
        board.tick++;
        timer_isr();
    }
    tick_pending--;
}

/* Read both hardware counters: raw counts, modulo 2^counter_bits (the counters start at an
 * arbitrary value: here close to their wrap). swing_est turns them into q and qd. A garbled
 * read (scenario 3) returns a count far from the last one: the estimator's glitch check. */
static void board_read_counts(uint32_t counts[2])
{
    const uint32_t start[2] = {board.enc_mask - 0xFFu, 0x000123u};
    const double rad_per_count = 2.0 * EX_PI / (double)board.enc_cpt;
    int j;
    for (j = 0; j < 2; j++) {
        double n = floor(board.arm.x[j] / rad_per_count + 0.5);
        counts[j] = (start[j] + (uint32_t)(int32_t)n) & board.enc_mask;
    }
    if (board.sc == SCENARIO_ENCODER && board.tick == 1000u)
        counts[1] ^= 0x5A5A5Au & board.enc_mask;
}

/* Write the torque commands to the motor drivers (MCU: current set-points, tau / K_t). */
static void board_write_torque(const swing_real tau_Nm[2])
{
    board.tau_applied_Nm[0] = (double)tau_Nm[0];
    board.tau_applied_Nm[1] = (double)tau_Nm[1];
}

/* Motors off: the last resort when the controller itself cannot be used. */
static void board_motors_off(void)
{
    board.tau_applied_Nm[0] = 0.0;
    board.tau_applied_Nm[1] = 0.0;
}

/* ==== the application ======================================================================= */

typedef struct run_log {
    uint32_t ticks, ok, saturated, done, efault, etracking;
    int last_status;
    double err_peak_rad;
} run_log;

/* The control loop: one swing_est_tick and one swing_ctrl_step per tick until the motion is
 * done (and held a while), a fault has been latched and handled, or a hard stop. */
static void control_loop(swing_ctrl *ctl, swing_est *est, run_log *log, uint32_t max_ticks)
{
    uint32_t done_ticks = 0, fault_ticks = 0, counts[2];
    swing_cmd last;
    int have_last = 0;
    memset(log, 0, sizeof(*log));
    while (log->ticks < max_ticks) {
        swing_meas meas;
        swing_cmd cmd;
        int st;

        board_wait_for_tick();
        board_read_counts(counts);
        /* counts -> q, qd; the prediction uses the acceleration the controller commanded last
         * tick (ctl->s.qdd_cmd, and on a clipped tick what the clip took off) and its flags
         * (DONE once the clock is in the final hold: the quiet hold's gains; not in a planned
         * stop). On an estimator fault meas is a reading the controller refuses: it latches
         * EFAULT, zero torque. The first tick has no command yet (NULL: a = 0). */
        (void)swing_est_tick(est, counts, have_last ? ctl : NULL, have_last ? &last : NULL,
                             &meas);
        st = swing_ctrl_step(ctl, &meas, &cmd);
        last = cmd; /* unmodified: swing_est_tick reads its flags and torques */
        have_last = 1;
        log->ticks++;
        log->last_status = st;
        switch (st) {
        case SWING_STATUS_OK:          /* tracking */
            log->ok++;
            board_write_torque(cmd.tau_Nm);
            break;
        case SWING_STATUS_SATURATED:   /* tracking, a torque was clipped to +-tau_max: apply it;
                                          the counter in ctl->d.sat_ticks tells how often */
            log->saturated++;
            board_write_torque(cmd.tau_Nm);
            break;
        case SWING_STATUS_DONE:        /* past t_f: the planned stop (if any), then holding its end */
            log->done++;
            board_write_torque(cmd.tau_Nm);
            if (++done_ticks >= HOLD_AFTER_DONE_TICKS)
                return;
            break;
        case SWING_STATUS_EFAULT:      /* a measurement was NaN/inf or out of range, or the
                                          estimator faulted: latched; cmd holds the safe command
                                          (braking, or zero torque if q is not known), apply it */
            if (log->efault++ == 0)
                printf("    tick %u: EFAULT (faults 0x%x, estimator 0x%x): sensor fault, "
                       "safe command\n", (unsigned)ctl->d.fault_tick, (unsigned)ctl->d.faults,
                       (unsigned)est->s.faults);
            board_write_torque(cmd.tau_Nm);
            if (++fault_ticks >= 100u)     /* brake 0.1 s, then hand over to the operator */
                return;
            break;
        case SWING_STATUS_ETRACKING:   /* |q_d - q| beyond err_max_rad: latched, braking */
            if (log->etracking++ == 0)
                printf("    tick %u: ETRACKING: tracking error beyond %.3g rad, braking\n",
                       (unsigned)ctl->d.fault_tick, (double)ctl->c.p->err_max_rad);
            board_write_torque(cmd.tau_Nm);
            if (++fault_ticks >= 100u)
                return;
            break;
        default:                       /* EINVAL: controller not initialised - motors off */
            printf("    tick %u: %s: motors off\n", (unsigned)log->ticks, swing_status_str(st));
            board_motors_off();
            return;
        }
    }
}

static int run_scenario(scenario sc, const swing_params *params)
{
    static swing_ctrl ctl;   /* the controller's whole memory: static, no heap */
    static swing_est est;    /* the estimator's */
    double q0[4];
    run_log log;
    uint32_t max_ticks;
    int st, ok;

    st = swing_ctrl_init(&ctl, params);
    if (st != SWING_STATUS_OK) {
        printf("swing_ctrl_init: %s\n", swing_status_str(st));
        return 0;
    }
    /* start where the trajectory starts (a real arm would be homed there first) */
    {
        swing_real q[2], qd[2];
        (void)swing_ctrl_reference(&ctl, 0, q, qd, 0);
        q0[0] = (double)q[0];
        q0[1] = (double)q[1];
        q0[2] = (double)qd[0];
        q0[3] = (double)qd[1];
    }
    if (board_init(sc, (double)params->tick_hz, &params->est, q0) != SWING_STATUS_OK)
        return 0;
    /* the estimator: after swing_ctrl_init, from the same set (its estimator section p->est,
     * the tick rate and limits); started with the counters' readings where the arm is known to
     * be (homing) */
    {
        uint32_t counts[2];
        swing_real qh[2];
        const double rpc = 2.0 * EX_PI / (double)params->est.counts_per_turn;
        st = swing_est_init(&est, params);
        if (st != SWING_STATUS_OK) {
            printf("swing_est_init: %s%s\n", swing_status_str(st), st == SWING_STATUS_EFORMAT
                   ? " (the header has no estimator section: give the task encoder_counts)" : "");
            return 0;
        }
        board_read_counts(counts);
        qh[0] = (swing_real)(rpc * floor(q0[0] / rpc + 0.5)); /* the count's own angle */
        qh[1] = (swing_real)(rpc * floor(q0[1] / rpc + 0.5));
        if (swing_est_start(&est, counts, qh) != SWING_STATUS_OK)
            return 0;
    }
    max_ticks = swing_ctrl_motion_ticks(&ctl) + 2u * HOLD_AFTER_DONE_TICKS;
    printf("  scenario: %s\n", scenario_name[sc]);
    control_loop(&ctl, &est, &log, max_ticks);
    printf("    %u ticks: %u ok, %u saturated, %u done, %u efault, %u etracking; diag: "
           "sat_ticks %u, peak error %.3g rad\n", (unsigned)log.ticks, (unsigned)log.ok,
           (unsigned)log.saturated, (unsigned)log.done, (unsigned)log.efault,
           (unsigned)log.etracking, (unsigned)ctl.d.sat_ticks, (double)ctl.d.err_peak_rad);

    switch (sc) {
    case SCENARIO_NOMINAL:
        ok = log.last_status == SWING_STATUS_DONE && !log.efault && !log.etracking;
        break;
    case SCENARIO_PUSH:
        ok = log.saturated > 0 && log.last_status == SWING_STATUS_DONE;
        break;
    case SCENARIO_ENCODER:
        ok = log.efault > 0 && (ctl.d.faults & SWING_CTRL_FAULT_MEAS_Q) &&
             est.s.faults == SWING_EST_FAULT_GLITCH;
        /* the operator clears the fault (after homing again): reset puts the clock back to
         * tick 0, start takes the counters' readings as the known angles */
        if (ok && swing_ctrl_reset(&ctl) != SWING_STATUS_OK)
            ok = 0;
        if (ok)
            printf("    swing_ctrl_reset: faults cleared (0x%x), clock at tick %u\n",
                   (unsigned)ctl.d.faults, (unsigned)ctl.d.ticks);
        break;
    default:
        ok = log.etracking > 0 && (ctl.d.faults & SWING_CTRL_FAULT_TRACKING);
        break;
    }
    printf("    -> %s\n", ok ? "as expected" : "UNEXPECTED");
    return ok;
}

int main(void)
{
    const swing_params *params = &SWING_EXAMPLE_PARAMS;
    int sc, all = 1;
    printf("swing_loop: %u control points, t_f %.3g s, tick %u Hz, runtime %s\n",
           (unsigned)params->n_ctrl, (double)params->traj[2 * params->n_ctrl],
           (unsigned)params->tick_hz, SWING_SCALAR_NAME);
    for (sc = 0; sc < SCENARIO_COUNT; sc++)
        all &= run_scenario((scenario)sc, params);
    printf("swing_loop: %s\n", all ? "all scenarios as expected" : "SOME SCENARIOS UNEXPECTED");
    return all ? 0 : 1;
}
