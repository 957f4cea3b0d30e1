# Renderer tests (issue 6): headless through OSMesa (llvmpipe), so they run in CI without a GPU.
overcoat_add_test(test_render
  SOURCES splat_sorter_test.cpp splat_generator_test.cpp camera_projector_test.cpp render_scene_test.cpp
          brush_textures_test.cpp sculpted_proxy_mesh_test.cpp splat_render_test.cpp splat_tile_binner_test.cpp front_stroke_map_test.cpp
          cli_render_test.cpp brush_pressure_test.cpp level_preview_test.cpp proxy_preview_test.cpp png_writer_test.cpp
          brush_tip_test.cpp stroke_ribbons_test.cpp gltf_export_test.cpp
  LIBS overcoat_render overcoat_embed nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF LABEL render)
add_dependencies(test_render overcoat)

# The glTF export read back by Khronos' glTF-Validator and three.js (npm; scripts/setup.sh installs them).
add_test(NAME gltf_readers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_gltf_export.sh $<TARGET_FILE:overcoat>
                                     ${PROJECT_SOURCE_DIR})
set_tests_properties(gltf_readers PROPERTIES LABELS render SKIP_RETURN_CODE 2)
