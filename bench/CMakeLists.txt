
# CGAL is the exact-query peer, for the benchmarks only (header-only, with GMP/MPFR).
find_package(CGAL REQUIRED)
add_library(overcoat_cgal_peer STATIC cgal_peer.cpp)
target_link_libraries(overcoat_cgal_peer PUBLIC overcoat_mesh PRIVATE CGAL::CGAL)
target_compile_options(overcoat_cgal_peer PRIVATE -Wno-pedantic)

add_executable(field_bench field_bench.cpp)
target_link_libraries(field_bench PRIVATE overcoat_field overcoat_cgal_peer TBB::tbb)
target_compile_definitions(field_bench PRIVATE OVERCOAT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
