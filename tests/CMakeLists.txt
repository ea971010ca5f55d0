set(RINGSIDE_TAKES_DIR /usr/share/assimp/models/BVH CACHE PATH "Where assimp-testmodels installs the raw takes")
set(RINGSIDE_TEST_OUT ${CMAKE_BINARY_DIR}/test_out)
set(RINGSIDE_MINI_BOUT ${CMAKE_SOURCE_DIR}/tests/data/bout/mini_bout.glb)

include(GoogleTest)
include(support/ShippedTree.cmake)  # ringside_shipped_tree: annotations/intention_tree.xml for runtime-only tests

# Labels: unit (no raw takes, no network, seconds), real (needs the raw takes), cli (runs the
# ringside binary), js (node checkers), fuzz (seeded mutations), layers (configure-time checks),
# viewer (headless OpenGL on Mesa), build (the build tree itself: no warnings), scripts (setup and
# the main job's own scripts), install (the installed runtime used from outside, tests/install),
# hostile (the generated hostile corpus, docs/reliability.md), tsan (the ThreadSanitizer tree's
# threads test), heavy (added to the cases that pack the whole default repertoire or need what it
# packs, and to the kill tests: the sanitizer tree leaves out heavy and real, scripts/sanitize).
# Every case has a label and a timeout; ringside_finish_tests() refuses a case without a label.
# Timeouts are for a plain build; a sanitizer tree's code runs several times slower (and CI's two
# cores run two tests at once), so there every timeout is RINGSIDE_TIMEOUT_SCALE times longer.
if(RINGSIDE_SANITIZE)
  set(RINGSIDE_TIMEOUT_SCALE 4)
else()
  set(RINGSIDE_TIMEOUT_SCALE 1)
endif()
foreach(_seconds 120 300 600)
  math(EXPR RINGSIDE_TIMEOUT_${_seconds} "${_seconds} * ${RINGSIDE_TIMEOUT_SCALE}")
endforeach()
# The sanitizer tree leaves out the real-data GoogleTest executables (scripts/sanitize): not built,
# not registered.
option(RINGSIDE_REAL_TESTS "Build and register the real-data GoogleTest executables (ringside_*_real_tests)" ON)
set(RINGSIDE_HEAVY_FIXTURES bout_glb bout_plain_glb cli_glbs unit_glbs)
function(ringside_finish_tests)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(t IN LISTS tests)
    get_test_property(${t} LABELS labels)
    if(NOT labels)
      message(FATAL_ERROR "CTest case ${t} has no label (see the list at the top of tests/CMakeLists.txt)")
    endif()
    # heavy: the cases that pack the whole default repertoire (or need what it packs): the
    # sanitizer tree leaves them out with the real label (scripts/sanitize), since they repeat
    # under ASan, ten times slower, code the unit, CLI, hostile and fuzz cases already cover there.
    get_test_property(${t} FIXTURES_REQUIRED required)
    get_test_property(${t} FIXTURES_SETUP provided)
    foreach(f IN LISTS required provided)
      if(f IN_LIST RINGSIDE_HEAVY_FIXTURES AND NOT "heavy" IN_LIST labels)
        list(APPEND labels heavy)
        set_tests_properties(${t} PROPERTIES LABELS "${labels}")
      endif()
    endforeach()
    get_test_property(${t} TIMEOUT timeout)
    if(NOT timeout)
      set(timeout 600)
    endif()
    math(EXPR timeout "${timeout} * ${RINGSIDE_TIMEOUT_SCALE}")
    set_tests_properties(${t} PROPERTIES TIMEOUT ${timeout})
  endforeach()
endfunction()

