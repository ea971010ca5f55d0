cmake_minimum_required(VERSION 3.25)
project(ringside VERSION 0.1.0 LANGUAGES CXX)

# As the top-level project everything is on; as a subproject (add_subdirectory, FetchContent) only
# the runtime libraries are built, with no tests, tools or viewer, and nothing beyond Draco and
# nlohmann_json is needed (docs/index.md, "Using the runtime in another project").
option(RINGSIDE_BUILD_TOOLS  "Build the offline pipeline and the ringside CLI (needs CLI11, libxml2, OpenMesh, ...)" ${PROJECT_IS_TOP_LEVEL})
option(RINGSIDE_BUILD_VIEWER "Build the OpenGL bout viewer (needs GL and EGL; headless on Mesa)" ${PROJECT_IS_TOP_LEVEL})
# The tests and benchmarks default on only with the tools: a runtime-only tree then needs no
# GoogleTest (the runtime's own tests still build with -DRINGSIDE_BUILD_TESTS=ON).
if(PROJECT_IS_TOP_LEVEL AND RINGSIDE_BUILD_TOOLS)
  set(_ringside_tests_default ON)
else()
  set(_ringside_tests_default OFF)
endif()
option(RINGSIDE_BUILD_TESTS  "Build the unit and CLI tests (needs GoogleTest)" ${_ringside_tests_default})
option(RINGSIDE_BUILD_BENCH  "Build the Google Benchmark programs" ${_ringside_tests_default})
option(RINGSIDE_BUILD_FUZZ   "Build fuzz entry points (needs clang for libFuzzer)" OFF)
option(RINGSIDE_INSTALL      "Generate the install rules of the runtime (cmake --install, find_package(Ringside))" ${PROJECT_IS_TOP_LEVEL})
# Proves the layer check once: makes a runtime library link ("gl", "pipeline") or include ("include") what it must not.
set(RINGSIDE_LAYER_SELFTEST "" CACHE STRING "Deliberately break the layer rule (tests/layers)")

if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# A parent project keeps its own layout.
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
endif()

add_compile_options(-Wall -Wextra)
# CI builds treat warnings as errors (scripts/setup sets this when CI is set); a user's newer
# compiler may warn about new things, so elsewhere warnings stay warnings.
option(RINGSIDE_WERROR "Treat compiler warnings as errors" OFF)
if(RINGSIDE_WERROR)
  add_compile_options(-Werror)
endif()
# Every compile's and link's messages are kept per output file in logs/diagnostics, so that the
# test build.no_compiler_warnings sees the whole tree's warnings without building it again.
option(RINGSIDE_LOG_DIAGNOSTICS "Keep each compile's messages in logs/diagnostics (cmake/compile-logged)" ${PROJECT_IS_TOP_LEVEL})
if(RINGSIDE_LOG_DIAGNOSTICS)
  set(RINGSIDE_DIAGNOSTICS_DIR ${PROJECT_BINARY_DIR}/logs/diagnostics)
  set(_logged ${PROJECT_SOURCE_DIR}/cmake/compile-logged ${RINGSIDE_DIAGNOSTICS_DIR} ${PROJECT_BINARY_DIR})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${_logged} ${CMAKE_CXX_COMPILER_LAUNCHER})
  set(CMAKE_CXX_LINKER_LAUNCHER ${_logged} ${CMAKE_CXX_LINKER_LAUNCHER})
endif()

# Sanitizers for every library and executable (docs/reliability.md), e.g. -DRINGSIDE_SANITIZE=address,undefined.
# Undefined behaviour stops the program (no recovery), so a test cannot pass over it.
set(RINGSIDE_SANITIZE "" CACHE STRING "Instrument everything with these sanitizers (e.g. address,undefined)")
if(RINGSIDE_SANITIZE)
  add_compile_options(-fsanitize=${RINGSIDE_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${RINGSIDE_SANITIZE})
endif()
# With RINGSIDE_BUILD_FUZZ (clang only), every library is also instrumented for libFuzzer's coverage.
if(RINGSIDE_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RINGSIDE_BUILD_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 warns falsely about std::string concatenation (GCC bug 105329).
  add_compile_options(-Wno-restrict)
endif()

# Dependencies (Debian 12 packages; see scripts/setup and docs/index.md). The runtime needs only
# Draco and nlohmann_json (through its tinygltf); the tools and tests need the rest.
find_package(draco CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
include(cmake/LayerCheck.cmake)

add_subdirectory(runtime)
include(cmake/RingsideInstall.cmake)
if(RINGSIDE_BUILD_TOOLS)
  find_package(Threads REQUIRED)
  find_package(glm CONFIG REQUIRED)
  find_package(CLI11 CONFIG REQUIRED)
  # Static libcrypto for the CLI (see tools/ringside/CMakeLists.txt).
  set(OPENSSL_USE_STATIC_LIBS TRUE)
  find_package(OpenSSL REQUIRED)
  add_subdirectory(tools)
  include(cmake/BoutAsset.cmake)
endif()

if(RINGSIDE_LAYER_SELFTEST STREQUAL "gl")
  set(OpenGL_GL_PREFERENCE GLVND)
  find_package(OpenGL REQUIRED)
  target_link_libraries(ringside_anim PUBLIC OpenGL::GL)
elseif(RINGSIDE_LAYER_SELFTEST STREQUAL "pipeline")
  target_link_libraries(ringside_assets PRIVATE ringside::pipeline)
elseif(RINGSIDE_LAYER_SELFTEST STREQUAL "include")
  # An upward include: the animation layer reaching for the bout's header.
  file(WRITE ${CMAKE_BINARY_DIR}/layer_selftest/upward_include.cpp "#include \"ringside/sim/bout.hpp\"\n")
  target_sources(ringside_anim PRIVATE ${CMAKE_BINARY_DIR}/layer_selftest/upward_include.cpp)
endif()
ringside_check_layers(${RINGSIDE_RUNTIME_LIBRARIES})
if(TARGET ringside_viewer)
  ringside_check_layer_includes(${RINGSIDE_RUNTIME_LIBRARIES} ringside_viewer)
else()
  ringside_check_layer_includes(${RINGSIDE_RUNTIME_LIBRARIES})
endif()

if(RINGSIDE_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  add_subdirectory(tests)
endif()
if(RINGSIDE_BUILD_BENCH)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(tests/bench)
endif()
