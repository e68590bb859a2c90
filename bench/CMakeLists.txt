# Google Benchmark programs; find_package(benchmark) is done at top level.
add_executable(bench_glyph_cache bench_glyph_cache.cpp)
target_link_libraries(bench_glyph_cache PRIVATE lucid::lucid benchmark::benchmark_main)
target_compile_definitions(bench_glyph_cache PRIVATE
  LUCID_DEJAVU_DIR="${LUCID_DEJAVU_DIR}" LUCID_LIBERATION_DIR="${LUCID_LIBERATION_DIR}")
add_executable(bench_renderer bench_renderer.cpp)
target_link_libraries(bench_renderer PRIVATE lucid::lucid benchmark::benchmark)
add_executable(bench_text_layout bench_text_layout.cpp)
target_link_libraries(bench_text_layout PRIVATE lucid::lucid benchmark::benchmark_main)
target_compile_definitions(bench_text_layout PRIVATE LUCID_DEJAVU_DIR="${LUCID_DEJAVU_DIR}")
add_executable(bench_kerning bench_kerning.cpp)
target_link_libraries(bench_kerning PRIVATE lucid::text benchmark::benchmark_main)
target_compile_definitions(bench_kerning PRIVATE LUCID_DEJAVU_DIR="${LUCID_DEJAVU_DIR}")
