# The hostile corpus (docs/reliability.md): inputs generated from the project's small seeds, one
# CTest case per class, each case run under a memory limit and a timeout.
add_executable(ringside_hostile hostile.cpp)
target_link_libraries(ringside_hostile PRIVATE nlohmann_json::nlohmann_json)
# Cases are written as aggregates that name only the fields they set.
target_compile_options(ringside_hostile PRIVATE -Wno-missing-field-initializers)
set(_limits "")
if(RINGSIDE_SANITIZE MATCHES "address")
  # ASan reserves terabytes of address space (time bounds only), and runs several times slower.
  set(_limits --no-limits --time-scale 6)
endif()
# Issue 24's classes: shell, links, output-is-input, two-outputs, partial, unbounded, slow-xml, merge,
# causes, wrap, lint-load, nan, root.
foreach(class gltf-memory uri outputs limits numbers diagnostics asf
        shell links output-is-input two-outputs partial unbounded slow-xml merge causes wrap lint-load nan root)
  add_test(NAME hostile.${class}
    COMMAND ringside_hostile --ringside $<TARGET_FILE:ringside> --source ${CMAKE_SOURCE_DIR}
            --work ${CMAKE_BINARY_DIR}/hostile/${class} --class ${class} ${_limits})
  set_tests_properties(hostile.${class} PROPERTIES LABELS "cli;hostile" TIMEOUT 300)
endforeach()

# Kill tests: pack and a long sim --json killed by SIGKILL at many moments (and right after the
# temporary appears) leave the old output or the complete new one, and nothing once the next run starts.
set(_moments 12)
if(RINGSIDE_SANITIZE)
  set(_moments 4)  # each run is several times slower there
endif()
foreach(what pack sim)
  add_test(NAME hostile.kill_${what}
    COMMAND ringside_hostile --ringside $<TARGET_FILE:ringside> --source ${CMAKE_SOURCE_DIR}
            --work ${CMAKE_BINARY_DIR}/hostile --kill ${what} --moments ${_moments})
  # heavy: the sanitizer tree leaves them out (they check atomicity, which ASan does not change).
  set_tests_properties(hostile.kill_${what} PROPERTIES LABELS "cli;hostile;heavy" TIMEOUT 600)
endforeach()

# The soak, short (the documented full run is 10,000 bouts: docs/reliability.md).
set(RINGSIDE_SOAK_BOUTS 300 CACHE STRING "Learning bouts of the soak test in the suite")
if(RINGSIDE_SANITIZE)
  set(RINGSIDE_SOAK_BOUTS 60)
endif()
add_test(NAME soak.sim_learn
  COMMAND ringside_hostile --ringside $<TARGET_FILE:ringside> --source ${CMAKE_SOURCE_DIR}
          --work ${CMAKE_BINARY_DIR}/hostile --soak ${RINGSIDE_SOAK_BOUTS} ${_limits})
set_tests_properties(soak.sim_learn PROPERTIES LABELS "cli;soak" TIMEOUT 1200)
ringside_finish_tests()
