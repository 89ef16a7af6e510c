#!/usr/bin/env bash
# Static analysis of core/ and port/ (issue 5): cppcheck, then clang-tidy with
# the checked-in /.clang-tidy over a clang host configure (preset "tidy",
# build/tidy, compile_commands.json only: nothing is built). Fails on any
# finding not suppressed (with its reason) in toolchains/analysis/.
set -euo pipefail
bash toolchains/analysis/run_cppcheck.sh
cmake --preset tidy >/dev/null
python3 toolchains/analysis/run_clang_tidy.py build/tidy -j 2
# Static worst-case stack of a full plan (gcc -fstack-usage call-graph sum):
# fails on recursion, indirect calls other than step()'s phase hooks, unbounded
# frames or growth past the bound
# documented in toolchains/analysis/README.md.
python3 toolchains/analysis/stack_usage.py --bound 2048
