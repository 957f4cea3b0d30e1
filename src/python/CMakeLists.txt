# The `overcoat` Python module (pybind11, Debian's pybind11-dev): a thin layer over the
# libraries, built into build/python/ beside its type stubs, importable with
# PYTHONPATH=build/python, installable with `cmake --install build --component python`.
# Its objects are linked into a shared module, so every library it uses is built with -fPIC
# (CMAKE_POSITION_INDEPENDENT_CODE in the top CMakeLists.txt).
find_package(pybind11 2.10 CONFIG REQUIRED)

# NO_EXTRAS: no LTO (it would double the link time of every static library linked in).
pybind11_add_module(overcoat_python MODULE NO_EXTRAS
  overcoat_module.cpp python_errors.cpp numpy_arrays.cpp json_to_python.cpp
  mesh_bindings.cpp field_bindings.cpp painting_bindings.cpp render_bindings.cpp)
set_target_properties(overcoat_python PROPERTIES
  OUTPUT_NAME overcoat
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_compile_definitions(overcoat_python PRIVATE OVERCOAT_VERSION="${PROJECT_VERSION}")
# python -> cli's operations, render, paint, cache, field (DESIGN.md §7).
target_link_libraries(overcoat_python PRIVATE overcoat_cli_ops overcoat_cli_render overcoat_render overcoat_paint overcoat_cache
                                              overcoat_field TBB::tbb nlohmann_json::nlohmann_json)
# The type stubs editors read, beside the module.
add_custom_command(TARGET overcoat_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${PROJECT_SOURCE_DIR}/python/overcoat.pyi
          ${PROJECT_BINARY_DIR}/python/overcoat.pyi
  VERBATIM)

# Into the interpreter's own site-packages layout under the install prefix, e.g.
#   cmake --install build --component python --prefix ~/.local
set(OVERCOAT_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
    CACHE STRING "Where `cmake --install --component python` puts the module, relative to the prefix")
install(TARGETS overcoat_python LIBRARY DESTINATION ${OVERCOAT_PYTHON_INSTALL_DIR} COMPONENT python)
# The mesh importer's helper goes beside the module, where importMesh looks first.
install(TARGETS overcoat-import RUNTIME DESTINATION ${OVERCOAT_PYTHON_INSTALL_DIR} COMPONENT python)
install(FILES ${PROJECT_SOURCE_DIR}/python/overcoat.pyi DESTINATION ${OVERCOAT_PYTHON_INSTALL_DIR} COMPONENT python)
