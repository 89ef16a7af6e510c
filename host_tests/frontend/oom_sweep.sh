#!/usr/bin/env bash
# No allocation failure may abort (issue 12): mpso-plan runs under address-space
# limits (ulimit -v) rising in steps of 10 MB from below what the binary needs
# to start until a run succeeds, on a scenario whose output needs much memory
# (a name of 2,000,000 C1 characters: 4 MB of JSON, 16 MB once escaped for the
# summary and the SVG). At every limit the exit status is 2 with one line on
# stderr, or 127 from the loader (too little to start), until the run's own 0;
# never an abort (134), a crash, or 1 (the old "internal error"). Some limit
# must give "out of memory", or the sweep missed the point. The sweep starts
# 8 MB above the binary's own static image (its text, data and bss, `size`;
# the 8 MB for the loader, the C library and the stack): with less the kernel
# cannot map the program and kills it before its first instruction (SIGSEGV,
# exit 139), which says nothing about mpso-plan.
#   oom_sweep.sh PLAN WORK
set -uo pipefail
plan=$1 work=$2
dir="$work/oom-sweep"
rm -rf "$dir" && mkdir -p "$dir" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
s="$dir/long-name.json"
python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
d["name"] = "\u0085" * 2000000
json.dump(d, open(sys.argv[2], "w"), ensure_ascii=False)' "$(dirname "$0")/../../bench/scenarios/paper-env1.json" "$s" \
  || fail "cannot write the scenario"

sweep() {  # LABEL CMD...
  local label=$1; shift
  local oom=0 ok=0 kb rc
  local image
  image=$(size "$1" | awk 'NR == 2 { print $4 }') || fail "size $1"
  for ((kb = ((image / 1024 + 8192) / 10000 + 1) * 10000; ok == 0 && kb <= 2000000; kb += 10000)); do
    ( ulimit -v "$kb"; exec "$@" ) > /dev/null 2> "$dir/err"
    rc=$?
    case $rc in
      0) ok=$((ok + 1)) ;;
      2) [[ $(wc -l < "$dir/err") == 1 ]] && grep -q '^mpso-[a-z]*: ' "$dir/err" \
           || fail "$label under ulimit -v $kb: exit 2 without one line: $(head -c 300 "$dir/err")"
         grep -q 'out of memory' "$dir/err" && oom=$((oom + 1)) ;;
      127) grep -q 'error while loading shared libraries' "$dir/err" \
             || fail "$label under ulimit -v $kb: exit 127: $(head -c 300 "$dir/err")" ;;
      *) fail "$label under ulimit -v $kb: exit $rc: $(head -c 300 "$dir/err")" ;;
    esac
  done
  (( oom > 0 && ok > 0 )) || fail "$label: $oom limits ran out of memory, $ok succeeded: the sweep missed"
  echo "$label: $oom limits out of memory (exit 2, one line), success from ulimit -v $((kb - 10000)) KB"
}
sweep "mpso-plan (summary)" "$plan" "$s"
sweep "mpso-plan --svg" "$plan" "$s" --svg "$dir/out.svg"
sweep "mpso-plan --json" "$plan" "$s" --json
rm -rf "$dir"
