set(RINGSIDE_TAKES_DIR /usr/share/assimp/models/BVH CACHE PATH "Where assimp-testmodels installs the raw takes")
set(RINGSIDE_TEST_OUT ${CMAKE_BINARY_DIR}/test_out)

include(GoogleTest)

add_library(ringside_test_support STATIC support/reference_bvh.cpp support/gltf_reference.cpp support/transition_metric.cpp)
target_include_directories(ringside_test_support PUBLIC support)
target_link_libraries(ringside_test_support PUBLIC ringside::tinygltf ringside::anim)

add_executable(ringside_unit_tests
  unit/test_bvh_reader.cpp
  unit/test_error_metric.cpp
  unit/test_features.cpp
  unit/test_ingest.cpp
  unit/test_ingest_real.cpp
  unit/test_lint.cpp
  unit/test_pack.cpp
  unit/test_runtime.cpp
  unit/test_segment.cpp
  unit/test_simplify.cpp
  unit/test_take_gltf.cpp
  unit/test_zup.cpp)
target_link_libraries(ringside_unit_tests PRIVATE ringside::pipeline ringside::anim ringside::skin ringside::assets ringside_test_support GTest::gtest_main)
target_compile_definitions(ringside_unit_tests PRIVATE
  RINGSIDE_TAKES_DIR="${RINGSIDE_TAKES_DIR}" RINGSIDE_TEST_OUT="${RINGSIDE_TEST_OUT}"
  RINGSIDE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(ringside_unit_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "unit."
  PROPERTIES FIXTURES_SETUP unit_glbs)

add_subdirectory(cli)
add_subdirectory(fuzz)

# The manifest's hashes match the installed takes.
add_test(NAME takes.manifest_hashes COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-takes)

# The Khronos glTF validator over every .glb the tests above wrote: no errors, no warnings.
find_program(NODE node REQUIRED)
add_test(NAME gltf_validator.test_outputs
  COMMAND ${NODE} ${CMAKE_SOURCE_DIR}/tests/js/validate.mjs --no-warnings ${RINGSIDE_TEST_OUT})
set_tests_properties(gltf_validator.test_outputs PROPERTIES FIXTURES_REQUIRED "unit_glbs;cli_glbs")
