# install.consumer_runs_a_bout: -DTREE (a built tree) -DSCRATCH (emptied first) -DCONSUMER (its
# source) -DCXX -DBUILD_TYPE -DFLAGS -DLAUNCHER (a|b|c, may be empty) -DBOUT. Every step must succeed; the consumer's line is the
# test's output (checked by its PASS_REGULAR_EXPRESSION).
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("--- ${what} (exit ${rc})\n${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: ${what} failed (exit ${rc})")
  endif()
endfunction()

set(prefix ${SCRATCH}/prefix)
file(REMOVE_RECURSE ${SCRATCH})
run("install the runtime component" ${CMAKE_COMMAND} --install ${TREE} --component runtime --prefix ${prefix})
file(GLOB_RECURSE installed RELATIVE ${prefix} ${prefix}/*)
list(LENGTH installed count)
string(REPLACE ";" "\n  " listing "${installed}")
message("installed ${count} files:\n  ${listing}")
# The consumer's settings go in an initial cache (-C): a list such as the launcher would split into
# separate arguments on a command line. Only the prefix: no package registry, so a build tree
# cannot stand in for the install.
string(REPLACE "|" ";" launcher "${LAUNCHER}")
file(WRITE ${SCRATCH}/consumer-cache.cmake
  "set(CMAKE_PREFIX_PATH \"${prefix}\" CACHE PATH \"\")\n"
  "set(CMAKE_FIND_USE_PACKAGE_REGISTRY OFF CACHE BOOL \"\")\n"
  "set(CMAKE_CXX_COMPILER \"${CXX}\" CACHE FILEPATH \"\")\n"
  "set(CMAKE_BUILD_TYPE \"${BUILD_TYPE}\" CACHE STRING \"\")\n"
  "set(CMAKE_CXX_FLAGS \"${FLAGS}\" CACHE STRING \"\")\n"
  "set(CMAKE_EXE_LINKER_FLAGS \"${FLAGS}\" CACHE STRING \"\")\n"
  "set(CMAKE_CXX_COMPILER_LAUNCHER \"${launcher}\" CACHE STRING \"\")\n"
  "set(CMAKE_CXX_LINKER_LAUNCHER \"${launcher}\" CACHE STRING \"\")\n")
run("configure the consumer" ${CMAKE_COMMAND} -C ${SCRATCH}/consumer-cache.cmake -S ${CONSUMER} -B ${SCRATCH}/consumer)
run("build the consumer" ${CMAKE_COMMAND} --build ${SCRATCH}/consumer)
run("run the consumer" ${SCRATCH}/consumer/ringside_consumer ${BOUT})
