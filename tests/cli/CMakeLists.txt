# CLI tests: plain CTest cases that run build/bin/ringside and check exit code, messages and files.
set(RUN ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
set(BVH ${CMAKE_SOURCE_DIR}/tests/data/bvh)
set(OUT ${RINGSIDE_TEST_OUT}/cli)
file(MAKE_DIRECTORY ${OUT})

# ringside_cli_test(NAME ARGS a|b|c [EXIT n] [STDERR re] [STDOUT re] [NO_FILE p] [FILE p] [FIXTURE f])
function(ringside_cli_test name)
  cmake_parse_arguments(T "" "ARGS;EXIT;STDERR;STDOUT;NO_FILE;FILE;FIXTURE" "" ${ARGN})
  set(defs -DEXE=$<TARGET_FILE:ringside> "-DARGS=${T_ARGS}")
  if(DEFINED T_EXIT)
    list(APPEND defs -DEXPECT_EXIT=${T_EXIT})
  endif()
  if(DEFINED T_STDERR)
    list(APPEND defs "-DEXPECT_STDERR=${T_STDERR}")
  endif()
  if(DEFINED T_STDOUT)
    list(APPEND defs "-DEXPECT_STDOUT=${T_STDOUT}")
  endif()
  if(DEFINED T_NO_FILE)
    list(APPEND defs "-DNO_FILE=${T_NO_FILE}")
  endif()
  if(DEFINED T_FILE)
    list(APPEND defs "-DFILE=${T_FILE}")
  endif()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${RUN})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 300)
  if(DEFINED T_FIXTURE)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_SETUP ${T_FIXTURE})
  endif()
endfunction()

# Conventions.
ringside_cli_test(help ARGS --help STDOUT "ingest.*inspect")
ringside_cli_test(version ARGS --version STDOUT "^ringside [0-9]+\\.[0-9]+\\.[0-9]+")
ringside_cli_test(ingest_help ARGS ingest|--help STDOUT "--units.*Exit codes")
ringside_cli_test(inspect_help ARGS inspect|--help STDOUT "--json")
ringside_cli_test(no_subcommand ARGS "" EXIT 2 STDERR "subcommand")
# Start-up: a command loads only what it uses (docs/ingest.md, "Start-up"). The viewer's libraries
# only in `ringside bout` (its own executable), libxml2 and ICU only in the commands that read XML.
set(_viewer_libs "libGL|libEGL|libOpenGL|libGLX|libglfw|libX11|libOpenEXR|libImath")
set(_xml_libs "libxml2|libicu|liblzma")
set(_mesh_libs "libringside_openmesh|libOpenMesh|libmeshoptimizer")
if(NOT RINGSIDE_SANITIZE)  # the sanitizer trees link the shared C++ library (tools/ringside/CMakeLists.txt)
  string(APPEND _mesh_libs "|libstdc\\+\\+")
endif()
function(ringside_loads_test name args)
  add_test(NAME cli.loads_${name} COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ringside> "-DARGS=${args}" ${ARGN}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/loaded_libraries.cmake)
  set_tests_properties(cli.loads_${name} PROPERTIES LABELS cli TIMEOUT 60)
endfunction()
ringside_loads_test(nothing_for_version --version "-DMUST_NOT=${_viewer_libs}|${_xml_libs}|${_mesh_libs}")
ringside_loads_test(no_gl_xml_or_mesh_for_ingest "ingest|${BVH}/good.bvh|-o|${OUT}/loads_ingest.glb"
                    "-DMUST_NOT=${_viewer_libs}|${_xml_libs}|${_mesh_libs}")
set(_mesh_args "pack|--repertoire|${CMAKE_SOURCE_DIR}/tests/data/bout/mini_repertoire.xml|--mesh|${BVH}/good.bvh|-o|${OUT}/loads_mesh.glb")
ringside_loads_test(openmesh_for_a_mesh_but_no_gl "${_mesh_args}" -DEXIT=1 "-DMUST_NOT=${_viewer_libs}" "-DMUST=libOpenMeshCore")
ringside_loads_test(meshoptimizer_for_meshopt "simplify|${OUT}/good.glb|-o|${OUT}/loads_meshopt.glb|--quantize|--meshopt|-q"
                    "-DMUST_NOT=${_viewer_libs}|${_xml_libs}" "-DMUST=libmeshoptimizer")
set_tests_properties(cli.loads_meshoptimizer_for_meshopt PROPERTIES FIXTURES_REQUIRED cli_glbs)
ringside_loads_test(xml_for_lint_but_no_gl "lint|${CMAKE_SOURCE_DIR}/annotations/repertoire.xml"
                    "-DMUST_NOT=${_viewer_libs}" "-DMUST=libxml2")
# Without the OpenMesh module beside it, a command that reads a mesh says so (exit 3) and writes nothing.
set(_alone ${OUT}/ringside_alone_mesh)
string(REPLACE "|" " " _mesh_words "${_mesh_args}")
add_test(NAME cli.mesh_without_the_openmesh_module
         COMMAND sh -c "rm -rf '${_alone}' && mkdir -p '${_alone}' && cp '$<TARGET_FILE:ringside>' '${_alone}/' && { '${_alone}/ringside' ${_mesh_words} 2>&1; echo \"exit $?\"; }; test -e '${OUT}/loads_mesh.glb' || echo 'no output'")
set_tests_properties(cli.mesh_without_the_openmesh_module PROPERTIES LABELS cli TIMEOUT 60
  PASS_REGULAR_EXPRESSION "good.bvh: error: cannot load [^\n]*/ringside_alone_mesh/libringside_openmesh.so, which does the mesh work[^\n]*\nexit 3\nno output")
if(TARGET ringside-bout)
  ringside_loads_test(gl_for_bout bout|--help "-DMUST=libEGL|libglfw")
  # Without the viewer beside it, `ringside bout` says so in one line (exit 3, I/O).
  set(_alone ${OUT}/ringside_alone_bout)
  add_test(NAME cli.bout_without_the_viewer_executable
           COMMAND sh -c "rm -rf '${_alone}' && mkdir -p '${_alone}' && cp '$<TARGET_FILE:ringside>' '${_alone}/' && { '${_alone}/ringside' bout --help 2>&1; echo \"exit $?\"; }")
  set_tests_properties(cli.bout_without_the_viewer_executable PROPERTIES LABELS cli TIMEOUT 60
    PASS_REGULAR_EXPRESSION "^ringside bout: error: cannot run the viewer [^\n]*/ringside_alone_bout/ringside-bout: No such file or directory[^\n]*\nexit 3")
endif()

# Usage errors: the command's name, the error, the usage line and where the options are; exit 2.
ringside_cli_test(unknown_option ARGS ingest|${BVH}/good.bvh|-o|${OUT}/x.glb|--bogus EXIT 2 NO_FILE ${OUT}/x.glb
                  STDERR "^ringside ingest: error: The following argument was not expected: --bogus[\r\n]+Usage: ringside ingest \\[OPTIONS\\][^\r\n]*[\r\n]+Run 'ringside ingest --help' for the options")
ringside_cli_test(missing_output ARGS ingest|${BVH}/good.bvh EXIT 2
                  STDERR "^ringside ingest: error: --output is required[\r\n]+Usage: ringside ingest \\[OPTIONS\\][^\r\n]*[\r\n]+Run 'ringside ingest --help' for the options")
ringside_cli_test(bad_units ARGS ingest|${BVH}/good.bvh|-o|${OUT}/bad_units.glb|--units|furlong EXIT 2
                  STDERR "error: --units: 'furlong' is not" NO_FILE ${OUT}/bad_units.glb)
ringside_cli_test(bad_up ARGS ingest|${BVH}/good.bvh|-o|${OUT}/bad_up.glb|--up|w EXIT 2
                  STDERR "error: --up: 'w' is not" NO_FILE ${OUT}/bad_up.glb)

# Success on a small file, and what ingest prints about its choices.
ringside_cli_test(ingest_good ARGS ingest|${BVH}/good.bvh|-o|${OUT}/good.glb
                  STDOUT "units cm = 0.01 m \\(detected: rest pose 175 units tall.*up \\+Y|up \\+Y.*units cm"
                  FILE ${OUT}/good.glb FIXTURE cli_glbs)
ringside_cli_test(ingest_six_channel ARGS ingest|${BVH}/six_channel_joint.bvh|-o|${OUT}/six.glb
                  STDERR "six_channel_joint.bvh:15: warning: joint 'LeftLeg' has position channels that move \\(up to 5.0 mm over the take, 5.0 mm from its OFFSET at frame 2\\): kept as a translation track"
                  FILE ${OUT}/six.glb FIXTURE cli_glbs)
ringside_cli_test(ingest_extra_frames ARGS ingest|${BVH}/extra_frames.bvh|-o|${OUT}/extra.glb
                  STDERR "extra_frames.bvh:40:1: warning: 1 motion line beyond the 3 frames" FILE ${OUT}/extra.glb FIXTURE cli_glbs)
ringside_cli_test(ingest_json ARGS ingest|${BVH}/good.bvh|-o|${OUT}/good_json.glb|--json
                  STDOUT "\"metresPerUnit\": 0.01" FILE ${OUT}/good_json.glb FIXTURE cli_glbs)

# Bad input data: path:line[:col]: error: ..., exit 1, no output file.
foreach(case
    "truncated|truncated.bvh:2[0-9]:[0-9]+: error: unexpected end of file inside joint 'Hips' \\(opened at line 2\\): truncated file\\?"
    "truncated_motion|truncated_motion.bvh:39:[0-9]+: error: file ends inside frame 3 \\([0-9]+ of 15 values\\): truncated file\\?"
    "wrong_value_count|wrong_value_count.bvh:38:[0-9]+: error: frame 2 has 14 values, but the CHANNELS declare 15"
    "wrong_channel_count|wrong_channel_count.bvh:5:12: error: channel count of joint 'Hips' must be 0..6, found 7"
    "non_numeric|non_numeric.bvh:38:6: error: frame 2: 'one' is not a number"
    "nan|nan.bvh:38:8: error: frame 2: value 'NaN' is not finite"
    "inf|inf.bvh:39:10: error: frame 3: value 'inf' is not finite"
    "no_motion|no_motion.bvh:34:1: error: unexpected end of file: missing MOTION section"
    "zero_frames|zero_frames.bvh:35:9: error: the take has zero frames"
    "unknown_channel|unknown_channel.bvh:9:36: error: unknown channel 'Yrot' in joint 'Spine'"
    "frame_count_mismatch|frame_count_mismatch.bvh:35:1: error: the header declares 5 frames, but the motion data ends after 3 \\(line 39\\): truncated file\\?")
  string(FIND "${case}" "|" bar)
  string(SUBSTRING "${case}" 0 ${bar} name)
  math(EXPR after "${bar} + 1")
  string(SUBSTRING "${case}" ${after} -1 regex)
  ringside_cli_test(error_${name} ARGS ingest|${BVH}/${name}.bvh|-o|${OUT}/${name}.glb EXIT 1
                    STDERR "${regex}" NO_FILE ${OUT}/${name}.glb)