# Tests live next to what they test: tests/LIB/ holds the tests of ringside_LIB. Its test_*.cpp files
# build into ringside_LIB_tests, labelled unit; its *_real.cpp files into ringside_LIB_real_tests,
# labelled real. The label follows the executable, never a kept list: only real executables are given
# RINGSIDE_TAKES_DIR (tests/support/test_support.hpp's take_path), so a unit test that reached for the
# raw takes would not compile. Real tests may also read the bout cli.pack_draco packs (fixture bout_glb).
#   ringside_library_tests(LIB [UNIT_ONLY|REAL_ONLY] [LINK libs...] [REAL_LINK libs...])
function(ringside_library_tests lib)
  cmake_parse_arguments(T "UNIT_ONLY;REAL_ONLY" "" "LINK;REAL_LINK" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/test_*.cpp)
  set(own "")
  if(TARGET ringside::${lib})
    set(own ringside::${lib})
  endif()
  set(unit_sources "")
  set(real_sources "")
  foreach(f IN LISTS sources)
    if(f MATCHES "_real\\.cpp$")
      list(APPEND real_sources ${f})
    else()
      list(APPEND unit_sources ${f})
    endif()
  endforeach()
  set(common_definitions RINGSIDE_TEST_OUT="${RINGSIDE_TEST_OUT}" RINGSIDE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      RINGSIDE_MINI_BOUT="${RINGSIDE_MINI_BOUT}")
  if(unit_sources AND NOT T_REAL_ONLY)
    add_executable(ringside_${lib}_tests ${unit_sources})
    target_include_directories(ringside_${lib}_tests PRIVATE support)
    target_link_libraries(ringside_${lib}_tests PRIVATE ${own} ${T_LINK} GTest::gtest_main)
    target_compile_definitions(ringside_${lib}_tests PRIVATE ${common_definitions})
    gtest_discover_tests(ringside_${lib}_tests DISCOVERY_MODE PRE_TEST NO_PRETTY_VALUES TEST_PREFIX "unit."
      PROPERTIES FIXTURES_SETUP unit_glbs LABELS unit TIMEOUT ${RINGSIDE_TIMEOUT_300})
  endif()
  if(real_sources AND NOT T_UNIT_ONLY AND RINGSIDE_REAL_TESTS)
    add_executable(ringside_${lib}_real_tests ${real_sources})
    target_include_directories(ringside_${lib}_real_tests PRIVATE support)
    target_link_libraries(ringside_${lib}_real_tests PRIVATE ${own} ${T_LINK} ${T_REAL_LINK} GTest::gtest_main)
    target_compile_definitions(ringside_${lib}_real_tests PRIVATE ${common_definitions} RINGSIDE_TAKES_DIR="${RINGSIDE_TAKES_DIR}")
    gtest_discover_tests(ringside_${lib}_real_tests DISCOVERY_MODE PRE_TEST NO_PRETTY_VALUES TEST_PREFIX "real."
      PROPERTIES FIXTURES_SETUP unit_glbs FIXTURES_REQUIRED bout_glb LABELS real TIMEOUT ${RINGSIDE_TIMEOUT_600})
  endif()
endfunction()

# The ThreadSanitizer tree (preset `threads`, scripts/sanitize): only what runs on several threads
# at once (docs/runtime.md, "Threads"): two bouts on two threads over one shared set. Nothing else is
# built there (test_actor.cpp's counting operator new cannot be linked beside TSan's own).
if(RINGSIDE_SANITIZE MATCHES "thread")
  add_executable(ringside_threads_tests runtime/test_threads.cpp)
  target_include_directories(ringside_threads_tests PRIVATE support)
  target_link_libraries(ringside_threads_tests PRIVATE ringside::assets ringside::sim ringside_shipped_tree Threads::Threads GTest::gtest_main)
  target_compile_definitions(ringside_threads_tests PRIVATE RINGSIDE_MINI_BOUT="${RINGSIDE_MINI_BOUT}")
  gtest_discover_tests(ringside_threads_tests DISCOVERY_MODE PRE_TEST NO_PRETTY_VALUES TEST_PREFIX "tsan."
    PROPERTIES LABELS tsan TIMEOUT ${RINGSIDE_TIMEOUT_600})
  return()
endif()

# The runtime on its own: runtime libraries and GoogleTest only, over the project's checked-in
# mini bout asset (tests/data/bout), so these run where neither the pipeline nor the raw takes are.
ringside_library_tests(runtime UNIT_ONLY LINK ringside::anim ringside::skin ringside::assets ringside::sim ringside_shipped_tree Threads::Threads)

