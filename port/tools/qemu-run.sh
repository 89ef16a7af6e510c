#!/usr/bin/env bash
# CTest emulator for the bare-metal targets:
#   qemu-run.sh <machine> <program.elf> [args...]
# Runs the program on qemu-system-arm (or, for riscv64-virt,
# qemu-system-riscv64 -M virt -bios none) with semihosting (its output on stdout,
# the arguments passed through SYS_GET_CMDLINE) and exits with the program's
# own exit status (SYS_EXIT_EXTENDED). qemu is killed after MPSO_QEMU_TIMEOUT
# seconds (default 600), so a hung program fails instead of hanging CI.
# MPSO_QEMU_ICOUNT=1 adds -icount shift=0,sleep=off: one virtual nanosecond per
# retired instruction, exact and repeatable (for the instruction benchmarks).
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 <machine> <program.elf> [args...]" >&2
  exit 2
fi
machine="$1"
elf="$2"
shift 2
semi="enable=on,target=native,chardev=semi0,arg=$(basename "$elf")"
for a in "$@"; do
  case "$a" in
    *,*) echo "qemu-run.sh: argument with a comma is not supported: $a" >&2; exit 2 ;;
  esac
  semi="$semi,arg=$a"
done
extra=()
if [ "${MPSO_QEMU_ICOUNT:-0}" = "1" ]; then
  extra+=(-icount shift=0,sleep=off)
fi
case "$machine" in
  riscv64-virt) system=(qemu-system-riscv64 -M virt -bios none) ;;  # bare-metal RISC-V, M-mode
  *) system=(qemu-system-arm -M "$machine") ;;
esac
rc=0
timeout -k 5 "${MPSO_QEMU_TIMEOUT:-600}" \
  "${system[@]}" -nographic -monitor none -serial none \
  -chardev stdio,id=semi0,mux=off -semihosting-config "$semi" \
  "${extra[@]}" -kernel "$elf" </dev/null || rc=$?
if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
  echo "qemu-run.sh: timeout after ${MPSO_QEMU_TIMEOUT:-600} s: $elf" >&2
fi
exit "$rc"
