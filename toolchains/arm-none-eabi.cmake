# Shared part of the bare-metal Cortex-M toolchain files (arm-none-eabi GCC,
# newlib for the test image only). A target file sets MPSO_ARM_FLAGS and
# MPSO_BOARD, then includes this file.
#
#   MPSO_ARM_FLAGS  -mcpu/-mfpu/-mfloat-abi of the target
#   MPSO_BOARD      linker script in port/cortex-m/ld/<board>.ld and the qemu machine
#   MPSO_QEMU_MACHINE  qemu-system-arm -M value (defaults to MPSO_BOARD)
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_AR arm-none-eabi-ar CACHE FILEPATH "")
set(CMAKE_RANLIB arm-none-eabi-ranlib CACHE FILEPATH "")
set(CMAKE_NM arm-none-eabi-nm CACHE FILEPATH "")
set(CMAKE_SIZE arm-none-eabi-size CACHE FILEPATH "size tool of the target")
# Compiler checks cannot link without start-up code and a linker script.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(MPSO_PLATFORM cortex-m CACHE STRING "port/ platform layer" FORCE)
set(MPSO_BOARD "${MPSO_BOARD}" CACHE STRING "board: linker script and qemu machine" FORCE)
if(NOT MPSO_QEMU_MACHINE)
  set(MPSO_QEMU_MACHINE "${MPSO_BOARD}")
endif()
set(MPSO_QEMU_MACHINE "${MPSO_QEMU_MACHINE}" CACHE STRING "qemu-system-arm machine" FORCE)

# -ffunction-sections/--gc-sections keep only what is used; no exceptions, no
# RTTI and no thread-safe statics on bare metal (no unwinder, no threads).
set(CMAKE_C_FLAGS_INIT "${MPSO_ARM_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT "${MPSO_ARM_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_ASM_FLAGS_INIT "${MPSO_ARM_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${MPSO_ARM_FLAGS} -nostartfiles -Wl,--gc-sections")

# Programs run under qemu-system-arm with semihosting; the wrapper returns the
# program's exit status and kills qemu after a timeout.
set(CMAKE_CROSSCOMPILING_EMULATOR "${CMAKE_CURRENT_LIST_DIR}/../port/tools/qemu-run.sh;${MPSO_QEMU_MACHINE}")

# Eigen and doctest are header-only and come from the build machine's
# packages; libraries and programs never do.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
