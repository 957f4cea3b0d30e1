
add_executable(field_bench field_bench.cpp)
target_link_libraries(field_bench PRIVATE overcoat_field TBB::tbb)
target_compile_definitions(field_bench PRIVATE OVERCOAT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
