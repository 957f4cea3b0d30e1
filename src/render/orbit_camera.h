#pragma once
// Cameras around a painting for --orbit, --fit and turntables. World up is +Y. Azimuth 0 puts the
// eye on the +Z side of the centre looking towards -Z; positive azimuth moves it towards
// +X (counter-clockwise seen from above). Elevation is the angle above the XZ plane:
//   eye = centre + distance * (cos(el) sin(az), sin(el), cos(el) cos(az)).

#include <optional>

#include "geometry/camera.h"
#include "render/render_scene.h"

namespace overcoat {

struct OrbitSpec {
  double azimuthDeg = 0.0;
  double elevationDeg = 0.0;               // -90..90
  std::optional<double> distance;          // world units; empty: frame the whole painting
};

// The point orbits turn about: the centre of the painting's strokes and sculpts, or the
// base camera's target when the painting has none.
Vec3 orbitCenter(const RenderScene& scene, const Camera& base);

// Azimuth and elevation (degrees) of base.eye seen from `center`, in the convention above.
Eigen::Vector2d orbitAnglesOf(const Camera& base, const Vec3& center);

// A camera on the orbit, with the base camera's projection, field of view and image size.
// Without a distance it frames the bounding sphere of the strokes and sculpts (an
// orthographic camera also fits its ortho_height to it). Throws ArgumentError for a
// non-finite angle, an elevation outside [-90, 90] or a distance <= 0.
Camera orbitCamera(const RenderScene& scene, const Camera& base, const OrbitSpec& spec);

// `base` looking the same way, moved (perspective: along and across its view; orthographic:
// across, with ortho_height refitted) so the stroke points fill `fill` of the image in its
// binding dimension, centred: `render --fit`. The bounding sphere of orbitCamera fits any
// view; this fits the one view, for stills. base unchanged without strokes. Throws
// ArgumentError for a fill outside (0, 1].
Camera framedCamera(const RenderScene& scene, const Camera& base, double fill);

}  // namespace overcoat
