// The view's highlight of intersecting cage faces: every pair found once, then only the pairs of
// the faces at moved vertices.
#include "ui/cage_intersection_highlight.h"

#include <algorithm>

#include "core/geometry/cage_self_intersections.h"
#include "core/util/errors.h"

namespace gc {

namespace {

/// Pairs kept at most (a cage folded onto itself everywhere has about as many as faces).
constexpr std::size_t kMaxPairs = std::size_t(1) << 20;

}  // namespace

const std::vector<int>& CageIntersectionHighlight::update(const Cage2& cage) {
  return updateCage(cage, previous2_);
}

const std::vector<int>& CageIntersectionHighlight::update(const Cage3& cage) {
  return updateCage(cage, previous3_);
}

template <int D>
const std::vector<int>& CageIntersectionHighlight::updateCage(const Cage<D>& cage,
                                                              Cage<D>& previous) {
  const bool sameFaces =
      dim_ == D && previous.faces == cage.faces && previous.vertices.size() == cage.vertices.size();
  std::vector<int> moved;
  if (sameFaces) {
    for (std::size_t i = 0; i < cage.vertices.size(); ++i)
      if (cage.vertices[i] != previous.vertices[i]) moved.push_back(int(i));
    if (moved.empty()) {
      last_ = Update::Unchanged;
      return faces_;
    }
  }
  try {
    if (sameFaces && moved.size() * 4 <= cage.vertices.size()) {
      // The faces at the moved vertices: their pairs anew, the others' kept.
      std::vector<int> at;
      for (const int v : moved)
        at.insert(at.end(), vertexFaces_[std::size_t(v)].begin(),
                  vertexFaces_[std::size_t(v)].end());
      std::sort(at.begin(), at.end());
      at.erase(std::unique(at.begin(), at.end()), at.end());
      const auto touches = [&](int j) { return std::binary_search(at.begin(), at.end(), j); };
      std::vector<std::pair<int, int>> pairs;
      for (const auto& p : pairs_)
        if (!touches(p.first) && !touches(p.second)) pairs.push_back(p);
      const SelfIntersections found = findSelfIntersectionsOf(cage, at, kMaxPairs);
      pairs.insert(pairs.end(), found.pairs.begin(), found.pairs.end());
      std::sort(pairs.begin(), pairs.end());
      if (found.count > found.pairs.size() || pairs.size() > kMaxPairs) dim_ = 0;
      setPairs(std::move(pairs));
      last_ = Update::Moved;
      previous.vertices = cage.vertices;
      return faces_;
    }
    const SelfIntersections found = findSelfIntersections(cage, kMaxPairs);
    setPairs(found.pairs);
    vertexFaces_.assign(cage.vertices.size(), {});
    for (std::size_t j = 0; j < cage.faces.size(); ++j)
      for (const int v : cage.faces[j]) vertexFaces_[std::size_t(v)].push_back(int(j));
    last_ = Update::Full;
    // Every pair is known only when none was left out; else every change is checked whole.
    dim_ = found.count == found.pairs.size() ? D : 0;
  } catch (const Error&) {
    setPairs({});
    last_ = Update::Full;
    dim_ = 0;
  }
  previous = cage;
  return faces_;
}

void CageIntersectionHighlight::setPairs(std::vector<std::pair<int, int>> pairs) {
  pairs_ = std::move(pairs);
  faces_.clear();
  for (const auto& [a, b] : pairs_) {
    faces_.push_back(a);
    faces_.push_back(b);
  }
  std::sort(faces_.begin(), faces_.end());
  faces_.erase(std::unique(faces_.begin(), faces_.end()), faces_.end());
}

}  // namespace gc
