#!/usr/bin/env bash
# Every host test (core, front end, bench, fuzz corpus replays) built with
# AddressSanitizer + UndefinedBehaviorSanitizer (gcc, preset "sanitize",
# build/sanitize); the first report of either aborts the test that hit it.
set -euo pipefail
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize -j 2
ctest --preset sanitize
