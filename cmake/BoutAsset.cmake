# The default bout asset (docs/pack.md) as a build step: `cmake --build build --target bout_asset`
# repacks build/assets/bout.glb when the CLI, the repertoire, the manifest, the schemas or a raw
# take the repertoire cuts changed, and only then (scripts/setup's pack step builds it).
set(_repertoire ${PROJECT_SOURCE_DIR}/annotations/repertoire.xml)
set(_manifest ${PROJECT_SOURCE_DIR}/assets_raw/takes.xml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_repertoire} ${_manifest})

# The raw takes the repertoire's clips name, by their manifest paths (a relative path is relative to
# the manifest's folder, as the pipeline reads it).
file(READ ${_repertoire} _text)
string(REGEX MATCHALL "take=\"[^\"]+\"" _used "${_text}")
list(TRANSFORM _used REPLACE "take=\"([^\"]+)\"" "\\1")
list(REMOVE_DUPLICATES _used)
file(READ ${_manifest} _text)
string(REGEX MATCHALL "<take [^>]*>" _entries "${_text}")
set(_takes "")
foreach(_entry IN LISTS _entries)
  if(_entry MATCHES "id=\"([^\"]+)\"" AND CMAKE_MATCH_1 IN_LIST _used AND _entry MATCHES "path=\"([^\"]+)\"")
    cmake_path(ABSOLUTE_PATH CMAKE_MATCH_1 BASE_DIRECTORY ${PROJECT_SOURCE_DIR}/assets_raw OUTPUT_VARIABLE _take)
    list(APPEND _takes ${_take})
    if(_entry MATCHES "skeleton=\"([^\"]+)\"")  # an ASF/AMC take's skeleton
      cmake_path(ABSOLUTE_PATH CMAKE_MATCH_1 BASE_DIRECTORY ${PROJECT_SOURCE_DIR}/assets_raw OUTPUT_VARIABLE _take)
      list(APPEND _takes ${_take})
    endif()
  endif()
endforeach()

file(GLOB _annotations CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/annotations/*.xml)
file(GLOB _schemas CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/annotations/schemas/*.xsd)
set(RINGSIDE_BOUT_ASSET ${PROJECT_BINARY_DIR}/assets/bout.glb)
add_custom_command(OUTPUT ${RINGSIDE_BOUT_ASSET}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/assets
  # From the source folder with the relative path, as scripts/setup always packed it.
  COMMAND ringside pack --repertoire annotations/repertoire.xml -o ${RINGSIDE_BOUT_ASSET} -q
  DEPENDS ringside ${_annotations} ${_schemas} ${_manifest} ${_takes}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Packing the default bout asset assets/bout.glb (the boxer and every clip of annotations/repertoire.xml)"
  VERBATIM)
add_custom_target(bout_asset DEPENDS ${RINGSIDE_BOUT_ASSET})
