# The commands' operations as a library (loading a canvas, inspecting a mesh, comparing the
# cache with the exact field, re-embedding a painting): the `overcoat` executable parses
# flags and prints, and the Python module (src/python) calls the same functions, so both give
# the same answers. cli -> render, paint, cache, field (DESIGN.md §7).
add_library(overcoat_cli_ops STATIC
  canvas_source.cpp mesh_inspection.cpp field_comparison.cpp script_source.cpp painting_reembed.cpp points_file.cpp)
target_link_libraries(overcoat_cli_ops PUBLIC overcoat_paint overcoat_cache overcoat_field nlohmann_json::nlohmann_json)

# The render flags (--size, --camera, --background ...) that `overcoat render`, `turntable`
# and the Python module's render() share.
add_library(overcoat_cli_render STATIC render_flags.cpp)
target_link_libraries(overcoat_cli_render PUBLIC overcoat_render)

add_executable(overcoat main.cpp command_interrupter.cpp info_command.cpp field_command.cpp)
# `overcoat compare`, `overcoat export-field` and `field --cached` (issue 3): the sparse cache.
target_sources(overcoat PRIVATE compare_command.cpp export_field_command.cpp)
# `overcoat render` and `overcoat turntable` (issue 6): stills and turntables, headless.
target_sources(overcoat PRIVATE render_command.cpp turntable_command.cpp)
target_link_libraries(overcoat PRIVATE overcoat_cli_render overcoat_render)
# `overcoat paint` (issue 4): input scripts to paintings.
target_sources(overcoat PRIVATE paint_command.cpp)
# `overcoat reembed`, `export` and `stats` (issue 5): the painting as a document.
target_sources(overcoat PRIVATE reembed_command.cpp export_command.cpp stats_command.cpp convert_command.cpp)
target_link_libraries(overcoat PRIVATE overcoat_cli_ops overcoat_paint overcoat_cache overcoat_field CLI11::CLI11
                                       nlohmann_json::nlohmann_json)
