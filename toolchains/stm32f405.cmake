# The Cortex-M4F build linked for an STM32F405 flight controller: 1 MB flash at
# 0x08000000, 128 KB SRAM at 0x20000000 (the 64 KB CCM is not used). qemu netduinoplus2.
set(MPSO_ARM_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(MPSO_BOARD stm32f405)
set(MPSO_QEMU_MACHINE netduinoplus2)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
