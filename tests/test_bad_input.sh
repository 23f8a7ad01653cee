#!/bin/sh
# test_bad_input.sh - every bad task file in tests/bad_tasks/EXPECT, plus generated ones (a 1 MB
# line, a file over 1 MiB, missing and unreadable paths, unwritable output paths, a torque bound
# no trajectory meets), goes through the CLI; each must exit with its documented status, print
# "file:line: key: what was expected" and leave an existing header byte-for-byte intact.
# Run from the repository root: SWINGOPT=build/swingopt sh tests/test_bad_input.sh
# (make bad-input-test picks build/swingopt, or the stand-in tests/bad_input_driver.c before the
# CLI exists; rows marked cli-only need the optimiser and are skipped with the stand-in).
set -u
TOOL=${SWINGOPT:-build/swingopt}
DIR=tests/bad_tasks
if [ ! -x "$TOOL" ]; then
    echo "test_bad_input: $TOOL not built"
    exit 1
fi
case $TOOL in *bad_input_driver*) STANDIN=1 ;; *) STANDIN=0 ;; esac
TIMEOUT=
command -v timeout >/dev/null 2>&1 && TIMEOUT="timeout 300"

tmp=$(mktemp -d /tmp/swing_bad_input.XXXXXX) || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
out=$tmp/out
mkdir "$out"
hdr=$out/swing_gen_x.h
golden=$tmp/golden.h
printf '/* a pre-existing header: any failed run must leave it byte-for-byte intact */\n' >"$golden"
pass=0
fail=0

