overcoat_add_test(test_cli SOURCES cli_field_test.cpp LIBS overcoat_geometry nlohmann_json::nlohmann_json LABEL cli)
add_dependencies(test_cli overcoat)
# Hostile inputs (issue 9): every case of the issue's list through the CLI, one test case each.
overcoat_add_test(test_hostile_inputs SOURCES hostile_inputs_test.cpp LIBS overcoat_geometry nlohmann_json::nlohmann_json LABEL cli)
add_dependencies(test_hostile_inputs overcoat)
# The render flags the CLI's render commands and the Python module share.
overcoat_add_test(test_cli_render_flags SOURCES render_flags_test.cpp LIBS overcoat_cli_render LABEL cli)
# Ctrl+C during paint and turntable (SIGINT through coreutils' timeout): exit 130, outputs intact.
overcoat_add_test(test_cli_interrupt SOURCES cli_interrupt_test.cpp LIBS overcoat_paint LABEL cli)
add_dependencies(test_cli_interrupt overcoat)
# The one durable writer under SIGKILL, for each output kind: painting, PNG, .vdb, glTF, video.
overcoat_add_test(test_cli_durable_outputs SOURCES durable_outputs_test.cpp LIBS overcoat_render overcoat_cache LABEL cli)
add_dependencies(test_cli_durable_outputs overcoat)
