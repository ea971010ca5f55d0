add_library(ringside_fuzz_targets STATIC fuzz_targets.cpp)
target_link_libraries(ringside_fuzz_targets PUBLIC ringside::mocap ringside::mesh ringside::annotations ringside::assets CLI11::CLI11
  ringside::simreport)
target_include_directories(ringside_fuzz_targets PRIVATE ${CMAKE_SOURCE_DIR}/tools/ringside)
target_link_libraries(ringside_fuzz_targets PUBLIC ringside::simreport)  # the profile, tree and tuning targets

# Always: seeded mutations of the test data through every target, as a CTest case.
add_executable(ringside_fuzz_smoke fuzz_smoke.cpp)
target_link_libraries(ringside_fuzz_smoke PRIVATE ringside_fuzz_targets)
file(GLOB _bvh_seeds ${CMAKE_SOURCE_DIR}/tests/data/bvh/*.bvh)
file(GLOB _xml_seeds ${CMAKE_SOURCE_DIR}/tests/data/xml/*.xml ${CMAKE_SOURCE_DIR}/annotations/profiles/*.xml)
add_test(NAME fuzz.smoke_bvh COMMAND ringside_fuzz_smoke bvh 3000 ${_bvh_seeds})
# seeds/asf: a hand-written figure, and 13.asf with the first frames of 13_17.amc (CMU data: "The data
# used in this project was obtained from mocap.cs.cmu.edu", assets_raw/cmu/README.md). ASF, NUL, AMC.
file(GLOB _asf_seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds/asf/*)
add_test(NAME fuzz.smoke_asf COMMAND ringside_fuzz_smoke asf 20000 ${_asf_seeds})
add_test(NAME fuzz.smoke_xml COMMAND ringside_fuzz_smoke xml 400 ${_xml_seeds}
         ${CMAKE_SOURCE_DIR}/annotations/intention_tree.xml ${CMAKE_SOURCE_DIR}/assets_raw/takes.xml)
add_test(NAME fuzz.smoke_gltf COMMAND ringside_fuzz_smoke gltf 300 ${RINGSIDE_TEST_OUT}/cli/good.glb)
set_tests_properties(fuzz.smoke_gltf PROPERTIES FIXTURES_REQUIRED cli_glbs)
add_test(NAME fuzz.smoke_gltf_meshopt COMMAND ringside_fuzz_smoke gltf 200 ${RINGSIDE_TEST_OUT}/unit/simplify_meshopt.glb)
set_tests_properties(fuzz.smoke_gltf_meshopt PROPERTIES FIXTURES_REQUIRED unit_glbs)

add_test(NAME fuzz.smoke_mesh COMMAND ringside_fuzz_smoke mesh 500 ${CMAKE_CURRENT_SOURCE_DIR}/seeds/mesh/tetra_obj
         ${CMAKE_CURRENT_SOURCE_DIR}/seeds/mesh/tetra_ply ${CMAKE_CURRENT_SOURCE_DIR}/seeds/mesh/tetra_off
         ${CMAKE_CURRENT_SOURCE_DIR}/seeds/mesh/tetra_stl)
add_test(NAME fuzz.smoke_numbers COMMAND ringside_fuzz_smoke numbers 20000 ${CMAKE_CURRENT_SOURCE_DIR}/seeds/numbers/values
         ${CMAKE_CURRENT_SOURCE_DIR}/seeds/numbers/integers)
# sim merge: two shards of `sim --bouts 2 --shard K/2 --json`, alone and joined by a NUL (both merged).
file(GLOB _merge_seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds/merge/*)
add_test(NAME fuzz.smoke_merge COMMAND ringside_fuzz_smoke merge 3000 ${_merge_seeds})

# The bout loader: thousands of mutations of the project's mini bout asset (Draco, 3 LODs), and some
# of the plain default bout.
add_test(NAME fuzz.smoke_bout_mini COMMAND ringside_fuzz_smoke bout 3000 ${CMAKE_SOURCE_DIR}/tests/data/bout/mini_bout.glb)
add_test(NAME fuzz.smoke_bout COMMAND ringside_fuzz_smoke bout 300 ${RINGSIDE_TEST_OUT}/cli/bout_plain.glb)
set_tests_properties(fuzz.smoke_bout PROPERTIES FIXTURES_REQUIRED "bout_plain_glb")

# The sim's annotation loaders (simreport::load_profile, load_tree, load_tuning) over the shipped files.
file(GLOB _profile_seeds ${CMAKE_SOURCE_DIR}/annotations/profiles/*.xml ${CMAKE_SOURCE_DIR}/tests/data/xml/bad_profile.xml
     ${CMAKE_SOURCE_DIR}/tests/data/xml/bad_learning.xml)
add_test(NAME fuzz.smoke_profile COMMAND ringside_fuzz_smoke profile 2000 ${_profile_seeds})
add_test(NAME fuzz.smoke_tree COMMAND ringside_fuzz_smoke tree 2000 ${CMAKE_SOURCE_DIR}/annotations/intention_tree.xml
         ${CMAKE_SOURCE_DIR}/tests/data/xml/bad_tree.xml)
add_test(NAME fuzz.smoke_tuning COMMAND ringside_fuzz_smoke tuning 2000 ${CMAKE_SOURCE_DIR}/annotations/tuning.xml)

# The checked-in corpora (tests/fuzz/corpus/TARGET, grown and minimised by scripts/fuzz): every
# file once as it is, and a bounded number of mutations spread over the folder (fuzz_smoke takes a
# folder as one seed). Regressions (tests/fuzz/regressions/TARGET, each input a fuzzer once crashed
# or hung on) are replayed as they are, in both trees.
set(RINGSIDE_FUZZ_TARGETS bvh asf gltf xml bout mesh numbers)
list(APPEND RINGSIDE_FUZZ_TARGETS profile tree tuning merge)  # the sim's annotation loaders and sim merge
foreach(target ${RINGSIDE_FUZZ_TARGETS})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    add_test(NAME fuzz.corpus_${target} COMMAND ringside_fuzz_smoke ${target} 2000 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  endif()
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    add_test(NAME fuzz.regressions_${target} COMMAND ringside_fuzz_smoke ${target} 0 ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  endif()
endforeach()

get_property(_fuzz_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${_fuzz_tests} PROPERTIES LABELS fuzz TIMEOUT 600)
ringside_finish_tests()

# With RINGSIDE_BUILD_FUZZ and clang: libFuzzer binaries, e.g. build/bin/ringside_fuzz_bvh tests/data/bvh
if(RINGSIDE_BUILD_FUZZ)
  foreach(target ${RINGSIDE_FUZZ_TARGETS})
    add_executable(ringside_fuzz_${target} fuzz_libfuzzer.cpp)
    target_compile_definitions(ringside_fuzz_${target} PRIVATE RINGSIDE_FUZZ_TARGET=${target})
    # libFuzzer's main; the sanitizers come from RINGSIDE_SANITIZE, for the libraries as well.
    target_link_options(ringside_fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(ringside_fuzz_${target} PRIVATE ringside_fuzz_targets)
  endforeach()
  # Bounded libFuzzer runs in CI (RINGSIDE_FUZZ_SECONDS each; docs/reliability.md): seeds from the
  # project's real files and the checked-in corpus (tests/fuzz/corpus/TARGET, read only), a dictionary
  # per format, new inputs kept in build/fuzz_corpus/TARGET.
  set(RINGSIDE_FUZZ_SECONDS 120 CACHE STRING "At most this many seconds of libFuzzer per target in the test suite")
  # libFuzzer takes folders: each target's seeds are copied into build/fuzz_seeds/TARGET.
  file(GLOB _seeds_bvh ${CMAKE_SOURCE_DIR}/tests/data/bvh/*.bvh ${CMAKE_SOURCE_DIR}/tests/data/bout/mini_take.bvh)
  file(GLOB _seeds_xml ${CMAKE_SOURCE_DIR}/tests/data/xml/*.xml ${CMAKE_SOURCE_DIR}/annotations/profiles/*.xml
       ${CMAKE_SOURCE_DIR}/annotations/repertoire.xml ${CMAKE_SOURCE_DIR}/annotations/intention_tree.xml
       ${CMAKE_SOURCE_DIR}/assets_raw/takes.xml)
  file(GLOB _seeds_asf ${CMAKE_CURRENT_SOURCE_DIR}/seeds/asf/*)
  # glTF and bout seeds without Draco (made by tests/fuzz/seeds/make): a Draco decode per input made these
  # targets 20 times slower. The Draco reader is fuzzed by fuzz.smoke_bout_mini.
  file(GLOB _seeds_gltf ${CMAKE_CURRENT_SOURCE_DIR}/seeds/gltf/*)
  file(GLOB _seeds_bout ${CMAKE_CURRENT_SOURCE_DIR}/seeds/bout/*)
  file(GLOB _seeds_mesh ${CMAKE_CURRENT_SOURCE_DIR}/seeds/mesh/*)
  file(GLOB _seeds_numbers ${CMAKE_CURRENT_SOURCE_DIR}/seeds/numbers/*)
  file(GLOB _seeds_merge ${CMAKE_CURRENT_SOURCE_DIR}/seeds/merge/*)
  set(_runs_merge 30000)
  set(_seeds_profile ${_profile_seeds})
  set(_seeds_tree ${CMAKE_SOURCE_DIR}/annotations/intention_tree.xml ${CMAKE_SOURCE_DIR}/tests/data/xml/bad_tree.xml)
  set(_seeds_tuning ${CMAKE_SOURCE_DIR}/annotations/tuning.xml)
  set(_runs_bvh 100000)
  set(_runs_asf 60000)
  set(_runs_gltf 40000)  # 1,500 with the Draco mini bout as the seed
  set(_runs_xml 150000)
  set(_runs_bout 20000)  # 2,500 with the Draco mini bout as the seed
  set(_runs_mesh 200000)
  set(_runs_numbers 30000)
  set(_runs_profile 30000)
  set(_runs_tree 30000)
  set(_runs_tuning 30000)
  set(_dict_gltf gltf)
  set(_dict_bout gltf)
  foreach(target ${RINGSIDE_FUZZ_TARGETS})
    set(dict ${target})
    if(DEFINED _dict_${target})
      set(dict ${_dict_${target}})
    endif()
    set(corpus ${CMAKE_BINARY_DIR}/fuzz_corpus/${target})
    set(seeds ${CMAKE_BINARY_DIR}/fuzz_seeds/${target})
    file(MAKE_DIRECTORY ${corpus})
    file(REMOVE_RECURSE ${seeds})  # a seed no longer listed (the Draco mini bout) must not linger
    file(COPY ${_seeds_${target}} DESTINATION ${seeds})
    set(checked_in "")
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
      set(checked_in "'${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}'")
    endif()
    # Deterministic in the suite: a fresh corpus from the seeds and the checked-in corpus, a fixed
    # seed and a fixed number of runs (about a minute each here), so a run that passes here passes in CI. Longer, open-ended
    # runs are documented in docs/reliability.md.
    add_test(NAME fuzz.libfuzzer_${target}
      COMMAND sh -c "rm -rf '${corpus}' && mkdir -p '${corpus}' && exec '$<TARGET_FILE:ringside_fuzz_${target}>' -seed=1 -runs=${_runs_${target}} -max_total_time=${RINGSIDE_FUZZ_SECONDS} -timeout=20 -rss_limit_mb=4096 -max_len=1200000 -print_final_stats=1 -dict='${CMAKE_CURRENT_SOURCE_DIR}/dict/${dict}.dict' '${corpus}' '${seeds}' ${checked_in}")
    # Crash inputs land in the build folder (artifact_prefix), not in the source tree.
    set_tests_properties(fuzz.libfuzzer_${target} PROPERTIES LABELS "fuzz;libfuzzer" TIMEOUT 900
      WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz_corpus)
  endforeach()
endif()
