#!/usr/bin/env bash
# Host: configure, build and run the whole CTest suite.
set -euo pipefail
cmake --preset host >/dev/null
cmake --build --preset host -j 2
ctest --preset host
