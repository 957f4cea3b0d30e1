#pragma once
// Splat generation (paper 3.2, 3.5, Fig. 3): each stroke's centerline is projected into the
// view and stamped with brush splats at a spacing that is a fraction of the local projected
// diameter. Position (in 3D, so perspective is exact), width, pressure, colour, opacity and
// the embedding ray are interpolated linearly between stroke points.
//
// Width: stored in world units (the embedder turned the painted pixels into world units at
// the stroke's depth), so on this image it is widthWorld * pixelsPerWorld(depth): the same
// pixels from the painting camera, perspectively scaled from any other.
//
// Opacity: a stroke's opacity is what its centre line reaches on a hard round brush. Each of
// the ~1/spacing splats that overlap a point there gets alpha 1 - (1 - opacity)^spacing, so
// the result does not depend on the spacing. Strokes thinner than minDiameterPixels are drawn
// at that diameter with their opacity scaled by the lost width (coverage, not flicker).
//
// Sort key (eq. 10): the view depth of q = p - C * seq * d, d the unit embedding ray (eye to
// point) and C = depthOffset. The minus makes a later stroke nearer along its own painting
// ray: seen from the painting view a later stroke covers an earlier one on the same
// surface, while across surfaces further apart than C * (seq difference) depth wins. (With d
// taken pointing back to the eye this is the paper's q = p + C n d.) SplatOrder::ViewAxis
// shifts q along the view's axis f instead: from the painting view nearly the same, but the
// shift's depth no longer turns with the camera, so overlapping strokes far apart in paint
// order keep their order as the view moves (bench render.popping).

#include <vector>

#include "geometry/camera.h"
#include "paint/paint_settings.h"
#include "render/render_stroke.h"
#include "render/splat.h"

namespace overcoat {

struct SplatGeneratorOptions {
  double depthOffset = 0.0;        // C, world units per sequence number (>= 0)
  SplatOrder order = kDefaultSplatOrder;  // which way C shifts the splats
  double minDiameterPixels = 1.0;  // thinner strokes are drawn this wide, fainter
  bool cullOffscreen = true;       // drop splats that cannot touch the image
  // The view whose depths and forward axis make the sort keys; null: the drawing camera.
  // Another view's keys on this view's splats are that view's order (the popping measure).
  const Camera* keyCamera = nullptr;
};

// Splats of every stroke as seen by `camera`, in stroke order (parallel over strokes,
// deterministic). Parts of a stroke behind a perspective camera are clipped away.
SplatList generateSplats(const std::vector<RenderStroke>& strokes, const Camera& camera,
                         const SplatGeneratorOptions& options);

// The same for frame after frame: keeps its scratch buffers and the output's storage, so a
// steady view change allocates nothing (fresh memory measured at a third of the time,
// page faults and clearing, on 1.6M splats).
class SplatGenerator {
 public:
  // Fills `out` (its storage reused) with the splats of `strokes` seen by `camera`.
  void generate(const std::vector<RenderStroke>& strokes, const Camera& camera,
                const SplatGeneratorOptions& options, SplatList& out);
  // Frees the per-block storage the next frame would reuse.
  void releaseWorkingMemory() { blocks_ = {}; }

 private:
  std::vector<SplatList> blocks_;  // per block of strokes, reused
};

// A stroke already on the image (pixels), e.g. the 2D input as it was painted: centre line,
// per-point diameter in pixels, stamped exactly like a projected stroke.
struct ScreenSplatStroke {
  std::vector<Eigen::Vector2d> sPixels;    // image points, origin top-left, y down
  std::vector<double> diameterPixels;      // per point
  Vec4 color = Vec4(0.0, 0.0, 0.0, 1.0);   // straight RGBA
  double opacity = 1.0;
  BrushSettings brush;
  float depthKey = 0.0f;                   // the same for every splat of the stroke
};

// Splats of strokes given on the image; camera size bounds the culling only.
SplatList generateScreenSplats(const std::vector<ScreenSplatStroke>& strokes, int widthPixels, int heightPixels,
                               const SplatGeneratorOptions& options);

}  // namespace overcoat
