// Binds every valid model/cage pair of ../shared/data (when present) and checks the identities on
// the model's own points; skips cleanly when the folder is absent.
#include <catch2/catch.hpp>

#include <filesystem>
#include <random>

#include "core/deform/cage_deformer.h"
#include "core/io/cage_loading.h"
#include "core/io/mesh.h"

using namespace gc;

namespace {

const std::string kData = GREENCAGE_SHARED_DATA;

bool haveSharedData() { return std::filesystem::is_directory(kData + "/cages"); }

/// Green: sum phi_i v_i + sum psi_j n_j = (sum phi) eta holds at every point off any closed cage
/// (the winding number is 1 inside, 0 outside, 2 where a self-crossing cage overlaps). MVC: partition
/// of unity and linear precision at the points inside.
template <int D>
void checkIdentities(const Cage<D>& cage, const std::vector<typename Cage<D>::Vec>& pts,
                     const std::string& what) {
  using Vec = typename Cage<D>::Vec;
  const double diam = cageDiameter(cage);
  const std::size_t nv = cage.numVertices(), nf = cage.numFaces();
  CageDeformer<D> green(makeDeformationMethod<D>("green", {}));
  green.bind(cage, pts, {});
  CageDeformer<D> mvc(makeDeformationMethod<D>("mvc", {}));
  mvc.bind(cage, pts, {});
  std::vector<Vec> normals(nf);
  for (std::size_t j = 0; j < nf; ++j) normals[j] = faceNormal(cage, j);
  std::vector<double> g(nv + nf), m(nv);
  double worstGreen = 0, worstMvc = 0, worstUnity = 0;
  std::size_t inside = 0;
  for (std::size_t p = 0; p < pts.size(); ++p) {
    green.coordinateRow(p, g.data());
    mvc.coordinateRow(p, m.data());
    Vec sum(0.0), lin(0.0);
    double w = 0, unity = 0;
    for (std::size_t i = 0; i < nv; ++i) {
      sum += g[i] * cage.vertices[i];
      w += g[i];
      lin += m[i] * cage.vertices[i];
      unity += m[i];
    }
    for (std::size_t j = 0; j < nf; ++j) sum += g[nv + j] * normals[j];
    worstGreen = std::max(worstGreen, glm::length(sum - w * pts[p]) / diam);
    if (std::abs(w - 1.0) < 1e-6) {
      ++inside;
      worstMvc = std::max(worstMvc, glm::length(lin - pts[p]) / diam);
      worstUnity = std::max(worstUnity, std::abs(unity - 1.0));
    }
  }
  INFO(what << ": " << pts.size() << " points, " << inside << " inside");
  CHECK(worstGreen < 1e-8);
  CHECK(worstMvc < 1e-8);
  CHECK(worstUnity < 1e-9);
}

}  // namespace

TEST_CASE("shared data: every listed 3D model/cage pair satisfies the identities", "[shared-data]") {
  if (!haveSharedData()) {
    WARN("skipped: " << kData << " is absent");
    return;
  }
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"armadilloman", "armadilloman_cage"},
      {"beast_pgc", "beast_pgc_cage"},
      {"horse_pgc", "horse_pgc_cage"},
      {"hand_pgc", "hand_pgc_cage"},
      {"gargo_pgc", "gargo_pgc_cage"},
      {"cylinder_pgc", "cylinder_pgc_cage"},
      {"armadillo_junyu_low", "armadillo_junyu_cage77"},
      {"armadillo_junyu_dense", "armadillo_junyu_cage77"},
      {"armadillo_junyu_dense", "armadillo_junyu_cage127"},
      {"armadillo_junyu_low", "armadillo_junyu_cage127"},  // 14 points outside: identity still holds
      {"bunny_junyu", "bunny_junyu_cage"},                 // self-crossing cage
      {"animal_junyu", "animal_junyu_cage"},
      {"boy_junyu", "boy_junyu_bounding-proxy"},
      {"moomoo_junyu", "moomoo_junyu_cage"},
      {"bar", "bar_cage"},
      {"bar", "bar_cage_partial"},  // partial cage: 209 points outside
      {"sphere_riemann", "sphere_riemann_cage"},
      {"surreal_template", "surreal_cage_rpose"},
      {"horse_barral", "horse_barral_cage"},
  };
  for (const auto& [model, cageName] : pairs) {
    std::vector<std::string> warnings;
    const LoadedCage cage = loadCage(kData + "/cages/" + cageName + ".obj", warnings);
    REQUIRE(cage.dim == 3);
    const Mesh mesh = readMesh(kData + "/meshes/" + model + ".obj");
    checkIdentities<3>(cage.cage3, mesh.points(), model + " in " + cageName);
  }
}

TEST_CASE("shared data: the 2D cages satisfy the identities on sampled points", "[shared-data]") {
  if (!haveSharedData()) {
    WARN("skipped: " << kData << " is absent");
    return;
  }
  for (const std::string name : {"checkerboard_cage", "checkerboard_def_cage", "L-checkerboard_cage",
                                 "plane_289_cage", "L_plane_cage", "long-fish-linear-cage",
                                 "long-fish-cubic-cage"}) {
    std::vector<std::string> warnings;
    const LoadedCage cage = loadCage(kData + "/2d/" + name + ".obj", warnings);
    REQUIRE(cage.dim == 2);
    glm::dvec2 lo = cage.cage2.vertices[0], hi = lo;
    for (const auto& v : cage.cage2.vertices) {
      lo = glm::min(lo, v);
      hi = glm::max(hi, v);
    }
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<glm::dvec2> pts(2000);
    for (auto& p : pts) p = lo + (hi - lo) * glm::dvec2(u(rng), u(rng)) * 1.2 - 0.1 * (hi - lo);
    checkIdentities<2>(cage.cage2, pts, name);
  }
}
