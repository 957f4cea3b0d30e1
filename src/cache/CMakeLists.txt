# The sparse OpenVDB cache of the canvas field (issue 3). Only these sources see OpenVDB.
set(OVERCOAT_CACHE_SOURCES
  field_cache.cpp
  band_prefill.cpp
  grid_ray_tracer.cpp
  leaf_store.cpp
  band_classifier.cpp
  sculpt_grid.cpp
  band_points.cpp
  eager_narrow_band.cpp
  level_set_export.cpp
  vdb_file.cpp)
add_library(overcoat_cache STATIC ${OVERCOAT_CACHE_SOURCES})
target_link_libraries(overcoat_cache PUBLIC overcoat_field PRIVATE overcoat_util OpenVDB::openvdb TBB::tbb)
