/* The replan bar's independent path check (path_check.cpp): every segment
 * free by host_tests/support/path_validator.hpp's brute-force rule, which
 * shares no code with the core. */
#ifndef MPSO_BENCH_PATH_CHECK_H
#define MPSO_BENCH_PATH_CHECK_H

#include "mpso/mpso_c.h"

#ifdef __cplusplus
extern "C" {
#endif

/* 1 when the instance's best path is free on its grid, 0 otherwise. */
int independent_path_free(const mpso_instance* inst, int ex, int ey, int ez);

#ifdef __cplusplus
}
#endif

#endif
