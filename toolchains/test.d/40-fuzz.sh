#!/usr/bin/env bash
# libFuzzer targets (clang, ASan + UBSan, preset "fuzz", build/fuzz), each run
# for a bounded time from the committed corpus. Fails on any crash, sanitizer
# report, leak, hang (-timeout per input) or memory blow-up (-rss_limit_mb).
# Time per target: the core and the first two readers 60 s, the Moving AI and
# mission readers 20 s each (small formats: coverage stops growing within
# seconds) and the C API 35 s: 4 min 35 s of fuzzing in all (issue 12 added
# 95 s, and about a minute of building). MPSO_FUZZ_SECONDS, when set, is the
# time of every target instead.
set -euo pipefail
root="$(pwd)"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j 2
bin="$root/build/fuzz/host_tests/fuzz"
work="$root/build/fuzz/fuzz-work"
src="$root/host_tests/fuzz"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"
status=0
for entry in core:60 scenario:60 octomap:60 movingai_map:20 movingai_scen:20 mission:20 c_api:35; do
  target="${entry%%:*}"
  seconds="${MPSO_FUZZ_SECONDS:-${entry##*:}}"
  exe="$bin/fuzz_$target"
  if [ ! -x "$exe" ]; then
    echo "fuzz: fuzz_$target was not built (its library is not in this tree): skipped"
    continue
  fi
  mkdir -p "$work/$target" "$work/artifacts/$target"
  extra=()
  [ -f "$src/$target.dict" ] && extra+=("-dict=$src/$target.dict")
  seeds=("$src/corpus/$target")
  [ -d "$src/regressions/$target" ] && seeds+=("$src/regressions/$target")
  echo "fuzz: fuzz_$target for ${seconds}s"
  if ! timeout $((seconds + 120)) "$exe" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -max_len=4096 -print_final_stats=1 -artifact_prefix="$work/artifacts/$target/" "${extra[@]}" \
      "$work/$target" "${seeds[@]}" >"$work/$target.log" 2>&1; then
    tail -n 60 "$work/$target.log"
    echo "fuzz: fuzz_$target FAILED; inputs in $work/artifacts/$target/ (add each to $src/regressions/$target/)"
    status=1
  else
    grep -E "^(Done|stat::number_of_executed_units|stat::peak_rss_mb)" "$work/$target.log" || true
  fi
done
exit $status
