# ui: the editor (Dear ImGui panels, cage-editing tools, editor state, undo history, picking,
# input scripts); links core and render, never calls GL directly.
file(GLOB_RECURSE GREENCAGE_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(greencage_ui STATIC ${GREENCAGE_UI_SOURCES})
target_link_libraries(greencage_ui PUBLIC greencage_core greencage_render PkgConfig::IMGUI)
