#!/usr/bin/env bash
# Byte-for-byte comparison of two boomdyn binaries' outputs (issue 9: behaviour unchanged).
#
#   tests/compare_outputs.sh OLD_BINARY NEW_BINARY
#
# Runs both binaries on the same cases (run, modes, obstacle, validate, sweep, compare,
# identify-damping, coupled FE, rapier excitation), each case in its own folder, and diffs every
# stdout, stderr and output file. The only exception: the timing part ("in X s (Y cases/s)") of
# the `sweep` stdout line. Exit 0 when everything is identical, 1 otherwise.
set -u
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
# Both copies named `boomdyn`, so that messages quoting the program name agree.
mkdir -p "$WORK/bin-old" "$WORK/bin-new"
cp "$1" "$WORK/bin-old/boomdyn"
cp "$2" "$WORK/bin-new/boomdyn"
OLD=$WORK/bin-old/boomdyn
NEW=$WORK/bin-new/boomdyn

# Fixtures: deterministic text, written by awk (independent of either binary).
awk 'BEGIN { print "t,x"; for (i = 0; i < 5000; i++) { t = i * 0.002;
  printf "%.6f,%.9e\n", t, 2 * exp(-0.12 * 5.2779 * t) * cos(5.2395 * t) } }' >"$WORK/decay.csv"
awk 'BEGIN { print "t,tip"; for (i = 0; i <= 3000; i++) { t = i * 0.001;
  printf "%.6f,%.9e\n", t, 0.05 * exp(-0.4 * t) * sin(6.0 * t) } }' >"$WORK/measured.csv"
awk 'BEGIN { print "t,accel"; for (i = 0; i <= 2000; i++) { t = i * 0.001;
  printf "%.6f,%.9e\n", t, (t < 0.2) ? 1.0 : 0.0 } }' >"$WORK/accel.csv"

# name|arguments (the token OUT is replaced by the case's output folder)
CASES=(
  "run_default|run"
  "run_speed4|run --speed 4"
  "run_speed6|run --speed 6"
  "run_speed8|run --speed 8"
  "run_both|run --method both"
  "run_json|run --format json"
  "run_out|run --out OUT"
  "run_both_json_out8|run --method both --speed 8 --format json --out OUT"
  "run_coupled_fe|run --coupling coupled --method fe --format json"
  "run_rapier|run --excitation rapier --format json --out OUT"
  "modes_default|modes"
  "modes_json|modes --format json"
  "obstacle_default|obstacle"
  "obstacle_4|obstacle --speed 4 --out OUT"
  "obstacle_6|obstacle --speed 6 --format json --out OUT"
  "obstacle_8|obstacle --speed 8 --format json"
  "validate|validate --out OUT"
  "sweep|sweep --speeds 4,6,8 --lengths 5,6 --threads 1 --out OUT"
  "compare_text|compare --measured $WORK/measured.csv"
  "compare_json|compare --measured $WORK/measured.csv --speed 6 --format json"
  "identify_log|identify-damping $WORK/decay.csv"
  "identify_fit|identify-damping $WORK/decay.csv --method fit --format json"
  "run_fe_diffsol|run --method fe --solver diffsol --duration 2 --format json"
  "run_fe_modal|run --method both --solver modal --format json"
  "run_fe_hht|run --method fe --solver hht --format json"
  "run_base_motion_fe|run --method both --base-motion $WORK/accel.csv --format json"
  "bad_speed|run --speed -1"
  "bad_hht_alpha|run --method fe --solver hht --hht-alpha -0.5"
  "bad_modal_coupled|run --method fe --solver modal --coupling coupled"
  "bad_base_motion_coupled|run --method fe --coupling coupled --base-motion $WORK/accel.csv"
  "bad_elements|run --method fe --elements 0"
  "bad_obstacle_dt|obstacle --dt 0"
)

fail=0
for entry in "${CASES[@]}"; do
  name=${entry%%|*}
  args=${entry#*|}
  for side in old new; do
    bin=$OLD
    [ "$side" = new ] && bin=$NEW
    dir="$WORK/$side/$name"
    mkdir -p "$dir"
    # shellcheck disable=SC2086
    "$bin" ${args//OUT/$dir/out} >"$dir/stdout" 2>"$dir/stderr"
    echo "$?" >"$dir/exit_code"
    sed -i "s#$dir#DIR#g" "$dir/stdout" "$dir/stderr"
    if [ "$name" = sweep ]; then
      sed -i -E 's/ in [0-9.]+ s \([0-9]+ cases\/s\)/ in T/' "$dir/stdout"
      : >"$dir/stderr" # progress bar
    fi
  done
  if diff -r "$WORK/old/$name" "$WORK/new/$name" >"$WORK/diff_$name" 2>&1; then
    echo "same   $name ($(find "$WORK/old/$name" -type f | wc -l) files)"
  else
    echo "DIFFER $name"
    head -20 "$WORK/diff_$name"
    fail=1
  fi
done
[ $fail = 0 ] && echo "ALL IDENTICAL" || echo "SOME OUTPUTS DIFFER"
exit $fail
