# The runtime as an installable package: `cmake --install <tree> --component runtime` puts the
# runtime's static libraries, their public headers and a CMake package (RingsideConfig.cmake) under
# the prefix, so that another project links them with find_package(Ringside) and Ringside::sim.
# The viewer, when built, is the component `viewer` (its own export set, since it needs GL).
# The same Ringside:: names work after add_subdirectory()/FetchContent (aliases below).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# ringside_tinygltf is installed too: ringside_assets links it privately, and a static library's
# private links are its consumers' links. It installs no header (none of the public ones includes it).
set(_ringside_runtime_targets ${RINGSIDE_RUNTIME_LIBRARIES} ringside_tinygltf)
set(_ringside_all_targets ${_ringside_runtime_targets})
if(TARGET ringside_viewer)
  list(APPEND _ringside_all_targets ringside_viewer)
endif()
foreach(_target IN LISTS _ringside_all_targets)
  string(REGEX REPLACE "^ringside_" "" _name ${_target})
  set_target_properties(${_target} PROPERTIES EXPORT_NAME ${_name})
  add_library(Ringside::${_name} ALIAS ${_target})
endforeach()

if(NOT RINGSIDE_INSTALL)
  return()
endif()

set(RINGSIDE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Ringside)
install(TARGETS ${_ringside_runtime_targets} EXPORT RingsideTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# Each library's include root (runtime/LIB/include) holds ringside/LIB/*.hpp.
foreach(_target IN LISTS RINGSIDE_RUNTIME_LIBRARIES)
  string(REGEX REPLACE "^ringside_" "" _name ${_target})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/${_name}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT runtime)
endforeach()
install(EXPORT RingsideTargets NAMESPACE Ringside:: DESTINATION ${RINGSIDE_CMAKE_DIR} COMPONENT runtime)

if(TARGET ringside_viewer)
  install(TARGETS ringside_viewer EXPORT RingsideViewerTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT viewer
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/viewer/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT viewer)
  install(EXPORT RingsideViewerTargets NAMESPACE Ringside:: DESTINATION ${RINGSIDE_CMAKE_DIR} COMPONENT viewer)
endif()

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/RingsideConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/RingsideConfig.cmake INSTALL_DESTINATION ${RINGSIDE_CMAKE_DIR})
# 0.x: a minor version may change the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/RingsideConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/RingsideConfig.cmake ${PROJECT_BINARY_DIR}/cmake/RingsideConfigVersion.cmake
  DESTINATION ${RINGSIDE_CMAKE_DIR} COMPONENT runtime)
