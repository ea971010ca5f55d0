# ringside_shipped_tree: the include folder of shipped_tree.hpp and its generated data (from
# annotations/intention_tree.xml at build time), for tests and benchmarks over the runtime only.
if(NOT TARGET ringside_shipped_tree)
  set(_tree_xml ${PROJECT_SOURCE_DIR}/annotations/intention_tree.xml)
  set(_tree_dir ${PROJECT_BINARY_DIR}/generated/shipped_tree)
  set(_tree_script ${CMAKE_CURRENT_LIST_DIR}/shipped_tree_data.cmake)
  add_custom_command(OUTPUT ${_tree_dir}/shipped_tree_data.hpp
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_tree_dir}
    COMMAND ${CMAKE_COMMAND} -DXML=${_tree_xml} -DOUT=${_tree_dir}/shipped_tree_data.hpp -P ${_tree_script}
    DEPENDS ${_tree_xml} ${_tree_script}
    COMMENT "Generating the shipped intention tree's nodes for the runtime tests")
  add_custom_target(ringside_shipped_tree_data DEPENDS ${_tree_dir}/shipped_tree_data.hpp)
  add_library(ringside_shipped_tree INTERFACE)
  target_include_directories(ringside_shipped_tree INTERFACE ${_tree_dir} ${CMAKE_CURRENT_LIST_DIR})
  target_link_libraries(ringside_shipped_tree INTERFACE ringside::behaviour)
  add_dependencies(ringside_shipped_tree ringside_shipped_tree_data)
endif()
