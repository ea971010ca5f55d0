# The installed runtime works for a project outside this tree: install the runtime component into
# a scratch prefix, build tests/install/consumer against it with find_package(Ringside), run it on
# the mini bout (docs/index.md, "Using the runtime in another project").
if(NOT RINGSIDE_INSTALL)
  return()
endif()
# A sanitizer tree's libraries need the same instrumentation at the consumer's link.
set(_consumer_flags "")
if(RINGSIDE_SANITIZE)
  set(_consumer_flags "-fsanitize=${RINGSIDE_SANITIZE}")
endif()
add_test(NAME install.consumer_runs_a_bout
  COMMAND ${CMAKE_COMMAND} -DTREE=${CMAKE_BINARY_DIR} -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch
          -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DCXX=${CMAKE_CXX_COMPILER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          "-DFLAGS=${_consumer_flags}" -DBOUT=${RINGSIDE_MINI_BOUT}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(install.consumer_runs_a_bout PROPERTIES LABELS install TIMEOUT 300
  PASS_REGULAR_EXPRESSION "consumer: [0-9]+ clips, a bout of [0-9.]+ s, (red|blue|nobody) won, points [0-9.]+-[0-9.]+")
ringside_finish_tests()
