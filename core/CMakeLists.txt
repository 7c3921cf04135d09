# core: maths and data, no GL, no UI.
file(GLOB_RECURSE GREENCAGE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(greencage_core STATIC ${GREENCAGE_CORE_SOURCES})
target_include_directories(greencage_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(greencage_core PUBLIC GLM_FORCE_XYZW_ONLY
  GREENCAGE_VERSION="${PROJECT_VERSION}")
# The built-in scenes are read from the source tree's assets/ (GREENCAGE_ASSETS overrides it).
target_compile_definitions(greencage_core PRIVATE
  GREENCAGE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(greencage_core
  PUBLIC glm::glm Threads::Threads
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json PkgConfig::STB)
# Untrusted pictures are decoded by libraries made and fuzzed for it (stb only writes PNGs).
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)
target_link_libraries(greencage_core PRIVATE PkgConfig::SPNG PkgConfig::TURBOJPEG)
# Meshing (pictures clipped to their cages): CGAL's constrained Delaunay triangulation.
find_package(CGAL REQUIRED)
target_link_libraries(greencage_core PRIVATE CGAL::CGAL)
# Harmonic coordinates' 3D interior meshes: Gmsh's C++ API (libgmsh-dev).
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
target_include_directories(greencage_core SYSTEM PRIVATE ${GMSH_INCLUDE_DIR})
target_link_libraries(greencage_core PRIVATE ${GMSH_LIBRARY})
# Harmonic coordinates' sparse Laplacian: Eigen's simplicial LDL^T.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(greencage_core PRIVATE Eigen3::Eigen)
# CHOLMOD (libsuitesparse-dev), when present, factors the Laplacian supernodally: 3D meshes of
# 35K nodes factor about 10 times faster than with Eigen's simplicial LDL^T.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/harmonic/harmonic_solve.cpp PROPERTIES
    COMPILE_DEFINITIONS GREENCAGE_HAVE_CHOLMOD=1 INCLUDE_DIRECTORIES ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(greencage_core PRIVATE ${CHOLMOD_LIBRARY})
  message(STATUS "harmonic coordinates: CHOLMOD ${CHOLMOD_LIBRARY}")
else()
  message(STATUS "harmonic coordinates: no CHOLMOD (apt-get install libsuitesparse-dev), Eigen's LDL^T")
endif()
