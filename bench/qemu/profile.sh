#!/usr/bin/env bash
# Where the planner's instructions go on a Cortex-M target (default cortex-m4f):
#   bench/qemu/profile.sh [preset-name] [paper|tuned|tuned-scratch|tuned-replan]
# (default tuned-scratch: the tuned preset with the guide scratch lent; tuned
# is the swarm alone). Builds in ${MPSO_BENCH_BUILD_ROOT:-build}/<preset>.
# Samples the PC every 1,000 retired instructions (qemu -icount shift=0) over one
# full plan of paper-env2 and prints the share of samples per function, inlined
# functions attributed to themselves (addr2line -i, innermost frame).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
t="${1:-cortex-m4f}"
which="${2:-tuned-scratch}"
dir="${MPSO_BENCH_BUILD_ROOT:-build}/$t"
cmake --preset "$t" -B "$dir" >/dev/null
cmake --build "$dir" -j 2 --target mpso_qemu_profile >/dev/null
elf="$dir/bench/qemu/mpso_qemu_profile"
machine="$(sed -n 's/^MPSO_QEMU_MACHINE:[A-Z]*=//p' "$dir/CMakeCache.txt")"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
MPSO_QEMU_ICOUNT=1 port/tools/qemu-run.sh "$machine" "$elf" "$which" > "$tmp/out.txt"
head -1 "$tmp/out.txt"
tail -n +2 "$tmp/out.txt" | tr ' ' '\n' | sed '/^$/d' | sort | uniq -c > "$tmp/pcs.txt"
awk '{print $2}' "$tmp/pcs.txt" | arm-none-eabi-addr2line -e "$elf" -f -i -C -a > "$tmp/lines.txt"
# addr2line -a prints the address, then (function, file:line) pairs, innermost first.
awk -v pcs="$tmp/pcs.txt" '
  BEGIN { while ((getline l < pcs) > 0) { split(l, w, " "); n[w[2]] = w[1] } }
  /^0x/ { cur = ($0 in n) ? $0 : ""; want = 1; next }
  want && cur != "" { fn = $0; sub(/\(.*/, "", fn); total[fn] += n[cur]; all += n[cur]; want = 0; next }
  END { for (g in total) printf "%6.2f%%  %s\n", 100 * total[g] / all, g }' "$tmp/lines.txt" | sort -rn | head -25
