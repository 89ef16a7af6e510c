#!/usr/bin/env bash
# Cross targets: configure, build and run the CTest suite of every target
# preset under qemu (bare metal through port/tools/qemu-run.sh, Linux targets
# under qemu user mode). MPSO_TARGETS="cortex-m4f riscv64" limits the set.
set -euo pipefail
targets="${MPSO_TARGETS:-cortex-m4f cortex-m7 cortex-m3 stm32f405 riscv64 aarch64 riscv64-virt}"
for t in $targets; do
  echo "--- target ${t}"
  cmake --preset "$t" >/dev/null
  cmake --build --preset "$t" -j 2
  ctest --preset "$t"
done
