# Cortex-M7 with double-precision FPU (fpv5-d16, hard float), qemu mps2-an500.
set(MPSO_ARM_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
set(MPSO_BOARD mps2-an500)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
