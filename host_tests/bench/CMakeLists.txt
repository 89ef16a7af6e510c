# Benchmark tests (label bench). Host: the exact grid references (A*, Theta*)
# against the Moving AI optima, and a smoke run of mpso-bench. Cross builds:
# a smoke run of the qemu instruction benchmark (bench/qemu).
if(NOT CMAKE_CROSSCOMPILING)
  add_executable(mpso_bench_tests test_grid_search.cpp)
  target_link_libraries(mpso_bench_tests PRIVATE mpso::bench_refs mpso::warnings doctest::doctest)
  target_include_directories(mpso_bench_tests PRIVATE ${PROJECT_SOURCE_DIR}/host_tests)  # support/
  # A missing A1 data set fails the A1 case and the smoke run (a skipped
  # family is not a pass), unless MPSO_ALLOW_MISSING_MOVINGAI_DATA is ON.
  option(MPSO_ALLOW_MISSING_MOVINGAI_DATA "Skip, not fail, the Moving AI A1 tests when the data is absent" OFF)
  if(MPSO_ALLOW_MISSING_MOVINGAI_DATA)
    set(_mpso_a1_required 0)
  else()
    set(_mpso_a1_required 1)
  endif()
  target_compile_definitions(mpso_bench_tests PRIVATE MPSO_MOVINGAI_DIR="${MPSO_MOVINGAI_DIR}"
    MPSO_MOVINGAI_REQUIRED=${_mpso_a1_required})
  add_test(NAME bench_grid_references COMMAND mpso_bench_tests)
  set_tests_properties(bench_grid_references PROPERTIES LABELS "bench;unit")

  # Smoke run of the harness: a few small worlds per family. It fails when a grid
  # reference misses a path, a sealed goal gets a path or any returned path fails
  # the independent segment check. Timings are never asserted.
  add_test(NAME bench_smoke
    COMMAND $<TARGET_FILE:mpso-bench> --quick --no-progress --out ${CMAKE_CURRENT_BINARY_DIR}/smoke)
  set_tests_properties(bench_smoke PROPERTIES TIMEOUT 120 LABELS bench)
  if(_mpso_a1_required)
    set_tests_properties(bench_smoke PROPERTIES FAIL_REGULAR_EXPRESSION "Moving AI family skipped")
  endif()
elseif(TARGET mpso_qemu_bench)
  # Seed 1 of every row; the program exits non-zero if a plan fails, and the
  # output must show the default configuration (tuned + scratch) and the end.
  add_test(NAME bench_qemu_smoke COMMAND mpso_qemu_bench quick)
  set_tests_properties(bench_qemu_smoke PROPERTIES LABELS bench
    PASS_REGULAR_EXPRESSION "preset=tuned scratch=0 seed=1 status=ok.*preset=tuned scratch=1 seed=1 status=ok.*preset=tuned-limits scratch=1 seed=1 status=ok.*preset=tuned-replan scratch=1 seed=1 status=ok.*bench-done plans=10 failures=0")
endif()

# mpso-bench's command line (issue 11, CLI11): strict numbers and family names,
# --help and --version exit 0; off a terminal (CTest's stderr is a file) no
# \r progress line even without --no-progress; an output folder whose name
# has a quote is made (std::filesystem, no shell).
if(NOT CMAKE_CROSSCOMPILING)
  set(MPSO_BENCH_CLI bash ${PROJECT_SOURCE_DIR}/host_tests/frontend/run_cli.sh)
  set(MPSO_BENCH_EXE $<TARGET_FILE:mpso-bench>)
  add_test(NAME bench_cli_help COMMAND ${MPSO_BENCH_CLI} --expect 0 --stdout-contains "Usage: mpso-bench"
    -- ${MPSO_BENCH_EXE} --help)
  add_test(NAME bench_cli_version COMMAND ${MPSO_BENCH_CLI} --expect 0 --stdout-contains "mpso-bench ${PROJECT_VERSION}"
    -- ${MPSO_BENCH_EXE} --version)
  add_test(NAME bench_cli_bad_count COMMAND ${MPSO_BENCH_CLI} --expect 2 --one-line-error -- ${MPSO_BENCH_EXE} --urban abc)
  add_test(NAME bench_cli_bad_family COMMAND ${MPSO_BENCH_CLI} --expect 2 --one-line-error
    --stderr-contains "paper, urban, walls, sealed, slabs, movingai, scaling" -- ${MPSO_BENCH_EXE} --families papr)
  add_test(NAME bench_cli_bad_sizes COMMAND ${MPSO_BENCH_CLI} --expect 2 --one-line-error
    -- ${MPSO_BENCH_EXE} --sizes 25,1x)
  add_test(NAME bench_cli_unknown_option COMMAND ${MPSO_BENCH_CLI} --expect 2 --one-line-error
    -- ${MPSO_BENCH_EXE} --bogus)
  add_test(NAME bench_cli_no_progress_off_terminal
    COMMAND bash -c "rm -rf \"$1\" && \"$0\" --quick --families paper --no-ompl --out \"$1/it's here\" 2> \"$1.err\" && test -s \"$1/it's here/runs.csv\" && ! grep -q $'\\r' \"$1.err\""
            ${MPSO_BENCH_EXE} ${CMAKE_CURRENT_BINARY_DIR}/cli-out)
  # One capacity table (mpso_host/capacities.hpp) drives both tools: their
  # --help lines about it are the same, and a bench world runs on it.
  add_test(NAME bench_same_capacities_as_plan
    COMMAND bash -c "a=$(\"$0\" --help | grep '^Grid capacities') && b=$(\"$1\" --help | grep '^Grid capacities') && echo \"$a\" && test -n \"$a\" && test \"$a\" = \"$b\""
            ${MPSO_BENCH_EXE} $<TARGET_FILE:mpso-plan>)
  set_tests_properties(bench_same_capacities_as_plan bench_cli_help bench_cli_version bench_cli_bad_count bench_cli_bad_family bench_cli_bad_sizes
    bench_cli_unknown_option bench_cli_no_progress_off_terminal PROPERTIES LABELS bench)
endif()
