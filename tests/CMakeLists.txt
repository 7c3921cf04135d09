# Catch2 tests mirroring the source tree, one executable per area.
find_package(Catch2 2 REQUIRED)
include(Catch)

file(GLOB_RECURSE GREENCAGE_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(core_tests ${GREENCAGE_CORE_TESTS})
target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(core_tests PRIVATE
  GREENCAGE_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
target_link_libraries(core_tests PRIVATE greencage_core Catch2::Catch2WithMain)
# CGAL's Harmonic_coordinates_2 (with Eigen) as the reference of tests/core/harmonic.
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(core_tests PRIVATE CGAL::CGAL Eigen3::Eigen)
catch_discover_tests(core_tests PROPERTIES LABELS core)  # CI runs these apart, with leak checks

# The command line, run as a user runs it (exit statuses, files, messages).
add_executable(app_tests app/test_command_line.cpp)
target_include_directories(app_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(app_tests PRIVATE GREENCAGE_EXECUTABLE="$<TARGET_FILE:greencage>"
  GREENCAGE_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
target_link_libraries(app_tests PRIVATE greencage_core Catch2::Catch2WithMain)
add_dependencies(app_tests greencage)
catch_discover_tests(app_tests)

# The renderer, headless (OSMesa / EGL); a backend that cannot open is reported and skipped.
file(GLOB GREENCAGE_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
add_executable(render_tests ${GREENCAGE_RENDER_TESTS})
target_include_directories(render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(render_tests PRIVATE
  GREENCAGE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
target_link_libraries(render_tests PRIVATE greencage_render Catch2::Catch2WithMain)
catch_discover_tests(render_tests)

# A real GLFW window under Xvfb, compared with the headless frame.
add_executable(window_tests app/test_window_render.cpp)
target_include_directories(window_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(window_tests PRIVATE greencage_window Catch2::Catch2WithMain)
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME window_matches_headless
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:window_tests>)
else()
  message(WARNING "xvfb-run not found (apt-get install xvfb): the window test runs only with a DISPLAY")
  add_test(NAME window_matches_headless COMMAND window_tests)
endif()

# The editor's logic below the UI (history, selection, tools, picking, scripts), without GL.
file(GLOB GREENCAGE_UI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/*.cpp)
add_executable(ui_tests ${GREENCAGE_UI_TESTS})
target_include_directories(ui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ui_tests PRIVATE greencage_ui Catch2::Catch2WithMain)
catch_discover_tests(ui_tests)

# The editor driven by input scripts, headless (goldens of the view region), and once in a real
# window under Xvfb compared with the headless run.
add_executable(editor_tests app/test_editor_scripts.cpp)
target_include_directories(editor_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(editor_tests PRIVATE GREENCAGE_EXECUTABLE="$<TARGET_FILE:greencage>"
  GREENCAGE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  GREENCAGE_GOLDEN_FAILURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/golden-failures")
target_link_libraries(editor_tests PRIVATE greencage_core Catch2::Catch2WithMain)
add_dependencies(editor_tests greencage)
catch_discover_tests(editor_tests)
if(XVFB_RUN)
  add_test(NAME editor_window_matches_headless
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:editor_tests> "[.xvfb]")
else()
  add_test(NAME editor_window_matches_headless COMMAND editor_tests "[.xvfb]")
endif()

# The dependency direction inside core/ (docs/architecture.md).
add_test(NAME core_layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_core_layers.sh)

# Fuzz targets: libFuzzer executables with GREENCAGE_FUZZ, otherwise replays of their corpora.
add_subdirectory(fuzz)
