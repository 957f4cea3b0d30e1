add_executable(overcoat main.cpp info_command.cpp field_command.cpp points_file.cpp)
# `overcoat compare`, `overcoat export-field` and `field --cached` (issue 3): the sparse cache.
target_sources(overcoat PRIVATE compare_command.cpp export_field_command.cpp canvas_source.cpp)
target_link_libraries(overcoat PRIVATE overcoat_cache)
# `overcoat render` and `overcoat turntable` (issue 6): stills and turntables, headless.
target_sources(overcoat PRIVATE render_command.cpp turntable_command.cpp)
target_link_libraries(overcoat PRIVATE overcoat_render)
# `overcoat paint` (issue 4): input scripts to paintings.
target_sources(overcoat PRIVATE paint_command.cpp)
# `overcoat reembed`, `export` and `stats` (issue 5): the painting as a document.
target_sources(overcoat PRIVATE reembed_command.cpp export_command.cpp stats_command.cpp)
target_link_libraries(overcoat PRIVATE overcoat_paint)
target_link_libraries(overcoat PRIVATE overcoat_field CLI11::CLI11 nlohmann_json::nlohmann_json)
