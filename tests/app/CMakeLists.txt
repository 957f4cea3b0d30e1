# App tests (issue 7): scripted runs of overcoat-app under Xvfb, comparing real pixels of
# its --screenshot and the painting it --saves. Every test case runs under `xvfb-run -a`
# (CTest and Catch's test discovery alike, through CROSSCOMPILING_EMULATOR).
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  # As overcoat_add_test, but the emulator must be set before catch_discover_tests reads it.
  add_executable(test_app app_test.cpp $<TARGET_OBJECTS:overcoat_catch_main>)
  find_path(STB_INCLUDE_DIR stb/stb_image.h REQUIRED)
  target_link_libraries(test_app PRIVATE Catch2::Catch2 overcoat_paint overcoat_field nlohmann_json::nlohmann_json)
  target_include_directories(test_app PRIVATE ${PROJECT_SOURCE_DIR}/tests ${STB_INCLUDE_DIR})
  target_compile_definitions(test_app PRIVATE OVERCOAT_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                              OVERCOAT_APP="$<TARGET_FILE:overcoat-app>"
                                              OVERCOAT_CLI="$<TARGET_FILE:overcoat>")
  # A 24-bit screen: the default 8-bit one has no visual for an OpenGL 3.3 window.
  set_target_properties(test_app PROPERTIES CROSSCOMPILING_EMULATOR "${XVFB_RUN};-a;-s;-screen 0 1280x1024x24")
  add_dependencies(test_app overcoat-app)
  catch_discover_tests(test_app EXTRA_ARGS --warn NoTests PROPERTIES LABELS app DISCOVERY_TIMEOUT 120)
else()
  # No X server to run the window in: report the app tests as skipped, not passed.
  add_test(NAME app_tests_need_xvfb COMMAND sh -c "echo 'xvfb-run not found: app tests skipped'; exit 77")
  set_tests_properties(app_tests_need_xvfb PROPERTIES SKIP_RETURN_CODE 77 LABELS app)
endif()

# Autosave rotation and recovery need no window: a plain test of the app's RecoveryStore.
overcoat_add_test(test_app_recovery
  SOURCES recovery_store_test.cpp ${PROJECT_SOURCE_DIR}/src/app/recovery_store.cpp
  LIBS overcoat_paint LABEL app)
target_include_directories(test_app_recovery PRIVATE ${PROJECT_SOURCE_DIR}/src)

# The document session (document, canvas, worker, undo) without a window.
overcoat_add_test(test_app_session SOURCES document_session_test.cpp document_files_test.cpp script_player_test.cpp
                  LIBS overcoat_app_session LABEL app)

# The worker's tests again under ThreadSanitizer (tests/CMakeLists.txt), the session and
# everything it runs instrumented: jobs, Cancel, the canvas the worker reads.
if(NOT OVERCOAT_SANITIZE)
  overcoat_add_tsan_objects(overcoat_tsan_app LIBS overcoat_embed overcoat_paint overcoat_app_session DEPENDS overcoat_tsan_core)
  overcoat_add_tsan_test(app_tsan_test app.worker.tsan "app;tsan" SOURCES document_session_test.cpp OBJECTS overcoat_tsan_app overcoat_tsan_core)
endif()
