# Cortex-M3, no FPU: every float operation is libgcc's soft float. qemu mps2-an385.
set(MPSO_ARM_FLAGS "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
set(MPSO_BOARD mps2-an385)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