# Sanitizer trees: processes that create a GL context run without leak detection (ASan and UBSan
# stay on). Mesa unloads its driver (dlclose) before LeakSanitizer reports, so its per-process
# allocations show as leaks in an "<unknown module>" that no suppression can name
# (docs/reliability.md). Every other process keeps leak detection.
set(RINGSIDE_GL_TEST_PROPERTIES "")
if(RINGSIDE_SANITIZE)
  set(RINGSIDE_GL_TEST_PROPERTIES ENVIRONMENT
      "ASAN_OPTIONS=detect_leaks=0:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=1")
endif()

# The viewer headless on Mesa (EGL surfaceless): real frames, looked at by the tests.
if(TARGET ringside_viewer)
  add_executable(ringside_viewer_tests viewer/test_viewer.cpp viewer/test_camera.cpp)
  target_link_libraries(ringside_viewer_tests PRIVATE ringside::viewer ringside_shipped_tree GTest::gtest_main)
  target_compile_definitions(ringside_viewer_tests PRIVATE RINGSIDE_MINI_BOUT="${RINGSIDE_MINI_BOUT}")
  gtest_discover_tests(ringside_viewer_tests DISCOVERY_MODE PRE_TEST NO_PRETTY_VALUES TEST_PREFIX "viewer."
    PROPERTIES LABELS viewer TIMEOUT ${RINGSIDE_TIMEOUT_120} ${RINGSIDE_GL_TEST_PROPERTIES})
  if(RINGSIDE_BUILD_TOOLS AND RINGSIDE_REAL_TESTS)
    # Two performers: the asset cli.duo_bout_pack packs from a raw take (labelled real).
    add_executable(ringside_viewer_real_tests viewer/test_viewer_performers_real.cpp)
    target_link_libraries(ringside_viewer_real_tests PRIVATE ringside::viewer ringside_shipped_tree GTest::gtest_main)
    target_compile_definitions(ringside_viewer_real_tests PRIVATE RINGSIDE_DUO_BOUT="${RINGSIDE_TEST_OUT}/cli/duo_bout.glb")
    gtest_discover_tests(ringside_viewer_real_tests DISCOVERY_MODE PRE_TEST NO_PRETTY_VALUES TEST_PREFIX "real."
      PROPERTIES FIXTURES_REQUIRED duo_bout LABELS real TIMEOUT ${RINGSIDE_TIMEOUT_120} ${RINGSIDE_GL_TEST_PROPERTIES})  # one label: CMake 3.25 cannot pass a list here
  endif()
  if(RINGSIDE_BUILD_TOOLS)  # cli.bout_exr_reads_back_with_depth's reader
    find_package(OpenEXR CONFIG REQUIRED)
    add_executable(ringside_exr_check viewer/exr_check.cpp)
    target_link_libraries(ringside_exr_check PRIVATE OpenEXR::OpenEXR)
  endif()
endif()

# The docs' example (docs/runtime.md) compiles and runs: the file is extracted from the page.
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/docs_example.cpp
  COMMAND ${CMAKE_COMMAND} -DDOC=${CMAKE_SOURCE_DIR}/docs/runtime.md -DOUT=${CMAKE_CURRENT_BINARY_DIR}/docs_example.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/extract_example.cmake
  DEPENDS ${CMAKE_SOURCE_DIR}/docs/runtime.md ${CMAKE_CURRENT_SOURCE_DIR}/extract_example.cmake)
add_executable(ringside_docs_example ${CMAKE_CURRENT_BINARY_DIR}/docs_example.cpp)
target_link_libraries(ringside_docs_example PRIVATE ringside::anim ringside::skin ringside::assets)
add_test(NAME unit.docs_runtime_example COMMAND ringside_docs_example ${RINGSIDE_MINI_BOUT})
set_tests_properties(unit.docs_runtime_example PROPERTIES LABELS unit TIMEOUT 60
  PASS_REGULAR_EXPRESSION "jab_01: right fist at [-0-9.]+ [-0-9.]+ [-0-9.]+ m")

# The layer rule fails the configure when a runtime library links GL or the pipeline, or includes a
# header of a layer above it (shown once each: a scratch configure with RINGSIDE_LAYER_SELFTEST).
set(_layer_kinds gl include)
if(RINGSIDE_BUILD_TOOLS)
  list(APPEND _layer_kinds pipeline)  # needs the pipeline's own dependencies to configure
