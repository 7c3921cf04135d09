// The method registry: every method describes itself completely, and names are looked up one way.
#include <catch2/catch.hpp>
#include <set>

#include "core/deform/deformation_method.h"
#include "core/util/errors.h"

using namespace gc;

TEST_CASE("every registered method describes itself for every layer", "[registry]") {
  std::set<std::string> names, labels;
  for (const MethodInfo& m : deformationMethods()) {
    INFO(m.name);
    CHECK(!m.name.empty());
    CHECK(!m.label.empty());
    CHECK(!m.shortLabel.empty());
    CHECK(!m.description.empty());
    CHECK((m.supports2d || m.supports3d));
    CHECK(m.cost.secondsPerPointFace > 0.0);
    CHECK(m.cost.gradientFactor >= 1.0);
    for (int k = 0; k < 3; ++k) CHECK((m.colour[k] >= 0.0f && m.colour[k] <= 1.0f));
    CHECK(names.insert(m.name).second);
    CHECK(labels.insert(m.shortLabel).second);
    CHECK(methodInfo(m.name).label == m.label);
  }
  CHECK(names.count("green") == 1);
  CHECK(names.count("mvc") == 1);
  CHECK(methodInfo("green").supportsExitFaces);
  CHECK(methodInfo("green").supportsScaleBlend);
  CHECK_FALSE(methodInfo("mvc").supportsExitFaces);
}

TEST_CASE("an unknown method name is refused with the known ones", "[registry]") {
  try {
    methodInfo("harmonic-but-misspelt");
    FAIL("an unknown method was accepted");
  } catch (const InvalidInput& e) {
    const std::string message = e.what();
    CHECK(message.find("harmonic-but-misspelt") != std::string::npos);
    CHECK(message.find("green") != std::string::npos);
    CHECK(message.find("mvc") != std::string::npos);
  }
}
