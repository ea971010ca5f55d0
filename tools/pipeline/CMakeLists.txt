# The offline pipeline library: one stage per file over plain structs (take.hpp).
find_package(LibXml2 REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)  # no version file: do not ask for a version

set(SCHEMA_DIR ${CMAKE_SOURCE_DIR}/annotations/schemas)
set(SCHEMAS ${SCHEMA_DIR}/takes.xsd ${SCHEMA_DIR}/repertoire.xsd ${SCHEMA_DIR}/profile.xsd ${SCHEMA_DIR}/intention_tree.xsd)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/schemas.cpp
  COMMAND ${CMAKE_COMMAND} -DDIR=${SCHEMA_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/schemas.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_schemas.cmake
  DEPENDS ${SCHEMAS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_schemas.cmake
  COMMENT "Embedding the annotation schemas")

add_library(ringside_pipeline STATIC
  annotations.cpp
  clean.cpp
  body.cpp
  bvh_reader.cpp
  contact_sheet.cpp
  error_metric.cpp
  features.cpp
  file_io.cpp
  glb_builder.cpp
  ingest.cpp
  isosurface.cpp
  inspect.cpp
  lint.cpp
  mesh_gltf.cpp
  mesh_import.cpp
  mesh_ops.cpp
  mesh_render.cpp
  meshopt.cpp
  naming.cpp
  pack.cpp
  parallel.cpp
  pose.cpp
  raster.cpp
  replay.cpp
  segment.cpp
  simplify.cpp
  skinned_mesh.cpp
  suggest.cpp
  take.cpp
  take_gltf.cpp
  xml.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/schemas.cpp)
target_include_directories(ringside_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(ringside_pipeline SYSTEM PRIVATE /usr/include/stb)  # libstb-dev (no CMake package)
target_link_libraries(ringside_pipeline
  PUBLIC ringside::core ringside::assets ringside::skin ringside::sim glm::glm nlohmann_json::nlohmann_json
  PRIVATE ringside::tinygltf meshoptimizer::meshoptimizer OpenMeshTools OpenMeshCore OpenSSL::Crypto LibXml2::LibXml2 Threads::Threads)
add_library(ringside::pipeline ALIAS ringside_pipeline)