endforeach()
ringside_cli_test(error_extra_frames_strict ARGS ingest|${BVH}/extra_frames.bvh|-o|${OUT}/strict.glb|--strict EXIT 1
                  STDERR "extra_frames.bvh:40:1: error: more motion lines than the 3 frames" NO_FILE ${OUT}/strict.glb)
ringside_cli_test(error_units_undetectable ARGS ingest|${BVH}/good.bvh|-o|${OUT}/undetectable.glb|--up|x EXIT 1
                  STDERR "good.bvh: error: cannot tell the units" NO_FILE ${OUT}/undetectable.glb)

# I/O failures: exit 3, no output file.
ringside_cli_test(error_unreadable_input ARGS ingest|${BVH}/does_not_exist.bvh|-o|${OUT}/nothing.glb EXIT 3
                  STDERR "does_not_exist.bvh: error: cannot read: No such file or directory" NO_FILE ${OUT}/nothing.glb)
ringside_cli_test(error_directory_input ARGS ingest|${BVH}|-o|${OUT}/dir.glb EXIT 3
                  STDERR "bvh: error: cannot read: is a directory" NO_FILE ${OUT}/dir.glb)
ringside_cli_test(error_unwritable_output ARGS ingest|${BVH}/good.bvh|-o|${OUT}/no/such/dir/out.glb EXIT 3
                  STDERR "out.glb: error: cannot write: No such file or directory" NO_FILE ${OUT}/no/such/dir/out.glb)
ringside_cli_test(error_inspect_missing ARGS inspect|${OUT}/missing.glb EXIT 3 STDERR "missing.glb: error: cannot read")
# The format comes from the bytes: a file that is neither says so (not a BVH parse error).
ringside_cli_test(error_inspect_neither_bvh_nor_gltf ARGS inspect|${CMAKE_SOURCE_DIR}/tests/data/not_a_take.md EXIT 1
                  STDERR "not_a_take.md: error: not a BVH or glTF file \\(it begins '# Not a take'\\); inspect reads .bvh takes, ASF/AMC pairs and .glb/.gltf assets")
ringside_cli_test(error_inspect_not_gltf ARGS inspect|${CMAKE_SOURCE_DIR}/tests/data/not_gltf.glb EXIT 1
                  STDERR "not_gltf.glb:1:1: error: .*glTF")

# The real takes, through the CLI.
foreach(take Boxing_Toes 01_01 01_03)
  ringside_cli_test(ingest_${take} ARGS ingest|${RINGSIDE_TAKES_DIR}/${take}.bvh|-o|${OUT}/${take}.glb
                    STDOUT "wrote .*${take}.glb" FILE ${OUT}/${take}.glb FIXTURE cli_glbs)
endforeach()
ringside_cli_test(ingest_boxing_toes_detects ARGS ingest|${RINGSIDE_TAKES_DIR}/Boxing_Toes.bvh|-o|${OUT}/bt_detect.glb
                  STDOUT "up \\+Y \\(detected.*units cm = 0.01 m \\(detected: rest pose 173.3 units tall = 1.733 m"
                  FILE ${OUT}/bt_detect.glb FIXTURE cli_glbs)
ringside_cli_test(inspect_bvh ARGS inspect|${RINGSIDE_TAKES_DIR}/Boxing_Toes.bvh
                  STDOUT "bvh, [0-9,]+ bytes\\)[^a-z]+frames +3069 at 100 Hz, 30.680 s.*joints +21 \\(\\+5 end sites\\), 66 channels.*height +1.733 m.*units +cm.*Hips \\[Xposition")
ringside_cli_test(inspect_cmu_bvh ARGS inspect|${RINGSIDE_TAKES_DIR}/01_01.bvh|--json
                  STDOUT "\"jointCount\": 31.*\"name\": \"cmu\"")
ringside_cli_test(inspect_glb ARGS inspect|${OUT}/Boxing_Toes.glb
                  STDOUT "glb, [^)]*\\)[^a-z]+frames +3069 at 100 Hz.*joints +21 \\(\\+5 end sites\\).*1 \\(22 tracks\\).*root travel")
ringside_cli_test(inspect_glb_json ARGS inspect|${OUT}/Boxing_Toes.glb|--json
                  STDOUT "\"animationCount\": 1.*\"frames\": 3069.*\"jointCount\": 21.*\"trackCount\": 22")
# CMU's ASF/AMC takes (committed in assets_raw/cmu): told apart by content, in either order.
set(CMU ${CMAKE_SOURCE_DIR}/assets_raw/cmu)
ringside_cli_test(ingest_asf_amc ARGS ingest|${CMU}/13.asf|${CMU}/13_17.amc|-o|${OUT}/13_17.glb
                  STDOUT "units asf = 0.0564444 m \\(given: the ASF's :units length 0.45.*wrote .*13_17.glb: 31 joints, 4840 frames at 120 Hz \\(40.325 s\\)"
                  FILE ${OUT}/13_17.glb FIXTURE cli_glbs)
ringside_cli_test(ingest_amc_asf_json ARGS ingest|${CMU}/13_18.amc|${CMU}/13.asf|-o|${OUT}/13_18.glb|--json|--rate|60
                  STDOUT "\"frameRate\": 60.0.*\"format\": \"asf/amc\".*\"frames\": 3000.*\"skeletonSha256\": \"eb33390b"
                  FILE ${OUT}/13_18.glb FIXTURE cli_glbs)
ringside_cli_test(inspect_asf_amc ARGS inspect|${CMU}/13_17.amc|${CMU}/13.asf|--no-motion
                  STDOUT "asf/amc, 3,855,764 bytes\\)[^a-z]+frames +4840 at 120 Hz, 40.325 s.*joints +31 \\(\\+7 end sites\\), 62 channels.*facing +12 left/right joint pairs")
ringside_cli_test(error_asf_without_amc ARGS ingest|${CMU}/13.asf|-o|${OUT}/asf_only.glb EXIT 2 NO_FILE ${OUT}/asf_only.glb
                  STDERR "13.asf: error: an ASF skeleton needs its AMC motion")
ringside_cli_test(error_inspect_amc_without_asf ARGS inspect|${CMU}/13_17.amc EXIT 2
                  STDERR "13_17.amc: error: an AMC motion needs its ASF skeleton")
ringside_cli_test(error_two_asf ARGS ingest|${CMU}/13.asf|${CMU}/13.asf|-o|${OUT}/two.glb EXIT 2 NO_FILE ${OUT}/two.glb
                  STDERR "are asf and asf: two files must be an ASF skeleton and its AMC motion")
ringside_cli_test(error_three_inputs ARGS ingest|${CMU}/13.asf|${CMU}/13_17.amc|${CMU}/13_18.amc|-o|${OUT}/three.glb EXIT 2
                  NO_FILE ${OUT}/three.glb)
ringside_cli_test(error_amc_rate ARGS ingest|${CMU}/13.asf|${CMU}/13_17.amc|-o|${OUT}/rate.glb|--rate|0 EXIT 2
                  NO_FILE ${OUT}/rate.glb STDERR "--rate")
set_tests_properties(cli.ingest_Boxing_Toes PROPERTIES FIXTURES_SETUP "cli_glbs;bt_glb")
set_tests_properties(cli.inspect_glb cli.inspect_glb_json PROPERTIES FIXTURES_REQUIRED bt_glb)

# clean (docs/clean.md): the report on the real take, JSON, the picture, inspect's motion figures,
# and its errors (usage 2, bad input 1, nothing written).
ringside_cli_test(clean_help ARGS clean|--help STDOUT "--filter-hz.*--lock-feet.*Exit codes")
ringside_cli_test(clean_real ARGS clean|${OUT}/Boxing_Toes.glb|--repertoire|${CMAKE_SOURCE_DIR}/annotations/repertoire.xml|--lock-feet|--plot|${OUT}/clean.png|-o|${OUT}/bt_clean.glb
                  STDOUT "trim +kept 1.77-30.68 s.*177 calibration pose.*filter +12.0 Hz.*jitter 6383 -> 432 m/s\\^3 \\(14.8x less\\).*punch jab_07 +peak fist speed 6.41 -> 6.17 m/s \\(-3.7%\\).*52 foot contacts.*0.00 cleaned.*0 knee flips"
                  FILE ${OUT}/clean.png)
ringside_cli_test(clean_json ARGS clean|${OUT}/Boxing_Toes.glb|--no-trim|--filter-hz|8|--json|-o|${OUT}/bt_clean8.glb
                  STDOUT "\"chosen\": false.*\"cutoffHz\": 8.0.*\"trim\".*\"applied\": false" FILE ${OUT}/bt_clean8.glb)
ringside_cli_test(clean_inspect ARGS inspect|${OUT}/bt_clean.glb
                  STDOUT "frames +2892 at 100 Hz.*jitter [0-9]+ m/s\\^3, 52 foot contacts sliding 0.00 cm each")
ringside_cli_test(clean_bad_hz ARGS clean|${OUT}/Boxing_Toes.glb|--filter-hz|-3|-o|${OUT}/bt_bad.glb EXIT 2
                  STDERR "filter-hz" NO_FILE ${OUT}/bt_bad.glb)
ringside_cli_test(clean_not_a_take ARGS clean|${CMAKE_SOURCE_DIR}/README.md|-o|${OUT}/bt_bad2.glb EXIT 1
                  STDERR "README.md.*error" NO_FILE ${OUT}/bt_bad2.glb)
# Outputs that would destroy data are refused before any work (docs/index.md, "Outputs").
ringside_cli_test(output_is_input ARGS simplify|${OUT}/Boxing_Toes.glb|-o|${OUT}/Boxing_Toes.glb EXIT 2
                  STDERR "Boxing_Toes.glb: error: is the same file as the input .*would destroy the source")
ringside_cli_test(output_is_device ARGS clean|${OUT}/Boxing_Toes.glb|-o|/dev/null EXIT 2 STDERR "/dev/null: error: is not a regular file")
set_tests_properties(cli.output_is_input cli.output_is_device PROPERTIES FIXTURES_REQUIRED bt_glb)
set_tests_properties(cli.clean_real cli.clean_json cli.clean_bad_hz PROPERTIES FIXTURES_REQUIRED bt_glb)
set_tests_properties(cli.clean_real PROPERTIES FIXTURES_SETUP bt_clean)
set_tests_properties(cli.clean_inspect PROPERTIES FIXTURES_REQUIRED bt_clean)

# lint: the shipped annotations are clean; findings are path:line:col; --json; exit codes.
set(ANN ${CMAKE_SOURCE_DIR}/annotations)
set(XML ${CMAKE_SOURCE_DIR}/tests/data/xml)
ringside_cli_test(lint_help ARGS lint|--help STDOUT "--json.*Exit codes")
ringside_cli_test(lint_shipped ARGS lint|${ANN}/profiles/grinder.xml|${ANN}/profiles/boxer.xml|${ANN}/profiles/puncher.xml|${ANN}/intention_tree.xml|${ANN}/tuning.xml|${CMAKE_SOURCE_DIR}/assets_raw/takes.xml
                  STDERR "lint: 6 files, 0 errors, 0 warnings")
