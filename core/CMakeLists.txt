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
# Harmonic coordinates' sparse Laplacian: Eigen's simplicial LDL^T.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(greencage_core PRIVATE Eigen3::Eigen)
