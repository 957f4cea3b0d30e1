# overcoat-bench: every benchmark case (issue 8) in one runner; docs/benchmarks.md.

# CGAL is the exact-query peer, for the benchmarks only (header-only, with GMP/MPFR).
find_package(CGAL REQUIRED)
add_library(overcoat_cgal_peer STATIC cgal_peer.cpp)
target_link_libraries(overcoat_cgal_peer PUBLIC overcoat_mesh PRIVATE CGAL::CGAL)
target_compile_options(overcoat_cgal_peer PRIVATE -Wno-pedantic)

add_executable(overcoat-bench
  overcoat_bench.cpp
  machine_info.cpp
  field_cases.cpp
  cache_cases.cpp
  embed_cases.cpp
  render_cases.cpp render_popping_case.cpp
  quality_cases.cpp
  heavy_sculpt_session.cpp
  session_cases.cpp
  app_cases.cpp
  scale_cases.cpp scale_proxy_case.cpp scale_painting.cpp measured_child.cpp
  naive_surface_placement.cpp)
target_link_libraries(overcoat-bench PRIVATE
  overcoat_field overcoat_cache overcoat_embed overcoat_paint overcoat_render overcoat_cgal_peer
  TBB::tbb CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(overcoat-bench PRIVATE OVERCOAT_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                                  OVERCOAT_CLI="$<TARGET_FILE:overcoat>"
                                                  OVERCOAT_APP="$<TARGET_FILE:overcoat-app>")
add_dependencies(overcoat-bench overcoat overcoat-app)  # app.dense_painting runs both
# Unity batches, as the tests (tests/CMakeLists.txt): CLI11's and nlohmann's headers parsed once.
set_target_properties(overcoat-bench PROPERTIES UNITY_BUILD ON)

# CI smoke test: --quick, then the JSON must hold every case with finite values. No timing
# is asserted.
if(OVERCOAT_BUILD_TESTS)
  add_test(NAME bench.quick_smoke
    COMMAND ${CMAKE_COMMAND}
      -DBENCH=$<TARGET_FILE:overcoat-bench>
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bench_quick.json
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_json.cmake)
  set_tests_properties(bench.quick_smoke PROPERTIES LABELS bench TIMEOUT 600 RUN_SERIAL TRUE)
endif()
