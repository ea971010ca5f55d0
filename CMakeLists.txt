cmake_minimum_required(VERSION 3.25)
project(ringside VERSION 0.1.0 LANGUAGES CXX)

option(RINGSIDE_BUILD_TESTS  "Build the unit and CLI tests" ON)
option(RINGSIDE_BUILD_BENCH  "Build the Google Benchmark programs" ON)
option(RINGSIDE_BUILD_FUZZ   "Build fuzz entry points (needs clang for libFuzzer)" OFF)
option(RINGSIDE_BUILD_VIEWER "Build the OpenGL bout viewer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_compile_options(-Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 warns falsely about std::string concatenation (GCC bug 105329).
  add_compile_options(-Wno-restrict)
endif()

# Dependencies (Debian 12 packages; see scripts/setup and docs/index.md).
find_package(draco CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
# Static libcrypto, Draco and libstdc++: a pipeline stage is a short process, and dynamic loading of
# these three costs more than ingesting a whole take (docs/ingest.md, "Performance").
set(OPENSSL_USE_STATIC_LIBS TRUE)
find_package(OpenSSL REQUIRED)
add_link_options(-static-libstdc++ -static-libgcc -no-pie)
find_package(Threads REQUIRED)

add_subdirectory(runtime)
add_subdirectory(tools)

if(RINGSIDE_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  add_subdirectory(tests)
endif()
if(RINGSIDE_BUILD_BENCH)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(tests/bench)
endif()
