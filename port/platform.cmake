# Defines the platform layer for the current toolchain (include()d by every
# part that builds programs; defines its targets once):
#   mpso::platform         the platform interface, no allocator: Cortex-M
#                          start-up + semihosting + a minimal libc, linked
#                          -nostdlib (firmware, determinism, C API test, benchmarks)
#   mpso::platform_hosted  the same plus newlib-nano, libstdc++ and a heap
#                          (the doctest images); on Linux both are plain libc.
# MPSO_PLATFORM (set by the toolchain file): cortex-m or posix (default).
include_guard(GLOBAL)

set(MPSO_PORT_DIR ${CMAKE_CURRENT_LIST_DIR})
if(NOT MPSO_PLATFORM)
  set(MPSO_PLATFORM posix)
endif()

if(MPSO_PLATFORM STREQUAL "cortex-m")
  # Board: linker script, SysTick clock (qemu's models), stack sizes.
  if(MPSO_BOARD MATCHES "^mps2-")
    set(_ld ${MPSO_PORT_DIR}/cortex-m/ld/mps2.ld)
    set(_sysclk 25000000)
    set(_hosted_stack 0x8000)
  elseif(MPSO_BOARD STREQUAL "stm32f405")
    set(_ld ${MPSO_PORT_DIR}/cortex-m/ld/stm32f405.ld)
    set(_sysclk 168000000)
    set(_hosted_stack 0x4000)
  else()
    message(FATAL_ERROR "port: unknown MPSO_BOARD '${MPSO_BOARD}'")
  endif()
  set(MPSO_PORT_LINKER_SCRIPT ${_ld} CACHE INTERNAL "")

  add_library(mpso_port_cm OBJECT
    ${MPSO_PORT_DIR}/cortex-m/startup.c
    ${MPSO_PORT_DIR}/cortex-m/semihosting.c
    ${MPSO_PORT_DIR}/cortex-m/platform_cortex_m.c
    ${MPSO_PORT_DIR}/common/format.c)
  target_include_directories(mpso_port_cm PUBLIC ${MPSO_PORT_DIR}/include PRIVATE ${MPSO_PORT_DIR}/cortex-m)
  target_compile_definitions(mpso_port_cm PRIVATE MPSO_PORT_SYSCLK_HZ=${_sysclk})
  target_link_libraries(mpso_port_cm PRIVATE mpso::warnings)

  # No allocator: -nostdlib, the minimal libc, libm for soft-float sqrtf, libgcc.
  add_library(mpso_port_minilibc STATIC ${MPSO_PORT_DIR}/common/minilibc.c)
  target_compile_options(mpso_port_minilibc PRIVATE -fno-builtin)
  target_link_libraries(mpso_port_minilibc PRIVATE mpso::warnings)
  add_library(mpso_platform INTERFACE)
  target_sources(mpso_platform INTERFACE $<TARGET_OBJECTS:mpso_port_cm>)
  target_include_directories(mpso_platform INTERFACE ${MPSO_PORT_DIR}/include)
  target_link_options(mpso_platform INTERFACE
    -nostdlib -L${MPSO_PORT_DIR}/cortex-m/ld -T${_ld} -Wl,--defsym=__stack_size=0x2000)
  target_link_libraries(mpso_platform INTERFACE mpso_port_minilibc m gcc)

  # Test images: newlib-nano (+ float printf for doctest's output), a heap.
  add_library(mpso_port_syscalls OBJECT ${MPSO_PORT_DIR}/cortex-m/syscalls.c)
  target_include_directories(mpso_port_syscalls PRIVATE ${MPSO_PORT_DIR}/cortex-m)
  target_compile_options(mpso_port_syscalls PRIVATE --specs=nano.specs)
  target_link_libraries(mpso_port_syscalls PRIVATE mpso::warnings)
  add_library(mpso_platform_hosted INTERFACE)
  target_sources(mpso_platform_hosted INTERFACE $<TARGET_OBJECTS:mpso_port_cm> $<TARGET_OBJECTS:mpso_port_syscalls>)
  target_include_directories(mpso_platform_hosted INTERFACE ${MPSO_PORT_DIR}/include)
  target_compile_options(mpso_platform_hosted INTERFACE --specs=nano.specs)
  target_link_options(mpso_platform_hosted INTERFACE
    --specs=nano.specs -u _printf_float -L${MPSO_PORT_DIR}/cortex-m/ld -T${_ld}
    -Wl,--defsym=__stack_size=${_hosted_stack})
elseif(MPSO_PLATFORM STREQUAL "riscv-virt")
  # Bare-metal RISC-V on qemu virt: no C library at all, so no hosted flavour
  # (no mpso::platform_hosted: the doctest images are not built here).
  enable_language(ASM)
  add_library(mpso_port_rv OBJECT
    ${MPSO_PORT_DIR}/riscv/startup.S
    ${MPSO_PORT_DIR}/riscv/platform_riscv.c
    ${MPSO_PORT_DIR}/common/format.c)
  target_include_directories(mpso_port_rv PUBLIC ${MPSO_PORT_DIR}/include)
  target_link_libraries(mpso_port_rv PRIVATE mpso::warnings)
  add_library(mpso_port_minilibc STATIC ${MPSO_PORT_DIR}/common/minilibc.c)
  target_compile_options(mpso_port_minilibc PRIVATE -fno-builtin)
  target_link_libraries(mpso_port_minilibc PRIVATE mpso::warnings)
  add_library(mpso_platform INTERFACE)
  target_sources(mpso_platform INTERFACE $<TARGET_OBJECTS:mpso_port_rv>)
  target_include_directories(mpso_platform INTERFACE ${MPSO_PORT_DIR}/include)
  target_link_options(mpso_platform INTERFACE -nostdlib -T${MPSO_PORT_DIR}/riscv/virt.ld
    -Wl,--no-warn-rwx-segments -Wl,--build-id=none)
  target_link_libraries(mpso_platform INTERFACE mpso_port_minilibc gcc)
else()
  add_library(mpso_platform STATIC ${MPSO_PORT_DIR}/posix/platform_posix.c ${MPSO_PORT_DIR}/common/format.c)
  target_include_directories(mpso_platform PUBLIC ${MPSO_PORT_DIR}/include)
  target_link_libraries(mpso_platform PRIVATE mpso::warnings)
  add_library(mpso_platform_hosted INTERFACE)
  target_link_libraries(mpso_platform_hosted INTERFACE mpso_platform)
endif()
add_library(mpso::platform ALIAS mpso_platform)
if(TARGET mpso_platform_hosted)
  add_library(mpso::platform_hosted ALIAS mpso_platform_hosted)
endif()

# Prints .text/.data/.bss of a program after each build (bare metal).
function(mpso_print_size target)
  if(CMAKE_SIZE)
    add_custom_command(TARGET ${target} POST_BUILD COMMAND ${CMAKE_SIZE} $<TARGET_FILE:${target}> VERBATIM)
  endif()
endfunction()
