# Front end tests: the scenario/result I/O and world generator (doctest), and
# mpso-plan's command line end to end, every path checked by an independent
# validator (host_tests/support/path_validator.hpp, exact rational arithmetic).
# Every test here is labelled frontend; the doctest suites unit as well.
set_property(DIRECTORY APPEND PROPERTY LABELS frontend)
find_package(doctest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
set(MPSO_FRONTEND_MOVINGAI_DIR "${PROJECT_SOURCE_DIR}/../shared/data/movingai" CACHE PATH
    "Moving AI A1 map and scenarios for the front end tests (a missing folder fails them)")
# A missing data set must not pass quietly in CI: the A1 tests are always
# registered and fail without the files, unless this is ON (then the doctest
# case skips with a message and the A1 command-line tests are left out).
option(MPSO_ALLOW_MISSING_MOVINGAI_DATA "Skip, not fail, the Moving AI A1 tests when the data is absent" OFF)
if(EXISTS ${MPSO_FRONTEND_MOVINGAI_DIR}/A1.3dmap OR NOT MPSO_ALLOW_MISSING_MOVINGAI_DATA)
  set(MPSO_FRONTEND_MOVINGAI_TESTS ON)
else()
  set(MPSO_FRONTEND_MOVINGAI_TESTS OFF)
endif()
if(MPSO_ALLOW_MISSING_MOVINGAI_DATA)
  set(MPSO_MOVINGAI_REQUIRED 0)
else()
  set(MPSO_MOVINGAI_REQUIRED 1)
  # Named for what it guards: some A1 tests expect exit 2 and would pass on a missing file.
  add_test(NAME frontend_movingai_data_present COMMAND ${CMAKE_COMMAND} -E sha256sum
    ${MPSO_FRONTEND_MOVINGAI_DIR}/A1.3dmap ${MPSO_FRONTEND_MOVINGAI_DIR}/A1.3dmap.3dscen)
endif()
# Issue 2 requires a path on generated worlds too. OFF turns "no_path" there
# into a skipped test (exit 77) while a planner change is being worked on;
# an invalid path fails either way, and paper environments always need a path.
option(MPSO_REQUIRE_PATH_ON_GENERATED_WORLDS "Fail, not skip, when mpso-plan finds no path on a generated world" ON)

add_executable(mpso_frontend_tests
  test_main.cpp test_scenario_parser.cpp test_result_json.cpp test_paper_env_files.cpp test_worldgen.cpp
  test_movingai.cpp test_octomap.cpp test_limited_swarm.cpp)
target_include_directories(mpso_frontend_tests PRIVATE ${PROJECT_SOURCE_DIR}/host_tests)  # support/
# OctoMap directly too: the tests build their octrees in code.
find_package(octomap REQUIRED)
target_include_directories(mpso_frontend_tests SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(mpso_frontend_tests PRIVATE mpso::host_io mpso::scenario ${OCTOMAP_LIBRARIES} mpso::warnings
  doctest::doctest)
target_compile_definitions(mpso_frontend_tests PRIVATE
  MPSO_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/bench/scenarios" MPSO_MOVINGAI_DIR="${MPSO_FRONTEND_MOVINGAI_DIR}"
  MPSO_MOVINGAI_REQUIRED=${MPSO_MOVINGAI_REQUIRED})
add_test(NAME frontend_unit_tests COMMAND mpso_frontend_tests)
set_tests_properties(frontend_unit_tests PROPERTIES LABELS unit)

# The independent validator shares nothing with the planner but the file formats.
add_executable(validate_result validate_result.cpp)
target_include_directories(validate_result PRIVATE ${PROJECT_SOURCE_DIR}/host_tests)
target_link_libraries(validate_result PRIVATE nlohmann_json::nlohmann_json mpso::warnings)

set(RUN ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.sh)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(SCEN ${PROJECT_SOURCE_DIR}/bench/scenarios)
set(PLAN $<TARGET_FILE:mpso-plan>)
set(GEN $<TARGET_FILE:mpso-worldgen>)
set(CHECK $<TARGET_FILE:validate_result>)
set(WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${WORK})

function(cli_test name)
  add_test(NAME frontend_cli_${name} COMMAND bash ${RUN} ${ARGN})
endfunction()

# --- bad input: exit 2 and one line on stderr -------------------------------
foreach(bad malformed unknown_key grid_too_big start_outside goal_outside start_in_obstacle goal_in_obstacle
            start_equals_goal box_out_of_range zero_extent wrong_type duplicate_key)
  cli_test(bad_${bad} --expect 2 --one-line-error -- ${PLAN} ${DATA}/${bad}.json --json)
endforeach()
set(ENV1 ${SCEN}/paper-env1.json)
cli_test(bad_unknown_option --expect 2 --one-line-error -- ${PLAN} ${ENV1} --bogus)
cli_test(bad_seed_not_numeric --expect 2 --one-line-error -- ${PLAN} ${ENV1} --seed abc)
cli_test(bad_seed_negative --expect 2 --one-line-error -- ${PLAN} ${ENV1} --seed -1)
cli_test(bad_seed_too_large --expect 2 --one-line-error -- ${PLAN} ${ENV1} --seed 4294967296)
cli_test(bad_seed_missing_value --expect 2 --one-line-error -- ${PLAN} ${ENV1} --seed)
cli_test(bad_preset --expect 2 --one-line-error -- ${PLAN} ${ENV1} --preset fast)
cli_test(bad_particles_over_capacity --expect 2 --one-line-error -- ${PLAN} ${ENV1} --particles 1000)
cli_test(bad_waypoints_zero --expect 2 --one-line-error -- ${PLAN} ${ENV1} --waypoints 0)
cli_test(bad_no_scenario --expect 2 --one-line-error -- ${PLAN} --json)
cli_test(bad_two_scenarios --expect 2 --one-line-error -- ${PLAN} ${ENV1} ${ENV1})
cli_test(bad_missing_file --expect 2 --one-line-error -- ${PLAN} ${WORK}/does-not-exist.json)
cli_test(bad_scen_without_index --expect 2 --one-line-error -- ${PLAN} ${ENV1} --scen x.3dscen)
cli_test(bad_start_blocked_by_clearance --expect 2 --one-line-error -- ${PLAN} ${DATA}/near_wall.json --clearance 2)
cli_test(bad_clearance_too_large --expect 2 --one-line-error -- ${PLAN} ${ENV1} --clearance 64)
cli_test(bad_directory --expect 2 --one-line-error -- ${PLAN} ${SCEN})
cli_test(bad_svg_unwritable --expect 1 --one-line-error -- ${PLAN} ${ENV1} --svg ${WORK}/no/such/dir/x.svg)
cli_test(help --expect 0 -- ${PLAN} --help)

# --- no path: exit 3 --------------------------------------------------------
foreach(edge 25 64)
  cli_test(unreachable_sealed_${edge} --expect 3 --status unreachable
    --world ${GEN} sealed ${edge} 3 ${WORK}/sealed-${edge}.json -- ${PLAN} ${WORK}/sealed-${edge}.json --json)
endforeach()
cli_test(unreachable_sealed_summary --expect 3 --world ${GEN} sealed 25 4 ${WORK}/sealed-25-4.json
  -- ${PLAN} ${WORK}/sealed-25-4.json)

# --- paths, each checked by the independent validator -----------------------
foreach(env 1 2)
  foreach(preset tuned paper)
    foreach(seed RANGE 1 20)
      cli_test(path_env${env}_${preset}_seed${seed} --expect 0 --validate ${CHECK} ${SCEN}/paper-env${env}.json ${seed}
        -- ${PLAN} ${SCEN}/paper-env${env}.json --json --preset ${preset} --seed ${seed})
    endforeach()
  endforeach()
  cli_test(path_env${env}_plain_pso --expect 0 --validate ${CHECK} ${SCEN}/paper-env${env}.json 1
    -- ${PLAN} ${SCEN}/paper-env${env}.json --json --preset plain-pso)
  cli_test(deterministic_env${env} --expect 0 --repeat -- ${PLAN} ${SCEN}/paper-env${env}.json --json --seed 7)
endforeach()
cli_test(path_env2_clearance --expect 0 --validate ${CHECK} ${SCEN}/paper-env2.json 1
  -- ${PLAN} ${SCEN}/paper-env2.json --json --clearance 1)
cli_test(path_env2_more_particles --expect 0 --validate ${CHECK} ${SCEN}/paper-env2.json 3
  -- ${PLAN} ${SCEN}/paper-env2.json --json --particles 32 --waypoints 16 --max-iterations 300 --seed 3)

set(skip_no_path --skip-no-path)
if(MPSO_REQUIRE_PATH_ON_GENERATED_WORLDS)
  set(skip_no_path)
endif()
foreach(kind urban walls slabs)
  foreach(edge 25 64)
    foreach(seed 1 2 3 4)
      set(world ${WORK}/${kind}-${edge}-${seed}.json)
      cli_test(path_${kind}_${edge}_seed${seed} --expect 0 ${skip_no_path}
        --world ${GEN} ${kind} ${edge} ${seed} ${world} --validate ${CHECK} ${world} 1
        -- ${PLAN} ${world} --json)
      set_tests_properties(frontend_cli_path_${kind}_${edge}_seed${seed} PROPERTIES SKIP_RETURN_CODE 77)
    endforeach()
  endforeach()
endforeach()

# --- regression worlds (copies of ../shared/regressions/) ---------------------
# dense-city-64: the tuned preset said no_path (its route needs 14 turns, more
# than the 8 waypoints it had); a path exists (Theta* 129.536).
foreach(seed 1 2 3)
  cli_test(regression_dense_city_64_seed${seed} --expect 0 --status ok
    --validate ${CHECK} ${DATA}/regressions/dense-city-64.json ${seed}
    -- ${PLAN} ${DATA}/regressions/dense-city-64.json --json --seed ${seed})
endforeach()

# --- pictures ----------------------------------------------------------------
cli_test(svg_env2 --expect 0 --file-contains ${WORK}/env2.svg "</svg>"
  -- ${PLAN} ${SCEN}/paper-env2.json --svg ${WORK}/env2.svg)
cli_test(svg_urban64 --expect 0 --skip-no-path --world ${GEN} urban 64 4 ${WORK}/svg-urban-64.json
  --file-contains ${WORK}/urban64.svg "</svg>" -- ${PLAN} ${WORK}/svg-urban-64.json --svg ${WORK}/urban64.svg)
set_tests_properties(frontend_cli_svg_urban64 PROPERTIES SKIP_RETURN_CODE 77)
# The committed pictures (README) are what mpso-plan draws, to the byte, with
# the options they were drawn with; the last test shows the comparison can fail.
function(committed_picture name picture)
  add_test(NAME frontend_picture_${name}
    COMMAND ${CMAKE_COMMAND} -DPLAN=${PLAN} -DROOT=${PROJECT_SOURCE_DIR} -DPICTURE=${picture}
            -DOUT=${WORK}/picture-${name}.svg "-DARGS=${ARGN}" -P ${CMAKE_CURRENT_SOURCE_DIR}/committed_picture.cmake)
endfunction()
committed_picture(paper_env1 bench/scenarios/paper-env1.svg bench/scenarios/paper-env1.json)
committed_picture(paper_env2 bench/scenarios/paper-env2.svg bench/scenarios/paper-env2.json)
committed_picture(paper_env2_limits bench/scenarios/paper-env2-limits.svg
  bench/scenarios/paper-env2-framed.json --max-climb 40 --max-descent 30 --max-turn 75)
add_test(NAME frontend_picture_detects_difference
  COMMAND ${CMAKE_COMMAND} -DPLAN=${PLAN} -DROOT=${PROJECT_SOURCE_DIR} -DPICTURE=bench/scenarios/paper-env2.svg
          -DOUT=${WORK}/picture-changed.svg -DARGS=bench/scenarios/paper-env2.json -DEXPECT_DIFFERENCE=ON
          -P ${CMAKE_CURRENT_SOURCE_DIR}/committed_picture.cmake)

# --- Moving AI A1 (a missing data set fails, see MPSO_ALLOW_MISSING_MOVINGAI_DATA) ---
if(MPSO_FRONTEND_MOVINGAI_TESTS)
  set(A1 ${MPSO_FRONTEND_MOVINGAI_DIR}/A1.3dmap)
  cli_test(bad_movingai_without_scen --expect 2 --one-line-error -- ${PLAN} ${A1})
  cli_test(bad_movingai_index_past_end --expect 2 --one-line-error
    -- ${PLAN} ${A1} --scen ${A1}.3dscen --index 10000)
  # One real plan on the 896x390x255 map (static grids of 11 MB each), checked independently.
  cli_test(path_movingai_a1_row1 --expect 0 --validate ${CHECK} ${A1}:${A1}.3dscen:1 1
    -- ${PLAN} ${A1} --scen ${A1}.3dscen --index 1 --json)
endif()

# --- frames in JSON (issue 10) ----------------------------------------------
foreach(bad frame_not_object frame_unknown_key frame_missing_cell_size frame_cell_size_zero frame_cell_size_negative
            frame_cell_size_string frame_cell_size_overflow frame_origin_short frame_latitude frame_longitude
            frame_altitude_overflow frame_altitude_null)
  cli_test(bad_${bad} --expect 2 --one-line-error -- ${PLAN} ${DATA}/${bad}.json --json)
endforeach()
# Its metres: start (2,2,2) and goal (23,23,23) at 2 m per cell.
cli_test(path_with_frame --expect 0 --validate ${CHECK} ${DATA}/with_frame.json 1 --stdout-contains "46.0, 46.0, 46.0"
  -- ${PLAN} ${DATA}/with_frame.json --json)

# --- wide, flat maps: compiled capacities beyond 256^3 cells of area ---------
cli_test(path_wide_flat_512x512x20 --expect 0 --validate ${CHECK} ${DATA}/wide_flat_512x512x20.json 1
  -- ${PLAN} ${DATA}/wide_flat_512x512x20.json --json)
cli_test(capacity_wide_flat_512x512x20 --expect 0 --stdout-contains "grid capacity 512x512x64"
  -- ${PLAN} ${DATA}/wide_flat_512x512x20.json)
cli_test(path_wide_flat_1000x1000x30 --expect 0 --validate ${CHECK} ${DATA}/wide_flat_1000x1000x30.json 1
  -- ${PLAN} ${DATA}/wide_flat_1000x1000x30.json --json)

# --- OctoMap maps (issue 10) ---------------------------------------------------
# data/octomap/small.{bt,ot} are small.json as 0.5 m voxels (mpso-convert): cell
# c is the voxel centred at (c + 0.5) 0.5 m; start (1,1,1) and goal (8,6,4) are
# at (0.75,0.75,0.75) and (4.25,3.25,2.25) m. truncated.bt is small.bt without
# its last 3 bytes; empty.bt a header with no nodes.
set(OCT ${DATA}/octomap)
set(CONVERT $<TARGET_FILE:mpso-convert>)
set(SG --start 0.75,0.75,0.75 --goal 4.25,3.25,2.25)
foreach(ext bt ot)
  cli_test(path_octomap_small_${ext} --expect 0 --validate ${CHECK} ${OCT}/small.json 1
    -- ${PLAN} ${OCT}/small.${ext} ${SG} --json)
endforeach()
cli_test(octomap_summary_frame --expect 0 --stdout-contains "cell (0, 0, 0) centred at (0.25, 0.25, 0.25) m"
  -- ${PLAN} ${OCT}/small.bt ${SG})
# Unknown space: a box beyond the known voxels, the goal in the unknown part.
set(BEYOND --bbox -1,-1,-1,6,5,4 --start 0.75,0.75,0.75 --goal 5.75,4.75,3.75)
cli_test(bad_octomap_goal_in_unknown --expect 2 --one-line-error -- ${PLAN} ${OCT}/small.bt ${BEYOND})
cli_test(octomap_unknown_free --expect 0 --status ok -- ${PLAN} ${OCT}/small.bt ${BEYOND} --unknown free --json)
foreach(case
    "not_octree:${OCT}/not_octree.bt:${SG}"
    "truncated:${OCT}/truncated.bt:${SG}"
    "no_known_voxels:${OCT}/empty.bt:${SG}"
    "missing_file:${WORK}/does-not-exist.bt:${SG}"
    "start_outside:${OCT}/small.bt:--start;-0.1,0.75,0.75;--goal;4.25,3.25,2.25"
    "goal_outside:${OCT}/small.bt:--start;0.75,0.75,0.75;--goal;4.25,3.25,3.5"
    "start_in_obstacle:${OCT}/small.bt:--start;2.75,0.75,0.75;--goal;4.25,3.25,2.25"
    "without_start:${OCT}/small.bt:--goal;4.25,3.25,2.25"
    "without_goal:${OCT}/small.bt:--start;0.75,0.75,0.75"
    "start_not_three_numbers:${OCT}/small.bt:--start;0.75,0.75;--goal;4.25,3.25,2.25"
    "start_not_numbers:${OCT}/small.bt:--start;a,b,c;--goal;4.25,3.25,2.25"
    "start_nan:${OCT}/small.bt:--start;nan,0,0;--goal;4.25,3.25,2.25"
    "bbox_malformed:${OCT}/small.bt:--bbox;0,0,0,4,4;${SG}"
    "bbox_empty:${OCT}/small.bt:--bbox;0,0,0,-1,4,4;${SG}"
    "bbox_no_voxel_centre:${OCT}/small.bt:--bbox;0.3,0,0,0.7,4,4;${SG}"
    "bbox_no_known_voxel:${OCT}/small.bt:--bbox;100,100,100,101,101,101;${SG}"
    "unknown_value:${OCT}/small.bt:--unknown;maybe;${SG}"
    "octomap_option_on_json:${SCEN}/paper-env1.json:--start;1,1,1")
  string(REPLACE ":" ";" parts "${case}")
  list(POP_FRONT parts name file)
  cli_test(bad_octomap_${name} --expect 2 --one-line-error -- ${PLAN} ${file} ${parts})
endforeach()

# The bar: a generated world as an octree of 0.5 m voxels, every cell known;
# mpso-plan on the .bt with start/goal in metres; waypoints_m back in cells
# must be a valid path in the JSON world (sealed: unreachable).
foreach(kind urban walls slabs sealed)
  foreach(edge 25 64)
    foreach(seed 1 2)
      add_test(NAME frontend_octomap_bar_${kind}_${edge}_seed${seed}
        COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/octomap_bar.sh ${GEN} ${CONVERT} ${PLAN} ${CHECK} ${kind} ${edge} ${seed} ${WORK})
    endforeach()
  endforeach()
endforeach()

# The validator's --metres: waypoints_m = 1 m + 2 m per cell, and one point off by 2 m.
cli_test(validator_accepts_valid_metres --expect 0 -- ${CHECK} ${SCEN}/paper-env2.json ${DATA}/result_metres_valid.json
  --metres 2 1,1,1)
cli_test(validator_rejects_metres_off --expect 1 -- ${CHECK} ${SCEN}/paper-env2.json ${DATA}/result_metres_off.json
  --metres 2 1,1,1)

# --- mpso-convert ------------------------------------------------------------------
cli_test(convert_json_to_bt --expect 0 --file-contains ${WORK}/small-conv.bt "# Octomap OcTree binary file"
  -- ${CONVERT} ${OCT}/small.json -o ${WORK}/small-conv.bt --resolution 0.5)
cli_test(convert_bt_to_json --expect 0 --file-contains ${WORK}/small-back.json "\"frame\": {\"cell_size\": 0.5}"
  -- ${CONVERT} ${OCT}/small.bt ${SG} -o ${WORK}/small-back.json)
cli_test(convert_ot_to_json --expect 0 --file-contains ${WORK}/small-back-ot.json "\"goal\": [8, 6, 4]"
  -- ${CONVERT} ${OCT}/small.ot ${SG} -o ${WORK}/small-back-ot.json)
cli_test(convert_json_to_json --expect 0 --file-contains ${WORK}/env2-copy.json "\"name\": \"paper-env2\""
  -- ${CONVERT} ${SCEN}/paper-env2.json -o ${WORK}/env2-copy.json)
cli_test(convert_frame_kept --expect 0 --file-contains ${WORK}/with-frame-copy.json "\"geodetic_origin\": [47.397742, 8.545594, 488.0]"
  -- ${CONVERT} ${DATA}/with_frame.json -o ${WORK}/with-frame-copy.json)
cli_test(convert_frame_cell_size_is_the_default_resolution --expect 0
  --file-contains ${WORK}/with-frame.bt "res 2" -- ${CONVERT} ${DATA}/with_frame.json -o ${WORK}/with-frame.bt)
cli_test(bad_convert_no_output --expect 2 --one-line-error -- ${CONVERT} ${OCT}/small.json)
cli_test(bad_convert_output_kind --expect 2 --one-line-error --no-file ${WORK}/small.txt
  -- ${CONVERT} ${OCT}/small.json -o ${WORK}/small.txt)
cli_test(bad_convert_no_resolution --expect 2 --one-line-error --no-file ${WORK}/small-nores.bt
  -- ${CONVERT} ${OCT}/small.json -o ${WORK}/small-nores.bt)
cli_test(bad_convert_resolution_zero --expect 2 --one-line-error -- ${CONVERT} ${OCT}/small.json -o ${WORK}/x.bt --resolution 0)
cli_test(bad_convert_resolution_for_json --expect 2 --one-line-error
  -- ${CONVERT} ${OCT}/small.json -o ${WORK}/x.json --resolution 0.5)
cli_test(bad_convert_octomap_to_json_without_start --expect 2 --one-line-error --no-file ${WORK}/nostart.json
  -- ${CONVERT} ${OCT}/small.bt -o ${WORK}/nostart.json)
cli_test(bad_convert_unwritable --expect 1 --one-line-error -- ${CONVERT} ${OCT}/small.json -o ${WORK}/no/such/dir/x.json)
# A failed conversion leaves an existing output as it was.
cli_test(bad_convert_keeps_old_output --expect 2 --one-line-error --keep-file ${WORK}/kept.json "old contents"
  -- ${CONVERT} ${OCT}/truncated.bt ${SG} -o ${WORK}/kept.json)
cli_test(convert_help --expect 0 --stdout-contains "Usage: mpso-convert" -- ${CONVERT} --help)
if(MPSO_FRONTEND_MOVINGAI_TESTS)
  cli_test(convert_movingai_to_json --expect 0 --file-contains ${WORK}/a1-row1.json "\"name\": \"A1.3dmap#1\""
    -- ${CONVERT} ${A1} --scen ${A1}.3dscen --index 1 -o ${WORK}/a1-row1.json)
endif()

# --- mpso-worldgen ------------------------------------------------------------
cli_test(worldgen_slabs_to_file --expect 0 --file-contains ${WORK}/slabs-gen.json "\"name\": \"slabs-25-s3\""
  -- ${GEN} slabs 25 3 ${WORK}/slabs-gen.json)
cli_test(bad_worldgen_family --expect 2 -- ${GEN} forest 25 3)

# --- the validator itself must reject what is wrong --------------------------
set(ENV2 ${SCEN}/paper-env2.json)
cli_test(validator_accepts_valid_path --expect 0 -- ${CHECK} ${ENV2} ${DATA}/result_valid_over.json)
foreach(bad blocked wrong_start wrong_length leaves_grid)
  cli_test(validator_rejects_${bad} --expect 1 -- ${CHECK} ${ENV2} ${DATA}/result_${bad}.json)
endforeach()

# --- metres, geodesy and mission files (issue 10) ---------------------------
add_executable(mpso_mission_tests test_main.cpp test_geodesy.cpp test_mission.cpp test_mission_strict.cpp)
target_include_directories(mpso_mission_tests PRIVATE ${PROJECT_SOURCE_DIR}/host_tests)  # support/
target_link_libraries(mpso_mission_tests PRIVATE
  mpso::host_mission GeographicLib::GeographicLib mpso::warnings doctest::doctest)
target_compile_definitions(mpso_mission_tests PRIVATE MPSO_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/bench/scenarios")
add_test(NAME frontend_mission_tests COMMAND mpso_mission_tests)
set_tests_properties(frontend_mission_tests PROPERTIES LABELS unit)
# Do mission files fly a result's path? For CLI tests of --qgc-plan / --wpl:
#   mpso-mission-check RESULT.json --scenario S.json MISSION.plan MISSION.waypoints
add_executable(mpso-mission-check check_mission.cpp)
target_link_libraries(mpso-mission-check PRIVATE mpso::host_mission mpso::warnings)
target_sources(mpso_frontend_tests PRIVATE test_svg.cpp)

# --- flight limits (issues 10 and 17) ----------------------------------------
# The bar: 64^3 cities, floating-slab fields and walls with windows, 40/30/75
# degrees, all 10 worlds solved (with the flight-limit lattice; before it 8
# of 10 cities and slab fields, and 3 of 50 walls worlds), every returned
# path within the limits.
foreach(kind urban slabs walls)
  add_test(NAME frontend_flight_limits_bar_${kind}_64
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/flight_limits_bar.sh ${GEN} ${PLAN} ${CHECK} ${kind} 64 10 ${WORK})
endforeach()
# The flyable bar (issue 17): mpso-plan against the exhaustive lattice
# search of check_flyable (support/flyable_reference.hpp, no core code) on
# the walls regression world, the dense city and generated worlds of three
# families at 25^3 (a 64^3 walls world takes the reference about 3 s).
add_executable(check_flyable check_flyable.cpp)
target_include_directories(check_flyable PRIVATE ${PROJECT_SOURCE_DIR}/host_tests)
target_link_libraries(check_flyable PRIVATE nlohmann_json::nlohmann_json)
set(FLYABLE_WORLDS ${DATA}/regressions/walls-flyable-64.json ${DATA}/regressions/dense-city-64.json)
foreach(kind walls urban slabs)
  foreach(seed 31 32 33 34 35)
    set(world ${WORK}/flyable-${kind}-25-${seed}.json)
    add_custom_command(OUTPUT ${world} COMMAND mpso-worldgen ${kind} 25 ${seed} ${world} DEPENDS mpso-worldgen VERBATIM)
    list(APPEND FLYABLE_WORLDS ${world})
  endforeach()
endforeach()
add_custom_target(flyable_worlds ALL DEPENDS ${FLYABLE_WORLDS})
foreach(seed 1 2)
  add_test(NAME frontend_flyable_bar_seed${seed}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/flyable_bar.sh ${PLAN} ${CHECK} $<TARGET_FILE:check_flyable> 40,30,75
            ${seed} ${WORK} ${FLYABLE_WORLDS})
endforeach()
# The fixed-wing turn radius (issue 17): paper-env2 with a radius of 3 cells
# (and in metres with the frame: 6 m at 2 m a cell), the path checked by the
# validator's own double tan; the options' bad input.
add_test(NAME frontend_turn_radius_cells
  COMMAND bash -c "\"$0\" \"$1\" --min-turn-radius 3 --max-climb 40 --json > \"$2\" && \"$3\" \"$1\" \"$2\" --limits 40,0,0 --radius 3"
          ${PLAN} ${SCEN}/paper-env2.json ${WORK}/radius-cells.json ${CHECK})
add_test(NAME frontend_turn_radius_metres
  COMMAND bash -c "\"$0\" \"$1\" --min-turn-radius-m 6 --json > \"$2\" && grep -q '\"min_turn_radius\": 3' \"$2\" && \"$3\" \"$1\" \"$2\" --radius 3"
          ${PLAN} ${SCEN}/paper-env2-framed.json ${WORK}/radius-metres.json ${CHECK})
cli_test(turn_radius_negative --expect 2 -- ${PLAN} ${SCEN}/paper-env2.json --min-turn-radius -1)
cli_test(turn_radius_nan --expect 2 -- ${PLAN} ${SCEN}/paper-env2.json --min-turn-radius nan)
cli_test(turn_radius_metres_without_frame --expect 2 -- ${PLAN} ${SCEN}/paper-env2.json --min-turn-radius-m 6)
cli_test(turn_radius_both_units --expect 2 -- ${PLAN} ${SCEN}/paper-env2-framed.json --min-turn-radius 3 --min-turn-radius-m 6)
# A goal at the top of a one-cell shaft: only a vertical climb reaches it.
cli_test(not_flyable_shaft --expect 3 --status not_flyable -- ${PLAN} ${DATA}/shaft.json --json --max-climb 40)
cli_test(path_shaft_without_limits --expect 0 --validate ${CHECK} ${DATA}/shaft.json 1 -- ${PLAN} ${DATA}/shaft.json --json)
cli_test(limits_summary --expect 0 --stdout-contains "limits      climb 40 deg, descent 30 deg, turn 75 deg"
  -- ${PLAN} ${SCEN}/paper-env2.json --max-climb 40 --max-descent 30 --max-turn 75)
cli_test(bad_max_climb_over_90 --expect 2 --one-line-error -- ${PLAN} ${ENV1} --max-climb 91)
cli_test(bad_max_turn_not_a_number --expect 2 --one-line-error -- ${PLAN} ${ENV1} --max-turn abc)
cli_test(bad_max_descent_negative --expect 2 --one-line-error -- ${PLAN} ${ENV1} --max-descent -5)

# --- clearance in metres, from obstacles, the ground and the faces ----------
set(FRAMED ${SCEN}/paper-env2-framed.json)
foreach(seed 1 2)
  # 1.5 m at 2 m per cell: 1 cell; the validator grows the world the same way itself.
  add_test(NAME frontend_cli_path_clearance_m_seed${seed}
    COMMAND bash -c "$<TARGET_FILE:mpso-plan> ${FRAMED} --json --clearance-m 1.5 --seed ${seed} > ${WORK}/clear-m-${seed}.json && $<TARGET_FILE:validate_result> ${FRAMED} ${WORK}/clear-m-${seed}.json --clearance 1")
endforeach()
add_test(NAME frontend_cli_clearance_check_can_fail
  COMMAND bash -c "$<TARGET_FILE:mpso-plan> ${FRAMED} --json > ${WORK}/clear-none.json && ! $<TARGET_FILE:validate_result> ${FRAMED} ${WORK}/clear-none.json --clearance 1")
cli_test(path_clearance_obstacles_only --expect 0 -- ${PLAN} ${FRAMED} --clearance-m 1.5 --clearance-from obstacles)
cli_test(bad_clearance_m_without_frame --expect 2 --one-line-error -- ${PLAN} ${ENV1} --clearance-m 3)
cli_test(bad_clearance_from --expect 2 --one-line-error -- ${PLAN} ${FRAMED} --clearance-m 3 --clearance-from roof)
cli_test(bad_clearance_both_units --expect 2 --one-line-error -- ${PLAN} ${FRAMED} --clearance 1 --clearance-m 3)

# --- missions out -------------------------------------------------------------
# The bar: paper-env2 with the issue's frame, both files, both altitude modes.
foreach(seed 1 2 3)
  add_test(NAME frontend_mission_bar_amsl_seed${seed}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mission_bar.sh ${PLAN} $<TARGET_FILE:mpso-mission-check> ${FRAMED} ${WORK}
            mission-amsl-${seed} --seed ${seed})
endforeach()
add_test(NAME frontend_mission_bar_relative_takeoff_land
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mission_bar.sh ${PLAN} $<TARGET_FILE:mpso-mission-check> ${FRAMED} ${WORK}
          mission-rel --mission-altitude relative --takeoff --land --max-climb 40 --max-descent 30 --max-turn 75)
cli_test(bad_qgc_plan_without_frame --expect 2 --one-line-error --no-file ${WORK}/noframe.plan
  -- ${PLAN} ${ENV1} --qgc-plan ${WORK}/noframe.plan)
cli_test(bad_wpl_without_geodetic_origin --expect 2 --one-line-error --no-file ${WORK}/noorigin.waypoints
  -- ${PLAN} ${DATA}/with_frame_no_origin.json --wpl ${WORK}/noorigin.waypoints)
cli_test(bad_takeoff_without_mission --expect 2 --one-line-error -- ${PLAN} ${FRAMED} --takeoff)
# An unwritable second file: neither the plan nor the SVG is written.
cli_test(bad_mission_unwritable_leaves_nothing --expect 1 --one-line-error --no-file ${WORK}/partial.plan
  -- ${PLAN} ${FRAMED} --qgc-plan ${WORK}/partial.plan --wpl ${WORK}/no/such/dir/x.waypoints)
cli_test(no_mission_without_path --expect 3 --no-file ${WORK}/unflyable.plan
  -- ${PLAN} ${FRAMED} --max-climb 5 --qgc-plan ${WORK}/unflyable.plan)

# --- command lines on CLI11, standard input, the result's keys (issue 11) ----
cli_test(help_shows_defaults --expect 0 --stdout-contains "--seed S=1" -- ${PLAN} --help)
cli_test(help_lists_presets --expect 0 --stdout-contains "paper, tuned, plain-pso" -- ${PLAN} --help)
cli_test(version --expect 0 --stdout-contains "mpso-plan ${PROJECT_VERSION}" -- ${PLAN} --version)
cli_test(convert_version --expect 0 --stdout-contains "mpso-convert ${PROJECT_VERSION}" -- ${CONVERT} --version)
cli_test(worldgen_version --expect 0 --stdout-contains "mpso-worldgen ${PROJECT_VERSION}" -- ${GEN} --version)
cli_test(worldgen_help --expect 0 --stdout-contains "Usage: mpso-worldgen" -- ${GEN} --help)
cli_test(bad_worldgen_family_named --expect 2 --one-line-error --stderr-contains "(urban, walls, sealed, slabs)"
  -- ${GEN} forest 25 3)
cli_test(bad_worldgen_edge_not_numeric --expect 2 --one-line-error -- ${GEN} urban 2x 3)
cli_test(bad_worldgen_missing_seed --expect 2 --one-line-error -- ${GEN} urban 25)
# CLI11 alone would read "010" as octal 8 and take "0x10", "nan" and "inf".
cli_test(seed_leading_zero_is_decimal --expect 0 --stdout-contains "\"seed\": 10," -- ${PLAN} ${ENV1} --json --seed 010)
cli_test(seed_inline_value --expect 0 --stdout-contains "\"seed\": 5," -- ${PLAN} ${ENV1} --json --seed=5)
cli_test(bad_seed_hex --expect 2 --one-line-error -- ${PLAN} ${ENV1} --seed 0x10)
cli_test(bad_seed_trailing --expect 2 --one-line-error -- ${PLAN} ${ENV1} --seed 12x)
cli_test(bad_max_climb_nan --expect 2 --one-line-error -- ${PLAN} ${ENV1} --max-climb nan)
cli_test(bad_max_turn_inf --expect 2 --one-line-error -- ${PLAN} ${ENV1} --max-turn inf)
cli_test(bad_max_climb_hex_float --expect 2 --one-line-error -- ${PLAN} ${ENV1} --max-climb 0x1p3)
cli_test(bad_flag_with_value --expect 2 --one-line-error -- ${PLAN} ${ENV1} --json=1)
cli_test(bad_option_twice --expect 2 --one-line-error -- ${PLAN} ${ENV1} --seed 1 --seed 2)
cli_test(bad_unknown_short_option --expect 2 --one-line-error --stderr-contains "unknown option -x" -- ${PLAN} ${ENV1} -x)
cli_test(bad_convert_unknown_option --expect 2 --one-line-error -- ${CONVERT} ${OCT}/small.json -o ${WORK}/u.json --bogus)
cli_test(bad_convert_resolution_nan --expect 2 --one-line-error -- ${CONVERT} ${OCT}/small.json -o ${WORK}/n.bt --resolution nan)
# "-" is standard input: a JSON scenario, at most 256 MiB.
cli_test(path_from_stdin --expect 0 --stdin ${SCEN}/paper-env2.json --validate ${CHECK} ${SCEN}/paper-env2.json 1
  -- ${PLAN} - --json)
cli_test(bad_stdin_malformed --expect 2 --one-line-error --stdin ${DATA}/malformed.json
  --stderr-contains "mpso-plan: standard input: malformed JSON" -- ${PLAN} - --json)
cli_test(bad_stdin_empty --expect 2 --one-line-error -- ${PLAN} -)
cli_test(bad_stdin_over_256_mib --expect 2 --one-line-error --stderr-contains "more than 256 MiB"
  -- bash -c "head -c 268435457 /dev/zero | \"$0\" - --json" ${PLAN})
cli_test(convert_from_stdin --expect 0 --stdin ${SCEN}/paper-env2.json
  --file-contains ${WORK}/env2-stdin.json "\"name\": \"paper-env2\"" -- ${CONVERT} - -o ${WORK}/env2-stdin.json)
cli_test(result_echoes_the_run --expect 3
  --stdout-contains "\"grid\": [25, 25, 25], \"limits\": {\"max_climb_deg\": 40, \"max_descent_deg\": null, \"max_turn_deg\": null, \"min_turn_radius\": null}, \"tightest_turn_radius\": null"
  -- ${PLAN} ${DATA}/shaft.json --json --max-climb 40)

# Replanning (issue 18): paper-env2 with two events (a box across the path at
# 30 %, one far from it at 50 %), every replan judged by the validator on its
# own grid as the events edit it; the SVG draws them; bad event files exit 2
# with one line; a vehicle buried by its event's box gets start_blocked (exit 3).
set(EVENTS ${CMAKE_CURRENT_SOURCE_DIR}/events)
add_test(NAME frontend_replan_events
  COMMAND bash -c "\"$0\" \"$1\" --events \"$2\" --json > \"$3\" && \"$4\" \"$1\" \"$3\" --events \"$2\" && grep -Eq '\"kind\": \"(repaired|rerouted)\"' \"$3\" && grep -q '\"kind\": \"kept\"' \"$3\""
          ${PLAN} ${SCEN}/paper-env2.json ${EVENTS}/paper-env2.json ${WORK}/replan-events.json ${CHECK})
cli_test(replan_events_svg --expect 0 -- ${PLAN} ${SCEN}/paper-env2.json --events ${EVENTS}/paper-env2.json
         --svg ${WORK}/replan-events.svg)
add_test(NAME frontend_replan_events_svg_draws
  COMMAND bash -c "\"$0\" \"$1\" --events \"$2\" --svg \"$3\" > /dev/null && grep -q 'class=\"replan\"' \"$3\" && grep -q 'class=\"flown\"' \"$3\""
          ${PLAN} ${SCEN}/paper-env2.json ${EVENTS}/paper-env2.json ${WORK}/replan-events-draws.svg)
foreach(bad bad_at bad_box bad_key malformed)
  cli_test(replan_events_${bad} --expect 2 --one-line-error -- ${PLAN} ${SCEN}/paper-env2.json --events ${EVENTS}/${bad}.json)
endforeach()
cli_test(replan_events_missing_file --expect 2 --one-line-error -- ${PLAN} ${SCEN}/paper-env2.json --events ${WORK}/no-such-events.json)
cli_test(replan_events_vehicle_buried --expect 3 --stdout-contains "start_blocked"
         -- ${PLAN} ${SCEN}/paper-env2.json --events ${EVENTS}/start_buried.json --json)

# --- JSON Schema files (port/host/schema/), checked with python3-jsonschema --
# Debian's python3 first: python3-jsonschema is installed for it.
find_program(MPSO_SCHEMA_PYTHON NAMES python3 HINTS /usr/bin DOC "python3 with jsonschema (Debian python3-jsonschema)")
set(SCHEMAS ${PROJECT_SOURCE_DIR}/port/host/schema)
set(SCHEMA_CHECK ${MPSO_SCHEMA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_schema.py)
# Every committed scenario: the schema and the strict reader (through
# mpso-convert) must agree on it, but for what the schema cannot state.
file(GLOB schema_scenarios CONFIGURE_DEPENDS ${SCEN}/*.json ${DATA}/*.json ${DATA}/*/*.json)
list(FILTER schema_scenarios EXCLUDE REGEX "/result_[^/]*\\.json$")
add_test(NAME schema_scenarios
  COMMAND ${SCHEMA_CHECK} scenarios ${SCHEMAS}/scenario.schema.json ${CONVERT} ${WORK}
          --reader-only malformed.json,duplicate_key.json,box_out_of_range.json,start_outside.json,goal_outside.json,frame_cell_size_overflow.json,frame_altitude_overflow.json
          -- ${schema_scenarios})
set(RESULT_SCHEMA ${SCHEMAS}/result.schema.json)
# Real outputs of every kind; the first two also with each broken variant, which must fail.
add_test(NAME schema_result_ok COMMAND ${SCHEMA_CHECK} results ${RESULT_SCHEMA} --status ok --broken
  -- ${PLAN} ${SCEN}/paper-env2.json --json)
add_test(NAME schema_result_unreachable COMMAND ${SCHEMA_CHECK} results ${RESULT_SCHEMA} --status unreachable --broken
  -- bash -c "\"$0\" sealed 25 5 \"$1\" && \"$2\" \"$1\" --json" ${GEN} ${WORK}/schema-sealed-25.json ${PLAN})
add_test(NAME schema_result_unreachable_plain_pso COMMAND ${SCHEMA_CHECK} results ${RESULT_SCHEMA} --status unreachable
  -- bash -c "\"$0\" sealed 25 6 \"$1\" && \"$2\" \"$1\" --json --preset plain-pso" ${GEN} ${WORK}/schema-sealed-25-6.json ${PLAN})
add_test(NAME schema_result_replans COMMAND ${SCHEMA_CHECK} results ${RESULT_SCHEMA} --status ok
  -- ${PLAN} ${SCEN}/paper-env2.json --events ${CMAKE_CURRENT_SOURCE_DIR}/events/paper-env2.json --json)
add_test(NAME schema_result_not_flyable COMMAND ${SCHEMA_CHECK} results ${RESULT_SCHEMA} --status not_flyable
  -- ${PLAN} ${DATA}/shaft.json --json --max-climb 40)
add_test(NAME schema_result_frame_geodetic COMMAND ${SCHEMA_CHECK} results ${RESULT_SCHEMA} --status ok
  -- ${PLAN} ${SCEN}/paper-env2-framed.json --json --max-climb 40 --max-descent 30 --max-turn 75)
add_test(NAME schema_result_frame_metres COMMAND ${SCHEMA_CHECK} results ${RESULT_SCHEMA} --status ok
  -- ${PLAN} ${DATA}/with_frame_no_origin.json --json --preset paper)
add_test(NAME schema_result_octomap COMMAND ${SCHEMA_CHECK} results ${RESULT_SCHEMA} --status ok
  -- ${PLAN} ${OCT}/small.bt ${SG} --json)
file(GLOB schema_result_files CONFIGURE_DEPENDS ${DATA}/result_*.json)
add_test(NAME schema_result_validator_data COMMAND ${SCHEMA_CHECK} files ${RESULT_SCHEMA} -- ${schema_result_files})

# --- issue 12: hostile input and failing outputs ------------------------------
include(${CMAKE_CURRENT_SOURCE_DIR}/hostile_input.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/hostile_output.cmake)
