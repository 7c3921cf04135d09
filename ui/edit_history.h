// Unbounded undo/redo history of editor states (one entry per completed edit).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace gc {

/// Keeps snapshots of a state type; push() after every completed edit (a whole drag is one push).
template <typename State>
class EditHistory {
 public:
  explicit EditHistory(State initial) { states_.push_back(std::move(initial)); }

  /// Records a new current state, dropping anything that could have been redone.
  void push(State s) {
    states_.resize(current_ + 1);
    states_.push_back(std::move(s));
    ++current_;
  }
  bool canUndo() const { return current_ > 0; }
  bool canRedo() const { return current_ + 1 < states_.size(); }
  /// Steps back; returns the state now current.
  const State& undo() {
    if (canUndo()) --current_;
    return states_[current_];
  }
  /// Steps forward; returns the state now current.
  const State& redo() {
    if (canRedo()) ++current_;
    return states_[current_];
  }
  const State& current() const { return states_[current_]; }
  std::size_t size() const { return states_.size(); }

 private:
  std::vector<State> states_;
  std::size_t current_ = 0;
};

}  // namespace gc
