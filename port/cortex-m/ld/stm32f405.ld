/* STM32F405 (qemu netduinoplus2): 1 MB flash, 128 KB SRAM (CCM unused). */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x08000000, LENGTH = 1M
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 128K
}
INCLUDE common.ld
