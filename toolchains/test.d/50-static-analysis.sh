#!/usr/bin/env bash
# Static analysis of core/ and port/ (issue 5): cppcheck, then clang-tidy with
# the checked-in /.clang-tidy over a clang host configure (preset "tidy",
# build/tidy, compile_commands.json only: nothing is built). Fails on any
# finding not suppressed (with its reason) in toolchains/analysis/.
set -euo pipefail
bash toolchains/analysis/run_cppcheck.sh
cmake --preset tidy >/dev/null
python3 toolchains/analysis/run_clang_tidy.py build/tidy -j 2
