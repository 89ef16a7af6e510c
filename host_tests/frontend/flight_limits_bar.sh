#!/usr/bin/env bash
# The flight-limits bar (issue 10): with --max-climb 40 --max-descent 30
# --max-turn 75 on ten generated worlds of one family, every returned path is
# collision-free and within the limits (the independent validator, double
# atan2/acos), and at least MIN of the ten are solved. "not_flyable",
# "flyable_undecided" and "no_path" count as unsolved; any other answer fails.
#   flight_limits_bar.sh GEN PLAN VALIDATOR KIND EDGE MIN WORKDIR
set -uo pipefail
gen="$1"; plan="$2"; check="$3"; kind="$4"; edge="$5"; min="$6"; work="$7"
limits=(--max-climb 40 --max-descent 30 --max-turn 75)
solved=0
for seed in 1 2 3 4 5 6 7 8 9 10; do
  world="$work/limits-$kind-$edge-$seed.json"; result="$work/limits-$kind-$edge-$seed.out"
  "$gen" "$kind" "$edge" "$seed" "$world" || { echo "FAIL: world generator"; exit 1; }
  "$plan" "$world" "${limits[@]}" --json > "$result" 2> /dev/null
  rc=$?
  status="$(sed -n 's/.*"status": "\([a-z_]*\)".*/\1/p' "$result")"
  echo "$kind $edge seed $seed: exit $rc, $status"
  if [[ $rc == 0 ]]; then
    "$check" "$world" "$result" --limits 40,30,75 || { echo "FAIL: returned path rejected"; exit 1; }
    solved=$((solved + 1))
  elif [[ $rc != 3 || ( "$status" != not_flyable && "$status" != flyable_undecided && "$status" != no_path ) ]]; then
    echo "FAIL: expected ok, not_flyable, flyable_undecided or no_path"; exit 1
  fi
done
echo "$kind $edge: $solved of 10 solved within the limits (bar: $min)"
[[ $solved -ge $min ]] || { echo "FAIL: fewer than $min solved"; exit 1; }
