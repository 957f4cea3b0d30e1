overcoat_add_test(test_mesh SOURCES mesh_import_test.cpp mesh_validation_test.cpp child_process_import_test.cpp
  assimp_testmodels_test.cpp
  LIBS overcoat_mesh assimp::assimp LABEL mesh)
# The importer's helper executable, for the tests that run it or point importMesh at it.
target_compile_definitions(test_mesh PRIVATE OVERCOAT_IMPORT_HELPER_FOR_TESTS="$<TARGET_FILE:overcoat-import>")