# check NAME TASK-PATH STATUS MESSAGE [OUTPUT-PATH]; $xargs: more arguments (word-split)
xargs=
check() {
    name=$1 path=$2 want=$3 msg=$4 target=${5:-$hdr}
    cp "$golden" "$hdr"
    # shellcheck disable=SC2086
    $TIMEOUT "$TOOL" "$path" -o "$target" -q $xargs >"$tmp/log" 2>&1
    got=$?
    ok=1
    if [ "$got" -ne "$want" ]; then
        echo "FAIL $name: exit status $got, expected $want"
        ok=0
    fi
    if [ -n "$msg" ] && ! grep -F -q -- "$msg" "$tmp/log"; then
        echo "FAIL $name: output lacks: $msg"
        ok=0
    fi
    if [ "$want" -ne 0 ] && ! cmp -s "$golden" "$hdr"; then
        echo "FAIL $name: the existing header was changed"
        ok=0
    fi
    if [ "$want" -eq 0 ] && cmp -s "$golden" "$hdr"; then
        echo "FAIL $name: exit 0 but the header was not written"
        ok=0
    fi
    n=$(ls -A "$out" | wc -l)
    if [ "$n" -ne 1 ]; then
        echo "FAIL $name: stray files left in the output folder:" $(ls -A "$out")
        ok=0
    fi
    if [ $ok -eq 1 ]; then
        pass=$((pass + 1))
        printf 'ok   %-32s exit %d: %s\n' "$name" "$got" "$(head -n 1 "$tmp/log" | cut -c1-110)"
    else
        fail=$((fail + 1))
        sed -n '1,5s/^/     | /p' "$tmp/log"
    fi
    rm -f "$out"/* "$out"/.[!.]* 2>/dev/null
}

echo "test_bad_input: using $TOOL"

# ---- the committed table ------------------------------------------------------------------
rows=0
while IFS='|' read -r file status msg; do
    case $file in '#'* | '') continue ;; esac
    rows=$((rows + 1))
    check "$file" "$DIR/$file" "$status" "$DIR/$file$msg"
done <"$DIR/EXPECT"

# ---- generated at test time ---------------------------------------------------------------
long=$tmp/long_line.task
{
    printf 'q0 = 0 0 0 0\nm1 = '
    head -c 1000000 /dev/zero | tr '\0' '1'
    printf '\nqf = pi/2 0 0 0\nn_ctrl = 6\n'
} >"$long"
check one_mb_line "$long" 2 "$long:2: m1: line is 1000005 bytes long; at most 4096"

big=$tmp/big_file.task
{
    printf 'q0 = 0 0 0 0\nqf = pi/2 0 0 0\nn_ctrl = 6\n'
    yes '# filler filler filler filler filler filler filler' | head -c 1200000
} >"$big"
check file_over_1MiB "$big" 2 "$big: file is larger than 1048576 bytes"

check missing_path "$tmp/no/such.task" 3 "$tmp/no/such.task: cannot open: No such file or directory"
check directory_as_task "$tmp" 3 "$tmp: cannot read: Is a directory"

quick=$tmp/quick.task
printf 'q0 = 0 0 0 0\nqf = pi/2 0 0 0\nn_ctrl = 5\nstarts = 1\n' >"$quick"
check good_task_control "$quick" 0 ""
# unwritable output folders (tests run as root, so chmod would not stop the writes)
check output_under_a_file "$quick" 3 "$golden/x.h" "$golden/x.h"
check output_dir_missing "$quick" 3 "$tmp/missing/x.h" "$tmp/missing/x.h"
check output_under_dev_null "$quick" 3 "/dev/null/x.h" "/dev/null/x.h"
# the write itself fails after the solve: the target is a folder, so the final rename fails
mkdir "$tmp/adir"
check output_is_a_folder "$quick" 3 "$tmp/adir" "$tmp/adir"
if ls "$tmp" | grep -q '\.tmp'; then
    echo "FAIL output_is_a_folder: a temporary file was left beside the target:" $(ls "$tmp")
    fail=$((fail + 1))
fi
if ! cmp -s "$golden" "$tmp/golden.h"; then
    echo "FAIL: a header used as the output folder was changed"
    fail=$((fail + 1))
fi

if [ $STANDIN -eq 0 ]; then
    # ---- issue 10: the gate (tasks the parser takes but the runtime would refuse) ----------
    while IFS='|' read -r file status msg; do
        case $file in '#'* | '') continue ;; esac
        rows=$((rows + 1))
        check "$file" "$DIR/$file" "$status" "$DIR/$file$msg"
    done <"$DIR/EXPECT_GATE"

    # ---- issue 10: checks after the solve: exit 4 with the figure, header untouched --------
    clip=$tmp/clip_below_need.task
    printf 'q0 = 0 0 0 0\nqf = pi/2 0 0 0\nn_ctrl = 5\nstarts = 2\ntau_sat = 0.1 0.1\n' >"$clip"
    check tau_sat_below_need "$clip" 4 "joint 1: the trajectory needs |tau| = "
    check tau_sat_closed_loop "$clip" 4 "the tool's closed-loop run (double runtime + plant) latched 'tracking-error watchdog tripped'"
    short=$tmp/short_motion.task
    printf 'q0 = 0 0 0 0\nqf = pi/2 0 0 0\nn_ctrl = 5\nstarts = 2\ntf_min = 0.1\ntf_max = 0.1\ntf_guess = 0.1\n' >"$short"
    check q16_refuses_after_solve "$short" 4 "the q16 runtime (swing_ctrl_init: value out of range) refuses this parameter set: the reference"
    # --force writes a set that failed a check, never one a runtime build refuses
    xargs="--force"
    check q16_refuses_even_with_force "$short" 4 "a runtime build refuses it (not even --force writes such a header)"
    xargs=
    # --storage float: the q16 refusal is not asked for; the header then #errors in q16
    xargs="--storage float"
    check storage_float_accepts "$DIR/gate_lqr_q_1e8.task" 0 ""
    xargs=
    cp "$DIR/gate_lqr_q_1e8.task" "$tmp/lqrq.task"
    if "$TOOL" "$tmp/lqrq.task" -o "$tmp/swing_gen_lqrq.h" -q --storage float &&
        printf '#include "swing_gen_lqrq.h"\nint main(void) { return (int)swing_gen_lqrq.n_ctrl - 5; }\n' >"$tmp/g.c" &&
        cc -DSWING_SCALAR_FLOAT -Iinclude -I"$tmp" "$tmp/g.c" -o "$tmp/g" &&
        ! cc -DSWING_SCALAR_Q16 -Iinclude -I"$tmp" "$tmp/g.c" -o "$tmp/g" 2>"$tmp/cc.log" &&
        grep -q 'supports float storage only' "$tmp/cc.log"; then
        pass=$((pass + 1))
        echo "ok   storage_guard                    the float-only header compiles as float, #errors as q16"
    else
        fail=$((fail + 1))
        echo "FAIL storage_guard: --storage float header not guarded"
    fi
    rm -f "$tmp/lqrq.task" "$tmp/swing_gen_lqrq.h" "$tmp/g.c" "$tmp/g" "$tmp/cc.log"

    # ---- issue 10: read once (FIFO, stdin), outputs checked before the solve -----------------
    "$TOOL" "$quick" -o "$tmp/ref.h" -q
    refhash=$(grep 'FNV-1a 64' "$tmp/ref.h")
    rm -f "$tmp/fifo"
    mkfifo "$tmp/fifo"
    (cat "$quick" >"$tmp/fifo" &)
    cp "$golden" "$hdr"
    if $TIMEOUT "$TOOL" "$tmp/fifo" -o "$hdr" -q && [ "$(grep 'FNV-1a 64' "$hdr")" = "$refhash" ]; then
        pass=$((pass + 1))
        echo "ok   fifo_read_once                   exit 0, banner hash of the bytes solved"
    else
        fail=$((fail + 1))
        echo "FAIL fifo_read_once"
    fi
    if $TIMEOUT "$TOOL" - -o "$hdr" -q <"$quick" && [ "$(grep 'FNV-1a 64' "$hdr")" = "$refhash" ] &&
        grep -q 'swing_gen_stdin' "$hdr"; then
        pass=$((pass + 1))
        echo "ok   stdin_dash                       exit 0, same hash, task name 'stdin'"
    else
        fail=$((fail + 1))
        echo "FAIL stdin_dash"
    fi
    if [ -e /dev/stdin ] && $TIMEOUT "$TOOL" /dev/stdin --name quick -o "$hdr" -q <"$quick" &&
        [ "$(grep 'FNV-1a 64' "$hdr")" = "$refhash" ]; then
        pass=$((pass + 1))
        echo "ok   dev_stdin                        exit 0, the banner hash is of the bytes solved"
    else
        fail=$((fail + 1))
        echo "FAIL dev_stdin"
    fi
    rm -f "$hdr" "$tmp/fifo"
    if "$TOOL" "$quick" -o - -q >"$tmp/stdout.h" && cmp -s "$tmp/stdout.h" "$tmp/ref.h"; then
        pass=$((pass + 1))
        echo "ok   header_to_stdout                 -o - writes the same header to standard output"
    else
        fail=$((fail + 1))
        echo "FAIL header_to_stdout"
    fi
    rm -f "$tmp/stdout.h" "$tmp/ref.h"
    cp "$quick" "$tmp/keep.task"
    check output_is_the_task "$tmp/keep.task" 3 "is the task file itself: refusing to replace the input" "$tmp/keep.task"
    cmp -s "$quick" "$tmp/keep.task" || { fail=$((fail + 1)); echo "FAIL output_is_the_task: the task was changed"; }
    ln -f "$tmp/keep.task" "$tmp/link.h"
    check output_is_a_link_to_task "$tmp/keep.task" 3 "is the task file itself" "$tmp/link.h"
    rm -f "$tmp/link.h" "$tmp/keep.task"
    check output_is_dev_stdout "$quick" 3 "-o /dev/stdout: exists and is not a regular file" "/dev/stdout"
    [ -L /dev/stdout ] || [ ! -e /dev/stdout ] || { fail=$((fail + 1)); echo "FAIL: /dev/stdout is no longer a link"; }
    xargs="--json $hdr"
    check json_equals_header "$quick" 1 "are the same file: give each output its own name"
    xargs="--json $tmp/adir"
    check json_is_a_folder "$quick" 3 "--json $tmp/adir: exists and is not a regular file (a folder)"
    mkdir -p "$tmp/svg/quick_arm.svg"
    xargs="--svg $tmp/svg"
    check svg_file_is_a_folder "$quick" 3 "--svg $tmp/svg/quick_arm.svg: exists and is not a regular file"
    rm -rf "$tmp/svg"
    xargs="--seed 4294967295"
    check seed_as_wide_as_the_key "$quick" 0 ""
    xargs="--seed 4294967296"
    check seed_beyond_the_key "$quick" 1 "--seed expects an integer 0..4294967295"

    # ---- issue 10: bounded work -------------------------------------------------------------
    huge=$tmp/huge.task
    printf 'q0 = 0 0 0 0\nqf = pi/2 0 0 0\nn_ctrl = 32\nstarts = 100000\n' >"$huge"
    xargs="--time-limit 0.3"
    check time_limit_cuts_the_starts "$huge" 0 "the solve was cut at the time limit (0.3 s)"
    xargs=
    printf 'q0 = 0 0 0 0\nqf = pi/2 0 0 0\nn_ctrl = 32\nstarts = 100000\ntime_limit = 0.3\n' >"$huge"
    check time_limit_task_key "$huge" 0 "the solve was cut at the time limit (0.3 s)"
    cp "$golden" "$hdr"
    $TIMEOUT "$TOOL" "$quick" --sweep 5..32 --starts 4 --time-limit 0.5 -q >"$tmp/log" 2>&1
    got=$?
    if [ $got -eq 4 ] && grep -q 'the sweep was cut at the time limit' "$tmp/log"; then
        pass=$((pass + 1))
        echo "ok   sweep_time_limit                 exit 4: $(head -n 1 "$tmp/log" | cut -c1-80)"
    else
        fail=$((fail + 1))
        echo "FAIL sweep_time_limit: exit $got"
        sed -n '1,3s/^/     | /p' "$tmp/log"
    fi
    xargs=

    tiny=$tmp/tiny_torque.task
    printf 'q0 = 0 0 0 0\nqf = pi/2 0 0 0\nn_ctrl = 6\ntau_max = 0.01 0.01\nstarts = 2\n' >"$tiny"
    # 0.01 N m cannot even hold the arm against gravity: infeasible, status 4, nothing written
    check torque_bound_unmeetable "$tiny" 4 "none of its"
    # a throw whose stop after t_f cannot be done in 0.3 s with 3.5 N m: exit 4, then allowed
    stp=$tmp/stop_unmeetable.task
    printf 'q0 = 3*pi/4 0 0 0\nqf = 3*pi/8 -pi/8 -3 -6\nn_ctrl = 7\ntau_max = 3.5 3.5\nstarts = 4\nstop_tf_max = 0.3\n' >"$stp"
    check stop_unmeetable "$stp" 4 "no planned stop within the limits"
    # ... and the gate says why no runtime takes the set without a stop
    check stop_unmeetable_gate "$stp" 4 "and the set has no planned stop: sure to fault"
    cp "$stp" "$tmp/stop_optional.task"
    printf 'stop_optional = yes\n' >>"$tmp/stop_optional.task"
    # stop_optional: the header would carry the least-effort stop without the limits; this one
    # clips after t_f in the tool's closed loop, which judges it like any planned stop: exit 4
    check stop_optional "$tmp/stop_optional.task" 4 "the header carries the least-effort stop WITHOUT the torque, torque-rate and speed limits"
    # --force without stop_optional: the header written (exit 4) carries that stop too, so every
    # runtime build takes it (one without a stop would end in motion: refused, never written)
    cp "$golden" "$hdr"
    $TIMEOUT "$TOOL" "$stp" -o "$hdr" -q --force >"$tmp/log" 2>&1
    got=$?
    if [ "$got" -eq 4 ] && ! cmp -s "$golden" "$hdr" && grep -q 'SWING_PARAMS_SEC_STOP' "$hdr" &&
        grep -F -q -- "--force: the header carries the least-effort stop WITHOUT" "$tmp/log"; then
        pass=$((pass + 1))
        echo "ok   stop_unmeetable_force            exit 4: header written, with the stop without the limits"
    else
        fail=$((fail + 1))
        echo "FAIL stop_unmeetable_force: exit $got (want 4, a header with SWING_PARAMS_SEC_STOP)"
        sed -n '1,5s/^/     | /p' "$tmp/log"
    fi
    rm -f "$out"/* "$out"/.[!.]* 2>/dev/null
    # the throw's stop planned to the full 3.5 N m ends in a hold at the clip: the tool's closed
    # loop after t_f (judged with a planned stop in the header) clips there, exit 4
    grep -v '^tau_mode' tasks/throw.task >"$tmp/stop_full_share.task"
    printf 'tau_mode = hard\nstop_tau_share = 1\n' >>"$tmp/stop_full_share.task"
    check stop_clips_after_tf "$tmp/stop_full_share.task" 4 "ticks after t_f (the planned stop"
    # no -o with a report: every check runs, the report is written, no header (exit 0)
    rm -f "$tmp/only.json"
    $TIMEOUT "$TOOL" "$quick" --json "$tmp/only.json" -q >"$tmp/log" 2>&1
    got=$?
    if [ "$got" -eq 0 ] && [ -s "$tmp/only.json" ] && grep -q '"closed_loop"' "$tmp/only.json"; then
        pass=$((pass + 1))
        echo "ok   json_without_header              exit 0: the JSON written, no -o needed"
    else
        fail=$((fail + 1))
        echo "FAIL json_without_header: exit $got, output: $(head -n 2 "$tmp/log")"
    fi
    # --sweep KEY=A..B:N (issue 13): usage errors exit 1, a swept value the task file would
    # refuse exits 2 with the task-file message and the value
    check_sweep() {
        name=$1 arg=$2 want=$3 msg=$4
        $TIMEOUT "$TOOL" "$quick" --sweep "$arg" -q >"$tmp/log" 2>&1
        got=$?
        if [ "$got" -eq "$want" ] && grep -F -q -- "$msg" "$tmp/log"; then
            pass=$((pass + 1))
            printf 'ok   %-32s exit %d: %s\n' "$name" "$got" "$(head -n 1 "$tmp/log" | cut -c1-110)"
        else
            fail=$((fail + 1))
            echo "FAIL $name: exit $got (expected $want), output: $(head -n 2 "$tmp/log")"
        fi
    }
    check_sweep sweep_unknown_key 'tau_mx=1..2:3' 1 "'tau_mx' is not a task key"
    check_sweep sweep_word_key 'tau_mode=1..2:3' 1 "'tau_mode' takes a word"
    check_sweep sweep_index_range 'b1[2]=0..1:3' 1 "b1 has 1 number: index 2 is out of range"
    check_sweep sweep_bad_range 'b1=0..x:3' 1 "expected a number B in b1=A..B:N, got 'x'"
    check_sweep sweep_bad_count 'b1=0..1:0' 1 "expected N = 1..1000 values"
    check_sweep sweep_value_refused 'b1=-1..0:2' 2 "quick.task:5: b1: value -1 out of range: expected >= 0 (joint 1 viscous damping [N m s/rad])"
    check_sweep sweep_unit_in_value 'tau_max=1N..2:2' 1 "expected a number A in tau_max=A..B:N, got '1N'"
else
    echo "skip torque_bound_unmeetable (cli-only: needs the optimiser)"
fi

# the parser fuzz dictionary (fuzz/task.dict) names every task key of src/swing_task.c's table,
# so libFuzzer reaches the newer keys' parsers too
for k in $(sed -n 's/^    {"\([A-Za-z_0-9]*\)", KIND_.*/\1/p' src/swing_task.c); do
    if grep -qx "\"$k\"" fuzz/task.dict; then
        pass=$((pass + 1))
    else
        echo "FAIL fuzz/task.dict lacks the task key \"$k\""
        fail=$((fail + 1))
    fi
done

echo "test_bad_input: $rows table rows + generated cases: $pass passed, $fail failed"
[ $fail -eq 0 ] && [ $rows -ge 30 ]
