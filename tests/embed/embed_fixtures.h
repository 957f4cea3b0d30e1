#pragma once
// Shared set-ups for the embedding tests: cameras looking at the unit sphere, 2D strokes,
// and a two-sphere proxy (a small sphere in front of a large one).

#include <cmath>
#include <vector>

#include "geometry/camera.h"
#include "embed/screen_stroke.h"
#include "field/proxy_field.h"
#include "test_meshes.h"

namespace overcoat::test {

// 640x480 perspective camera on the +z axis looking at the origin.
inline Camera frontCamera(double distance = 5.0, double fovYDeg = 40.0) {
  Camera c;
  c.eye = Vec3(0.0, 0.0, distance);
  c.target = Vec3::Zero();
  c.up = Vec3::UnitY();
  c.projection = Projection::Perspective;
  c.fovYDeg = fovYDeg;
  c.widthPixels = 640;
  c.heightPixels = 480;
  return c;
}

inline Camera orthoCamera(double height = 3.0) {
  Camera c = frontCamera();
  c.projection = Projection::Orthographic;
  c.orthoHeight = height;
  return c;
}

// `count` points evenly along the 2D segment a -> b (pixels), full pressure.
inline ScreenStroke lineStroke(const Vec2& a, const Vec2& b, int count, double widthPixels = 6.0) {
  ScreenStroke s;
  s.widthPixels = widthPixels;
  for (int i = 0; i < count; ++i) {
    const double u = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1);
    s.sPixels.push_back((1.0 - u) * a + u * b);
    s.pressure.push_back(1.0);
  }
  return s;
}

// An arc of `count` points around image centre c with radius r pixels, from angle a0 to a1.
inline ScreenStroke arcStroke(const Vec2& c, double r, double a0, double a1, int count) {
  ScreenStroke s;
  s.widthPixels = 4.0;
  for (int i = 0; i < count; ++i) {
    const double a = a0 + (a1 - a0) * i / (count - 1);
    s.sPixels.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
    s.pressure.push_back(0.5 + 0.5 * i / (count - 1));
  }
  return s;
}

inline TriangleMesh scaledSphere(double radius, const Vec3& centre) {
  TriangleMesh mesh = loadTestMesh("sphere.obj");
  for (Vec3& v : mesh.vertices) v = centre + radius * v;
  return mesh;
}

// A sphere of radius 0.5 at z = +1.5 in front of one of radius 1.5 at z = -1.5 (seen from +z).
inline TriangleMesh nearAndFarSpheres() {
  TriangleMesh near = scaledSphere(0.5, Vec3(0.0, 0.0, 1.5));
  const TriangleMesh far = scaledSphere(1.5, Vec3(0.0, 0.0, -1.5));
  const auto offset = static_cast<std::uint32_t>(near.vertices.size());
  near.vertices.insert(near.vertices.end(), far.vertices.begin(), far.vertices.end());
  for (auto t : far.triangles) near.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return near;
}

// Turning angle (radians) at each inner point of a polyline.
inline std::vector<double> turningAngles(const std::vector<Vec3>& p) {
  std::vector<double> out;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Vec3 a = p[i] - p[i - 1], b = p[i + 1] - p[i];
    if (a.norm() == 0.0 || b.norm() == 0.0) continue;
    out.push_back(std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)));
  }
  return out;
}

}  // namespace overcoat::test
