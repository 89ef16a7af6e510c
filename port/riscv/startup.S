/* RISC-V bare-metal start-up for qemu virt (-bios none, M-mode, one hart):
 * stack, .bss cleared (.data is loaded in place: everything lives in RAM),
 * FPU on, traps to the fault handler, init arrays, main, exit. */
  .section .text.start, "ax"
  .globl _start
_start:
  .option push
  .option norelax
  la gp, __global_pointer$
  .option pop
  la sp, __stack_top
  /* mstatus.FS = initial (enables the FPU). */
  li t0, (1 << 13)
  csrs mstatus, t0
  csrw fcsr, zero
  la t0, mpso_port_trap_entry
  csrw mtvec, t0
  la t0, __bss_start
  la t1, __bss_end
1:
  bgeu t0, t1, 2f
  sd zero, 0(t0)
  addi t0, t0, 8
  j 1b
2:
  call mpso_port_riscv_main
3:
  j 3b

  .align 4
  .globl mpso_port_trap_entry
mpso_port_trap_entry:
  csrr a0, mcause
  csrr a1, mepc
  csrr a2, mtval
  j mpso_port_trap
