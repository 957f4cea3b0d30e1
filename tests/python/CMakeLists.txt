# The Python module's tests (pytest, Debian's python3-pytest), one CTest test per file,
# labelled "python". They compare the module with the CLI on the same inputs.
file(GLOB overcoat_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${overcoat_python_tests})
  get_filename_component(test_name ${test_file} NAME_WE)
  add_test(NAME python.${test_name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
  set_tests_properties(python.${test_name} PROPERTIES
    LABELS python
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;OVERCOAT_CLI=$<TARGET_FILE:overcoat>;OVERCOAT_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
endforeach()
