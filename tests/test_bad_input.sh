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

# check NAME TASK-PATH STATUS MESSAGE [OUTPUT-PATH]
check() {
    name=$1 path=$2 want=$3 msg=$4 target=${5:-$hdr}
    cp "$golden" "$hdr"
    $TIMEOUT "$TOOL" "$path" -o "$target" -q >"$tmp/log" 2>&1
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
    tiny=$tmp/tiny_torque.task
    printf 'q0 = 0 0 0 0\nqf = pi/2 0 0 0\nn_ctrl = 6\ntau_max = 0.01 0.01\nstarts = 2\n' >"$tiny"
    # 0.01 N m cannot even hold the arm against gravity: infeasible, status 4, nothing written
    check torque_bound_unmeetable "$tiny" 4 ""
    # a throw whose stop after t_f cannot be done in 0.3 s with 3.5 N m: exit 4, then allowed
    stp=$tmp/stop_unmeetable.task
    printf 'q0 = 3*pi/4 0 0 0\nqf = 3*pi/8 -pi/8 -3 -6\nn_ctrl = 7\ntau_max = 3.5 3.5\nstarts = 4\nstop_tf_max = 0.3\n' >"$stp"
    check stop_unmeetable "$stp" 4 "no planned stop within the limits"
    cp "$stp" "$tmp/stop_optional.task"
    printf 'stop_optional = yes\n' >>"$tmp/stop_optional.task"
    check stop_optional "$tmp/stop_optional.task" 0 "stop_optional = yes: going on without it"
else
    echo "skip torque_bound_unmeetable (cli-only: needs the optimiser)"
fi

echo "test_bad_input: $rows table rows + generated cases: $pass passed, $fail failed"
[ $fail -eq 0 ] && [ $rows -ge 30 ]
