# A committed picture is what mpso-plan draws today, to the byte (issue 20):
# renders -DARGS (a list: the scenario and its options, paths relative to the
# repository's root -DROOT) with -DPLAN into -DOUT and compares its SHA-256
# with the committed -DPICTURE. A change to the SVG code that moves one byte,
# or a planner change that moves the path, fails here until the picture is
# redrawn with the command in the message.
# -DEXPECT_DIFFERENCE=ON is the comparison's own negative test: the first
# byte of the rendering is changed, and the picture must then differ.
foreach(var PLAN ROOT PICTURE OUT ARGS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "committed_picture.cmake needs -D${var}")
  endif()
endforeach()
set(picture_path "${ROOT}/${PICTURE}")
if(NOT EXISTS "${picture_path}")
  message(FATAL_ERROR "the committed picture ${PICTURE} does not exist")
endif()
file(REMOVE "${OUT}")
execute_process(COMMAND "${PLAN}" ${ARGS} --svg "${OUT}" WORKING_DIRECTORY "${ROOT}"
                OUTPUT_QUIET ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}")
  message(FATAL_ERROR "mpso-plan ${ARGS} --svg ${OUT} failed (${rc}): ${err}")
endif()
if(EXPECT_DIFFERENCE)
  file(READ "${OUT}" drawn)
  string(SUBSTRING "${drawn}" 1 -1 rest)
  file(WRITE "${OUT}" "X${rest}")
endif()
file(SHA256 "${picture_path}" want)
file(SHA256 "${OUT}" got)
file(SIZE "${picture_path}" want_size)
file(SIZE "${OUT}" got_size)
if(EXPECT_DIFFERENCE)
  if(got STREQUAL want)
    message(FATAL_ERROR "a rendering with a changed byte still matched ${PICTURE}")
  endif()
  message(STATUS "difference detected as expected: ${got} against ${want}")
  return()
endif()
if(NOT got STREQUAL want)
  string(REPLACE ";" " " shown "${ARGS}")
  message(FATAL_ERROR "mpso-plan draws ${PICTURE} differently:\n"
          "  committed ${want} (${want_size} bytes)\n  drawn     ${got} (${got_size} bytes), in ${OUT}\n"
          "If the change is intended, redraw the picture from the repository's root with\n"
          "  build/host/port/host/mpso-plan ${shown} --svg ${PICTURE}\n"
          "and say in the commit why it changed (the README shows it).")
endif()
message(STATUS "${PICTURE} is what mpso-plan draws: ${got} (${got_size} bytes)")
