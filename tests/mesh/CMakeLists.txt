overcoat_add_test(test_mesh SOURCES mesh_import_test.cpp mesh_validation_test.cpp child_process_import_test.cpp
  assimp_testmodels_test.cpp
  LIBS overcoat_mesh assimp::assimp LABEL mesh)
