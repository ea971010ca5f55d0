# The hostile corpus (docs/reliability.md): inputs generated from the project's small seeds, one
# CTest case per class, each case run under a memory limit and a timeout.
add_executable(ringside_hostile hostile.cpp)
target_link_libraries(ringside_hostile PRIVATE nlohmann_json::nlohmann_json)
# Cases are written as aggregates that name only the fields they set.
target_compile_options(ringside_hostile PRIVATE -Wno-missing-field-initializers)
set(_limits "")
if(RINGSIDE_SANITIZE MATCHES "address")
  set(_limits --no-limits)  # ASan reserves terabytes of address space: time bounds only
endif()
foreach(class gltf-memory uri outputs limits numbers diagnostics)
  add_test(NAME hostile.${class}
    COMMAND ringside_hostile --ringside $<TARGET_FILE:ringside> --source ${CMAKE_SOURCE_DIR}
            --work ${CMAKE_BINARY_DIR}/hostile/${class} --class ${class} ${_limits})
  set_tests_properties(hostile.${class} PROPERTIES LABELS "cli;hostile" TIMEOUT 300)
endforeach()
