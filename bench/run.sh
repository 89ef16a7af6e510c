#!/usr/bin/env bash
# One command for the whole benchmark: builds mpso-bench (Release, its own build
# dir), runs every family and writes bench/results/report.md and SVG plots.
#   bash bench/run.sh                 # full run (~25 min on 2 cores)
#   bash bench/run.sh --quick         # smoke run, seconds
#   bash bench/run.sh --urban 10 ...  # any mpso-bench option (mpso-bench --help)
# Environment: MPSO_BENCH_OUT (default bench/results), MPSO_BENCH_BUILD (build dir),
# MPSO_BENCH_BIN (use this mpso-bench binary instead of building one).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${MPSO_BENCH_OUT:-$root/bench/results}"
build="${MPSO_BENCH_BUILD:-$root/build/bench}"
bin="${MPSO_BENCH_BIN:-}"
if [[ -z "$bin" ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" --target mpso-bench -j 2
  bin="$build/bench/mpso-bench"
fi
mkdir -p "$out"
{
  echo "date (UTC): $(date -u '+%Y-%m-%d %H:%M')"
  echo "commit: $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
  echo "nproc: $(nproc)"
  lscpu | head -n 15
  echo "options: ${*:-(defaults)}"
} > "$out/machine.txt"
nice -n 10 "$bin" --out "$out" "$@"
python3 "$root/bench/report.py" "$out"
if command -v rsvg-convert >/dev/null; then
  for f in "$out"/*.svg; do rsvg-convert "$f" -o "${f%.svg}.png" 2>/dev/null || echo "rsvg-convert failed on $f"; done
fi
echo "report: $out/report.md"
