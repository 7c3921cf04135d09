// Orthographic 2D and orbit 3D camera matrices, framing and projection to pixels.
#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <string>

#include "core/util/errors.h"

namespace gc {

glm::dvec3 orbitEye(const Camera& camera) {
  const double limit = glm::half_pi<double>() - 1e-4;
  const double pitch = std::clamp(camera.pitch, -limit, limit);
  const glm::dvec3 dir(std::cos(pitch) * std::sin(camera.yaw), std::sin(pitch),
                       std::cos(pitch) * std::cos(camera.yaw));
  return camera.target + camera.distance * dir;
}

ViewMatrices viewMatrices(const Camera& camera, int dim, double aspect) {
  if (dim != 2 && dim != 3)
    throw InvalidInput("camera: dimension " + std::to_string(dim) + " is not 2 or 3");
  if (!(aspect > 0.0) || !std::isfinite(aspect)) aspect = 1.0;
  ViewMatrices m;
  if (dim == 2) {
    const double halfH = 0.5 * (camera.viewHeight > 0.0 ? camera.viewHeight : 1.0);
    const double halfW = halfH * aspect;
    const glm::dvec2 c = camera.center;
    m.orthographic = true;
    m.view = glm::dmat4(1.0);
    m.projection = glm::ortho(c.x - halfW, c.x + halfW, c.y - halfH, c.y + halfH, -1e6, 1e6);
    m.eye = glm::dvec3(c, 1.0);
    return m;
  }
  const double distance = camera.distance > 0.0 ? camera.distance : 1.0;
  const double fovY = std::clamp(camera.fovY, 1.0, 170.0);
  Camera c = camera;
  c.distance = distance;
  m.eye = orbitEye(c);
  m.view = glm::lookAt(m.eye, camera.target, glm::dvec3(0.0, 1.0, 0.0));
  m.projection = glm::perspective(glm::radians(fovY), aspect, 0.01 * distance, 100.0 * distance);
  return m;
}

Camera frameBounds(const Camera& camera, int dim, const glm::dvec3& lo, const glm::dvec3& hi,
                   double aspect, double margin) {
  if (dim != 2 && dim != 3)
    throw InvalidInput("camera: dimension " + std::to_string(dim) + " is not 2 or 3");
  Camera c = camera;
  if (!(lo.x <= hi.x && lo.y <= hi.y && (dim == 2 || lo.z <= hi.z))) return c;
  if (!(aspect > 0.0) || !std::isfinite(aspect)) aspect = 1.0;
  margin = std::max(1.0, margin);
  const glm::dvec3 centre = 0.5 * (lo + hi);
  if (dim == 2) {
    const double w = hi.x - lo.x, h = hi.y - lo.y;
    double height = std::max(h, w / aspect);
    if (!(height > 0.0)) height = 1.0;
    c.center = glm::dvec2(centre);
    c.viewHeight = height * margin;
    return c;
  }
  double radius = 0.5 * glm::length(hi - lo);
  if (!(radius > 0.0)) radius = 0.5;
  // The nearest distance along the view direction at which every box corner is inside the
  // frustum (with the margin): corner q at height |q.u| and depth d - q.toEye needs
  // |q.u| <= tan(halfV) / margin * (d - q.toEye), the same across with tan(halfH).
  const double tanV = std::tan(0.5 * glm::radians(std::clamp(camera.fovY, 1.0, 170.0)));
  const double tanH = tanV * aspect;
  Camera unit = camera;
  unit.target = glm::dvec3(0.0);
  unit.distance = 1.0;
  const glm::dvec3 toEye = orbitEye(unit);
  const glm::dvec3 right = glm::normalize(glm::cross(-toEye, glm::dvec3(0.0, 1.0, 0.0)));
  const glm::dvec3 up = glm::cross(right, -toEye);
  double distance = 0.0;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 q =
        glm::dvec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z) - centre;
    const double z = glm::dot(q, toEye);
    distance = std::max(distance, z + 0.05 * radius);
    distance = std::max(distance, z + margin * std::abs(glm::dot(q, up)) / tanV);
    distance = std::max(distance, z + margin * std::abs(glm::dot(q, right)) / tanH);
  }
  c.target = centre;
  c.distance = distance;
  return c;
}

Camera framePoints(const Camera& camera, int dim, const std::vector<glm::dvec3>& points,
                   double aspect, double margin) {
  if (dim != 2 && dim != 3)
    throw InvalidInput("camera: dimension " + std::to_string(dim) + " is not 2 or 3");
  const double inf = std::numeric_limits<double>::infinity();
  glm::dvec3 lo(inf), hi(-inf);
  for (const glm::dvec3& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  if (dim == 2) {
    lo.z = hi.z = 0.0;
    return frameBounds(camera, 2, lo, hi, aspect, margin);
  }
  if (!(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z)) return camera;
  if (!(aspect > 0.0) || !std::isfinite(aspect)) aspect = 1.0;
  margin = std::max(1.0, margin);
  double radius = 0.5 * glm::length(hi - lo);
  if (!(radius > 0.0)) radius = 0.5;
  const double tanV = std::tan(0.5 * glm::radians(std::clamp(camera.fovY, 1.0, 170.0)));
  const double tanH = tanV * aspect;
  Camera unit = camera;
  unit.target = glm::dvec3(0.0);
  unit.distance = 1.0;
  const glm::dvec3 toEye = orbitEye(unit);
  const glm::dvec3 right = glm::normalize(glm::cross(-toEye, glm::dvec3(0.0, 1.0, 0.0)));
  const glm::dvec3 up = glm::cross(right, -toEye);
  // Across the view: the middle of the extent along right and up.
  const glm::dvec3 centre = 0.5 * (lo + hi);
  double rLo = inf, rHi = -inf, uLo = inf, uHi = -inf;
  for (const glm::dvec3& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    const double r = glm::dot(p - centre, right), u = glm::dot(p - centre, up);
    rLo = std::min(rLo, r);
    rHi = std::max(rHi, r);
    uLo = std::min(uLo, u);
    uHi = std::max(uHi, u);
  }
  const glm::dvec3 target = centre + 0.5 * (rLo + rHi) * right + 0.5 * (uLo + uHi) * up;
  double distance = 0.0;
  for (const glm::dvec3& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    const glm::dvec3 q = p - target;
    const double z = glm::dot(q, toEye);
    distance = std::max(distance, z + 0.05 * radius);
    distance = std::max(distance, z + margin * std::abs(glm::dot(q, up)) / tanV);
    distance = std::max(distance, z + margin * std::abs(glm::dot(q, right)) / tanH);
  }
  Camera c = camera;
  c.target = target;
  c.distance = distance;
  return c;
}

glm::dvec3 projectToPixel(const ViewMatrices& matrices, const Viewport& viewport,
                          const glm::dvec3& p) {
  const glm::dvec4 clip = matrices.projection * matrices.view * glm::dvec4(p, 1.0);
  if (clip.w <= 0.0) return glm::dvec3(0.0, 0.0, -1.0);
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  return glm::dvec3(viewport.x + (0.5 * ndc.x + 0.5) * viewport.width,
                    viewport.y + (0.5 - 0.5 * ndc.y) * viewport.height, 0.5 * ndc.z + 0.5);
}

}  // namespace gc
