# render: the OpenGL 3.3 core renderer; links core only, never knows about windows.

# GL entry points come from a glad loader generated at configure time (Debian python3-glad).
find_program(GLAD_EXECUTABLE glad PATHS /usr/bin)
if(NOT GLAD_EXECUTABLE)
  message(FATAL_ERROR "glad (the GL loader generator) was not found: apt-get install python3-glad")
endif()
set(GLAD_OUT ${CMAKE_BINARY_DIR}/glad)
if(NOT EXISTS ${GLAD_OUT}/src/gl.c)
  execute_process(COMMAND ${GLAD_EXECUTABLE} --api gl:core=3.3 --out-path ${GLAD_OUT} --reproducible c
                  RESULT_VARIABLE GLAD_RESULT OUTPUT_QUIET ERROR_QUIET)
  if(NOT GLAD_RESULT EQUAL 0 OR NOT EXISTS ${GLAD_OUT}/src/gl.c)
    message(FATAL_ERROR "glad failed to generate the GL 3.3 core loader in ${GLAD_OUT}")
  endif()
endif()
add_library(greencage_glad STATIC ${GLAD_OUT}/src/gl.c)
target_include_directories(greencage_glad SYSTEM PUBLIC ${GLAD_OUT}/include)
set_target_properties(greencage_glad PROPERTIES C_STANDARD 99)

find_path(EGL_INCLUDE_DIR EGL/egl.h)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
if(NOT EGL_INCLUDE_DIR OR NOT OSMESA_INCLUDE_DIR)
  message(FATAL_ERROR "EGL or OSMesa headers missing: apt-get install libegl-dev libosmesa6-dev")
endif()

# Dear ImGui's OpenGL 3 renderer backend, compiled here against glad (Debian's prebuilt copy in
# libimgui.a loads GL through libGL/GLX and fails under OSMesa); linked before libimgui.a.
set(IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends)
if(NOT EXISTS ${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
  message(FATAL_ERROR "${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp is missing: it comes with "
                      "the Debian package libimgui-dev (apt-get install --reinstall libimgui-dev; "
                      "an image that excludes /usr/share/doc in /etc/dpkg/dpkg.cfg.d/ drops it)")
endif()
add_library(greencage_imgui_gl STATIC ${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
target_compile_definitions(greencage_imgui_gl PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(greencage_imgui_gl PRIVATE -include glad/gl.h -w)
target_include_directories(greencage_imgui_gl PRIVATE /usr/include/imgui/backends)
target_link_libraries(greencage_imgui_gl PUBLIC greencage_glad PkgConfig::IMGUI)

# The GLSL files of assets/shaders, embedded as strings (render/shader_sources.h looks them up).
file(GLOB GREENCAGE_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/shaders/*.vert
  ${PROJECT_SOURCE_DIR}/assets/shaders/*.geom ${PROJECT_SOURCE_DIR}/assets/shaders/*.frag)
set(GREENCAGE_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(OUTPUT ${GREENCAGE_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} "-DINPUTS=${GREENCAGE_SHADERS}" -DOUTPUT=${GREENCAGE_EMBEDDED_SHADERS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${GREENCAGE_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding assets/shaders" VERBATIM)

file(GLOB GREENCAGE_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(greencage_render STATIC ${GREENCAGE_RENDER_SOURCES} ${GREENCAGE_EMBEDDED_SHADERS})
target_include_directories(greencage_render PRIVATE ${EGL_INCLUDE_DIR} ${OSMESA_INCLUDE_DIR})
# OSMesa and EGL are opened at run time (dlopen), so windowed runs never load LLVM.
target_link_libraries(greencage_render PUBLIC greencage_core greencage_glad greencage_imgui_gl
  ${CMAKE_DL_LIBS}
  PRIVATE PkgConfig::STB)
