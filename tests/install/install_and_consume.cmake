# install.consumer_runs_a_bout: -DTREE (a built tree) -DSCRATCH (emptied first) -DCONSUMER (its
# source) -DCXX -DBUILD_TYPE -DFLAGS -DBOUT. Every step must succeed; the consumer's line is the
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
# Only the prefix: no package registry, so a build tree cannot stand in for the install.
run("configure the consumer" ${CMAKE_COMMAND} -S ${CONSUMER} -B ${SCRATCH}/consumer -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
    "-DCMAKE_CXX_FLAGS=${FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${FLAGS}")
run("build the consumer" ${CMAKE_COMMAND} --build ${SCRATCH}/consumer)
run("run the consumer" ${SCRATCH}/consumer/ringside_consumer ${BOUT})
