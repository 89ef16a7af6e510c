#!/usr/bin/env bash
# The flyable bar (issue 17): on each world, with --max-climb C --max-descent D
# --max-turn T, mpso-plan's answer agrees with the exhaustive lattice search
# of check_flyable (written apart from the core): "ok" wherever a flyable
# lattice path exists, with a path the independent validator accepts and no
# longer than the lattice path; never "ok" where none exists.
#   flyable_bar.sh PLAN VALIDATOR CHECK_FLYABLE C,D,T SEED WORKDIR WORLD.json...
set -uo pipefail
plan="$1"; check="$2"; flyable="$3"; limits="$4"; seed="$5"; work="$6"; shift 6
IFS=, read -r climb descent turn <<< "$limits"
failed=0
for world in "$@"; do
  result="$work/$(basename "$world").flyable-$seed.out"
  "$plan" "$world" --max-climb "$climb" --max-descent "$descent" --max-turn "$turn" --seed "$seed" --json \
    > "$result" 2> /dev/null
  rc=$?
  echo "$(basename "$world") seed $seed: exit $rc"
  if [[ $rc == 0 ]] && ! "$check" "$world" "$result" --limits "$limits"; then
    echo "FAIL: returned path rejected by the validator"; failed=1
  fi
  "$flyable" "$world" "$result" --limits "$limits" || failed=1
done
exit $failed
