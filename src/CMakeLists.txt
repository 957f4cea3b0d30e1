# Modules point downward only, as docs/design.md's "Modules" graph says (the CTest test
# layers.includes checks every include against it): python -> cli -> render -> paint ->
# embed -> cache -> field -> mesh -> geometry, app beside cli, and all -> util.

# util: errors, checks, and the I/O every layer shares: the durable file writer every output
# goes through and the strict JSON reader every input goes through.
add_library(overcoat_util STATIC util/durable_file.cpp util/json_reader.cpp util/streamed_json.cpp util/document_writer.cpp)
target_link_libraries(overcoat_util PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)

# geometry: vectors, boxes, closest points, cameras and rays.
add_library(overcoat_geometry STATIC geometry/triangle_closest_point.cpp geometry/camera.cpp)
target_link_libraries(overcoat_geometry PUBLIC Eigen3::Eigen PRIVATE overcoat_util)

# The importer's child side: the socket server (which a forked child runs too), and the
# helper executable `overcoat-import`, that server with assimp's reader, the one program that
# links assimp. importMesh starts it with posix_spawn (a fork of a process running TBB and
# worker threads can inherit a held lock and hang).
add_library(overcoat_import_server STATIC mesh/import_server.cpp)
target_link_libraries(overcoat_import_server PUBLIC overcoat_geometry PRIVATE overcoat_util)
add_executable(overcoat-import mesh/import_helper_main.cpp mesh/assimp_import.cpp)
target_link_libraries(overcoat-import PRIVATE overcoat_import_server overcoat_util assimp::assimp)

add_library(overcoat_mesh STATIC mesh/triangle_mesh.cpp mesh/mesh_import.cpp mesh/off_reader.cpp mesh/obj_reader.cpp mesh/mesh_validation.cpp
  mesh/child_process_import.cpp)
target_link_libraries(overcoat_mesh PUBLIC overcoat_geometry overcoat_import_server)
# Where importMesh finds the helper (OVERCOAT_IMPORT_HELPER in the environment overrides it),
# and every program that imports meshes gets it built.
set_source_files_properties(mesh/mesh_import.cpp PROPERTIES COMPILE_DEFINITIONS "OVERCOAT_IMPORT_HELPER_PATH=\"$<TARGET_FILE:overcoat-import>\"")
add_dependencies(overcoat_mesh overcoat-import)

add_library(overcoat_field STATIC
  field/canvas_field.cpp field/fast_winding_number.cpp field/pseudonormals.cpp field/mesh_distance.cpp field/sculpt_index.cpp
  field/proxy_field.cpp field/sphere_trace.cpp field/canvas_scene.cpp)
target_link_libraries(overcoat_field PUBLIC overcoat_mesh TBB::tbb PRIVATE embree)

add_subdirectory(cache)
add_subdirectory(embed)
add_subdirectory(paint)
if(NOT OVERCOAT_FUZZ)  # the fuzz build needs no GL
  add_subdirectory(render)
  add_subdirectory(cli)
  add_subdirectory(app)  # the painting app (issue 7)
  if(OVERCOAT_BUILD_PYTHON)
    add_subdirectory(python)  # the `overcoat` Python module
  endif()
endif()
