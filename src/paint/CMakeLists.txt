# Paintings (issue 4; the painting issue builds on it): the input script loader, the
# painting model and its JSON, replay, the report. paint -> embed, field, mesh (DESIGN.md §7).

add_library(overcoat_paint STATIC
  input_script.cpp painting.cpp paint_report.cpp script_replay.cpp
  paint_settings.cpp stroke_seed.cpp document.cpp document_commands.cpp compound_command.cpp document_canvas.cpp curve_export.cpp
  sculpt_carry.cpp stroke_displacement.cpp)
target_link_libraries(overcoat_paint PUBLIC overcoat_embed overcoat_cache overcoat_util nlohmann_json::nlohmann_json)
