// Selection: sorted unique vertex indices; set operations and renumbering after edits.
#include "ui/selection.h"

#include <algorithm>
#include <iterator>
#include <string>

#include "core/util/errors.h"

namespace gc {

namespace {

void checkIndex(int v) {
  if (v < 0) throw InvalidInput("selection: vertex index " + std::to_string(v) + " is negative");
}

void normalise(std::vector<int>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

bool Selection::contains(int v) const {
  return std::binary_search(indices_.begin(), indices_.end(), v);
}

void Selection::set(std::vector<int> v) {
  for (int i : v) checkIndex(i);
  normalise(v);
  indices_ = std::move(v);
}

void Selection::add(const std::vector<int>& v) {
  for (int i : v) checkIndex(i);
  std::vector<int> added = v;
  normalise(added);
  std::vector<int> merged;
  merged.reserve(indices_.size() + added.size());
  std::set_union(indices_.begin(), indices_.end(), added.begin(), added.end(),
                 std::back_inserter(merged));
  indices_ = std::move(merged);
}

void Selection::remove(const std::vector<int>& v) {
  std::vector<int> removed = v;
  normalise(removed);
  std::vector<int> kept;
  std::set_difference(indices_.begin(), indices_.end(), removed.begin(), removed.end(),
                      std::back_inserter(kept));
  indices_ = std::move(kept);
}

void Selection::toggle(int v) {
  checkIndex(v);
  const auto it = std::lower_bound(indices_.begin(), indices_.end(), v);
  if (it != indices_.end() && *it == v)
    indices_.erase(it);
  else
    indices_.insert(it, v);
}

void Selection::selectAll(int count) {
  indices_.clear();
  for (int i = 0; i < count; ++i) indices_.push_back(i);
}

void Selection::clampTo(int count) {
  indices_.erase(std::lower_bound(indices_.begin(), indices_.end(), std::max(count, 0)),
                 indices_.end());
}

void Selection::remap(const std::vector<int>& newIndex) {
  std::vector<int> renumbered;
  renumbered.reserve(indices_.size());
  for (int old : indices_) {
    if (std::size_t(old) >= newIndex.size())
      throw InvalidInput("selection: vertex " + std::to_string(old) +
                         " is selected but the renumbering covers only " +
                         std::to_string(newIndex.size()) + " vertices");
    if (newIndex[old] >= 0) renumbered.push_back(newIndex[old]);
  }
  normalise(renumbered);
  indices_ = std::move(renumbered);
}

}  // namespace gc
