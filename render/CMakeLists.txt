# render: the OpenGL renderer; links core only, never knows about windows.
file(GLOB GREENCAGE_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(greencage_render STATIC ${GREENCAGE_RENDER_SOURCES})
target_link_libraries(greencage_render PUBLIC greencage_core)
