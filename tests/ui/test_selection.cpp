// Selection: sorted unique indices, set operations, clamping and renumbering after deletions.
#include <catch2/catch.hpp>

#include "support/error_message.h"
#include "ui/selection.h"

using Indices = std::vector<int>;

TEST_CASE("selection keeps sorted unique indices", "[ui][selection]") {
  gc::Selection s;
  CHECK(s.empty());
  s.set({5, 1, 3, 1, 5});
  CHECK(s.indices() == Indices{1, 3, 5});
  CHECK(s.size() == 3);
  CHECK(s.contains(3));
  CHECK_FALSE(s.contains(2));
  s.add({4, 3, 0});
  CHECK(s.indices() == Indices{0, 1, 3, 4, 5});
  s.remove({3, 9, 0});
  CHECK(s.indices() == Indices{1, 4, 5});
  s.toggle(4);
  s.toggle(2);
  CHECK(s.indices() == Indices{1, 2, 5});
  s.toggle(0);
  s.toggle(7);
  CHECK(s.indices() == Indices{0, 1, 2, 5, 7});
  CHECK(s == gc::Selection({7, 5, 2, 1, 0}));
  CHECK(s != gc::Selection({7, 5, 2, 1}));
  s.clear();
  CHECK(s.empty());
  s.selectAll(4);
  CHECK(s.indices() == Indices{0, 1, 2, 3});
  s.selectAll(0);
  CHECK(s.empty());
}

TEST_CASE("selection clamps to a shorter vertex list", "[ui][selection]") {
  gc::Selection s({0, 2, 4, 6});
  s.clampTo(5);
  CHECK(s.indices() == Indices{0, 2, 4});
  s.clampTo(4);
  CHECK(s.indices() == Indices{0, 2});
  s.clampTo(-3);
  CHECK(s.empty());
}

TEST_CASE("selection remaps after vertices are deleted or merged", "[ui][selection]") {
  // Six vertices, 1 and 3 deleted: 0 -> 0, 2 -> 1, 4 -> 2, 5 -> 3.
  const std::vector<int> afterDelete = {0, -1, 1, -1, 2, 3};
  gc::Selection s({1, 2, 4, 5});
  s.remap(afterDelete);
  CHECK(s.indices() == Indices{1, 2, 3});
  // Vertices 0 and 2 merged into 0; 1 shifts down.
  gc::Selection m({0, 1, 2});
  m.remap({0, 1, 0});
  CHECK(m.indices() == Indices{0, 1});
  // Only selected vertices need an entry.
  gc::Selection few({0, 1});
  few.remap({3, 2});
  CHECK(few.indices() == Indices{2, 3});
}

TEST_CASE("selection refuses negative indices and short renumberings", "[ui][selection]") {
  gc::Selection s({1, 2});
  CHECK(gc::test::invalidInputMessage([&] {
          s.set({0, -2});
        }) == "selection: vertex index -2 is negative");
  CHECK(gc::test::invalidInputMessage([&] { s.add({-1}); }) ==
        "selection: vertex index -1 is negative");
  CHECK(gc::test::invalidInputMessage([&] { s.toggle(-5); }) ==
        "selection: vertex index -5 is negative");
  CHECK(gc::test::invalidInputMessage([&] {
          s.remap({0, 1});
        }) == "selection: vertex 2 is selected but the renumbering covers only 2 vertices");
  CHECK(s.indices() == Indices{1, 2});  // unchanged by the refused calls
}
