#!/usr/bin/env bash
# Runs every test of the project: each toolchains/test.d/*.sh in name order
# (host first, then the cross targets and the analysers). Stops at the first failure.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
for part in toolchains/test.d/*.sh; do
  echo "=== ${part}"
  bash "$part"
done
echo "=== all test parts passed"
