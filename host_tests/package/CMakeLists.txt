# The package (label package; host builds with MPSO_INSTALL): this build
# installed into a prefix, a separate project (consumer/) built and run against
# it with find_package(mpso 0.4 REQUIRED) and against this build tree, a
# version it must refuse, the installed mpso-plan run from the prefix, and the
# same consumer using add_subdirectory() of the repository (none of our tests
# or tools) and of core/ alone (Eigen found by core/ itself).
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(consumer_build_type ${CMAKE_BUILD_TYPE})
if(NOT consumer_build_type)
  set(consumer_build_type Release)
endif()
set(prefix ${work}/prefix)
set(consumer
  -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  "-DGENERATOR=${CMAKE_GENERATOR}" -DC_COMPILER=${CMAKE_C_COMPILER} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
  -DBUILD_TYPE=${consumer_build_type}
  "-DC_FLAGS=${CMAKE_C_FLAGS}" "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}")
set(run -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set(tools OFF)
if(TARGET mpso-plan AND MPSO_BUILD_TOOLS)
  set(tools ON)
endif()

add_test(NAME package_install
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${prefix} -DCONFIG=$<CONFIG>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_prefix.cmake)
set_tests_properties(package_install PROPERTIES FIXTURES_SETUP mpso_prefix)

add_test(NAME package_find_package_prefix
  COMMAND ${CMAKE_COMMAND} ${consumer} -DMODE=package -DPREFIX=${prefix} -DTOOLS=${tools}
          -DBINARY=${work}/consumer-prefix ${run})
set_tests_properties(package_find_package_prefix PROPERTIES FIXTURES_REQUIRED mpso_prefix)
add_test(NAME package_find_package_build_tree
  COMMAND ${CMAKE_COMMAND} ${consumer} -DMODE=package -DMPSO_DIR=${PROJECT_BINARY_DIR} -DTOOLS=${tools}
          -DBINARY=${work}/consumer-build-tree ${run})
# 0.x: a minor version is a new API (SameMinorVersion), so 0.5 and 0.3 are refused.
foreach(request 0.5 0.3)
  string(REPLACE "." "_" r ${request})
  add_test(NAME package_refuses_version_${r}
    COMMAND ${CMAKE_COMMAND} ${consumer} -DMODE=package -DPREFIX=${prefix} -DREQUEST=${request}
            "-DEXPECT_CONFIGURE_FAILURE=version: ${PROJECT_VERSION}" -DBINARY=${work}/consumer-${r} ${run})
  set_tests_properties(package_refuses_version_${r} PROPERTIES FIXTURES_REQUIRED mpso_prefix)
endforeach()
if(tools)
  # The installed front end runs from the prefix and says its version.
  add_test(NAME package_tool_version_from_prefix COMMAND ${prefix}/bin/mpso-plan --version)
  set_tests_properties(package_tool_version_from_prefix PROPERTIES FIXTURES_REQUIRED mpso_prefix
    PASS_REGULAR_EXPRESSION "^mpso-plan ${PROJECT_VERSION}\n$")
endif()

add_test(NAME package_add_subdirectory
  COMMAND ${CMAKE_COMMAND} ${consumer} -DMODE=subdirectory -DBINARY=${work}/consumer-subdirectory ${run})
add_test(NAME package_core_subdirectory
  COMMAND ${CMAKE_COMMAND} ${consumer} -DMODE=core -DBINARY=${work}/consumer-core ${run})

get_property(package_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${package_tests} PROPERTIES LABELS package TIMEOUT 600)
