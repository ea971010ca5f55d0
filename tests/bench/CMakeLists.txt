# Google Benchmark programs; run them with scripts/bench-ingest (docs/ingest.md, "Performance").
set(RINGSIDE_TAKES_DIR /usr/share/assimp/models/BVH CACHE PATH "Where assimp-testmodels installs the raw takes")
add_executable(ringside_bench_ingest bench_ingest.cpp)
target_link_libraries(ringside_bench_ingest PRIVATE ringside::pipeline benchmark::benchmark)
target_compile_definitions(ringside_bench_ingest PRIVATE RINGSIDE_TAKES_DIR="${RINGSIDE_TAKES_DIR}")
add_executable(ringside_bench_simplify bench_simplify.cpp)
target_link_libraries(ringside_bench_simplify PRIVATE ringside::pipeline benchmark::benchmark)
target_compile_definitions(ringside_bench_simplify PRIVATE RINGSIDE_TAKES_DIR="${RINGSIDE_TAKES_DIR}")
