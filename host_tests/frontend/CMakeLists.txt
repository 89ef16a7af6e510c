# Front end tests: the scenario/result I/O and world generator (doctest), and
# mpso-plan's command line end to end, every path checked by an independent
# validator (host_tests/support/path_validator.hpp, exact rational arithmetic).
find_package(doctest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
set(MPSO_FRONTEND_MOVINGAI_DIR "${PROJECT_SOURCE_DIR}/../shared/data/movingai" CACHE PATH
    "Moving AI A1 map and scenarios for the front end tests (skipped when absent)")
# Issue 2 requires a path on generated worlds too. OFF turns "no_path" there
# into a skipped test (exit 77) while a planner change is being worked on;
# an invalid path fails either way, and paper environments always need a path.
option(MPSO_REQUIRE_PATH_ON_GENERATED_WORLDS "Fail, not skip, when mpso-plan finds no path on a generated world" ON)

add_executable(mpso_frontend_tests
  test_main.cpp test_scenario_parser.cpp test_result_json.cpp test_paper_env_files.cpp test_worldgen.cpp
  test_movingai.cpp)
target_link_libraries(mpso_frontend_tests PRIVATE mpso::host_io mpso::worldgen mpso::warnings doctest::doctest)
target_compile_definitions(mpso_frontend_tests PRIVATE
  MPSO_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/bench/scenarios" MPSO_MOVINGAI_DIR="${MPSO_FRONTEND_MOVINGAI_DIR}")
add_test(NAME frontend_unit_tests COMMAND mpso_frontend_tests)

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
cli_test(bad_svg_unwritable --expect 2 --one-line-error -- ${PLAN} ${ENV1} --svg ${WORK}/no/such/dir/x.svg)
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
foreach(kind urban walls)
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

# --- Moving AI A1 (only where the data set is) -------------------------------
if(EXISTS ${MPSO_FRONTEND_MOVINGAI_DIR}/A1.3dmap)
  set(A1 ${MPSO_FRONTEND_MOVINGAI_DIR}/A1.3dmap)
  cli_test(bad_movingai_without_scen --expect 2 --one-line-error -- ${PLAN} ${A1})
  cli_test(bad_movingai_index_past_end --expect 2 --one-line-error
    -- ${PLAN} ${A1} --scen ${A1}.3dscen --index 10000)
  # One real plan on the 896x390x255 map (static grids of 11 MB each), checked independently.
  cli_test(path_movingai_a1_row1 --expect 0 --validate ${CHECK} ${A1}:${A1}.3dscen:1 1
    -- ${PLAN} ${A1} --scen ${A1}.3dscen --index 1 --json)
endif()

# --- the validator itself must reject what is wrong --------------------------
set(ENV2 ${SCEN}/paper-env2.json)
cli_test(validator_accepts_valid_path --expect 0 -- ${CHECK} ${ENV2} ${DATA}/result_valid_over.json)
foreach(bad blocked wrong_start wrong_length leaves_grid)
  cli_test(validator_rejects_${bad} --expect 1 -- ${CHECK} ${ENV2} ${DATA}/result_${bad}.json)
endforeach()
