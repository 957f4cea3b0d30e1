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
# what of theirs TSan would otherwise misread.
# Not in a build that is already sanitized (TSan cannot be combined with ASan).
if(NOT OVERCOAT_SANITIZE)
set(tsan_sources field_cache_concurrency_test.cpp band_prefill_test.cpp ${PROJECT_SOURCE_DIR}/tests/catch_main.cpp)
set(tsan_libraries "")
foreach(lib overcoat_util overcoat_geometry overcoat_import_server overcoat_mesh overcoat_field overcoat_cache)
  get_target_property(dir ${lib} SOURCE_DIR)
  get_target_property(srcs ${lib} SOURCES)
  foreach(src ${srcs})
    if(IS_ABSOLUTE ${src})
      list(APPEND tsan_sources ${src})
    else()
      list(APPEND tsan_sources ${dir}/${src})
    endif()
  endforeach()
  get_target_property(libs ${lib} LINK_LIBRARIES)
  foreach(l ${libs})
    if(l AND NOT l MATCHES "^overcoat_")  # a library linking nothing reads libs-NOTFOUND
      list(APPEND tsan_libraries ${l})
    endif()
  endforeach()
endforeach()
list(REMOVE_DUPLICATES tsan_libraries)
add_executable(cache_tsan_test ${tsan_sources})
target_compile_options(cache_tsan_test PRIVATE -fsanitize=thread -fno-omit-frame-pointer -g1 -O1)
target_link_options(cache_tsan_test PRIVATE -fsanitize=thread)
target_include_directories(cache_tsan_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(cache_tsan_test PRIVATE OVERCOAT_TSAN_BUILD OVERCOAT_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                           OVERCOAT_IMPORT_HELPER_PATH="$<TARGET_FILE:overcoat-import>")
add_dependencies(cache_tsan_test overcoat-import)
target_link_libraries(cache_tsan_test PRIVATE Catch2::Catch2 ${tsan_libraries})
# In unity batches like the tests (tests/CMakeLists.txt); catch_main.cpp defines
# CATCH_CONFIG_MAIN before its one include, so it keeps a file of its own.
set_target_properties(cache_tsan_test PROPERTIES UNITY_BUILD ON)
set_source_files_properties(${PROJECT_SOURCE_DIR}/tests/catch_main.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# setarch -R: TSan's shadow memory layout wants the address space without randomisation.
add_test(NAME cache.concurrency.tsan COMMAND setarch x86_64 -R $<TARGET_FILE:cache_tsan_test>)
set_tests_properties(cache.concurrency.tsan PROPERTIES
  LABELS "cache;tsan" TIMEOUT 600
  ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1 exitcode=66 second_deadlock_stack=1 suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp")
endif()
