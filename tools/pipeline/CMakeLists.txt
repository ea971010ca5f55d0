# The offline pipeline library: one stage per file over plain structs (take.hpp).
add_library(ringside_pipeline STATIC
  bvh_reader.cpp
  file_io.cpp
  glb_builder.cpp
  ingest.cpp
  parallel.cpp
  inspect.cpp
  pose.cpp
  take.cpp
  take_gltf.cpp)
target_include_directories(ringside_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ringside_pipeline
  PUBLIC ringside::core glm::glm nlohmann_json::nlohmann_json
  PRIVATE ringside::tinygltf OpenSSL::Crypto Threads::Threads)
add_library(ringside::pipeline ALIAS ringside_pipeline)
