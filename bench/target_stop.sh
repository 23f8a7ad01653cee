#!/bin/sh
# bench/target_stop.sh - target_objective = motion (the option off) against motion+stop (on), on
# tasks/throw_target.task and on N random target throws generated here (seeded, not tuned: start
# posture, target, payload and torque bound drawn uniformly from the ranges below). Per task and
# option: J_motion, J_stop and their sum, the landing error of the spline's release (ballistic
# check) and of the closed loop (the plant's tip state at the release tick), the closed loop's
# faults, final status and rest. Usage: bench/target_stop.sh [N [SEED]] (make bench-target-stop).
set -u
N=${1:-5}
SEED=${2:-12}
TOOL=${TOOL:-build/swingopt}
DIR=${TMPDIR:-/tmp}/swing_target_stop.$$
mkdir -p "$DIR" || exit 1
trap 'rm -rf "$DIR"' EXIT INT TERM

cp tasks/throw_target.task "$DIR/throw_target.task"
awk -v n="$N" -v seed="$SEED" -v dir="$DIR" 'BEGIN {
    srand(seed); pi = atan2(0, -1)
    for (k = 1; k <= n; k++) {
        f = sprintf("%s/rt%02d.task", dir, k)
        printf "q0 = %.4f %.4f 0 0\n", pi / 2 + rand() * pi / 2, (rand() - 0.5) * pi / 2 > f
        printf "qf = 3*pi/8 -pi/8 -3 -6\n" > f
        printf "payload_kg = %.3f\nrelease = yes\n", 0.05 + 0.15 * rand() > f
        printf "target = %.3f %.3f\n", 1.2 + 1.6 * rand(), -1.5 + rand() > f
        printf "qf_min = 0 -pi/2 -8 -8\nqf_max = 3*pi/4 pi/2 8 8\n" > f
        printf "n_ctrl = 8\ntf_guess = 2\ntf_min = 0.1\ntf_max = 30\n" > f
        t = 3 + 2 * rand()
        printf "tau_max = %.3f %.3f\n", t, t > f
        close(f)
    }
}'

num() { # num KEY FILE [INDEX]: the INDEX-th (1-based) number after "KEY": in the JSON
    tr -d '\n ' <"$2" | grep -o "\"$1\":[^,}]*" | sed -n "${3:-1}p" | sed 's/.*://; s/\[//'
}
printf '%-13s %-12s %9s %9s %9s %8s %9s %9s %6s %-16s %s\n' task objective J_motion J_stop sum \
    lower_% land_mm cl_land_mm faults final_status at_rest
fail=0
for t in "$DIR"/*.task; do
    name=$(basename "$t" .task)
    s0=
    for obj in motion motion+stop; do
        cp "$t" "$DIR/$name.run"
        printf 'target_objective = %s\n' "$obj" >>"$DIR/$name.run"
        "$TOOL" "$DIR/$name.run" --name "$name" -q --json "$DIR/$name.json" >"$DIR/log" 2>&1
        rc=$?
        if [ ! -s "$DIR/$name.json" ]; then
            printf '%-13s %-12s exit %d: %s\n' "$name" "$obj" $rc "$(head -n 1 "$DIR/log")"
            fail=1
            continue
        fi
        jm=$(num J_N2m2s "$DIR/$name.json" 1)
        js=$(tr -d '\n ' <"$DIR/$name.json" | grep -o '"stop":{[^}]*' | grep -o '"J_N2m2s":[^,]*' \
            | sed 's/.*://')
        le=$(tr -d '\n ' <"$DIR/$name.json" | grep -o '"release":{[^}]*' \
            | grep -o '"landing_error_m":[^,}]*' | sed 's/.*://')
        cl=$(tr -d '\n ' <"$DIR/$name.json" | grep -o '"closed_loop":{.*' \
            | grep -o '"landing_error_m":[^,}]*' | head -n 1 | sed 's/.*://')
        fa=$(tr -d '\n ' <"$DIR/$name.json" | grep -o '"faults":[^,]*' | head -n 1 | sed 's/.*://')
        fs=$(tr -d '\n' <"$DIR/$name.json" | grep -o '"final_status": *"[^"]*"' | head -n 1 \
            | sed 's/.*: *"//; s/"$//')
        ar=$(tr -d '\n ' <"$DIR/$name.json" | grep -o '"at_rest":[a-z]*' | head -n 1 | sed 's/.*://')
        line=$(awk -v jm="$jm" -v js="$js" -v le="$le" -v cl="$cl" -v s0="$s0" 'BEGIN {
            s = jm + js; low = (s0 == "") ? "-" : sprintf("%.2f", 100 * (s0 - s) / s0)
            printf "%9.5g %9.5g %9.5g %8s %9.3f %9.3f", jm, js, s, low, 1e3 * le, 1e3 * cl }')
        printf '%-13s %-12s %s %6s %-16s %s (exit %d)\n' "$name" "$obj" "$line" "$fa" "$fs" "$ar" $rc
        [ "$obj" = motion ] && s0=$(awk -v a="$jm" -v b="$js" 'BEGIN { printf "%.17g", a + b }')
    done
done
exit $fail
