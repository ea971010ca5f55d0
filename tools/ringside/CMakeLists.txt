add_executable(ringside main.cpp cmd_ingest.cpp cmd_clean.cpp cmd_inspect.cpp cmd_lint.cpp cmd_sheet.cpp cmd_plot.cpp cmd_segment.cpp cmd_simplify.cpp cmd_error.cpp cmd_retarget.cpp cmd_pack.cpp cmd_render.cpp cmd_sim.cpp)
target_link_libraries(ringside PRIVATE ringside::pipeline ringside::simreport ringside::assets ringside::skin ringside::sim CLI11::CLI11 Threads::Threads)
# The source tree, where sim and bout find the shipped profiles when the working directory has none.
target_compile_definitions(ringside PRIVATE RINGSIDE_VERSION="${PROJECT_VERSION}" RINGSIDE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Static libcrypto, Draco and libstdc++ for the CLI only: a pipeline stage is a short process, and
# dynamic loading of these three costs more than ingesting a whole take (docs/ingest.md,
# "Performance"). Libraries and tests link normally.
if(NOT RINGSIDE_SANITIZE)  # the sanitizers' runtimes want the shared C++ library and PIE
  target_link_options(ringside PRIVATE -static-libstdc++ -static-libgcc -no-pie)
endif()
if(TARGET ringside_viewer)
  find_package(OpenEXR CONFIG REQUIRED)
  target_sources(ringside PRIVATE cmd_bout.cpp exr_frame.cpp ffmpeg.cpp)
  target_link_libraries(ringside PRIVATE ringside::viewer OpenEXR::OpenEXR)
  target_compile_definitions(ringside PRIVATE RINGSIDE_HAVE_VIEWER)
endif()
