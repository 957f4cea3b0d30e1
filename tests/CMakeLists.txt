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
