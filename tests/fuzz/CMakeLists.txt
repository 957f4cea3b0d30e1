# libFuzzer targets (issue 9), built only in the clang fuzz configuration:
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DOVERCOAT_FUZZ=ON
# Each target also runs briefly as a CTest test labelled "fuzz": a fixed number of mutations
# from a fixed seed (-seed=1 -runs=N, scaled by OVERCOAT_FUZZ_RUNS_SCALE), so CI replays the
# same inputs every time and a red run is a reproducible finding, not the luck of the clock.
# New inputs go to a fresh scratch folder so the committed corpus is only read. Long,
# random campaigns are scripts/fuzz_campaign.sh's job.
set(OVERCOAT_FUZZ_SECONDS 120 CACHE STRING "Upper bound on the seconds each fuzz target runs under CTest")
set(OVERCOAT_FUZZ_RUNS_SCALE 1 CACHE STRING "Multiplies each fuzz target's CTest mutation count")

# tests/sanitizers/lsan.supp names third-party leaks only (assimp keeps its singletons).
function(overcoat_add_fuzzer name)
  cmake_parse_arguments(F "" "CORPUS;DICT;RUNS" "SOURCES;LIBS" ${ARGN})
  math(EXPR runs "${F_RUNS} * ${OVERCOAT_FUZZ_RUNS_SCALE}")
  add_executable(${name} ${F_SOURCES})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE OVERCOAT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${F_CORPUS})
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch_${name})
  set(dict "")
  if(F_DICT)
    set(dict "-dict=${CMAKE_CURRENT_SOURCE_DIR}/${F_DICT}")
  endif()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp
      sh -c "rm -rf '${scratch}' && mkdir -p '${scratch}' && '$<TARGET_FILE:${name}>' -seed=1 -runs=${runs} -max_total_time=${OVERCOAT_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix='${scratch}/' ${dict} '${scratch}' '${corpus}'")
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

# RUNS: 20 to 30 s each on the quiet 2-core development VM (fourth session). The mesh
# target's time varies with how many inputs hit the 1 s importer limit: 36,000 runs took
# 31 s in the working tree and 77 s in a fresh clone (other paths, other mutations). The mesh target imports
# its assimp formats in one long-lived child process (mesh/child_process_import.h), which
# turns assimp's own hangs and aborts into refusals after importerSeconds. The mutation
# sequence is fixed by the seed for a given build (the comparison dictionary libFuzzer
# collects includes the build's paths).
overcoat_add_fuzzer(fuzz_mesh_import SOURCES fuzz_mesh_import.cpp LIBS overcoat_field CORPUS mesh RUNS 24000)
overcoat_add_fuzzer(fuzz_input_script SOURCES fuzz_input_script.cpp LIBS overcoat_paint DICT json.dict
                    CORPUS input_script RUNS 40000)
overcoat_add_fuzzer(fuzz_painting_load SOURCES fuzz_painting_load.cpp LIBS overcoat_paint DICT json.dict
                    CORPUS painting RUNS 40000)
overcoat_add_fuzzer(fuzz_paint_replay SOURCES fuzz_paint_replay.cpp LIBS overcoat_paint DICT json.dict
                    CORPUS paint_replay RUNS 25000)
# The app's event scripts (overcoat-app --play): the loader's source alone, since the app's
# library needs GL, which the fuzz build leaves out; it uses GLFW's key names from its header.
overcoat_add_fuzzer(fuzz_event_script SOURCES fuzz_event_script.cpp ${PROJECT_SOURCE_DIR}/src/app/event_script.cpp
                    LIBS overcoat_paint DICT json.dict CORPUS event_script RUNS 30000)
# Brush tip images (render/brush_tip_image.h) and the glTF export: their sources alone, since
# the render library needs GL, which the fuzz build leaves out.
find_path(STB_INCLUDE_DIR stb/stb_image.h REQUIRED)
set(render_dir ${PROJECT_SOURCE_DIR}/src/render)
overcoat_add_fuzzer(fuzz_brush_tip SOURCES fuzz_brush_tip.cpp ${render_dir}/brush_tip_image.cpp
                    LIBS overcoat_util CORPUS brush_tip RUNS 30000)
overcoat_add_fuzzer(fuzz_gltf_export SOURCES fuzz_gltf_export.cpp ${render_dir}/gltf_export.cpp ${render_dir}/render_scene.cpp
                    ${render_dir}/brush_tip_image.cpp ${render_dir}/brush_textures.cpp ${render_dir}/brush_shape.cpp
                    ${render_dir}/stroke_ribbons.cpp ${render_dir}/sculpted_proxy_mesh.cpp
                    LIBS overcoat_paint TinyGLTF::TinyGLTF DICT json.dict CORPUS gltf_export RUNS 10000)
foreach(target fuzz_brush_tip fuzz_gltf_export)
  target_include_directories(${target} PRIVATE ${STB_INCLUDE_DIR})
endforeach()
