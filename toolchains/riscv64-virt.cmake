# RISC-V 64 bare metal (rv64gc, M-mode) on qemu-system-riscv64 -M virt -bios none.
# Debian's Linux cross g++ compiles (its C++ headers serve Eigen), but nothing
# of glibc is linked: programs use port/riscv (start-up, semihosting, minstret)
# and port/common/minilibc.c, like the Cortex-M firmware. No C library means
# no doctest image here; the determinism, C API, firmware and benchmark
# programs run, and minstret gives exact retired instructions under -icount.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR riscv64)
set(CMAKE_C_COMPILER riscv64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER riscv64-linux-gnu-g++)
set(CMAKE_ASM_COMPILER riscv64-linux-gnu-gcc)
set(CMAKE_NM riscv64-linux-gnu-nm CACHE FILEPATH "")
set(CMAKE_SIZE riscv64-linux-gnu-size CACHE FILEPATH "size tool of the target")
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(MPSO_PLATFORM riscv-virt CACHE STRING "port/ platform layer" FORCE)
set(MPSO_QEMU_MACHINE riscv64-virt CACHE STRING "qemu machine (qemu-run.sh)" FORCE)
set(_rv "-march=rv64gc -mabi=lp64d -mcmodel=medany -fno-pie -fno-stack-protector -ffunction-sections -fdata-sections")
set(CMAKE_C_FLAGS_INIT "${_rv}")
set(CMAKE_CXX_FLAGS_INIT "${_rv} -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_ASM_FLAGS_INIT "-march=rv64gc -mabi=lp64d")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-static -no-pie -nostartfiles -Wl,--gc-sections")
set(CMAKE_CROSSCOMPILING_EMULATOR "${CMAKE_CURRENT_LIST_DIR}/../port/tools/qemu-run.sh;riscv64-virt")
set(CMAKE_FIND_ROOT_PATH /usr/riscv64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
