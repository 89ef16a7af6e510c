# Hostile input (issue 12): what the readers refuse at once, size caps,
# allocation failure, bounded fill cost. Included by CMakeLists.txt (its
# variables: RUN, DATA, SCEN, PLAN, GEN, CHECK, WORK; cli_test()).

target_sources(mpso_frontend_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test_fill_grid.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_input_files.cpp)

# --- only regular files, refused at once -------------------------------------
# /dev/zero never ends and a FIFO without a writer blocks open(): both must be
# refused before anything is read, under every format's name (a symlink
# gives /dev/zero the name). `timeout` turns a hang into a failure.
set(TINY_MAP ${DATA}/hostile/tiny.3dmap)
set(SG_HOSTILE --start 0.75,0.75,0.75 --goal 4.25,3.25,2.25)
cli_test(bad_input_dev_zero --expect 2 --one-line-error --stderr-contains "/dev/zero is a character device"
  -- timeout 10 ${PLAN} /dev/zero)
cli_test(bad_input_fifo --expect 2 --one-line-error --stderr-contains "is a FIFO, not a regular file"
  -- bash -c "rm -f \"$1\" && mkfifo \"$1\" && exec timeout 10 \"$0\" \"$1\" --json" ${PLAN} ${WORK}/input.fifo)
cli_test(bad_input_directory --expect 2 --one-line-error --stderr-contains "is a directory, not a regular file"
  -- ${PLAN} ${WORK})
cli_test(bad_scen_dev_zero --expect 2 --one-line-error --stderr-contains "/dev/zero is a character device"
  -- timeout 10 ${PLAN} ${TINY_MAP} --scen /dev/zero --index 0)
foreach(ext 3dmap bt ot)
  set(opts)
  if(ext STREQUAL "3dmap")
    set(opts --scen ${WORK}/none.3dscen --index 0)
  else()
    set(opts ${SG_HOSTILE})
  endif()
  cli_test(bad_input_dev_zero_as_${ext} --expect 2 --one-line-error --stderr-contains "is a character device"
    -- bash -c "ln -sf /dev/zero \"$1\" && exec timeout 10 \"$0\" \"$1\" \"\${@:2}\"" ${PLAN} ${WORK}/zero.${ext} ${opts})
endforeach()
cli_test(convert_bad_input_fifo --expect 2 --one-line-error --stderr-contains "is a FIFO"
  -- bash -c "rm -f \"$1\" && mkfifo \"$1\" && exec timeout 10 \"$0\" \"$1\" -o \"$2\"" ${CONVERT} ${WORK}/convert.fifo
     ${WORK}/convert-fifo.json)
# Standard input stays allowed (with its own 256 MiB cap, tested above).
cli_test(stdin_still_allowed --expect 0 --stdin ${SCEN}/paper-env1.json --status ok -- ${PLAN} - --json)

# --- a size cap per format, on sparse files (truncate: no disk, no reading) --
foreach(case "json:2049:scenario JSON larger than 2048 MiB:"
             "3dmap:1537:Moving AI map larger than 1536 MiB:--scen;${WORK}/none.3dscen;--index;0"
             "bt:257:OctoMap file larger than 256 MiB:${SG_HOSTILE}"
             "ot:1025:OctoMap file larger than 1024 MiB:${SG_HOSTILE}")
  string(REPLACE ":" ";" parts "${case}")
  list(POP_FRONT parts ext mib message)
  cli_test(bad_input_over_cap_${ext} --expect 2 --one-line-error --stderr-contains "${message}"
    -- bash -c "truncate -s ${mib}M \"$1\" && exec \"$0\" \"$1\" \"\${@:2}\"" ${PLAN} ${WORK}/sparse.${ext} ${parts})
endforeach()
cli_test(bad_scen_over_cap --expect 2 --one-line-error --stderr-contains "Moving AI scenario file larger than 64 MiB"
  -- bash -c "truncate -s 65M \"$1\" && exec \"$0\" \"$2\" --scen \"$1\" --index 0" ${PLAN} ${WORK}/sparse.3dscen ${TINY_MAP})

# --- memory: the JSON reader streams, and running out is one line -------------
# 2,000,000 cells (22.5 MB, big_scenario.py) under a 400 MB address space: the
# document tree took 374 MB resident and aborted here (bad_alloc thrown
# through its destructor, exit 134); streaming needs the cells' 24 MB and
# plans. The 9,000,000-cell file (100 MB) still needs 108 MB of cells, grown
# by doubling (about 300 MB of address space while they move): exit 2 with
# one line (the files are removed after). Not in sanitized builds: their
# shadow memory fits no such limit. (No ';' in these scripts: CMake splits there.)
set(BIG_GEN ${MPSO_SCHEMA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/big_scenario.py)
if(NOT MPSO_SANITIZED)
  cli_test(json_2m_cells_under_400mb --expect 0 --status ok
    -- bash -c "\"$0\" \"$1\" cells 2000000 \"$2\" || exit 9
                (ulimit -v 400000 && exec \"$3\" \"$2\" --json)
                rc=$? && rm -f \"$2\" && exit $rc"
       ${BIG_GEN} ${WORK}/cells-2m.json ${PLAN})
  cli_test(bad_json_9m_cells_under_400mb --expect 2 --one-line-error --stderr-contains "out of memory"
    -- bash -c "\"$0\" \"$1\" cells 9000000 \"$2\" || exit 9
                (ulimit -v 400000 && exec \"$3\" \"$2\" --json)
                rc=$? && rm -f \"$2\" && exit $rc"
       ${BIG_GEN} ${WORK}/cells-9m.json ${PLAN})
endif()

# --- fill cost bounded by the grid --------------------------------------------
# 1,000 copies of a 128 x 128 x 127 box (the issue's file: 256 x 256 x 255 in
# 256^3): test_fill_grid.cpp counts the work, this runs the tool on it.
cli_test(path_over_overlapping_boxes --expect 0 --status ok
  -- bash -c "\"$0\" \"$1\" boxes 128 1000 \"$2\" && exec \"$3\" \"$2\" --json" ${BIG_GEN} ${WORK}/boxes-128.json ${PLAN})
