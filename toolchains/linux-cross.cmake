# Shared part of the Linux cross toolchain files: Debian's <triple>-g++ with
# its own sysroot, programs run under qemu user mode. Set MPSO_TRIPLE and
# MPSO_QEMU_USER first.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_C_COMPILER ${MPSO_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${MPSO_TRIPLE}-g++)
set(CMAKE_NM ${MPSO_TRIPLE}-nm CACHE FILEPATH "")
set(CMAKE_SIZE ${MPSO_TRIPLE}-size CACHE FILEPATH "size tool of the target")
set(CMAKE_FIND_ROOT_PATH /usr/${MPSO_TRIPLE})
set(MPSO_PLATFORM posix CACHE STRING "port/ platform layer" FORCE)
set(CMAKE_CROSSCOMPILING_EMULATOR "${MPSO_QEMU_USER};-L;/usr/${MPSO_TRIPLE}")
# Header-only Eigen and doctest come from the build machine's packages.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
