# app: main(), the command line; the only place that wires everything together.
file(GLOB GREENCAGE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(greencage ${GREENCAGE_APP_SOURCES})
target_link_libraries(greencage PRIVATE greencage_core greencage_render greencage_ui)
