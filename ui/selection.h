// The selected cage vertices: a sorted set of unique vertex indices.
#pragma once

#include <cstddef>
#include <vector>

namespace gc {

/// The editor's vertex selection: indices into the cage's vertex list, always sorted ascending
/// and unique. Negative indices are refused with InvalidInput.
class Selection {
 public:
  Selection() = default;
  /// The selection of `v` (any order, duplicates allowed).
  explicit Selection(std::vector<int> v) { set(std::move(v)); }

  /// The selected indices, ascending and unique.
  const std::vector<int>& indices() const { return indices_; }
  bool empty() const { return indices_.empty(); }
  std::size_t size() const { return indices_.size(); }
  bool contains(int v) const;

  void clear() { indices_.clear(); }
  /// Replaces the selection with `v` (any order, duplicates allowed).
  void set(std::vector<int> v);
  /// Adds `v` to the selection (shift + click / box).
  void add(const std::vector<int>& v);
  /// Removes `v` from the selection (ctrl + box); indices not selected are ignored.
  void remove(const std::vector<int>& v);
  /// Selects `v` when it is not selected, deselects it when it is.
  void toggle(int v);
  /// Selects 0 .. count - 1 (nothing for count <= 0).
  void selectAll(int count);
  /// Drops indices >= count (after the cage lost vertices).
  void clampTo(int count);
  /// Renumbers after an edit of the vertex list: newIndex[old] is the new index of vertex `old`,
  /// or negative when it was deleted (dropped from the selection). Vertices merged into one
  /// index stay selected once. Throws InvalidInput when a selected index has no entry.
  void remap(const std::vector<int>& newIndex);

  bool operator==(const Selection& other) const { return indices_ == other.indices_; }
  bool operator!=(const Selection& other) const { return !(*this == other); }

 private:
  std::vector<int> indices_;
};

}  // namespace gc
