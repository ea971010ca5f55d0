# Runtime libraries, one per layer: core <- anim <- skin, assets <- behaviour <- sim. None links OpenGL, GLFW, ImGui,
# libxml2 or the pipeline (cmake/LayerCheck.cmake fails the configure if one does); tools may link
# these, never the other way round.

# Each library has its own include root (LIB/include/ringside/LIB), so a library sees only the
# headers of the libraries it links: an upward include does not compile (and cmake/LayerCheck.cmake
# refuses one at configure time with the file and line).
function(ringside_layer_headers target folder)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${folder}/include> $<INSTALL_INTERFACE:include>)
endfunction()

# Errors, the behaviour vocabulary, the seeded Rng.
add_library(ringside_core STATIC core/error.cpp core/file.cpp)
ringside_layer_headers(ringside_core core)
add_library(ringside::core ALIAS ringside_core)

# tinygltf with Draco decoding, compiled once (see gltf/tinygltf_impl.cpp for why). Its headers
# (ringside/tinygltf/gltf_accessor.hpp, gltf_load.hpp) are visible only to targets that link it: the
# assets library privately, and the pipeline's readers (mocap, rig).
add_library(ringside_tinygltf STATIC assets/gltf/tinygltf_impl.cpp assets/gltf/gltf_load.cpp)
set_source_files_properties(assets/gltf/tinygltf_impl.cpp PROPERTIES COMPILE_OPTIONS -w)
# (Installed as a library only: no installed header includes it.)
target_include_directories(ringside_tinygltf PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/assets/gltf/include>)
# Ringside assets carry no images (materials are factors only), so stb is not compiled in.
# Draco is decoded by gltf_load.cpp, which checks what tinygltf's decoder trusts (docs/reliability.md).
target_compile_definitions(ringside_tinygltf PUBLIC
  TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE TINYGLTF_NO_EXTERNAL_IMAGE)
target_link_libraries(ringside_tinygltf PUBLIC ringside::core nlohmann_json::nlohmann_json draco::draco_static)
add_library(ringside::tinygltf ALIAS ringside_tinygltf)

# The animation core: skeleton, clip sampling, root motion, transitions, mirroring, actors, repertoire.
add_library(ringside_anim STATIC anim/clip.cpp anim/clip_player.cpp anim/pose_cache.cpp anim/repertoire.cpp anim/action_selector.cpp anim/transition.cpp anim/actor.cpp anim/foot_lock.cpp anim/foot_lock_job.cpp anim/aim_job.cpp anim/reaction_job.cpp)
ringside_layer_headers(ringside_anim anim)
target_link_libraries(ringside_anim PUBLIC ringside::core)
add_library(ringside::anim ALIAS ringside_anim)

# Linear blend skinning over spans.
add_library(ringside_skin STATIC skin/skinning.cpp)
ringside_layer_headers(ringside_skin skin)
target_link_libraries(ringside_skin PUBLIC ringside::anim)
add_library(ringside::skin ALIAS ringside_skin)

# Loading bout assets (tinygltf + Draco) into the structures above.
add_library(ringside_assets STATIC assets/bout_asset.cpp)
ringside_layer_headers(ringside_assets assets)
target_link_libraries(ringside_assets PUBLIC ringside::anim PRIVATE ringside::tinygltf nlohmann_json::nlohmann_json)
add_library(ringside::assets ALIAS ringside_assets)

# The reactive boxer (paper 2.2): state, perception, conditions, the intention generator and its
# learning, the seven routines, the control interface.
add_library(ringside_behaviour STATIC behaviour/intention.cpp behaviour/boxer.cpp behaviour/tuning.cpp)
ringside_layer_headers(ringside_behaviour behaviour)
target_link_libraries(ringside_behaviour PUBLIC ringside::anim)
add_library(ringside::behaviour ALIAS ringside_behaviour)

# The bout: ring, fixed-dt world step, punches and their outcomes, knockdowns, rounds, scoring.
add_library(ringside_sim STATIC sim/bout.cpp sim/body_capsules.cpp sim/realism.cpp)
ringside_layer_headers(ringside_sim sim)
target_link_libraries(ringside_sim PUBLIC ringside::behaviour)
add_library(ringside::sim ALIAS ringside_sim)

set(RINGSIDE_RUNTIME_LIBRARIES ringside_core ringside_anim ringside_skin ringside_assets ringside_behaviour ringside_sim PARENT_SCOPE)

# The bout viewer: the only library that links OpenGL (and EGL for headless frames).
if(RINGSIDE_BUILD_VIEWER)
  set(OpenGL_GL_PREFERENCE GLVND)
  find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
  find_package(glfw3 CONFIG REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # Debian's libimgui.a holds the GLFW and OpenGL3 backends
  add_library(ringside_viewer STATIC viewer/renderer.cpp viewer/broadcast_camera.cpp viewer/headless_egl.cpp viewer/keyboard.cpp viewer/window.cpp)
  ringside_layer_headers(ringside_viewer viewer)
  target_link_libraries(ringside_viewer PUBLIC ringside::sim ringside::skin ringside::assets
                        PRIVATE OpenGL::OpenGL OpenGL::EGL glfw PkgConfig::IMGUI)
  add_library(ringside::viewer ALIAS ringside_viewer)
endif()