ringside_cli_test(lint_bad_profile ARGS lint|${XML}/bad_profile.xml EXIT 1
                  STDERR "bad_profile.xml:3:3: error: profile.xsd: Element 'skill': \\[facet 'maxInclusive'\\] The value '1.5' is greater than the maximum value allowed \\('1'\\).*lint: 1 file, 1 error")
ringside_cli_test(lint_bad_tree ARGS lint|${XML}/bad_tree.xml EXIT 1
                  STDERR "bad_tree.xml:5:22: error: unknown intention 'moonwalk'.*warning: intention 'recover' is never chosen")
ringside_cli_test(lint_json ARGS lint|${XML}/bad_tree.xml|--json EXIT 1
                  STDOUT "\"errors\": 1,.*\"code\": \"unknown-intention\",.*\"column\": 22,.*\"line\": 5")
ringside_cli_test(lint_unreadable ARGS lint|${XML}/missing.xml EXIT 3 STDERR "missing.xml: error: cannot read")
# The summary counts what was asked and what could not be read (not "1 file, 0 errors").
ringside_cli_test(lint_summary_counts_unreadable ARGS lint|${CMAKE_SOURCE_DIR}/annotations/repertoire.xml|${XML}/missing.xml EXIT 3
                  STDERR "missing.xml: error: cannot read.*lint: 2 files, 1 unreadable, 0 errors")

# Pictures: contact sheet and feature plot of the real take.
ringside_cli_test(sheet_take ARGS sheet|${OUT}/Boxing_Toes.glb|--from|2|--to|4|--step|0.5|-o|${OUT}/sheet.png
                  STDOUT "wrote .*sheet.png: 1 rows" FILE ${OUT}/sheet.png)
ringside_cli_test(plot_take ARGS plot|${OUT}/Boxing_Toes.glb|--from|0|--to|10|-o|${OUT}/plot.png
                  STDOUT "wrote .*plot.png: 0.00-10.00 s" FILE ${OUT}/plot.png)
ringside_cli_test(sheet_bad_step ARGS sheet|${OUT}/Boxing_Toes.glb|--step|0|-o|${OUT}/nosheet.png EXIT 2
                  STDERR "--step must be positive" NO_FILE ${OUT}/nosheet.png)
set_tests_properties(cli.sheet_take cli.plot_take cli.sheet_bad_step PROPERTIES FIXTURES_REQUIRED bt_glb)

# segment: the test repertoire over the real take; lint errors stop it.
ringside_cli_test(segment_test_repertoire ARGS segment|${OUT}/Boxing_Toes.glb|--repertoire|${XML}/test_repertoire.xml|-o|${OUT}/clips.glb
                  STDOUT "wrote .*clips.glb: 9 clips of take 'boxing_toes' \\(5 captured, 4 derived\\).*punch_a_mirror +jab"
                  FILE ${OUT}/clips.glb FIXTURE cli_glbs)
ringside_cli_test(segment_lint_errors ARGS segment|${OUT}/Boxing_Toes.glb|--repertoire|${XML}/bad_tree.xml|-o|${OUT}/noclips.glb EXIT 1
                  STDERR "unknown intention 'moonwalk'.*is not a repertoire" NO_FILE ${OUT}/noclips.glb)
ringside_cli_test(inspect_clips ARGS inspect|${OUT}/clips.glb STDOUT "animations +9.*punch_a_slow: 22 tracks")
set_tests_properties(cli.segment_test_repertoire PROPERTIES FIXTURES_REQUIRED bt_glb FIXTURES_SETUP "cli_glbs;clips_glb")
set_tests_properties(cli.segment_lint_errors PROPERTIES FIXTURES_REQUIRED bt_glb)
set_tests_properties(cli.inspect_clips PROPERTIES FIXTURES_REQUIRED clips_glb)

# retarget (docs/retarget.md): help, bad inputs (a skeleton without arms, an unknown clip: exit 1,
# nothing written), and the test repertoire's clips played on the CMU skeleton of 01_01.
ringside_cli_test(retarget_help ARGS retarget|--help STDOUT "--clip.*--no-lock-feet.*--json.*docs/retarget.md.*Exit codes")
ringside_cli_test(retarget_no_arms ARGS retarget|${OUT}/clips.glb|${OUT}/good.glb|-o|${OUT}/rt_no_arms.glb EXIT 1
                  STDERR "good.glb: error: the target skeleton: cannot find the left arm in the skeleton" NO_FILE ${OUT}/rt_no_arms.glb)
ringside_cli_test(retarget_unknown_clip ARGS retarget|${OUT}/clips.glb|${OUT}/01_01.glb|-o|${OUT}/rt_nope.glb|--clip|nope EXIT 1
                  STDERR "clips.glb: error: has no clip named 'nope'" NO_FILE ${OUT}/rt_nope.glb)
ringside_cli_test(retarget_real ARGS retarget|${OUT}/clips.glb|${OUT}/01_01.glb|-o|${OUT}/clips_on_cmu.glb
                  STDOUT "mapping 23 joints.*RightWrist +-> RightHand +right arm lower.*at rest LHipJoint.*punch_a +0.888x.*wrote .*clips_on_cmu.glb: 9 clips over the skeleton"
                  FILE ${OUT}/clips_on_cmu.glb FIXTURE cli_glbs)
ringside_cli_test(retarget_json ARGS retarget|${OUT}/clips.glb|${OUT}/01_01.glb|-o|${OUT}/clips_on_cmu_json.glb|--clip|punch_a|--json
                  STDOUT "\"clips\": .*\"clip\": \"punch_a\".*\"elbowFlips\": 0.*\"glovePathError\": [0-9.e-]+.*\"kneeFlips\": 0"
                  FILE ${OUT}/clips_on_cmu_json.glb)
set_tests_properties(cli.ingest_good PROPERTIES FIXTURES_SETUP "cli_glbs;good_glb")
set_tests_properties(cli.ingest_01_01 PROPERTIES FIXTURES_SETUP "cli_glbs;cmu_glb")
set_tests_properties(cli.retarget_no_arms PROPERTIES FIXTURES_REQUIRED "clips_glb;good_glb")
set_tests_properties(cli.retarget_unknown_clip cli.retarget_real cli.retarget_json PROPERTIES FIXTURES_REQUIRED "clips_glb;cmu_glb")

# The default repertoire: lint, segment, and its weights are exactly what the tool measures.
ringside_cli_test(lint_repertoire ARGS lint|${ANN}/repertoire.xml STDERR "lint: 1 file, 0 errors, 1 warning")
ringside_cli_test(segment_default ARGS segment|${OUT}/Boxing_Toes.glb|--repertoire|${ANN}/repertoire.xml|-o|${OUT}/default_clips.glb
                  STDOUT "wrote .*default_clips.glb: 36 clips of take 'boxing_toes' \\(35 captured, 1 derived\\)"
                  FILE ${OUT}/default_clips.glb)
ringside_cli_test(segment_weigh ARGS segment|${OUT}/Boxing_Toes.glb|--weigh|${ANN}/repertoire.xml|-o|${OUT}/reweighed.xml
                  STDOUT "measured the attributes of 35 clips" FILE ${OUT}/reweighed.xml)
add_test(NAME cli.repertoire_weights_are_measured
         COMMAND ${CMAKE_COMMAND} -E compare_files ${ANN}/repertoire.xml ${OUT}/reweighed.xml)
ringside_cli_test(segment_suggest ARGS segment|${OUT}/Boxing_Toes.glb|--suggest|--manifest|${CMAKE_SOURCE_DIR}/assets_raw/takes.xml|-o|${OUT}/draft.xml
                  STDOUT "wrote .*draft.xml: [0-9]+ suggested clips of take 'boxing_toes' \\(lead hand right" FILE ${OUT}/draft.xml)
ringside_cli_test(lint_draft ARGS lint|${OUT}/draft.xml STDERR "lint: 1 file, 0 errors")
set_tests_properties(cli.segment_default PROPERTIES FIXTURES_REQUIRED bt_glb FIXTURES_SETUP cli_glbs)
set_tests_properties(cli.segment_weigh cli.segment_suggest PROPERTIES FIXTURES_REQUIRED bt_glb)
set_tests_properties(cli.segment_weigh PROPERTIES FIXTURES_SETUP reweighed)
set_tests_properties(cli.segment_suggest PROPERTIES FIXTURES_SETUP draft)
set_tests_properties(cli.repertoire_weights_are_measured PROPERTIES FIXTURES_REQUIRED reweighed LABELS cli TIMEOUT 60)
set_tests_properties(cli.lint_draft PROPERTIES FIXTURES_REQUIRED draft)

# simplify and error: the budget is met and reported, per clip too; bad budgets and inputs.
ringside_cli_test(simplify_help ARGS simplify|--help STDOUT "--tolerance-mm.*--quantize.*--report.*Exit codes")
ringside_cli_test(error_help ARGS error|--help STDOUT "--virtual-point-mm.*Exit codes")
ringside_cli_test(simplify_take ARGS simplify|${OUT}/Boxing_Toes.glb|-o|${OUT}/bt_simplified.glb|--tolerance-mm|1|--quantize|--report|${OUT}/bt_simplified.json
                  STDOUT "keys +67518 -> .*ratio [4-9]\\.[0-9]+:1.*error +max 0\\.[0-9]+ mm, p99 .*budget 1 mm.*MB/s"
                  FILE ${OUT}/bt_simplified.json FIXTURE cli_glbs)
ringside_cli_test(simplify_clips ARGS simplify|${OUT}/clips.glb|-o|${OUT}/clips_simplified.glb|--tolerance-mm|0.5|--json
                  STDOUT "\"maxMm\": 0\\.[0-4].*\"keysBefore\": [0-9]+" FILE ${OUT}/clips_simplified.glb FIXTURE cli_glbs)
ringside_cli_test(error_simplified ARGS error|${OUT}/Boxing_Toes.glb|${OUT}/bt_simplified.glb|--joints
                  STDOUT "Boxing_Toes: max 0\\.[0-9]+ mm .*over 3069 samples.*LeftWrist +max")
ringside_cli_test(simplify_zero_tolerance ARGS simplify|${OUT}/Boxing_Toes.glb|-o|${OUT}/bt_zero.glb|--tolerance-mm|0 EXIT 2
                  STDERR "tolerance-mm" NO_FILE ${OUT}/bt_zero.glb)
ringside_cli_test(simplify_not_gltf ARGS simplify|${BVH}/good.bvh|-o|${OUT}/bvh_simplified.glb EXIT 1
                  STDERR "good.bvh:.*error: not a readable glTF" NO_FILE ${OUT}/bvh_simplified.glb)
ringside_cli_test(simplify_missing ARGS simplify|${OUT}/missing.glb|-o|${OUT}/missing_out.glb EXIT 3
                  STDERR "missing.glb: error: cannot" NO_FILE ${OUT}/missing_out.glb)
