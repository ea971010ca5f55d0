# The offline pipeline, one library per stage over plain structs (ringside/mocap/take.hpp). Each has
# its own include root (STAGE/include/ringside/STAGE) and links its third-party dependencies
# PRIVATE unless its headers expose them; dependencies point one way (docs/index.md, "Layout"):
#   infra <- mesh <- mocap <- annotations, pictures <- motion <- rig <- pack, and motion <- retarget
# and simreport (the sim command's reports) over the runtime only.
find_package(LibXml2 REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)  # no version file: do not ask for a version

function(ringside_stage_headers target folder)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${folder}/include>)
endfunction()

# Files (atomic outputs, hashing: the only OpenSSL user), parallel loops, number formatting, the
# GLB container writer.
add_library(ringside_infra STATIC infra/file_io.cpp infra/parallel.cpp infra/glb_builder.cpp infra/on_demand.cpp)
ringside_stage_headers(ringside_infra infra)
target_link_libraries(ringside_infra PUBLIC ringside::core nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} PRIVATE OpenSSL::Crypto Threads::Threads)
add_library(ringside::infra ALIAS ringside_infra)

# Triangle meshes: isosurface, OpenMesh cleanup and decimation, polygon file import, and
# EXT_meshopt_compression: the only OpenMesh and meshoptimizer user. It sits below mocap because a
# take's GLB may be meshopt-compressed (take_gltf calls meshopt.hpp).
# OpenMesh is in a module of its own, opened on first use (mesh/openmesh_module.h): loading it and
# the shared C++ library it needs at every command's start cost more than most commands' work. It is
# put beside the executables, where mesh_ops.cpp looks for it.
add_library(ringside_openmesh MODULE mesh/openmesh_module.cpp)
target_link_libraries(ringside_openmesh PRIVATE glm::glm OpenMeshTools OpenMeshCore)
set_target_properties(ringside_openmesh PROPERTIES PREFIX "lib")
if(CMAKE_RUNTIME_OUTPUT_DIRECTORY)
  set_target_properties(ringside_openmesh PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
endif()
add_library(ringside_mesh STATIC mesh/isosurface.cpp mesh/mesh_ops.cpp mesh/meshopt.cpp)
ringside_stage_headers(ringside_mesh mesh)
# meshoptimizer's header only: meshopt.cpp opens the library on first use (as libxml2, for the same reason).
target_link_libraries(ringside_mesh PUBLIC ringside::core glm::glm PRIVATE ringside::infra nlohmann_json::nlohmann_json)
target_include_directories(ringside_mesh SYSTEM PRIVATE $<TARGET_PROPERTY:meshoptimizer::meshoptimizer,INTERFACE_INCLUDE_DIRECTORIES>)
add_dependencies(ringside_mesh ringside_openmesh)
add_library(ringside::mesh ALIAS ringside_mesh)

# Motion capture in: the take, joint naming, poses, the BVH reader, ingest, and a take as glTF.
add_library(ringside_mocap STATIC mocap/take.cpp mocap/naming.cpp mocap/pose.cpp mocap/bvh_reader.cpp mocap/asf_amc.cpp mocap/take_files.cpp
  mocap/ingest.cpp mocap/take_gltf.cpp)
ringside_stage_headers(ringside_mocap mocap)
target_link_libraries(ringside_mocap PUBLIC ringside::core glm::glm nlohmann_json::nlohmann_json
  PRIVATE ringside::infra ringside::mesh ringside::tinygltf)
add_library(ringside::mocap ALIAS ringside_mocap)

# The XML annotations (takes, repertoire, profiles, intention tree, tuning), their lint and the embedded
# schemas: the only libxml2 user.
set(SCHEMA_DIR ${CMAKE_SOURCE_DIR}/annotations/schemas)
set(SCHEMAS ${SCHEMA_DIR}/takes.xsd ${SCHEMA_DIR}/repertoire.xsd ${SCHEMA_DIR}/profile.xsd ${SCHEMA_DIR}/intention_tree.xsd
  ${SCHEMA_DIR}/tuning.xsd)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/schemas.cpp
  COMMAND ${CMAKE_COMMAND} -DDIR=${SCHEMA_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/schemas.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/annotations/embed_schemas.cmake
  DEPENDS ${SCHEMAS} ${CMAKE_CURRENT_SOURCE_DIR}/annotations/embed_schemas.cmake
  COMMENT "Embedding the annotation schemas")
add_library(ringside_annotations STATIC annotations/xml.cpp annotations/annotations.cpp annotations/lint.cpp annotations/runtime_forms.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/schemas.cpp)
ringside_stage_headers(ringside_annotations annotations)
# ringside::sim: the runtime forms (runtime_forms.hpp), so that lint checks what the runtime loads.
target_link_libraries(ringside_annotations PUBLIC ringside::core ringside::sim nlohmann_json::nlohmann_json
  PRIVATE ringside::infra ringside::mocap)
# libxml2's headers only: xml.cpp loads the library on first use (dlopen), so that the commands that
# read no XML do not load it, ICU and liblzma at start (docs/ingest.md, "Start-up").
target_include_directories(ringside_annotations SYSTEM PRIVATE ${LIBXML2_INCLUDE_DIRS})
add_library(ringside::annotations ALIAS ringside_annotations)

# Pictures: the raster and its PNG output (the only stb user), mesh renders, contact sheets.
add_library(ringside_pictures STATIC pictures/raster.cpp pictures/mesh_render.cpp pictures/contact_sheet.cpp)
ringside_stage_headers(ringside_pictures pictures)
target_include_directories(ringside_pictures SYSTEM PRIVATE /usr/include/stb)  # libstb-dev (no CMake package)
target_link_libraries(ringside_pictures PUBLIC ringside::core ringside::mocap glm::glm PRIVATE ringside::infra)
add_library(ringside::pictures ALIAS ringside_pictures)

# Motion processing: body model, features, clean, segment, suggest, simplify and its error metric.
add_library(ringside_motion STATIC motion/body.cpp motion/features.cpp motion/clean.cpp motion/segment.cpp
  motion/suggest.cpp motion/error_metric.cpp motion/simplify.cpp
  motion/cubic.cpp)
ringside_stage_headers(ringside_motion motion)
target_link_libraries(ringside_motion PUBLIC ringside::core ringside::mocap ringside::annotations ringside::pictures
  PRIVATE ringside::infra ringside::mesh ringside::anim Threads::Threads)
add_library(ringside::motion ALIAS ringside_motion)

# The boxer's skinned mesh: generated from the body model or imported and rigged, written to glTF
# (Draco). Above motion because rigging weights come from the body model (motion/body.hpp).
add_library(ringside_rig STATIC rig/skinned_mesh.cpp rig/mesh_gltf.cpp rig/mesh_import.cpp)
ringside_stage_headers(ringside_rig rig)
target_link_libraries(ringside_rig PUBLIC ringside::core ringside::infra ringside::mesh ringside::mocap ringside::motion
  PRIVATE ringside::tinygltf draco::draco_static)
add_library(ringside::rig ALIAS ringside_rig)

# Retargeting between performers: a clip of one skeleton played on another (body roles, world-aligned
# rotations, scaled root, foot locking and impact IK by the runtime's two-bone solver), measured.
add_library(ringside_retarget STATIC retarget/retarget.cpp retarget/borrow.cpp)
ringside_stage_headers(ringside_retarget retarget)
target_link_libraries(ringside_retarget PUBLIC ringside::core ringside::mocap
  PRIVATE ringside::motion ringside::anim glm::glm nlohmann_json::nlohmann_json)
add_library(ringside::retarget ALIAS ringside_retarget)

# The bout asset: pack (composing every stage), inspect, replay.
add_library(ringside_pack STATIC pack/pack.cpp pack/inspect.cpp pack/replay.cpp)
ringside_stage_headers(ringside_pack pack)
target_link_libraries(ringside_pack PUBLIC ringside::core ringside::rig ringside::mocap ringside::assets nlohmann_json::nlohmann_json
  PRIVATE ringside::infra ringside::annotations ringside::motion ringside::retarget ringside::sim ringside::simreport)
add_library(ringside::pack ALIAS ringside_pack)

# The whole pipeline at once, for the CLI and the layer check's self-test (no headers of its own:
# sources include the stages' headers).
add_library(ringside_pipeline INTERFACE)
target_link_libraries(ringside_pipeline INTERFACE ringside::infra ringside::mesh ringside::mocap ringside::annotations
  ringside::pictures ringside::motion ringside::retarget ringside::rig ringside::pack)
add_library(ringside::pipeline ALIAS ringside_pipeline)

# `ringside sim`'s reports over the runtime: profile and tree XML to the runtime's structs, a bout's
# JSON record, the summary, shard merging.
add_library(ringside_simreport STATIC simreport/profiles.cpp simreport/report.cpp simreport/realism.cpp)
ringside_stage_headers(ringside_simreport simreport)
target_link_libraries(ringside_simreport PUBLIC ringside::core ringside::sim ringside::annotations nlohmann_json::nlohmann_json
  PRIVATE ringside::infra)
add_library(ringside::simreport ALIAS ringside_simreport)

set(RINGSIDE_PIPELINE_LIBRARIES ringside_infra ringside_mesh ringside_mocap ringside_annotations ringside_pictures
  ringside_motion ringside_retarget ringside_rig ringside_pack ringside_simreport)
# The include half of the layer rule for the stages too: a stage includes only the headers of the
# stages (and runtime libraries) it links.
ringside_check_layer_includes(${RINGSIDE_PIPELINE_LIBRARIES})

add_subdirectory(ringside)
