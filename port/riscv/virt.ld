/* qemu riscv virt, -bios none: the ELF is loaded into RAM at 0x80000000. */
ENTRY(_start)
MEMORY { RAM (rwx) : ORIGIN = 0x80000000, LENGTH = 16M }
SECTIONS
{
  .text : { KEEP(*(.text.start)) *(.text .text.*) } > RAM
  .rodata : { *(.rodata .rodata.* .srodata .srodata.*) } > RAM
  .init_array : {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array*))
    __init_array_end = .;
  } > RAM
  .data : { *(.data .data.*) } > RAM
  .sdata : { __global_pointer$ = . + 0x800; *(.sdata .sdata.*) } > RAM
  .bss (NOLOAD) : {
    . = ALIGN(8);
    __bss_start = .;
    *(.sbss .sbss.* .bss .bss.*) *(COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } > RAM
  __stack_top = ORIGIN(RAM) + LENGTH(RAM);
  __stack_limit = __stack_top - 0x10000;
  ASSERT(__bss_end <= __stack_limit, "RAM overflow")
  /DISCARD/ : { *(.note.* .comment .eh_frame*) }
}