ringside_cli_test(error_other_skeleton ARGS error|${OUT}/Boxing_Toes.glb|${OUT}/good.glb EXIT 1
                  STDERR "good.glb.*error: animation .* animates node '.*', which the source lacks")
set_tests_properties(cli.simplify_take cli.simplify_zero_tolerance cli.simplify_missing PROPERTIES FIXTURES_REQUIRED bt_glb)
set_tests_properties(cli.simplify_take PROPERTIES FIXTURES_SETUP bt_simplified)
set_tests_properties(cli.error_simplified PROPERTIES FIXTURES_REQUIRED "bt_glb;bt_simplified")
set_tests_properties(cli.error_other_skeleton PROPERTIES FIXTURES_REQUIRED "bt_glb;cli_glbs")
set_tests_properties(cli.simplify_clips PROPERTIES FIXTURES_REQUIRED clips_glb)

# simplify --cubic: CUBICSPLINE keys under the same budget, measured by `ringside error` on the file
# read back, and valid glTF by the Khronos validator.
ringside_cli_test(simplify_cubic ARGS simplify|${OUT}/Boxing_Toes.glb|-o|${OUT}/bt_cubic.glb|--tolerance-mm|1|--quantize|--cubic
                  STDOUT "error +max 0\\.[0-9]+ mm, .*budget 1 mm" FILE ${OUT}/bt_cubic.glb)
ringside_cli_test(error_simplified_cubic ARGS error|${OUT}/Boxing_Toes.glb|${OUT}/bt_cubic.glb
                  STDOUT "Boxing_Toes: max 0\\.[0-9]+ mm .*over 3069 samples")
set_tests_properties(cli.simplify_cubic PROPERTIES FIXTURES_REQUIRED bt_glb FIXTURES_SETUP bt_cubic)
set_tests_properties(cli.error_simplified_cubic PROPERTIES FIXTURES_REQUIRED "bt_glb;bt_cubic")
add_test(NAME gltf_validator.simplify_cubic COMMAND node ${CMAKE_SOURCE_DIR}/tests/js/validate.mjs --no-warnings ${OUT}/bt_cubic.glb)
set_tests_properties(gltf_validator.simplify_cubic PROPERTIES FIXTURES_REQUIRED bt_cubic LABELS js TIMEOUT 120
  PASS_REGULAR_EXPRESSION "bt_cubic.glb: 0 errors, 0 warnings")
# three.js samples the cubic file with its own interpolants: within the 1 mm budget at every frame.
add_test(NAME loaders.three_samples_simplify_cubic COMMAND node ${CMAKE_SOURCE_DIR}/tests/js/sample_error.mjs ${OUT}/Boxing_Toes.glb ${OUT}/bt_cubic.glb)
set_tests_properties(loaders.three_samples_simplify_cubic PROPERTIES FIXTURES_REQUIRED "bt_glb;bt_cubic" LABELS js TIMEOUT 120
  PASS_REGULAR_EXPRESSION "three: max 0\\.[0-9]+ mm at .* over 3069 frames")

# gltfpack (npm, tests/js) output, meshopt-compressed, is read and measured by ringside error.
set(GLTFPACK ${CMAKE_SOURCE_DIR}/tests/js/node_modules/.bin/gltfpack)
add_test(NAME cli.error_reads_gltfpack_meshopt
  COMMAND sh -c "'${GLTFPACK}' -i '${OUT}/Boxing_Toes.glb' -o '${OUT}/bt_gltfpack_cc.glb' -af 0 -cc >/dev/null && $<TARGET_FILE:ringside> error '${OUT}/Boxing_Toes.glb' '${OUT}/bt_gltfpack_cc.glb'")
set_tests_properties(cli.error_reads_gltfpack_meshopt PROPERTIES FIXTURES_REQUIRED bt_glb LABELS "cli;js" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "Boxing_Toes: max 1\\.[0-9]+ mm .*over 3069 samples")

# pack: the bout asset from the default repertoire, Draco and plain; bad inputs; two other loaders
# (three.js with draco3d, assimp) agree with ringside inspect; the render draws it.
ringside_cli_test(pack_help ARGS pack|--help STDOUT "--repertoire.*--mesh.*--tolerance-mm.*--no-draco.*Exit codes")
ringside_cli_test(pack_draco ARGS pack|--repertoire|${ANN}/repertoire.xml|-o|${OUT}/bout.glb
                  STDOUT "wrote .*bout.glb: [0-9]+ bytes .*clips +122 from 3 take.*error max 0\\.2[0-5][0-9] mm.*\\(Draco\\).*performer boxing_toes \\(southpaw\\): 43 clips, 7 of them retargeted from another performer; mesh levels: 16000 5000 1500 triangles.*performer cmu13 \\(orthodox\\): 79 clips, 5 of them retargeted.*retargeted 12 clips: worst foot slide 0\\.[0-9]+ mm per contact, worst glove error [0-4]\\.[0-9]+% of an arm at impact, 0 knee/elbow flips"
                  FILE ${OUT}/bout.glb)
ringside_cli_test(pack_plain ARGS pack|--repertoire|${ANN}/repertoire.xml|--no-draco|-o|${OUT}/bout_plain.glb|--json
                  STDOUT "\"clips\": 122.*\"draco\": false" FILE ${OUT}/bout_plain.glb)
set_tests_properties(cli.pack_draco PROPERTIES FIXTURES_SETUP "cli_glbs;bout_glb")
set_tests_properties(cli.pack_plain PROPERTIES FIXTURES_SETUP "cli_glbs;bout_plain_glb")
# Every clip the default bout borrows between its two performers, within the figures.
add_test(NAME cli.bout_retargeted_clips_within_the_figures
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ringside> -DASSET=${OUT}/bout_plain.glb -DOUT=${OUT}/bout_plain.retarget.json -DMIN=12
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/retarget_figures.cmake)
set_tests_properties(cli.bout_retargeted_clips_within_the_figures PROPERTIES FIXTURES_REQUIRED bout_plain_glb LABELS cli TIMEOUT 120)
ringside_cli_test(pack_missing_repertoire ARGS pack|--repertoire|${OUT}/missing.xml|-o|${OUT}/bout_missing.glb EXIT 3
                  STDERR "missing.xml: error: cannot" NO_FILE ${OUT}/bout_missing.glb)
ringside_cli_test(pack_not_a_repertoire ARGS pack|--repertoire|${CMAKE_SOURCE_DIR}/assets_raw/takes.xml|-o|${OUT}/bout_takes.glb EXIT 1
                  STDERR "takes.xml.*error: is not a repertoire" NO_FILE ${OUT}/bout_takes.glb)
ringside_cli_test(pack_bad_mesh ARGS pack|--repertoire|${CMAKE_SOURCE_DIR}/tests/data/bout/mini_repertoire.xml|--mesh|${BVH}/good.bvh|-o|${OUT}/bout_badmesh.glb EXIT 1
                  STDERR "good.bvh.*error: cannot read the mesh" NO_FILE ${OUT}/bout_badmesh.glb)
ringside_cli_test(pack_mesh_several_performers ARGS pack|--repertoire|${ANN}/repertoire.xml|--mesh|${BVH}/good.bvh|-o|${OUT}/bout_mesh2.glb EXIT 2
                  STDERR "--mesh with several performers \\(boxing_toes, cmu13, ...\\): an imported mesh fits one skeleton" NO_FILE ${OUT}/bout_mesh2.glb)
ringside_cli_test(pack_zero_tolerance ARGS pack|--repertoire|${ANN}/repertoire.xml|--tolerance-mm|0|-o|${OUT}/bout_zero.glb EXIT 2
                  STDERR "tolerance-mm" NO_FILE ${OUT}/bout_zero.glb)
ringside_cli_test(render_bout ARGS render|${OUT}/bout.glb|-o|${OUT}/boxer.png|--size|200
                  STDOUT "wrote .*boxer.png: [0-9]+ vertices, 16000 triangles, [1-9][0-9]+ pixels drawn" FILE ${OUT}/boxer.png)
ringside_cli_test(render_unknown_clip ARGS render|${OUT}/bout.glb|-o|${OUT}/boxer_none.png|--clip|nope EXIT 1
                  STDERR "has no animation named 'nope'" NO_FILE ${OUT}/boxer_none.png)
ringside_cli_test(inspect_bout ARGS inspect|${OUT}/bout.glb
                  STDOUT "bout.glb \\(glb, [^)]*\\)[^a-z]+clips +122, [0-9]+\\.[0-9]+ s in all \\(0\\.[0-9]+ to [0-9]\\.[0-9]+ s each\\) at 100 Hz, [0-9]+ tracks, [0-9,]+ keys[^a-z]+mesh +boxing_toes_boxer: [0-9,]+ vertices, 16,000 triangles in 5 primitives, skin of 21 joints, Draco, 3 levels of detail[^a-z]+materials +skin hair gloves trunks shoes[^a-z]+performers +2[^a-z]+boxing_toes: southpaw, 21 joints \\(\\+5 end sites\\), skin of 21 joints, 43 clips.*uppercut: boxing_toes/cmu_uppercut_01 \\(retargeted\\).*cmu13: orthodox, 31 joints \\(\\+7 end sites\\), skin of 31 joints, 79 clips.*block: cmu13/block_01 \\(retargeted\\).*clips per action \\(captured\\+derived\\+retargeted\\)[^a-z]+boxing_toes +cmu13 +captured in all[^a-z]+guard +1\\+0\\+0 +2\\+0\\+0 +3.*jab +7\\+0\\+0 +6\\+0\\+0 +13[^a-z]+cross +1\\+0\\+0 +10\\+0\\+0 +11[^a-z]+hook +1\\+0\\+0 +5\\+0\\+0 +6[^a-z]+uppercut +0\\+0\\+7 +7\\+0\\+0 +7.*joints +52 \\(\\+12 end sites\\).*animations +122 ")
set_tests_properties(cli.render_bout cli.render_unknown_clip cli.inspect_bout PROPERTIES FIXTURES_REQUIRED bout_glb)

find_program(NODE node REQUIRED)
find_program(ASSIMP assimp REQUIRED)
set(JS ${CMAKE_SOURCE_DIR}/tests/js)
# simplify --meshopt read by three.js (GLTFLoader with meshoptimizer's JS/wasm decoder, its mixer and
# matrices; tests/js/meshopt_check.mjs) at ACL's error: with the quaternions renormalized, as the
# runtime samples them, within 0.32 / p99 0.09 mm; as three.js plays them (not renormalized: a
# normalized int16 key is off unit length by up to ~1e-4, which scales every bone below it), within
# the same bounds when simplify is given p99 0.085 mm (docs/simplify.md).
add_test(NAME loaders.three_reads_simplify_meshopt_at_acl_error
  COMMAND sh -c "$<TARGET_FILE:ringside> simplify '${OUT}/Boxing_Toes.glb' -o '${OUT}/bt_meshopt_acl.glb' --tolerance-mm 0.32 --p99-mm 0.09 --quantize --meshopt -q && '${NODE}' '${CMAKE_SOURCE_DIR}/tests/js/meshopt_check.mjs' --source '${OUT}/Boxing_Toes.glb' --lossy '${OUT}/bt_meshopt_acl.glb' --rate 100 --max 0.32 --p99 0.09 --normalize")
