# Two executables: `ringside`, the pipeline and sim, and `ringside-bout`, the viewer, which `ringside
# bout` runs. Only the viewer links OpenGL, EGL, GLFW, ImGui and OpenEXR, so the other commands do
# not load them at start (docs/ingest.md, "Start-up"). Both share the front end (cli_main.cpp).
add_library(ringside_cli_front OBJECT cli_main.cpp)
target_link_libraries(ringside_cli_front PUBLIC ringside::core CLI11::CLI11)
target_compile_definitions(ringside_cli_front PRIVATE RINGSIDE_VERSION="${PROJECT_VERSION}")

add_executable(ringside main.cpp cmd_ingest.cpp cmd_clean.cpp cmd_inspect.cpp cmd_lint.cpp cmd_sheet.cpp cmd_plot.cpp cmd_segment.cpp cmd_simplify.cpp cmd_error.cpp cmd_retarget.cpp cmd_pack.cpp cmd_render.cpp cmd_sim.cpp)
target_link_libraries(ringside PRIVATE ringside_cli_front ringside::pipeline ringside::simreport ringside::assets ringside::skin ringside::sim CLI11::CLI11 Threads::Threads)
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
  add_executable(ringside-bout bout_main.cpp cmd_bout.cpp exr_frame.cpp ffmpeg.cpp)
  target_link_libraries(ringside-bout PRIVATE ringside_cli_front ringside::pipeline ringside::simreport ringside::assets
    ringside::skin ringside::sim ringside::viewer OpenEXR::OpenEXR CLI11::CLI11 Threads::Threads)
  target_compile_definitions(ringside-bout PRIVATE RINGSIDE_VERSION="${PROJECT_VERSION}" RINGSIDE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  # `ringside bout` runs it from its own folder: building ringside builds the viewer too.
  add_dependencies(ringside ringside-bout)
  target_compile_definitions(ringside PRIVATE RINGSIDE_HAVE_VIEWER)
endif()
