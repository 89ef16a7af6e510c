#!/usr/bin/env bash
# cppcheck over core/ (through host_tests/hardening/instantiate_core.cpp, which
# instantiates the whole header-only core) and every C/C++ source under port/.
# Suppressions, each with its reason: toolchains/analysis/cppcheck-suppressions.txt.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
mapfile -t sources < <(find port -type f \( -name '*.c' -o -name '*.cpp' \) | sort)
includes=(-I core/include -I port/include)
for d in port/*/include port/host/src port/cortex-m; do [ -d "$d" ] && includes+=(-I "$d"); done
cppcheck --std=c++17 --enable=warning,style,performance,portability --inline-suppr \
  --error-exitcode=1 --quiet --max-configs=1 -j 2 \
  --suppressions-list=toolchains/analysis/cppcheck-suppressions.txt \
  "${includes[@]}" host_tests/hardening/instantiate_core.cpp "${sources[@]}"
echo "cppcheck: clean (${#sources[@]} port sources + the core)"