add_test(NAME loaders.three_plays_simplify_meshopt_at_acl_error
  COMMAND sh -c "$<TARGET_FILE:ringside> simplify '${OUT}/Boxing_Toes.glb' -o '${OUT}/bt_meshopt_acl_margin.glb' --tolerance-mm 0.32 --p99-mm 0.085 --quantize --meshopt -q && '${NODE}' '${CMAKE_SOURCE_DIR}/tests/js/meshopt_check.mjs' --source '${OUT}/Boxing_Toes.glb' --lossy '${OUT}/bt_meshopt_acl_margin.glb' --rate 100 --max 0.32 --p99 0.09")
set_tests_properties(loaders.three_reads_simplify_meshopt_at_acl_error loaders.three_plays_simplify_meshopt_at_acl_error
  PROPERTIES FIXTURES_REQUIRED bt_glb LABELS "cli;js" TIMEOUT 120
  PASS_REGULAR_EXPRESSION "three.js \\(meshopt decoded\\): 26 nodes, 3069 frames.*within the bounds")

add_test(NAME loaders.three_draco_agrees_with_inspect
  COMMAND sh -c "$<TARGET_FILE:ringside> inspect '${OUT}/bout.glb' --json > '${OUT}/bout.inspect.json' && '${NODE}' '${JS}/compare_loaders.mjs' --inspect '${OUT}/bout.inspect.json' --three '${OUT}/bout.glb'")
add_test(NAME loaders.three_and_assimp_plain_agree_with_inspect
  COMMAND sh -c "$<TARGET_FILE:ringside> inspect '${OUT}/bout_plain.glb' --json > '${OUT}/bout_plain.inspect.json' && '${ASSIMP}' dump '${OUT}/bout_plain.glb' '${OUT}/bout_plain.assimp.xml' >/dev/null && '${NODE}' '${JS}/compare_loaders.mjs' --inspect '${OUT}/bout_plain.inspect.json' --three '${OUT}/bout_plain.glb' --assimp-dump '${OUT}/bout_plain.assimp.xml'")
set_tests_properties(loaders.three_draco_agrees_with_inspect PROPERTIES FIXTURES_REQUIRED bout_glb LABELS js TIMEOUT 300
  PASS_REGULAR_EXPRESSION "three: 52 joints, 122 animations")
set_tests_properties(loaders.three_and_assimp_plain_agree_with_inspect PROPERTIES FIXTURES_REQUIRED bout_plain_glb LABELS js TIMEOUT 300
  PASS_REGULAR_EXPRESSION "three: 52 joints, 122 animations.*assimp: 52 joints, 122 animations")
# The validator over both, explicitly (gltf_validator.test_outputs also covers them).
add_test(NAME gltf_validator.bout_draco_and_plain
  COMMAND ${NODE} ${JS}/validate.mjs --no-warnings ${OUT}/bout.glb ${OUT}/bout_plain.glb)
set_tests_properties(gltf_validator.bout_draco_and_plain PROPERTIES FIXTURES_REQUIRED "bout_glb;bout_plain_glb" LABELS js TIMEOUT 300
  PASS_REGULAR_EXPRESSION "bout.glb: 0 errors, 0 warnings.*bout_plain.glb: 0 errors, 0 warnings")

# The runtime tests' mini bout asset is exactly what tests/data/bout/make packs from the project's
# own synthetic take (provenance and pack determinism, without the raw takes).
set(MINI ${CMAKE_SOURCE_DIR}/tests/data/bout)
ringside_cli_test(mini_bout_pack ARGS pack|--repertoire|${MINI}/mini_repertoire.xml|--spacing-mm|14|-q|-o|${OUT}/mini_bout.glb
                  FILE ${OUT}/mini_bout.glb FIXTURE mini_bout)
add_test(NAME cli.mini_bout_is_reproducible COMMAND ${CMAKE_COMMAND} -E compare_files ${MINI}/mini_bout.glb ${OUT}/mini_bout.glb)
set_tests_properties(cli.mini_bout_is_reproducible PROPERTIES FIXTURES_REQUIRED mini_bout LABELS cli TIMEOUT 60)
# Determinism across thread counts (docs/reliability.md): the pack on one thread is the same file.
ringside_cli_test(mini_bout_pack_one_thread ARGS pack|--repertoire|${MINI}/mini_repertoire.xml|--spacing-mm|14|-q|-o|${OUT}/mini_bout_t1.glb
                  FILE ${OUT}/mini_bout_t1.glb FIXTURE mini_bout_t1)
set_tests_properties(cli.mini_bout_pack_one_thread PROPERTIES ENVIRONMENT RINGSIDE_THREADS=1)
add_test(NAME cli.mini_bout_same_on_one_thread COMMAND ${CMAKE_COMMAND} -E compare_files ${MINI}/mini_bout.glb ${OUT}/mini_bout_t1.glb)
set_tests_properties(cli.mini_bout_same_on_one_thread PROPERTIES FIXTURES_REQUIRED mini_bout_t1 LABELS cli TIMEOUT 60)

# sim: headless bouts on the mini asset; determinism, shards, errors (no output file on failure).
set(PROF ${CMAKE_SOURCE_DIR}/annotations/profiles)
set(SIM sim|--assets|${MINI}/mini_bout.glb|--red|${PROF}/boxer.xml|--blue|${PROF}/puncher.xml|--rounds|1|--bouts|4)
ringside_cli_test(sim_help ARGS sim|--help STDOUT "--bouts.*--learn.*--shard.*Exit codes")
ringside_cli_test(sim_run ARGS ${SIM}|--json|${OUT}/sim_a.json|--log|${OUT}/sim_a.jsonl
                  STDOUT "sim: 4 bouts \\(Boxer vs Puncher\\).*wins +red [0-9]+, blue [0-9]+, draws [0-9]+" FILE ${OUT}/sim_a.json FIXTURE sim_a)
ringside_cli_test(sim_run_again ARGS ${SIM}|--json|${OUT}/sim_b.json FILE ${OUT}/sim_b.json FIXTURE sim_b)
ringside_cli_test(sim_one_thread ARGS ${SIM}|--json|${OUT}/sim_t1.json FILE ${OUT}/sim_t1.json FIXTURE sim_t1)
set_tests_properties(cli.sim_one_thread PROPERTIES ENVIRONMENT RINGSIDE_THREADS=1)
add_test(NAME cli.sim_same_json_on_one_thread COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/sim_a.json ${OUT}/sim_t1.json)
set_tests_properties(cli.sim_same_json_on_one_thread PROPERTIES FIXTURES_REQUIRED "sim_a;sim_t1" LABELS cli TIMEOUT 60)
ringside_cli_test(sim_other_seed ARGS ${SIM}|--seed|2|--json|${OUT}/sim_c.json FILE ${OUT}/sim_c.json FIXTURE sim_c)
ringside_cli_test(sim_shard_1 ARGS ${SIM}|--shard|1/2|--json|${OUT}/sim_s1.json FILE ${OUT}/sim_s1.json FIXTURE sim_s1)
ringside_cli_test(sim_shard_2 ARGS ${SIM}|--shard|2/2|--json|${OUT}/sim_s2.json FILE ${OUT}/sim_s2.json FIXTURE sim_s2)
ringside_cli_test(sim_merge ARGS sim|merge|${OUT}/sim_s1.json|${OUT}/sim_s2.json|-o|${OUT}/sim_merged.json
                  STDOUT "merged 4 bouts from 2 files" FILE ${OUT}/sim_merged.json FIXTURE sim_merged)
set_tests_properties(cli.sim_merge PROPERTIES FIXTURES_REQUIRED "sim_s1;sim_s2")
add_test(NAME cli.sim_same_seed_same_json COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/sim_a.json ${OUT}/sim_b.json)
# Fails when the outputs are the same and when a run failed (its output is then missing).
add_test(NAME cli.sim_other_seed_differs COMMAND ${CMAKE_COMMAND} -DA=${OUT}/sim_a.json -DB=${OUT}/sim_c.json -P ${CMAKE_CURRENT_SOURCE_DIR}/outputs_differ.cmake)
add_test(NAME cli.sim_shards_merge_to_the_unsharded_run COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/sim_a.json ${OUT}/sim_merged.json)
set_tests_properties(cli.sim_same_seed_same_json PROPERTIES FIXTURES_REQUIRED "sim_a;sim_b" LABELS cli TIMEOUT 60)
set_tests_properties(cli.sim_other_seed_differs PROPERTIES FIXTURES_REQUIRED "sim_a;sim_c" LABELS cli TIMEOUT 60)
set_tests_properties(cli.sim_shards_merge_to_the_unsharded_run PROPERTIES FIXTURES_REQUIRED "sim_a;sim_merged" LABELS cli TIMEOUT 60)
# The shipped intention_tree.xml and tuning.xml are the defaults: naming them changes nothing.
ringside_cli_test(sim_tree_xml ARGS ${SIM}|--tree|${ANN}/intention_tree.xml|--tuning|${ANN}/tuning.xml|--json|${OUT}/sim_tree.json
                  FILE ${OUT}/sim_tree.json FIXTURE sim_tree)
