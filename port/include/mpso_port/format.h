/* A tiny allocation-free formatter for the programs that may not use printf
 * (the firmware links no C library). Every function writes into `out`, which
 * must hold the stated number of bytes, NUL-terminates it and returns the
 * number of characters written (without the NUL). */
#ifndef MPSO_PORT_FORMAT_H
#define MPSO_PORT_FORMAT_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

enum { MPSO_FMT_BUFFER = 32 }; /* enough for every function below */

size_t fmt_u64(char* out, uint64_t v);          /* decimal */
size_t fmt_i64(char* out, int64_t v);           /* decimal, '-' when negative */
size_t fmt_hex64(char* out, uint64_t v);        /* "0x" + 16 hex digits */
size_t fmt_hex32(char* out, uint32_t v);        /* "0x" + 8 hex digits */
/* Exact decimal of a float that is a multiple of 1/256 (the waypoint lattice)
 * and below 2^23 in magnitude; others are printed as their bits "0x...". */
size_t fmt_lattice_float(char* out, float v);
uint32_t fmt_float_bits(float v);               /* the IEEE 754 bits, no aliasing UB */

/* Convenience: write a number with platform_write. */
void print_u64(uint64_t v);
void print_hex64(uint64_t v);

#ifdef __cplusplus
}
#endif

#endif /* MPSO_PORT_FORMAT_H */