endif()
foreach(kind IN LISTS _layer_kinds)
  add_test(NAME layers.rejects_${kind}
    COMMAND ${CMAKE_COMMAND} -S ${CMAKE_SOURCE_DIR} -B ${CMAKE_BINARY_DIR}/layer_selftest_${kind}
            -DRINGSIDE_LAYER_SELFTEST=${kind} -DRINGSIDE_BUILD_TESTS=OFF -DRINGSIDE_BUILD_BENCH=OFF
            -DRINGSIDE_BUILD_TOOLS=$<IF:$<STREQUAL:${kind},pipeline>,ON,OFF>
            -DRINGSIDE_BUILD_VIEWER=$<IF:$<STREQUAL:${kind},gl>,ON,OFF>)
  set_tests_properties(layers.rejects_${kind} PROPERTIES LABELS "unit;layers" TIMEOUT 120 WILL_FAIL FALSE
    PASS_REGULAR_EXPRESSION "layer check:[\n ]+(the runtime library ringside_(anim|assets) links (OpenGL::GL|ringside::pipeline)|[^ \n]*/upward_include.cpp:1:[\n ]+ringside_anim[\n ]+includes[\n ]+ringside/sim/bout.hpp)")
endforeach()

add_subdirectory(install)

if(NOT RINGSIDE_BUILD_TOOLS)
  ringside_finish_tests()
  return()
endif()

add_library(ringside_test_support STATIC support/reference_bvh.cpp support/gltf_reference.cpp support/transition_metric.cpp)
target_include_directories(ringside_test_support PUBLIC support)
target_link_libraries(ringside_test_support PUBLIC ringside::tinygltf ringside::anim)

ringside_library_tests(infra)
ringside_library_tests(mesh)
ringside_library_tests(mocap REAL_LINK ringside::infra ringside::mesh ringside::motion ringside::pack ringside::assets ringside::anim ringside_test_support)
ringside_library_tests(annotations LINK ringside::infra)
ringside_library_tests(pictures REAL_LINK ringside::mocap ringside::motion)
ringside_library_tests(motion REAL_LINK ringside::annotations ringside::infra ringside::mesh ringside::anim ringside_test_support)
ringside_library_tests(retarget LINK glm::glm REAL_LINK ringside::annotations ringside::motion ringside::infra ringside::mocap)
ringside_library_tests(rig REAL_LINK ringside::mocap ringside::mesh ringside::motion ringside::infra glm::glm)
ringside_library_tests(pack REAL_LINK ringside::rig ringside::mesh ringside::infra ringside::mocap glm::glm)
ringside_library_tests(simreport LINK ringside_shipped_tree)
# The runtime's tests that need the pipeline (clips cut from the real take, the packed bout).
ringside_library_tests(runtime REAL_ONLY
  REAL_LINK ringside::anim ringside::skin ringside::assets ringside::mocap ringside::motion ringside::annotations
            ringside::pack ringside::infra ringside::sim ringside_test_support ringside_shipped_tree glm::glm)

# The build itself: no compile or link of this tree printed a warning (cmake/compile-logged).
if(RINGSIDE_LOG_DIAGNOSTICS)
  add_test(NAME build.no_compiler_warnings
    COMMAND ${CMAKE_COMMAND} -DDIR=${RINGSIDE_DIAGNOSTICS_DIR} -DTREE=${CMAKE_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/build/no_warnings.cmake)
  set_tests_properties(build.no_compiler_warnings PROPERTIES LABELS build TIMEOUT 60)
endif()

add_subdirectory(cli)
add_subdirectory(scripts)
add_subdirectory(fuzz)
add_subdirectory(hostile)

# The manifest's hashes match the installed takes.
add_test(NAME takes.manifest_hashes COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-takes)
set_tests_properties(takes.manifest_hashes PROPERTIES LABELS real TIMEOUT 60)

# The Khronos glTF validator over every .glb the tests above wrote: no errors, no warnings.
find_program(NODE node REQUIRED)
add_test(NAME gltf_validator.test_outputs
  COMMAND ${NODE} ${CMAKE_SOURCE_DIR}/tests/js/validate.mjs --no-warnings ${RINGSIDE_TEST_OUT})
set_tests_properties(gltf_validator.test_outputs PROPERTIES FIXTURES_REQUIRED "unit_glbs;cli_glbs" LABELS js TIMEOUT 300)
ringside_finish_tests()
