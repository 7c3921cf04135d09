// Topology of 2D cages: face index checks and the loop order of the edges.
#include "core/geometry/cage_2d_topology.h"

#include "core/util/errors.h"

namespace gc {

void checkFaceIndices(const Cage2& cage, const std::string& owner) {
  const int nv = int(cage.numVertices());
  for (std::size_t j = 0; j < cage.numFaces(); ++j)
    for (int k = 0; k < 2; ++k)
      if (cage.faces[j][k] < 0 || cage.faces[j][k] >= nv)
        throw InvalidInput(owner + ": face " + std::to_string(j) + " refers to vertex " +
                           std::to_string(cage.faces[j][k]) + " of " + std::to_string(nv));
}

std::vector<int> chainOrder(const Cage2& cage) {
  const std::size_t nv = cage.numVertices(), nf = cage.numFaces();
  std::vector<int> firstOut(nv, -1), outCount(nv, 0), order;
  order.reserve(nf);
  for (std::size_t j = 0; j < nf; ++j) {
    const int a = cage.faces[j][0];
    if (firstOut[a] < 0) firstOut[a] = int(j);
    ++outCount[a];
  }
  std::vector<char> used(nf, 0);
  for (std::size_t j = 0; j < nf; ++j) {
    int k = int(j);
    while (k >= 0 && !used[k]) {
      used[k] = 1;
      order.push_back(k);
      const int b = cage.faces[k][1];
      k = outCount[b] == 1 ? firstOut[b] : -1;
    }
  }
  return order;
}

}  // namespace gc
