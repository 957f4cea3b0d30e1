overcoat_add_test(test_cli SOURCES cli_field_test.cpp LIBS overcoat_geometry nlohmann_json::nlohmann_json LABEL cli)
add_dependencies(test_cli overcoat)
