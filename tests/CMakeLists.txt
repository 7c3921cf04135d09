# Catch2 tests mirroring the source tree, one executable per area.
find_package(Catch2 2 REQUIRED)
include(Catch)

file(GLOB GREENCAGE_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(core_tests ${GREENCAGE_CORE_TESTS})
target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(core_tests PRIVATE
  GREENCAGE_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
target_link_libraries(core_tests PRIVATE greencage_core Catch2::Catch2WithMain)
catch_discover_tests(core_tests)

# The command line, run as a user runs it (exit statuses, files, messages).
file(GLOB GREENCAGE_APP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(app_tests ${GREENCAGE_APP_TESTS})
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
