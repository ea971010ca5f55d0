# The installed runtime works for a project outside this tree: install the runtime component into
# a scratch prefix, build tests/install/consumer against it with find_package(Ringside), run it on
# the mini bout (docs/index.md, "Using the runtime in another project").
if(NOT RINGSIDE_INSTALL)
  return()
endif()
# A sanitizer tree's libraries need the same instrumentation at the consumer's link.
set(_consumer_flags "-Wall -Wextra")
if(RINGSIDE_SANITIZE)
  string(APPEND _consumer_flags " -fsanitize=${RINGSIDE_SANITIZE}")
endif()
# The consumer's compile and link are logged like the tree's, so that build.no_compiler_warnings
# also sees what the installed headers make a consumer's compiler say ('|' separates the command).
set(_consumer_launcher "")
if(RINGSIDE_LOG_DIAGNOSTICS)
  set(_consumer_launcher "${PROJECT_SOURCE_DIR}/cmake/compile-logged|${RINGSIDE_DIAGNOSTICS_DIR}|${CMAKE_BINARY_DIR}")
endif()
add_test(NAME install.consumer_runs_a_bout
  COMMAND ${CMAKE_COMMAND} -DTREE=${CMAKE_BINARY_DIR} -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch
          -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DCXX=${CMAKE_CXX_COMPILER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          "-DFLAGS=${_consumer_flags}" "-DLAUNCHER=${_consumer_launcher}" -DBOUT=${RINGSIDE_MINI_BOUT}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(install.consumer_runs_a_bout PROPERTIES LABELS install TIMEOUT 300
  PASS_REGULAR_EXPRESSION "consumer: [0-9]+ clips, a bout of [0-9.]+ s, (red|blue|nobody) won, points [0-9.]+-[0-9.]+")
# A runtime-only configure needs Draco and nlohmann_json and nothing else: every other package the
# project can look for is disabled, and find_package(... REQUIRED) of a disabled one is an error.
set(_not_for_the_runtime GTest benchmark CLI11 glm OpenSSL LibXml2 OpenMesh meshoptimizer OpenGL glfw3 PkgConfig OpenEXR Threads)
list(TRANSFORM _not_for_the_runtime PREPEND -DCMAKE_DISABLE_FIND_PACKAGE_)
list(TRANSFORM _not_for_the_runtime APPEND =ON)
add_test(NAME install.runtime_only_needs_only_draco_and_json
  COMMAND ${CMAKE_COMMAND} --fresh -S ${PROJECT_SOURCE_DIR} -B ${CMAKE_CURRENT_BINARY_DIR}/runtime_only
          -DRINGSIDE_BUILD_TOOLS=OFF -DRINGSIDE_BUILD_VIEWER=OFF -DRINGSIDE_LOG_DIAGNOSTICS=OFF ${_not_for_the_runtime})
set_tests_properties(install.runtime_only_needs_only_draco_and_json PROPERTIES LABELS install TIMEOUT 120)
ringside_finish_tests()
