#!/usr/bin/env bash
# Every host test (core, front end, bench, fuzz corpus replays) built with
# AddressSanitizer + UndefinedBehaviorSanitizer (gcc, preset "sanitize",
# build/sanitize); the first report of either aborts the test that hit it.
# -Wno-array-bounds in this preset only: under -fsanitize gcc 12 reports
# out-of-bounds reads on paths its own instrumentation made up (an outside-
# the-extent cell whose index the code never forms); ASan checks every real
# access here, and the other builds keep the warning as an error.
set -euo pipefail
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize -j 2
ctest --preset sanitize
