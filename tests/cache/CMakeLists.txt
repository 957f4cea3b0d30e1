# The cache tests (issue 3): lazy fill, sculpt updates, accuracy against the exact
# field, eviction, concurrency, export, and the commands built on them.
overcoat_add_test(test_cache
  SOURCES field_cache_fill_test.cpp field_cache_accuracy_test.cpp field_cache_sculpt_test.cpp
          field_cache_eviction_test.cpp field_cache_concurrency_test.cpp leaf_store_test.cpp
          level_set_export_test.cpp cache_cli_test.cpp sculpt_grid_test.cpp band_prefill_test.cpp
  LIBS overcoat_cache TBB::tbb LABEL cache)
add_dependencies(test_cache overcoat)

# The concurrency and background fill tests again, with everything they run (cache, field, mesh, geometry)
# compiled under ThreadSanitizer: a second executable from the libraries' own source lists.
# Embree, assimp, OpenVDB's and TBB's shared libraries stay uninstrumented; tsan.supp names
# what of theirs TSan would otherwise misread. The app's worker test (tests/app) builds on
# the same instrumented objects.
# Not in a build that is already sanitized (TSan cannot be combined with ASan).
if(NOT OVERCOAT_SANITIZE)
  overcoat_add_tsan_objects(overcoat_tsan_core LIBS overcoat_util overcoat_geometry overcoat_import_server overcoat_mesh
                            overcoat_field overcoat_cache)
  overcoat_add_tsan_test(cache_tsan_test cache.concurrency.tsan "cache;tsan"
                         SOURCES field_cache_concurrency_test.cpp band_prefill_test.cpp OBJECTS overcoat_tsan_core)
endif()
