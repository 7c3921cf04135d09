# app: main(), the command line, the GLFW window; the only place that wires everything together.
find_package(glfw3 3.3 REQUIRED)
file(GLOB GREENCAGE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM GREENCAGE_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/glfw_context.cpp)
# The window context as a library of its own, so tests can open a real window too.
add_library(greencage_window STATIC glfw_context.cpp)
target_include_directories(greencage_window PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(greencage_window PUBLIC greencage_render glfw)
add_executable(greencage ${GREENCAGE_APP_SOURCES})
target_link_libraries(greencage PRIVATE greencage_core greencage_render greencage_ui greencage_window)
