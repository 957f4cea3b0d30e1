
# CGAL is the exact-query peer, for the benchmarks only (header-only, with GMP/MPFR).
find_package(CGAL REQUIRED)
add_library(overcoat_cgal_peer STATIC cgal_peer.cpp)
target_link_libraries(overcoat_cgal_peer PUBLIC overcoat_mesh PRIVATE CGAL::CGAL)
target_compile_options(overcoat_cgal_peer PRIVATE -Wno-pedantic)

add_executable(field_bench field_bench.cpp)
target_link_libraries(field_bench PRIVATE overcoat_field overcoat_cgal_peer TBB::tbb)
target_compile_definitions(field_bench PRIVATE OVERCOAT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# Stroke embedding (issue 4).
add_executable(embed_bench embed_bench.cpp)
target_link_libraries(embed_bench PRIVATE overcoat_embed)

# The sparse cache against the exact field and OpenVDB's eager band (issue 3).
add_executable(cache_bench cache_bench.cpp)
target_link_libraries(cache_bench PRIVATE overcoat_cache TBB::tbb)
target_compile_definitions(cache_bench PRIVATE OVERCOAT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# The splat renderer on the paper's Table 1 splat counts, headless (issue 6).
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE overcoat_render nlohmann_json::nlohmann_json)
