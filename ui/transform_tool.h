// A modal transform of the selected vertices, as Blender's G / R / S: mouse, axis keys, typed
// value.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "ui/picking.h"

namespace gc {

enum class TransformMode { Grab, Rotate, Scale };
enum class AxisConstraint { None, X, Y, Z };

/// One running transform. It keeps the start positions and recomputes every position from them
/// (no drift); the editor applies positions() to the cage while it runs, and either keeps them
/// (confirm) or restores the start (cancel).
///
/// - Grab, mouse: the move of the point under the mouse on the plane through the pivot parallel to
///   the view; with an axis only its component along that axis. Typed v: v world units along the
///   axis (X when none, as in Blender).
/// - Rotate about the pivot. No axis: about the view axis pointing toward the viewer (2D: +z), by
///   the angle the mouse turned around the pivot's pixel, counter-clockwise on screen positive. The
///   angle accumulates over mouseMove calls, so turns beyond 180 degrees keep going. With an axis:
///   about that world axis, the sign flipped when it points away from the viewer so that the
///   screen motion matches. Typed v: degrees, right-hand rule about the axis (none: the view axis
///   toward the viewer; 2D: counter-clockwise).
/// - Scale about the pivot by |mouse - pivotPx| / max(|startMouse - pivotPx|, 1 px); with an axis
///   only that coordinate. Typed v: the factor.
/// - '-' toggles the sign of the typed value; with no digits typed it negates the mouse's value
///   (move backwards, turn the other way, mirror).
class TransformTool {
 public:
  /// `dim` 2: points have z = 0 and stay in the plane; 3: free. `view`: the camera the mouse is
  /// in. `start`: the selected vertices' positions when the tool began; `mouse`: the window pixel
  /// where it began. Throws InvalidInput for a dim other than 2 or 3, a non-finite start position,
  /// or an empty viewport.
  TransformTool(TransformMode mode, int dim, const PickView& view, std::vector<glm::dvec3> start,
                glm::dvec2 mouse);

  /// The mouse moved to window pixel `mouse` (non-finite positions are ignored).
  void mouseMove(glm::dvec2 mouse);
  /// Constrains to a world axis; the same axis again (or None) removes the constraint. In 2D, Z is
  /// refused for Grab / Scale and X / Y for Rotate (the points would leave the plane): returns
  /// false and nothing changes.
  bool setAxis(AxisConstraint axis);
  /// Typed value: digits, one '.', '-' (toggles the sign, anywhere); returns false for other
  /// characters (and for a second '.', or beyond 32 characters).
  bool typeChar(char c);
  /// Backspace: forgets the last character typeChar accepted ('-' included).
  void eraseChar();
  /// True when a number (a digit or '.') is typed: it overrides the mouse.
  bool hasTypedValue() const;

  /// Current positions, in the order of `start`.
  std::vector<glm::dvec3> positions() const;
  /// The centroid of `start` (the origin when empty).
  glm::dvec3 pivot() const { return pivot_; }
  TransformMode mode() const { return mode_; }
  AxisConstraint axis() const { return axis_; }
  int dim() const { return dim_; }
  /// One line for the status bar: typed values as typed ("Grab X: 0.25", "Rotate Z: 90°",
  /// "Scale: 1.5"), mouse values with 3 decimals, degrees with 1 ("Grab: (0.120, 0.300, 0.000)",
  /// 2D "Grab: (0.120, 0.300)", "Grab Y: 0.300", "Rotate: 45.0°", "Scale X: 1.500"); angles are
  /// right-hand about the axis, like typed ones.
  std::string describe() const;

 private:
  double typedValue() const;
  bool negated() const;
  glm::dvec3 grabDelta() const;
  /// Rotation angle (radians, right-hand) and unit axis.
  void rotation(double* angle, glm::dvec3* axis) const;
  double scaleFactor() const;

  TransformMode mode_;
  int dim_;
  PickView view_;
  std::vector<glm::dvec3> start_;
  glm::dvec3 pivot_{0.0};
  glm::dvec2 pivotPx_{0.0};
  glm::dvec2 startMouse_;
  glm::dvec2 mouse_;
  glm::dvec2 lastAngleMouse_;  ///< the last mouse position the accumulated angle was measured at
  double angle_ = 0.0;         ///< accumulated counter-clockwise screen angle (radians)
  AxisConstraint axis_ = AxisConstraint::None;
  std::string typed_;  ///< accepted characters in order, '-' included
};

}  // namespace gc
