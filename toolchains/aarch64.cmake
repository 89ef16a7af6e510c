# AArch64 Linux (companion computers), run under qemu-aarch64 user mode.
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(MPSO_TRIPLE aarch64-linux-gnu)
set(MPSO_QEMU_USER qemu-aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
