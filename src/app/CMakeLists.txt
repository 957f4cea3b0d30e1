# The painting app (issue 7): GLFW + Dear ImGui over the splat renderer.
# app -> paint, render, embed, field (DESIGN.md §7). Only render, app and cli see GL.

find_package(glfw3 3.3 REQUIRED)
find_package(Threads REQUIRED)
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
find_library(IMGUI_LIBRARY NAMES imgui REQUIRED)
find_library(STB_LIBRARY NAMES stb REQUIRED)  # Debian's static ImGui uses libstb's truetype and rect packer
# Debian ships ImGui's GLFW and OpenGL3 backends as example sources: compile them in.
find_path(IMGUI_BACKEND_SOURCE_DIR imgui_impl_glfw.cpp
          PATHS /usr/share/doc/libimgui-dev/examples/backends NO_DEFAULT_PATH REQUIRED)
find_path(IMGUI_BACKEND_INCLUDE_DIR imgui_impl_glfw.h PATHS ${IMGUI_INCLUDE_DIR}/backends NO_DEFAULT_PATH REQUIRED)
find_package(X11)
find_library(XI_LIBRARY NAMES Xi)
find_path(XI_INCLUDE_DIR X11/extensions/XInput2.h)

add_library(overcoat_imgui_backends STATIC
  ${IMGUI_BACKEND_SOURCE_DIR}/imgui_impl_glfw.cpp ${IMGUI_BACKEND_SOURCE_DIR}/imgui_impl_opengl3.cpp)
target_include_directories(overcoat_imgui_backends SYSTEM PUBLIC ${IMGUI_INCLUDE_DIR} ${IMGUI_BACKEND_INCLUDE_DIR})
target_link_libraries(overcoat_imgui_backends PUBLIC ${IMGUI_LIBRARY} ${STB_LIBRARY} glfw ${CMAKE_DL_LIBS})
# Third-party sources: their warnings are not ours. Nor are their UBSan reports in sanitized
# builds: ImGui's GL loader indexes one past its proc array through a union on purpose.
target_compile_options(overcoat_imgui_backends PRIVATE -w -fno-sanitize=undefined)
set_target_properties(overcoat_imgui_backends PROPERTIES UNITY_BUILD OFF)  # their statics were not written for it

# The document session, its files and the script player, GL-free: tested without a window (tests/app).
add_library(overcoat_app_session STATIC document_session.cpp document_files.cpp document_loader.cpp painting_exports.cpp
                                        recent_files.cpp recovery_store.cpp background_job.cpp message_log.cpp
                                        script_player.cpp)
target_include_directories(overcoat_app_session PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(overcoat_app_session PUBLIC overcoat_paint overcoat_cache Threads::Threads
                                           PRIVATE nlohmann_json::nlohmann_json)

add_executable(overcoat-app
  main.cpp app.cpp app_document.cpp app_files.cpp app_panels.cpp app_options.cpp app_state_dir.cpp
  event_script.cpp frame_stats.cpp navigation.cpp stroke_capture.cpp tablet_pressure.cpp
  view_texture.cpp viewport_camera.cpp window_gl_context.cpp)
# GLFW must not pull in the legacy <GL/gl.h>: the renderer's glcorearb.h declares the GL types.
target_compile_definitions(overcoat-app PRIVATE GLFW_INCLUDE_NONE
                                                  OVERCOAT_BRUSH_DIR="${PROJECT_SOURCE_DIR}/data/brushes")
target_link_libraries(overcoat-app PRIVATE overcoat_app_session overcoat_imgui_backends overcoat_render overcoat_paint overcoat_cache
                                           CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
if(X11_FOUND AND XI_LIBRARY AND XI_INCLUDE_DIR)
  # Tablet pressure through XInput2 (tablet_pressure.cpp); without it the app uses constant
  # pressure or pressure from speed.
  target_compile_definitions(overcoat-app PRIVATE OVERCOAT_HAVE_XINPUT2=1)
  target_include_directories(overcoat-app PRIVATE ${X11_INCLUDE_DIR} ${XI_INCLUDE_DIR})
  target_link_libraries(overcoat-app PRIVATE ${XI_LIBRARY} ${X11_LIBRARIES})
else()
  message(STATUS "overcoat-app: XInput2 (libxi-dev) not found; tablet pressure disabled")
endif()
