/* qemu mps2-an385/an386/an500: 4 MB code memory at 0, 4 MB SRAM at 0x20000000. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 4M
}
INCLUDE common.ld