add_test(NAME cli.sim_tree_xml_is_the_builtin_tree COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/sim_a.json ${OUT}/sim_tree.json)
set_tests_properties(cli.sim_tree_xml_is_the_builtin_tree PROPERTIES FIXTURES_REQUIRED "sim_a;sim_tree" LABELS cli TIMEOUT 60)
# --tuning: variants of the shipped tuning.xml (made from it at test time): slower decisions change
# the bouts; a broken relation is a lint error at its file:line; a file of another kind is refused.
function(ringside_tuning_variant name from to)
  add_test(NAME cli.tuning_variant_${name}
           COMMAND ${CMAKE_COMMAND} -DIN=${ANN}/tuning.xml -DOUT=${OUT}/tuning_${name}.xml "-DFROM=${from}" "-DTO=${to}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tuning_variant.cmake)
  set_tests_properties(cli.tuning_variant_${name} PROPERTIES FIXTURES_SETUP tuning_${name} LABELS cli TIMEOUT 60)
endfunction()
ringside_tuning_variant(slow "decisionPeriodS=\"0.1\"" "decisionPeriodS=\"0.3\"")
ringside_tuning_variant(bad "riseMaxS=\"8\"" "riseMaxS=\"12\"")
ringside_cli_test(sim_tuning ARGS ${SIM}|--tuning|${OUT}/tuning_slow.xml|--json|${OUT}/sim_tuning.json FILE ${OUT}/sim_tuning.json FIXTURE sim_tuning)
set_tests_properties(cli.sim_tuning PROPERTIES FIXTURES_REQUIRED tuning_slow)
add_test(NAME cli.sim_tuning_changes_the_bouts COMMAND ${CMAKE_COMMAND} -DA=${OUT}/sim_a.json -DB=${OUT}/sim_tuning.json
         -P ${CMAKE_CURRENT_SOURCE_DIR}/outputs_differ.cmake)
set_tests_properties(cli.sim_tuning_changes_the_bouts PROPERTIES FIXTURES_REQUIRED "sim_a;sim_tuning" LABELS cli TIMEOUT 60)
ringside_cli_test(sim_tuning_lint_error ARGS ${SIM}|--tuning|${OUT}/tuning_bad.xml|--json|${OUT}/sim_tuning_bad.json EXIT 1
                  STDERR "tuning_bad.xml:[0-9]+:[0-9]+: error: riseMaxS 12.000 must lie below the count" NO_FILE ${OUT}/sim_tuning_bad.json)
set_tests_properties(cli.sim_tuning_lint_error PROPERTIES FIXTURES_REQUIRED tuning_bad)
ringside_cli_test(sim_tuning_not_tuning ARGS ${SIM}|--tuning|${PROF}/boxer.xml EXIT 1 STDERR "boxer.xml: error: is not a tuning file")
ringside_cli_test(lint_bad_tuning ARGS lint|${OUT}/tuning_bad.xml EXIT 1 STDERR "tuning_bad.xml:[0-9]+:[0-9]+: error: riseMaxS.*lint: 1 file, 1 error")
set_tests_properties(cli.lint_bad_tuning PROPERTIES FIXTURES_REQUIRED tuning_bad)
ringside_cli_test(sim_tree_not_a_tree ARGS ${SIM}|--tree|${PROF}/boxer.xml EXIT 1 STDERR "boxer.xml: error: is not an intention tree")
ringside_cli_test(sim_log_lines ARGS sim|merge|${OUT}/sim_a.jsonl|-o|${OUT}/sim_nolog.json EXIT 1
                  STDERR "sim_a.jsonl: error: is not the --json output" NO_FILE ${OUT}/sim_nolog.json)
set_tests_properties(cli.sim_log_lines PROPERTIES FIXTURES_REQUIRED sim_a)
ringside_cli_test(lint_bad_learning ARGS lint|${XML}/bad_learning.xml EXIT 1
                  STDERR "bad_learning.xml:10:49: error: the adjustment bounds must hold 1 \\(minAlpha 2.000, maxAlpha 5.000\\).*bad_learning.xml:12:37: error: adjustment 7.000 lies outside the learning bounds")
ringside_cli_test(sim_bad_ring ARGS ${SIM}|--ring-m|1|--json|${OUT}/sim_ring.json EXIT 2 STDERR "--ring-m must be" NO_FILE ${OUT}/sim_ring.json)
ringside_cli_test(sim_zero_bouts ARGS sim|--assets|${MINI}/mini_bout.glb|--red|${PROF}/boxer.xml|--blue|${PROF}/puncher.xml|--bouts|0|--json|${OUT}/sim_zero.json
                  EXIT 2 STDERR "--bouts must be at least 1" NO_FILE ${OUT}/sim_zero.json)
ringside_cli_test(sim_bad_profile ARGS sim|--assets|${MINI}/mini_bout.glb|--red|${XML}/bad_profile.xml|--blue|${PROF}/puncher.xml|--json|${OUT}/sim_bad.json
                  EXIT 1 STDERR "bad_profile.xml:3:3: error: profile.xsd" NO_FILE ${OUT}/sim_bad.json)
ringside_cli_test(sim_not_a_bout ARGS sim|--assets|${CMAKE_SOURCE_DIR}/tests/data/not_gltf.glb|--red|${PROF}/boxer.xml|--blue|${PROF}/puncher.xml|--json|${OUT}/sim_nb.json
                  EXIT 1 STDERR "not_gltf.glb:1:1: error: not a readable glTF" NO_FILE ${OUT}/sim_nb.json)
ringside_cli_test(sim_missing_assets ARGS sim|--assets|${OUT}/no_such_bout.glb|--red|${PROF}/boxer.xml|--blue|${PROF}/puncher.xml
                  EXIT 3 STDERR "no_such_bout.glb: error: cannot read")
ringside_cli_test(sim_learn_sharded ARGS ${SIM}|--learn|--shard|1/2|--json|${OUT}/sim_ls.json EXIT 2
                  STDERR "learning run is sequential" NO_FILE ${OUT}/sim_ls.json)
file(MAKE_DIRECTORY ${OUT}/learned)
ringside_cli_test(sim_learn_saves ARGS ${SIM}|--learn|--save-adjustments|${OUT}/learned|--json|${OUT}/sim_learn.json
                  FILE ${OUT}/learned/red.xml FIXTURE learned)
ringside_cli_test(lint_learned ARGS lint|${OUT}/learned/red.xml|${OUT}/learned/blue.xml STDERR "lint: 2 files, 0 errors, 0 warnings")
ringside_cli_test(sim_from_learned ARGS sim|--assets|${MINI}/mini_bout.glb|--red|${OUT}/learned/red.xml|--blue|${OUT}/learned/blue.xml|--rounds|1
                  STDOUT "sim: 1 bout \\(Boxer vs Puncher\\)")
set_tests_properties(cli.lint_learned cli.sim_from_learned PROPERTIES FIXTURES_REQUIRED learned)
# Defaults (tools/ringside/defaults.hpp): with no --red/--blue the shipped profiles, boxer vs
# puncher, from the working directory's annotations/profiles when it has one, else from the source
# tree; the working-directory rule is shown by a folder whose "boxer.xml" is the puncher and vice versa.
ringside_cli_test(sim_default_profiles ARGS sim|--assets|${MINI}/mini_bout.glb|--rounds|1 STDOUT "sim: 1 bout \\(Boxer vs Puncher\\)")
configure_file(${PROF}/puncher.xml ${OUT}/swapped/annotations/profiles/boxer.xml COPYONLY)
configure_file(${PROF}/boxer.xml ${OUT}/swapped/annotations/profiles/puncher.xml COPYONLY)
ringside_cli_test(sim_default_profiles_from_working_directory ARGS sim|--assets|${MINI}/mini_bout.glb|--rounds|1
                  STDOUT "sim: 1 bout \\(Puncher vs Boxer\\)")
set_tests_properties(cli.sim_default_profiles_from_working_directory PROPERTIES WORKING_DIRECTORY ${OUT}/swapped)
# The default asset (build/assets/bout.glb under the working directory) missing: how to make it.
ringside_cli_test(sim_missing_default_assets ARGS sim|--rounds|1|--json|${OUT}/sim_noasset.json EXIT 3
                  STDERR "build/assets/bout.glb: error: no bout asset here \\(the default --assets\\); make it with scripts/setup or `ringside pack"
                  NO_FILE ${OUT}/sim_noasset.json)

# The realism meter (docs/realism.md): every measure in sim --realism --json, and the same bout's
# results with and without it.
ringside_cli_test(sim_realism ARGS ${SIM}|--realism|--json|${OUT}/sim_realism.json STDOUT "realism: 4 bouts.*hips distance within 0.9-1.4 m.*CompuBox.*round 1 +red"
                  FILE ${OUT}/sim_realism.json FIXTURE sim_realism)
add_test(NAME cli.sim_realism_has_every_measure COMMAND ${CMAKE_COMMAND} -DSIM=${OUT}/sim_realism.json -P ${CMAKE_CURRENT_SOURCE_DIR}/realism_check.cmake)
set_tests_properties(cli.sim_realism_has_every_measure PROPERTIES FIXTURES_REQUIRED sim_realism LABELS cli TIMEOUT 60)
# --realism shards carry the meter's sums per bout, so the merge recomputes summary.realism: merged ==
# unsharded byte for byte with --realism too.
ringside_cli_test(sim_realism_shard_1 ARGS ${SIM}|--realism|--shard|1/2|-q|--json|${OUT}/sim_rs1.json FILE ${OUT}/sim_rs1.json FIXTURE sim_rs1)
ringside_cli_test(sim_realism_shard_2 ARGS ${SIM}|--realism|--shard|2/2|-q|--json|${OUT}/sim_rs2.json FILE ${OUT}/sim_rs2.json FIXTURE sim_rs2)
ringside_cli_test(sim_realism_merge ARGS sim|merge|${OUT}/sim_rs2.json|${OUT}/sim_rs1.json|-o|${OUT}/sim_rmerged.json
                  STDOUT "merged 4 bouts from 2 files" FILE ${OUT}/sim_rmerged.json FIXTURE sim_rmerged)
set_tests_properties(cli.sim_realism_merge PROPERTIES FIXTURES_REQUIRED "sim_rs1;sim_rs2")
add_test(NAME cli.sim_realism_shards_merge_to_the_unsharded_run COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/sim_realism.json ${OUT}/sim_rmerged.json)
set_tests_properties(cli.sim_realism_shards_merge_to_the_unsharded_run PROPERTIES FIXTURES_REQUIRED "sim_realism;sim_rmerged" LABELS cli TIMEOUT 60)
# Limits (docs/reliability.md "Memory at scale"): rounds, bouts x rounds, a strict --shard (empty outputs: hostile.wrap).
set(SIM_BASE sim|--assets|${MINI}/mini_bout.glb|--red|${PROF}/boxer.xml|--blue|${PROF}/puncher.xml)
ringside_cli_test(sim_rounds_beyond_limit ARGS ${SIM_BASE}|--rounds|16|--json|${OUT}/sim_r16.json EXIT 2
                  STDERR "ringside sim: error: --rounds 16 is more than 15" NO_FILE ${OUT}/sim_r16.json)
ringside_cli_test(sim_bout_rounds_beyond_limit ARGS ${SIM_BASE}|--rounds|12|--bouts|300000|--json|${OUT}/sim_br.json EXIT 2
                  STDERR "--bouts x --rounds is 3600000, more than 3000000" NO_FILE ${OUT}/sim_br.json)
ringside_cli_test(sim_shard_trailing_text ARGS ${SIM}|--shard|1/2x|--json|${OUT}/sim_s2x.json EXIT 2 STDERR "--shard takes K/N" NO_FILE ${OUT}/sim_s2x.json)
ringside_cli_test(sim_realism_frames_alone ARGS ${SIM}|--realism-frames|60 EXIT 2 STDERR "--realism-frames takes a count of frames, with --realism")

# bout: the viewer headless (EGL on Mesa); the same command gives the same frames.
if(TARGET ringside_viewer)
  set(BOUT bout|--assets|${MINI}/mini_bout.glb|--red|${PROF}/boxer.xml|--blue|${PROF}/puncher.xml|--headless|--frames|3|--size|160x90)
  ringside_cli_test(bout_help ARGS bout|--help STDOUT "--headless.*--frames.*--out.*--size.*Exit codes")
  ringside_cli_test(bout_headless ARGS ${BOUT}|--out|${OUT}/frames_a STDOUT "wrote 3 frames \\(160x90\\)" FILE ${OUT}/frames_a/frame_00002.png FIXTURE frames_a)
  # The same command twice: every frame of two seconds of bout at the default size is the same.
  set(BOUT_LONG bout|--assets|${MINI}/mini_bout.glb|--red|${PROF}/boxer.xml|--blue|${PROF}/puncher.xml|--headless|--frames|60|--size|640x360)
  ringside_cli_test(bout_headless_long ARGS ${BOUT_LONG}|--out|${OUT}/frames_long_a FILE ${OUT}/frames_long_a/frame_00059.png FIXTURE frames_long_a)
  ringside_cli_test(bout_headless_long_again ARGS ${BOUT_LONG}|--out|${OUT}/frames_long_b FILE ${OUT}/frames_long_b/frame_00059.png FIXTURE frames_long_b)
  add_test(NAME cli.bout_same_command_same_frames COMMAND ${CMAKE_COMMAND} -DA=${OUT}/frames_long_a -DB=${OUT}/frames_long_b -DCOUNT=60
           -P ${CMAKE_CURRENT_SOURCE_DIR}/same_frames.cmake)
  set_tests_properties(cli.bout_same_command_same_frames PROPERTIES FIXTURES_REQUIRED "frames_long_a;frames_long_b" LABELS "cli;viewer" TIMEOUT 60)
  # Defaults: no --red/--blue is boxer vs puncher (the same frames as naming them); no default asset, how to make it.
  ringside_cli_test(bout_default_profiles ARGS bout|--assets|${MINI}/mini_bout.glb|--headless|--frames|3|--size|160x90|--out|${OUT}/frames_d
                    FILE ${OUT}/frames_d/frame_00002.png FIXTURE frames_d)
  add_test(NAME cli.bout_default_profiles_are_boxer_and_puncher COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/frames_a/frame_00002.png ${OUT}/frames_d/frame_00002.png)
  set_tests_properties(cli.bout_default_profiles_are_boxer_and_puncher PROPERTIES FIXTURES_REQUIRED "frames_a;frames_d" LABELS "cli;viewer" TIMEOUT 60)
  # --tuning and --tree: accepted (a slower-deciding bout still renders), and a lint error stops it.
  ringside_cli_test(bout_tuning ARGS ${BOUT}|--tuning|${OUT}/tuning_slow.xml|--tree|${ANN}/intention_tree.xml|--out|${OUT}/frames_tuning
                    STDOUT "wrote 3 frames \\(160x90\\)" FILE ${OUT}/frames_tuning/frame_00002.png)
  set_tests_properties(cli.bout_tuning PROPERTIES FIXTURES_REQUIRED tuning_slow)
  ringside_cli_test(bout_tuning_lint_error ARGS ${BOUT}|--tuning|${OUT}/tuning_bad.xml|--out|${OUT}/frames_tuning_bad EXIT 1
                    STDERR "tuning_bad.xml:[0-9]+:[0-9]+: error: riseMaxS" NO_FILE ${OUT}/frames_tuning_bad/frame_00000.png)
  set_tests_properties(cli.bout_tuning_lint_error PROPERTIES FIXTURES_REQUIRED tuning_bad)
  ringside_cli_test(bout_missing_default_assets ARGS bout|--headless|--frames|1|--out|${OUT}/frames_noasset EXIT 3
                    STDERR "build/assets/bout.glb: error: no bout asset here.*scripts/setup" NO_FILE ${OUT}/frames_noasset/frame_00000.png)
  ringside_cli_test(bout_exr ARGS ${BOUT}|--exr|--out|${OUT}/frames_exr FILE ${OUT}/frames_exr/frame_00002.exr FIXTURE frames_exr)
  add_test(NAME cli.bout_exr_reads_back_with_depth COMMAND ringside_exr_check ${OUT}/frames_exr/frame_00002.exr 0.1 60)
  set_tests_properties(cli.bout_exr_reads_back_with_depth PROPERTIES FIXTURES_REQUIRED frames_exr LABELS "cli;viewer" TIMEOUT 60
    PASS_REGULAR_EXPRESSION "160x90: Z [0-9.]+ \\.\\. [0-9.]+ m, nearest in the middle")
  find_program(FFMPEG ffmpeg)
  if(FFMPEG)
    ringside_cli_test(bout_video ARGS ${BOUT}|--out|${OUT}/frames_v|--video|${OUT}/bout.mp4 STDOUT "wrote .*bout.mp4 \\(H.264" FILE ${OUT}/bout.mp4)
  else()
    ringside_cli_test(bout_video ARGS ${BOUT}|--out|${OUT}/frames_v|--video|${OUT}/bout.mp4 EXIT 3
                      STDERR "ringside bout: error: no video: ffmpeg is not installed" NO_FILE ${OUT}/bout.mp4 FILE ${OUT}/frames_v/frame_00002.png)
  endif()
  # Issue 24: limits and usage errors found before any work (no frame written).
  ringside_cli_test(bout_a_billion_frames ARGS bout|--assets|${MINI}/mini_bout.glb|--headless|--frames|1000000000|--out|${OUT}/frames_billion EXIT 2
                    STDERR "^ringside bout: error: --frames 1000000000 is more than an hour of the bout at 30 fps \\(108000 frames at most\\)"
                    NO_FILE ${OUT}/frames_billion)
  ringside_cli_test(bout_video_with_exr ARGS ${BOUT}|--exr|--video|${OUT}/exr.mp4|--out|${OUT}/frames_exr_video EXIT 2
                    STDERR "^ringside bout: error: --video encodes PNG frames: leave out --exr" NO_FILE ${OUT}/frames_exr_video)
  ringside_cli_test(bout_seed_minus_one ARGS ${BOUT}|--seed|-1|--out|${OUT}/frames_seed EXIT 2
                    STDERR "^ringside bout: error: --seed: '-1' is not a number of zero or more" NO_FILE ${OUT}/frames_seed)
  ringside_cli_test(bout_size_with_junk ARGS bout|--assets|${MINI}/mini_bout.glb|--headless|--size|640x360junk|--out|${OUT}/frames_junk EXIT 2
                    STDERR "^ringside bout: error: --size takes WIDTHxHEIGHT" NO_FILE ${OUT}/frames_junk)
  ringside_cli_test(bout_export_dev_full ARGS ${BOUT}|--export|/dev/full|--out|${OUT}/frames_full EXIT 2
                    STDERR "^/dev/full: error: is not a regular file" NO_FILE ${OUT}/frames_full)
  # The replay: validator-clean, and three.js sees two skinned boxers, the ring and the span's length.
  ringside_cli_test(bout_export ARGS ${BOUT}|--out|${OUT}/frames_x|--export|${OUT}/replay.glb STDOUT "wrote .*replay.glb: the ring, both boxers and 3 frames"
                    FILE ${OUT}/replay.glb FIXTURE replay_glb)
  add_test(NAME gltf_validator.replay COMMAND ${NODE} ${JS}/validate.mjs --no-warnings ${OUT}/replay.glb)
  set_tests_properties(gltf_validator.replay PROPERTIES FIXTURES_REQUIRED replay_glb LABELS "js;viewer" TIMEOUT 120
    PASS_REGULAR_EXPRESSION "replay.glb: 0 errors, 0 warnings")
  add_test(NAME loaders.three_plays_the_replay COMMAND ${NODE} ${JS}/replay_check.mjs ${OUT}/replay.glb)
  set_tests_properties(loaders.three_plays_the_replay PROPERTIES FIXTURES_REQUIRED replay_glb LABELS "js;viewer" TIMEOUT 120
    PASS_REGULAR_EXPRESSION "three: 2 skinned boxers \\(21 and 21 bones\\), ring present, 1 animation: bout 0.0667 s")
  # The replay carries the realism meter's input: inspect prints its table, and it agrees with the
  # live meter of sim --realism over the same span (seed 1, 60 frames).
  ringside_cli_test(bout_export_realism ARGS bout|--assets|${MINI}/mini_bout.glb|--red|${PROF}/boxer.xml|--blue|${PROF}/puncher.xml|--headless|--frames|60|--size|160x90|--out|${OUT}/frames_realism|--export|${OUT}/replay_realism.glb
                    FILE ${OUT}/replay_realism.glb FIXTURE replay_realism)
  ringside_cli_test(inspect_replay_realism ARGS inspect|${OUT}/replay_realism.glb
                    STDOUT "realism \\(0.0 min of frames\\).*hips distance within 0.9-1.4 m.*CompuBox.*overall: (PASS|FAIL)")
  set_tests_properties(cli.inspect_replay_realism PROPERTIES FIXTURES_REQUIRED replay_realism)
  add_test(NAME cli.inspect_replay_realism_json
           COMMAND sh -c "$<TARGET_FILE:ringside> inspect '${OUT}/replay_realism.glb' --json > '${OUT}/replay_realism.json'")
  set_tests_properties(cli.inspect_replay_realism_json PROPERTIES FIXTURES_REQUIRED replay_realism FIXTURES_SETUP replay_realism_json
                       LABELS "cli;viewer" TIMEOUT 120)
  ringside_cli_test(sim_realism_span ARGS sim|--assets|${MINI}/mini_bout.glb|--red|${PROF}/boxer.xml|--blue|${PROF}/puncher.xml|--seed|1|--realism|--realism-frames|60|--json|${OUT}/sim_realism_span.json|-q
                    FILE ${OUT}/sim_realism_span.json FIXTURE sim_realism_span)
  add_test(NAME cli.realism_replay_agrees_with_sim COMMAND ${CMAKE_COMMAND} -DSIM=${OUT}/sim_realism_span.json -DREPLAY=${OUT}/replay_realism.json
           -P ${CMAKE_CURRENT_SOURCE_DIR}/realism_check.cmake)
  set_tests_properties(cli.realism_replay_agrees_with_sim PROPERTIES FIXTURES_REQUIRED "replay_realism_json;sim_realism_span" LABELS "cli;viewer" TIMEOUT 60)
  # Without a display the viewer says so in one line and renders headless instead.
  add_test(NAME cli.bout_without_a_display COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
           $<TARGET_FILE:ringside> bout --assets ${MINI}/mini_bout.glb --red ${PROF}/boxer.xml --blue ${PROF}/puncher.xml
           --frames 2 --size 160x90 --out ${OUT}/frames_nodisplay)
  set_tests_properties(cli.bout_without_a_display PROPERTIES LABELS "cli;viewer" TIMEOUT 120
    PASS_REGULAR_EXPRESSION "no display \\(\\$DISPLAY is not set\\): rendering 2 frames headless into .*frames_nodisplay instead")
  # The window writes only --screenshot: headless outputs asked of it are a usage error before any
  # window opens (DISPLAY names a display that need not exist), not silently dropped.
  add_test(NAME cli.bout_window_refuses_headless_outputs COMMAND ${CMAKE_COMMAND} -E env DISPLAY=:4242
           $<TARGET_FILE:ringside> bout --assets ${MINI}/mini_bout.glb --export ${OUT}/window_export.glb)
  set_tests_properties(cli.bout_window_refuses_headless_outputs PROPERTIES LABELS "cli;viewer" TIMEOUT 60
    PASS_REGULAR_EXPRESSION "^ringside bout: error: --export, --video, --exr and --out are outputs of headless frames: add --headless")
  # The window with its HUD, under Xvfb (Mesa's GLX), closed after 30 frames.
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    add_test(NAME viewer.window_with_hud_under_xvfb COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24"
             $<TARGET_FILE:ringside> bout --assets ${MINI}/mini_bout.glb --red ${PROF}/boxer.xml --blue ${PROF}/puncher.xml
             --frames 30 --size 960x540 --cones --keys --screenshot ${OUT}/window.png)
    set_tests_properties(viewer.window_with_hud_under_xvfb PROPERTIES LABELS viewer TIMEOUT 180
      PASS_REGULAR_EXPRESSION "window: 30 frames, HUD 5 panels \\([0-9]+ vertices\\), screenshot")
  endif()
  ringside_cli_test(bout_bad_size ARGS bout|--assets|${MINI}/mini_bout.glb|--red|${PROF}/boxer.xml|--blue|${PROF}/puncher.xml|--headless|--size|10x10|--out|${OUT}/frames_bad EXIT 2 STDERR "--size takes WIDTHxHEIGHT" NO_FILE ${OUT}/frames_bad/frame_00000.png)
endif()

# Two performers in one bout (docs/pack.md, "Performers"): the mini boxer and CMU subject 1's 31-joint
# skeleton (tests/data/bout/duo_repertoire.xml over the raw take 01_01.bvh), packed here. inspect
# lists both with their clips per action, the derived one flagged; a seeded sim with one performer per
# corner runs, reports per performer and gives the same outputs twice; an unknown performer is an
# input error; render draws the second; the viewer's frames and replay carry both skeletons.
ringside_cli_test(duo_bout_pack ARGS pack|--repertoire|${MINI}/duo_repertoire.xml|--spacing-mm|14|-q|-o|${OUT}/duo_bout.glb
                  FILE ${OUT}/duo_bout.glb FIXTURE duo_bout)
ringside_cli_test(duo_inspect_lists_both_performers ARGS inspect|${OUT}/duo_bout.glb
                  STDOUT "performers   2[\r\n]+    mini: orthodox, 21 joints \\(\\+5 end sites\\), skin of 21 joints, 16 clips.*    cmu01: [a-z]+, 31 joints \\(\\+7 end sites\\), skin of 31 joints, 16 clips[\r\n]+      guard: cmu01/cmu_guard_01 cmu01/cmu_guard_02 \\(derived\\).*      block: cmu01/block_01 \\(retargeted\\)[\r\n]+      hit_reaction: cmu01/hit_reaction_01 \\(retargeted\\)")
# What cmu01 lacks is borrowed from mini by retargeting, with its figures (docs/retarget.md).
ringside_cli_test(duo_bout_pack_reports_retargeted ARGS pack|--repertoire|${MINI}/duo_repertoire.xml|--spacing-mm|14|--json|-o|${OUT}/duo_bout_json.glb
                  STDOUT "\"performers\": .*\"id\": \"cmu01\".*\"retargeted\": 4.*\"retargeted\": .*\"action\": \"block\".*\"from\": \"mini\".*\"gloveError\": [0-9.e-]+.*\"performer\": \"cmu01\""
                  FILE ${OUT}/duo_bout_json.glb)
add_test(NAME cli.duo_retargeted_clips_within_the_figures
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ringside> -DASSET=${OUT}/duo_bout.glb -DOUT=${OUT}/duo_bout.inspect.json -DMIN=4
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/retarget_figures.cmake)
set_tests_properties(cli.duo_retargeted_clips_within_the_figures PROPERTIES FIXTURES_REQUIRED duo_bout LABELS cli TIMEOUT 120)
set(DUO_SIM sim|--assets|${OUT}/duo_bout.glb|--red|${PROF}/boxer.xml|--blue|${PROF}/puncher.xml|--blue-performer|cmu01|--rounds|1|--bouts|2|--seed|3|--motion)
ringside_cli_test(duo_sim_a ARGS ${DUO_SIM}|--json|${OUT}/duo_sim_a.json|--log|${OUT}/duo_sim_a.jsonl FILE ${OUT}/duo_sim_a.json FIXTURE duo_sim_a)
ringside_cli_test(duo_sim_b ARGS ${DUO_SIM}|--json|${OUT}/duo_sim_b.json|--log|${OUT}/duo_sim_b.jsonl FILE ${OUT}/duo_sim_b.json FIXTURE duo_sim_b)
add_test(NAME cli.duo_sim_is_deterministic COMMAND ${CMAKE_COMMAND} -DA=${OUT}/duo_sim_a.json -DB=${OUT}/duo_sim_b.json
         -DLOG_A=${OUT}/duo_sim_a.jsonl -DLOG_B=${OUT}/duo_sim_b.jsonl -P ${CMAKE_CURRENT_SOURCE_DIR}/duo_sim_check.cmake)
set_tests_properties(cli.duo_sim_is_deterministic PROPERTIES FIXTURES_REQUIRED "duo_sim_a;duo_sim_b" LABELS cli TIMEOUT 60)
ringside_cli_test(duo_sim_text_per_performer ARGS sim|--assets|${OUT}/duo_bout.glb|--blue-performer|cmu01|--rounds|1|--bouts|2|--seed|3
                  STDOUT "  red     thrown.*  blue    thrown.*  cmu01 +2 corners, [0-2] wins: thrown [0-9]+, landed head [0-9]+, body [0-9]+, hits taken [0-9]+, knockdowns [0-9]+[\r\n]+  mini +2 corners")
set_tests_properties(cli.duo_sim_text_per_performer PROPERTIES FIXTURES_REQUIRED duo_bout)
ringside_cli_test(duo_sim_unknown_performer ARGS sim|--assets|${OUT}/duo_bout.glb|--red-performer|nobody|--json|${OUT}/duo_sim_bad.json EXIT 1
                  STDERR "duo_bout.glb: error: red corner \\(--red-performer\\): the bout asset has no performer 'nobody' \\(it has mini, cmu01\\)"
                  NO_FILE ${OUT}/duo_sim_bad.json)
ringside_cli_test(duo_render_second_performer ARGS render|${OUT}/duo_bout.glb|--performer|cmu01|--clip|cmu_jab_01|-o|${OUT}/duo_cmu01.png
                  FILE ${OUT}/duo_cmu01.png)
set_tests_properties(cli.duo_inspect_lists_both_performers cli.duo_sim_a cli.duo_sim_b cli.duo_sim_unknown_performer
                     cli.duo_render_second_performer PROPERTIES FIXTURES_REQUIRED duo_bout)
if(TARGET ringside_viewer)
  ringside_cli_test(duo_bout_export ARGS bout|--assets|${OUT}/duo_bout.glb|--blue-performer|cmu01|--headless|--frames|3|--size|160x90|--out|${OUT}/frames_duo|--export|${OUT}/replay_duo.glb
                    STDOUT "wrote .*replay_duo.glb: the ring, both boxers and 3 frames" FILE ${OUT}/replay_duo.glb FIXTURE replay_duo_glb)
  set_tests_properties(cli.duo_bout_export PROPERTIES FIXTURES_REQUIRED duo_bout)
  add_test(NAME gltf_validator.replay_duo COMMAND ${NODE} ${JS}/validate.mjs --no-warnings ${OUT}/replay_duo.glb)
  set_tests_properties(gltf_validator.replay_duo PROPERTIES FIXTURES_REQUIRED replay_duo_glb LABELS "js;viewer" TIMEOUT 120
    PASS_REGULAR_EXPRESSION "replay_duo.glb: 0 errors, 0 warnings")
  add_test(NAME loaders.three_plays_the_duo_replay COMMAND ${NODE} ${JS}/replay_check.mjs ${OUT}/replay_duo.glb)
  set_tests_properties(loaders.three_plays_the_duo_replay PROPERTIES FIXTURES_REQUIRED replay_duo_glb LABELS "js;viewer" TIMEOUT 120
    PASS_REGULAR_EXPRESSION "three: 2 skinned boxers \\(21 and 31 bones\\), ring present, 1 animation: bout 0.0667 s")
endif()
# Out of memory while the subcommands are built (a small address-space limit: the shared libraries
# fit, the heap does not) is one line and exit 1, not std::terminate. (Not in the sanitizer tree:
# ASan reserves terabytes of address space.)
if(NOT RINGSIDE_SANITIZE)
  add_test(NAME cli.out_of_memory_is_one_line COMMAND sh -c "ulimit -v 61440 && \"$1\" sim --bouts 1 --rounds 1 -q; echo exit $?" sh $<TARGET_FILE:ringside>)
  set_tests_properties(cli.out_of_memory_is_one_line PROPERTIES LABELS cli TIMEOUT 60
    PASS_REGULAR_EXPRESSION "^ringside: error: out of memory\nexit 1\n$" FAIL_REGULAR_EXPRESSION "terminate called")
endif()
ringside_finish_tests()

# Processes that open GL (the bout viewer) run without leak detection in sanitizer trees (tests/CMakeLists.txt).
if(RINGSIDE_SANITIZE)
  get_property(_cli_tests DIRECTORY PROPERTY TESTS)
  foreach(t IN LISTS _cli_tests)
    if(t MATCHES "^cli\\.bout_|^cli\\.duo_bout_export|^viewer\\.")
      set_tests_properties(${t} PROPERTIES ${RINGSIDE_GL_TEST_PROPERTIES})
    endif()
  endforeach()
endif()

# Every --help example writes under build/ (never over a committed file).
add_test(NAME cli.help_examples_write_under_build
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ringside> -P ${CMAKE_CURRENT_SOURCE_DIR}/help_examples.cmake)
set_tests_properties(cli.help_examples_write_under_build PROPERTIES LABELS cli TIMEOUT 60)

# The refactor of issue 21 changed no behaviour: a seeded bout's --json and --log (with --motion)
# hash as they did before it (tests/cli/pinned_output.cmake says when to update the pins).
add_test(NAME cli.sim_output_pinned
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ringside>
          "-DARGS=sim|--assets|${MINI}/mini_bout.glb|--red|${PROF}/boxer.xml|--blue|${PROF}/puncher.xml|--rounds|1|--bouts|2|--seed|3|--motion|--json|${OUT}/sim_pinned.json|--log|${OUT}/sim_pinned.jsonl|-q"
          "-DFILES=${OUT}/sim_pinned.json|${OUT}/sim_pinned.jsonl"
          "-DHASHES=8a6727683d6ff83202ef1ba2f2b8bc5c7aeafdd0acb50a6375729f8ea566122e|b2cb92fbde4e9d5aeddb1d689837dc664b768126d7c8c500bbb8246df09e9cdd"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/pinned_output.cmake)
set_tests_properties(cli.sim_output_pinned PROPERTIES LABELS cli TIMEOUT 60)
