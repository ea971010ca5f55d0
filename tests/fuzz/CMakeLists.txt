add_library(ringside_fuzz_targets STATIC fuzz_targets.cpp)
target_link_libraries(ringside_fuzz_targets PUBLIC ringside::pipeline ringside::assets)

# Always: seeded mutations of the test data through every target, as a CTest case.
add_executable(ringside_fuzz_smoke fuzz_smoke.cpp)
target_link_libraries(ringside_fuzz_smoke PRIVATE ringside_fuzz_targets)
file(GLOB _bvh_seeds ${CMAKE_SOURCE_DIR}/tests/data/bvh/*.bvh)
file(GLOB _xml_seeds ${CMAKE_SOURCE_DIR}/tests/data/xml/*.xml ${CMAKE_SOURCE_DIR}/annotations/profiles/*.xml)
add_test(NAME fuzz.smoke_bvh COMMAND ringside_fuzz_smoke bvh 3000 ${_bvh_seeds})
add_test(NAME fuzz.smoke_xml COMMAND ringside_fuzz_smoke xml 400 ${_xml_seeds}
         ${CMAKE_SOURCE_DIR}/annotations/intention_tree.xml ${CMAKE_SOURCE_DIR}/assets_raw/takes.xml)
add_test(NAME fuzz.smoke_gltf COMMAND ringside_fuzz_smoke gltf 300 ${RINGSIDE_TEST_OUT}/cli/good.glb)
set_tests_properties(fuzz.smoke_gltf PROPERTIES FIXTURES_REQUIRED cli_glbs)
add_test(NAME fuzz.smoke_gltf_meshopt COMMAND ringside_fuzz_smoke gltf 200 ${RINGSIDE_TEST_OUT}/unit/simplify_meshopt.glb)
set_tests_properties(fuzz.smoke_gltf_meshopt PROPERTIES FIXTURES_REQUIRED unit_glbs)

# The bout loader: thousands of mutations of the project's mini bout asset (Draco, 3 LODs), and some
# of the plain default bout.
add_test(NAME fuzz.smoke_bout_mini COMMAND ringside_fuzz_smoke bout 3000 ${CMAKE_SOURCE_DIR}/tests/data/bout/mini_bout.glb)
add_test(NAME fuzz.smoke_bout COMMAND ringside_fuzz_smoke bout 300 ${RINGSIDE_TEST_OUT}/cli/bout_plain.glb)
set_tests_properties(fuzz.smoke_bout PROPERTIES FIXTURES_REQUIRED "bout_plain_glb")

get_property(_fuzz_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${_fuzz_tests} PROPERTIES LABELS fuzz TIMEOUT 600)
ringside_finish_tests()

# With RINGSIDE_BUILD_FUZZ and clang: libFuzzer binaries, e.g. build/bin/ringside_fuzz_bvh tests/data/bvh
if(RINGSIDE_BUILD_FUZZ)
  foreach(target bvh gltf xml bout)
    add_executable(ringside_fuzz_${target} fuzz_libfuzzer.cpp)
    target_compile_definitions(ringside_fuzz_${target} PRIVATE RINGSIDE_FUZZ_TARGET=${target})
    target_compile_options(ringside_fuzz_${target} PRIVATE -fsanitize=fuzzer,address)
    target_link_options(ringside_fuzz_${target} PRIVATE -fsanitize=fuzzer,address)
    target_link_libraries(ringside_fuzz_${target} PRIVATE ringside_fuzz_targets)
  endforeach()
endif()
