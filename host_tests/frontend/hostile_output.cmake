# Outputs under failure (issue 12): failed writes, option values, control
# characters, allocation failures, atomic files under kill -9. Included by
# CMakeLists.txt (its variables: RUN, DATA, SCEN, PLAN, GEN, CHECK, WORK; cli_test()).
# Exit statuses of every tool: 1 an output could not be written, 2 bad input
# (or not enough memory for it), mpso-plan's 3 no path.
set(CONVERT $<TARGET_FILE:mpso-convert>)
set(ENV1 ${SCEN}/paper-env1.json)

# --- a failed write to standard output exits 1 with one line, in every mode ---
set(full_cannot --expect 1 --one-line-error --stderr-contains "cannot write to standard output")
cli_test(full_plan_summary ${full_cannot} -- bash -c "\"$0\" \"$1\" > /dev/full" ${PLAN} ${ENV1})
cli_test(full_plan_json ${full_cannot} -- bash -c "\"$0\" \"$1\" --json > /dev/full" ${PLAN} ${ENV1})
cli_test(full_plan_no_path ${full_cannot} --world ${GEN} sealed 25 3 ${WORK}/full-sealed.json
  -- bash -c "\"$0\" \"$1\" > /dev/full" ${PLAN} ${WORK}/full-sealed.json)
cli_test(full_plan_help ${full_cannot} -- bash -c "\"$0\" --help > /dev/full" ${PLAN})
cli_test(full_plan_version ${full_cannot} -- bash -c "\"$0\" --version > /dev/full" ${PLAN})
cli_test(full_convert_help ${full_cannot} -- bash -c "\"$0\" --help > /dev/full" ${CONVERT})
cli_test(full_worldgen_stdout ${full_cannot} -- bash -c "\"$0\" urban 25 1 > /dev/full" ${GEN})
cli_test(full_worldgen_dash ${full_cannot} -- bash -c "\"$0\" urban 25 1 - > /dev/full" ${GEN})
cli_test(full_worldgen_help ${full_cannot} -- bash -c "\"$0\" --help > /dev/full" ${GEN})
# A file that cannot be written is the same status, and nothing else is written.
cli_test(unwritable_plan_svg --expect 1 --one-line-error -- ${PLAN} ${ENV1} --svg ${WORK}/no/such/dir/u.svg)
cli_test(unwritable_plan_json_mode --expect 1 --one-line-error -- ${PLAN} ${ENV1} --json --svg ${WORK}/no/such/dir/u.svg)
cli_test(unwritable_convert --expect 1 --one-line-error -- ${CONVERT} ${ENV1} -o ${WORK}/no/such/dir/u.json)
cli_test(unwritable_worldgen --expect 1 --one-line-error -- ${GEN} urban 25 1 ${WORK}/no/such/dir/u.json)
cli_test(help_exit_status_plan --expect 0 --stdout-contains "1 an output could not be written" -- ${PLAN} --help)
cli_test(help_exit_status_convert --expect 0 --stdout-contains "1 the output could not be written" -- ${CONVERT} --help)
cli_test(help_exit_status_worldgen --expect 0 --stdout-contains "1 the output (OUT.json or standard output)" -- ${GEN} --help)

# --- an option never takes the next option as its value (exit 2, one line) ----
cli_test(optval_svg_json --expect 2 --one-line-error --no-file ./--json
  --stderr-contains "--svg needs a value, not the option \"--json\"" -- ${PLAN} ${ENV1} --svg --json)
cli_test(optval_qgc_plan_wpl --expect 2 --one-line-error --no-file ./--wpl
  -- ${PLAN} ${SCEN}/paper-env2-framed.json --qgc-plan --wpl ${WORK}/optval.waypoints)
cli_test(optval_wpl_short --expect 2 --one-line-error --no-file ./-h -- ${PLAN} ${SCEN}/paper-env2-framed.json --wpl -h)
cli_test(optval_svg_inline --expect 2 --one-line-error --no-file ./-x.svg -- ${PLAN} ${ENV1} --svg=-x.svg)
cli_test(optval_svg_dash --expect 2 --one-line-error --no-file ./- -- ${PLAN} ${ENV1} --svg -)
cli_test(optval_scen_index --expect 2 --one-line-error -- ${PLAN} ${ENV1} --scen --index 3)
cli_test(optval_preset_json --expect 2 --one-line-error -- ${PLAN} ${ENV1} --preset --json)
cli_test(optval_seed_svg --expect 2 --one-line-error --no-file x.svg -- ${PLAN} ${ENV1} --seed --svg x.svg)
cli_test(optval_mission_altitude --expect 2 --one-line-error
  -- ${PLAN} ${SCEN}/paper-env2-framed.json --wpl ${WORK}/optval2.waypoints --mission-altitude --takeoff)
cli_test(optval_clearance_from --expect 2 --one-line-error -- ${PLAN} ${ENV1} --clearance-from --json)
cli_test(optval_convert_output --expect 2 --one-line-error --no-file ./--resolution
  -- ${CONVERT} ${ENV1} -o --resolution 0.5)
cli_test(optval_convert_output_dash_name --expect 2 --one-line-error --no-file ./-x.json -- ${CONVERT} ${ENV1} -o -x.json)
cli_test(optval_convert_resolution --expect 2 --one-line-error -- ${CONVERT} ${ENV1} -o ${WORK}/optval.bt --resolution --help)
cli_test(optval_worldgen_out --expect 2 --one-line-error --no-file ./-x.json -- ${GEN} urban 25 1 -x.json)
# Negative numbers and "-" (standard input) are still values.
cli_test(optval_negative_numbers --expect 0 --status ok
  -- ${PLAN} ${DATA}/octomap/small.bt --bbox -1,-1,-1,6,5,4 --start 0.75,0.75,0.75 --goal 5.75,4.75,3.75 --unknown free --json)
cli_test(optval_negative_start_is_a_value --expect 2 --one-line-error --stderr-contains "outside"
  -- ${PLAN} ${DATA}/octomap/small.bt --start -0.1,0.75,0.75 --goal 4.25,3.25,2.25)
cli_test(optval_negative_seed_is_a_value --expect 2 --one-line-error --stderr-contains "is not an integer"
  -- ${PLAN} ${ENV1} --seed -1)
cli_test(optval_stdin_dash --expect 0 --stdin ${ENV1} --status ok -- ${PLAN} --seed 3 - --json)

# --- control characters: SVG, summary, JSON, every error line -----------------
add_test(NAME frontend_output_control_characters
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ctrl_chars.sh ${PLAN} ${CONVERT} ${GEN} ${WORK})

# --- allocation failures: exit 2 with one line, never an abort ----------------
# Not in sanitized builds: their shadow memory fits no address-space limit.
if(NOT MPSO_SANITIZED)
  add_test(NAME frontend_output_out_of_memory
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/oom_sweep.sh ${PLAN} ${WORK})
endif()

# --- kill -9 at random moments: every output absent or complete ---------------
add_test(NAME frontend_output_kill_9
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_outputs.sh ${GEN} ${PLAN} ${WORK} 25)
