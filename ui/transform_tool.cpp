// TransformTool: grab / rotate / scale of the selection from the mouse, an axis key, a typed value.
#include "ui/transform_tool.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <glm/gtc/constants.hpp>

#include "core/util/errors.h"

namespace gc {

namespace {

constexpr const char* kDegree = "\xC2\xB0";

int axisIndex(AxisConstraint a) {
  return a == AxisConstraint::X ? 0 : a == AxisConstraint::Y ? 1 : a == AxisConstraint::Z ? 2 : -1;
}

glm::dvec3 axisVector(AxisConstraint a) {
  glm::dvec3 v(0.0);
  if (axisIndex(a) >= 0) v[axisIndex(a)] = 1.0;
  return v;
}

const char* axisName(AxisConstraint a) {
  switch (a) {
    case AxisConstraint::X:
      return " X";
    case AxisConstraint::Y:
      return " Y";
    case AxisConstraint::Z:
      return " Z";
    default:
      return "";
  }
}

const char* modeName(TransformMode m) {
  switch (m) {
    case TransformMode::Grab:
      return "Grab";
    case TransformMode::Rotate:
      return "Rotate";
    default:
      return "Scale";
  }
}

/// `v` with `decimals` decimals; no "-0.000".
std::string fixed(double v, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  std::string s = buffer;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

/// Rodrigues: `v` turned by `angle` (radians, right-hand) about the unit `axis`.
glm::dvec3 rotate(const glm::dvec3& v, const glm::dvec3& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return v * c + glm::cross(axis, v) * s + axis * (glm::dot(axis, v) * (1.0 - c));
}

/// Signed counter-clockwise angle on screen from a to b, both in top-down pixels.
double screenAngle(glm::dvec2 a, glm::dvec2 b) {
  // y-down pixels: flipping y makes counter-clockwise on screen positive.
  const double cross = a.x * (-b.y) - (-a.y) * b.x;
  const double dot = a.x * b.x + a.y * b.y;
  return std::atan2(cross, dot);
}

}  // namespace

TransformTool::TransformTool(TransformMode mode, int dim, const PickView& view,
                             std::vector<glm::dvec3> start, glm::dvec2 mouse)
    : mode_(mode),
      dim_(dim),
      view_(view),
      start_(std::move(start)),
      startMouse_(mouse),
      mouse_(mouse),
      lastAngleMouse_(mouse) {
  if (dim != 2 && dim != 3)
    throw InvalidInput("transform: dimension " + std::to_string(dim) + " is not 2 or 3");
  if (view.viewport.width <= 0 || view.viewport.height <= 0)
    throw InvalidInput("transform: the viewport is empty");
  if (!std::isfinite(mouse.x) || !std::isfinite(mouse.y))
    throw InvalidInput("transform: the start mouse position is not finite");
  for (std::size_t i = 0; i < start_.size(); ++i) {
    const glm::dvec3& p = start_[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InvalidInput("transform: start position " + std::to_string(i) + " is not finite");
    pivot_ += p;
  }
  if (!start_.empty()) pivot_ /= double(start_.size());
  const glm::dvec3 px = projectToPixel(view.matrices, view.viewport, pivot_);
  // A pivot behind the camera has no pixel; turn and scale about the viewport's centre then.
  pivotPx_ = px.z >= 0.0 ? glm::dvec2(px)
                         : glm::dvec2(view.viewport.x + 0.5 * view.viewport.width,
                                      view.viewport.y + 0.5 * view.viewport.height);
}

void TransformTool::mouseMove(glm::dvec2 mouse) {
  if (!std::isfinite(mouse.x) || !std::isfinite(mouse.y)) return;
  mouse_ = mouse;
  const glm::dvec2 from = lastAngleMouse_ - pivotPx_, to = mouse - pivotPx_;
  if (glm::length(to) < 1e-9) return;  // on the pivot: no direction; measure from here on
  if (glm::length(from) >= 1e-9) angle_ += screenAngle(from, to);
  lastAngleMouse_ = mouse;
}

bool TransformTool::setAxis(AxisConstraint axis) {
  if (dim_ == 2) {
    if (mode_ == TransformMode::Rotate && (axis == AxisConstraint::X || axis == AxisConstraint::Y))
      return false;
    if (mode_ != TransformMode::Rotate && axis == AxisConstraint::Z) return false;
  }
  axis_ = axis == axis_ ? AxisConstraint::None : axis;
  return true;
}

bool TransformTool::typeChar(char c) {
  const bool digit = c >= '0' && c <= '9';
  if (!digit && c != '.' && c != '-') return false;
  if (c == '.' && typed_.find('.') != std::string::npos) return false;
  if (typed_.size() >= 32) return false;
  typed_.push_back(c);
  return true;
}

void TransformTool::eraseChar() {
  if (!typed_.empty()) typed_.pop_back();
}

bool TransformTool::hasTypedValue() const {
  return typed_.find_first_not_of('-') != std::string::npos;
}

bool TransformTool::negated() const {
  std::size_t minus = 0;
  for (char c : typed_) minus += c == '-';
  return minus % 2 == 1;
}

double TransformTool::typedValue() const {
  std::string number;
  for (char c : typed_)
    if (c != '-') number.push_back(c);
  const double v = std::strtod(number.c_str(), nullptr);  // "." and "" read as 0
  return negated() ? -v : v;
}

glm::dvec3 TransformTool::grabDelta() const {
  if (hasTypedValue())
    return typedValue() * axisVector(axis_ == AxisConstraint::None ? AxisConstraint::X : axis_);
  glm::dvec3 d =
      unprojectAtDepthOf(view_, mouse_, pivot_) - unprojectAtDepthOf(view_, startMouse_, pivot_);
  if (axis_ != AxisConstraint::None) d = axisVector(axis_) * d[axisIndex(axis_)];
  if (dim_ == 2) d.z = 0.0;
  return negated() ? -d : d;
}

void TransformTool::rotation(double* angle, glm::dvec3* axis) const {
  const glm::dvec3 towardViewer = dim_ == 2 ? glm::dvec3(0.0, 0.0, 1.0) : -viewDirection(view_);
  const bool viewAxis = axis_ == AxisConstraint::None || dim_ == 2;
  *axis = viewAxis ? towardViewer : axisVector(axis_);
  if (hasTypedValue()) {
    *angle = glm::radians(typedValue());
    return;
  }
  *angle = negated() ? -angle_ : angle_;
  if (viewAxis) return;
  // Seen from the pivot: an axis pointing away from the viewer turns the other way on screen.
  const glm::dvec3 toViewer = view_.matrices.orthographic
                                  ? towardViewer
                                  : glm::dvec3(glm::inverse(view_.matrices.view)[3]) - pivot_;
  if (glm::dot(*axis, toViewer) < 0.0) *angle = -*angle;
}

double TransformTool::scaleFactor() const {
  if (hasTypedValue()) return typedValue();
  const double f =
      glm::length(mouse_ - pivotPx_) / std::max(glm::length(startMouse_ - pivotPx_), 1.0);
  return negated() ? -f : f;
}

std::vector<glm::dvec3> TransformTool::positions() const {
  std::vector<glm::dvec3> out = start_;
  switch (mode_) {
    case TransformMode::Grab: {
      const glm::dvec3 d = grabDelta();
      for (glm::dvec3& p : out) p += d;
      break;
    }
    case TransformMode::Rotate: {
      double angle;
      glm::dvec3 axis;
      rotation(&angle, &axis);
      for (glm::dvec3& p : out) p = pivot_ + rotate(p - pivot_, axis, angle);
      break;
    }
    case TransformMode::Scale: {
      const double f = scaleFactor();
      const int only = axisIndex(axis_);
      for (glm::dvec3& p : out)
        for (int k = 0; k < dim_; ++k)
          if (only < 0 || only == k) p[k] = pivot_[k] + f * (p[k] - pivot_[k]);
      break;
    }
  }
  if (dim_ == 2)
    for (std::size_t i = 0; i < out.size(); ++i) out[i].z = start_[i].z;
  return out;
}

std::string TransformTool::describe() const {
  const bool typed = hasTypedValue();
  AxisConstraint shown = axis_;
  if (mode_ == TransformMode::Grab && typed && shown == AxisConstraint::None)
    shown = AxisConstraint::X;  // a typed grab without an axis moves along X
  std::string line = std::string(modeName(mode_)) + axisName(shown) + ": ";
  if (typed) {
    std::string number;
    for (char c : typed_)
      if (c != '-') number.push_back(c);
    line += (negated() ? "-" : "") + number;
    if (mode_ == TransformMode::Rotate) line += kDegree;
    return line;
  }
  switch (mode_) {
    case TransformMode::Grab: {
      const glm::dvec3 d = grabDelta();
      if (axis_ != AxisConstraint::None) return line + fixed(d[axisIndex(axis_)], 3);
      line += "(" + fixed(d.x, 3) + ", " + fixed(d.y, 3);
      if (dim_ == 3) line += ", " + fixed(d.z, 3);
      return line + ")";
    }
    case TransformMode::Rotate: {
      double angle;
      glm::dvec3 axis;
      rotation(&angle, &axis);
      // Right-hand about the axis, as a typed value means it.
      return line + fixed(glm::degrees(angle), 1) + kDegree;
    }
    default:
      return line + fixed(scaleFactor(), 3);
  }
}

}  // namespace gc
