#!/usr/bin/env bash
# kill -9 at random moments of a run that writes --svg, --qgc-plan and --wpl
# (issue 12): every output file is absent or complete, i.e. byte for byte the
# file of an unkilled run with the same seed (the planner is deterministic;
# that file is checked well-formed: XML, JSON with its mission items, WPL).
# Half the kills are spread over the run's duration; the other half strike
# when the first output or temporary file appears (at once or a little
# later), the window where a writer that is not atomic leaves a partial file.
#   kill_outputs.sh GEN PLAN WORK [RUNS]
set -uo pipefail
gen=$1 plan=$2 work=$3 runs=${4:-25}
dir="$work/kill-outputs"
rm -rf "$dir" && mkdir -p "$dir" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

# A 128^3 city with a geodetic frame (missions need one): about a second.
world="$dir/world.json"
"$gen" urban 128 2 | python3 -c '
import json, sys
d = json.load(sys.stdin)
d["frame"] = {"cell_size": 2.0, "geodetic_origin": [47.397742, 8.545594, 488.0]}
json.dump(d, sys.stdout)' > "$world" || fail "cannot make the world"
outs=(out.svg out.plan out.waypoints)
args=("$world" --seed 1 --svg "$dir/out.svg" --qgc-plan "$dir/out.plan" --wpl "$dir/out.waypoints")

t0=$(date +%s%N)
"$plan" "${args[@]}" > /dev/null || fail "the unkilled run failed"
t1=$(date +%s%N)
ms=$(( (t1 - t0) / 1000000 ))
for f in "${outs[@]}"; do mv "$dir/$f" "$dir/ref.${f#out.}" || fail "no $f"; done
xmllint --noout "$dir/ref.svg" 2> /dev/null || python3 -c 'import sys, xml.etree.ElementTree as E; E.parse(sys.argv[1])' "$dir/ref.svg" \
  || fail "the reference SVG is not well-formed XML"
items=$(python3 -c 'import json, sys; print(len(json.load(open(sys.argv[1]))["mission"]["items"]))' "$dir/ref.plan") \
  || fail "the reference .plan is not a QGC plan"
# QGC WPL 110: the header, then one line of 12 tab-separated fields per item (home first).
awk -F'\t' -v items="$items" 'NR == 1 { ok = $0 == "QGC WPL 110"; next } NF != 12 { ok = 0 } END { exit !(ok && NR - 2 == items) }' \
  "$dir/ref.waypoints" || fail "the reference .waypoints is not a WPL file with its $items items"
echo "unkilled run: ${ms} ms; outputs $(wc -c < "$dir/ref.svg") + $(wc -c < "$dir/ref.plan") + $(wc -c < "$dir/ref.waypoints") bytes, $items mission items"

before=0 during=0 after=0 left=0
mkdir -p "$dir/left"
for ((i = 0; i < runs; i++)); do
  rm -f "$dir"/out.svg "$dir"/out.plan "$dir"/out.waypoints
  "$plan" "${args[@]}" > /dev/null 2>&1 &
  pid=$!
  if (( i % 2 == 0 )); then
    # Spread over 0 .. 1.2 times the unkilled run's duration.
    delay_us=$(( (i * ms * 1200 / runs) + RANDOM % (ms * 40 / runs + 1) ))
    sleep "$(printf '%d.%06d' $((delay_us / 1000000)) $((delay_us % 1000000)))"
  else
    deadline=$((SECONDS + 30))
    while ! compgen -G "$dir/out.*" > /dev/null && (( SECONDS < deadline )); do :; done
    spin=$(( (i / 2) % 3 == 0 ? 0 : RANDOM % 3000 ))
    for ((k = 0; k < spin; k++)); do :; done
  fi
  kill -9 "$pid" 2> /dev/null
  wait "$pid" 2> /dev/null
  rc=$?
  present=0
  for f in "${outs[@]}"; do
    [[ -e "$dir/$f" ]] || continue
    present=$((present + 1))
    cmp -s "$dir/$f" "$dir/ref.${f#out.}" || fail "run $i (exit $rc): $f is partial ($(wc -c < "$dir/$f") of $(wc -c < "$dir/ref.${f#out.}") bytes)"
  done
  temps=$(compgen -G "$dir/out.*.tmp.*" | wc -l)
  if [[ $rc != 137 ]]; then after=$((after + 1))
  elif (( present > 0 || temps > 0 )); then during=$((during + 1))
  else before=$((before + 1)); fi
  # Kept aside, so the next run's first output is its own; back for the last run.
  (( temps == 0 )) || mv "$dir"/out.*.tmp.* "$dir/left/"
  left=$((left + temps))
done
echo "$runs kills: $before before any output, $during while writing, $after after the run had ended;" \
     "every output absent or complete; $left temporary files (NAME.tmp.PID.N) left by kills"
(( during > 0 )) || fail "no kill struck while the outputs were written: the test proves nothing"
# The next run ignores what kills left (its temporary names are its own) and writes every output.
(( left == 0 )) || mv "$dir"/left/* "$dir/"
"$plan" "${args[@]}" > /dev/null || fail "the run after the kills failed"
for f in "${outs[@]}"; do cmp -s "$dir/$f" "$dir/ref.${f#out.}" || fail "the run after the kills wrote a different $f"; done
rm -rf "$dir"
