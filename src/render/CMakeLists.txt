# Splat renderer (issue 6). Only render, app and cli see GL.
# GL entry points are loaded at run time through the context's getProcAddress
# (gl_functions.h), so nothing here links libGL: OSMesa, EGL and GLFW all work.

find_library(OSMESA_LIBRARY NAMES OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_library(EGL_LIBRARY NAMES EGL)
find_path(EGL_INCLUDE_DIR EGL/egl.h)
find_path(STB_INCLUDE_DIR stb/stb_image_write.h REQUIRED)

# Shaders are embedded at build time: shaders/*.vert|frag -> generated/render/shader_sources.h.
set(OVERCOAT_SHADERS brush_masks.glsl splat.vert splat.frag splat_point.vert splat_point.frag splat_tile.vert splat_tile.frag proxy.vert proxy.frag line.vert line.frag)
set(shader_dir ${PROJECT_SOURCE_DIR}/shaders)
set(shader_header ${CMAKE_CURRENT_BINARY_DIR}/generated/render/shader_sources.h)
list(TRANSFORM OVERCOAT_SHADERS PREPEND ${shader_dir}/ OUTPUT_VARIABLE shader_files)
list(JOIN OVERCOAT_SHADERS "," shader_names)  # a ";" would split the shell command
add_custom_command(
  OUTPUT ${shader_header}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${shader_dir} -DOUTPUT=${shader_header}
          -DSHADERS=${shader_names} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${shader_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders/ into shader_sources.h"
  VERBATIM)

add_library(overcoat_render STATIC
  gl_functions.cpp gl_context.cpp osmesa_context.cpp egl_context.cpp shader_program.cpp render_target.cpp
  png_writer.cpp camera_projector.cpp brush_shape.cpp brush_textures.cpp brush_tip_image.cpp render_scene.cpp front_stroke_map.cpp
  splat_generator.cpp splat_sorter.cpp splat_tile_binner.cpp splat_renderer.cpp sculpted_proxy_mesh.cpp proxy_mesh_renderer.cpp
  centerline_renderer.cpp orbit_camera.cpp turntable.cpp painting_renderer.cpp stroke_ribbons.cpp gltf_export.cpp
  ${shader_header})
target_include_directories(overcoat_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated ${OSMESA_INCLUDE_DIR}
                                                   ${STB_INCLUDE_DIR})
# render -> paint (the painting model, the one camera), field (sculpted preview) -> mesh -> geometry (DESIGN.md §7).
target_link_libraries(overcoat_render PUBLIC overcoat_paint overcoat_field TBB::tbb PRIVATE overcoat_util ${OSMESA_LIBRARY} TinyGLTF::TinyGLTF
                                             nlohmann_json::nlohmann_json)
if(EGL_LIBRARY AND EGL_INCLUDE_DIR)
  target_compile_definitions(overcoat_render PRIVATE OVERCOAT_HAVE_EGL=1)
  target_include_directories(overcoat_render PRIVATE ${EGL_INCLUDE_DIR})
  target_link_libraries(overcoat_render PRIVATE ${EGL_LIBRARY})
endif()
