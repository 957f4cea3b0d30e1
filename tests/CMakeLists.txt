# Catch2 (v2, Debian's catch2 package) through CTest. One executable per module, its tests
# beside its layer: tests/<module>/ mirrors src/<module>/.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(overcoat_catch_main OBJECT catch_main.cpp)
target_link_libraries(overcoat_catch_main PUBLIC Catch2::Catch2)

# overcoat_add_test(NAME SOURCES... LIBS libs...): a test executable whose Catch2 test cases
# each become one CTest test, labelled with the module name.
# Test sources build as unity batches (8 files to one): Catch2's header and ours are parsed
# once per batch, which cut the release stage's CI time. The libraries and commands still
# build file by file, so a header missing an include still fails there.
function(overcoat_add_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:overcoat_catch_main>)
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 ${T_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    OVERCOAT_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    OVERCOAT_CLI="$<TARGET_FILE:overcoat>")
  # --warn NoTests: a CTest entry whose name matches no test case fails instead of passing
  # with "No tests ran" (Catch's discovery splits a name at a ';', so such a case never ran).
  catch_discover_tests(${name} EXTRA_ARGS --warn NoTests PROPERTIES LABELS "${T_LABEL}" DISCOVERY_TIMEOUT 60)
endfunction()

# ThreadSanitizer builds for the tests of threads (the cache's, the app's worker): the named
# libraries' own sources compiled again with -fsanitize=thread into an OBJECT library, so
# every access of ours is seen; the third-party shared libraries they link stay as they are
# (tests/cache/tsan.supp). Each executable runs as one CTest test under `setarch -R` (TSan's
# shadow memory wants the address space unrandomised).
set(OVERCOAT_TSAN_FLAGS -fsanitize=thread -fno-omit-frame-pointer -g1 -O1)
set(OVERCOAT_TSAN_DEFINITIONS OVERCOAT_TSAN_BUILD OVERCOAT_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                              OVERCOAT_IMPORT_HELPER_PATH="$<TARGET_FILE:overcoat-import>")

# overcoat_add_tsan_objects(NAME LIBS...): the sources of LIBS under TSan, linking what they
# link outside this project (and the TSan objects a later set builds on: DEPENDS).
function(overcoat_add_tsan_objects name)
  cmake_parse_arguments(T "" "" "LIBS;DEPENDS" ${ARGN})
  set(sources "")
  set(libraries "")
  foreach(lib ${T_LIBS})
    get_target_property(dir ${lib} SOURCE_DIR)
    get_target_property(srcs ${lib} SOURCES)
    foreach(src ${srcs})
      if(IS_ABSOLUTE ${src})
        list(APPEND sources ${src})
      else()
        list(APPEND sources ${dir}/${src})
      endif()
    endforeach()
    get_target_property(libs ${lib} LINK_LIBRARIES)
    foreach(l ${libs})
      if(l AND NOT l MATCHES "^overcoat_")  # a library linking nothing reads libs-NOTFOUND
        list(APPEND libraries ${l})
      endif()
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES libraries)
  add_library(${name} OBJECT ${sources})
  target_compile_options(${name} PRIVATE ${OVERCOAT_TSAN_FLAGS})
  target_compile_definitions(${name} PRIVATE ${OVERCOAT_TSAN_DEFINITIONS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${libraries} ${T_DEPENDS})
  add_dependencies(${name} overcoat-import)
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON)
endfunction()

# overcoat_add_tsan_test(NAME TEST LABELS SOURCES... OBJECTS...): test SOURCES under TSan,
# linked with the TSan OBJECTS, as the CTest test TEST.
function(overcoat_add_tsan_test name test labels)
  cmake_parse_arguments(T "" "" "SOURCES;OBJECTS" ${ARGN})
  add_executable(${name} ${T_SOURCES} ${PROJECT_SOURCE_DIR}/tests/catch_main.cpp)
  target_compile_options(${name} PRIVATE ${OVERCOAT_TSAN_FLAGS})
  target_link_options(${name} PRIVATE -fsanitize=thread)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE ${OVERCOAT_TSAN_DEFINITIONS})
  target_link_libraries(${name} PRIVATE Catch2::Catch2 ${T_OBJECTS})
  # In unity batches like the tests; catch_main.cpp defines CATCH_CONFIG_MAIN before its one
  # include, so it keeps a file of its own.
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/tests/catch_main.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  add_test(NAME ${test} COMMAND setarch x86_64 -R $<TARGET_FILE:${name}>)
  set_tests_properties(${test} PROPERTIES
    LABELS "${labels}" TIMEOUT 600
    ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1 exitcode=66 second_deadlock_stack=1 suppressions=${PROJECT_SOURCE_DIR}/tests/cache/tsan.supp")
endfunction()

# The module graph of docs/design.md, checked against every include in src/ (stdlib Python).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layers.includes
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/layers/check_layers.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layers.includes PROPERTIES LABELS layers)

add_subdirectory(util)
add_subdirectory(geometry)
add_subdirectory(mesh)
add_subdirectory(field)
add_subdirectory(cache)
add_subdirectory(embed)
add_subdirectory(paint)
add_subdirectory(render)
add_subdirectory(cli)
add_subdirectory(app)
if(OVERCOAT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
