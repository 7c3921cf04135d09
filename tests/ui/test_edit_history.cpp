// EditHistory: undo/redo order, redo dropped by a new edit, unbounded.
#include <catch2/catch.hpp>

#include "ui/edit_history.h"

TEST_CASE("edit history undoes and redoes in order", "[ui][history]") {
  gc::EditHistory<int> h(0);
  CHECK_FALSE(h.canUndo());
  for (int i = 1; i <= 1000; ++i) h.push(i);
  CHECK(h.size() == 1001);
  CHECK(h.undo() == 999);
  CHECK(h.undo() == 998);
  CHECK(h.redo() == 999);
  h.push(42);
  CHECK_FALSE(h.canRedo());
  CHECK(h.undo() == 999);
  CHECK(h.redo() == 42);
  while (h.canUndo()) h.undo();
  CHECK(h.current() == 0);
  CHECK(h.undo() == 0);
}
