# RISC-V 64 (rv64gc, lp64d) Linux, run under qemu-riscv64 user mode.
set(CMAKE_SYSTEM_PROCESSOR riscv64)
set(MPSO_TRIPLE riscv64-linux-gnu)
set(MPSO_QEMU_USER qemu-riscv64)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
