#pragma once
// Stroke embedding (paper 3.3): finds a depth along its view ray for every point of a 2D
// stroke so that the 3D stroke minimises the tool's energy (eqs. 1-4) on a canvas field.
// Works on any CanvasField: the exact field or the cache.

#include "embed/embed_tool.h"
#include "embed/embedded_stroke.h"
#include "embed/screen_stroke.h"
#include "embed/stroke_refinement.h"

namespace overcoat {

struct StrokeEmbedderOptions {
  InitialDepthOptions init;
  DepthOptimizerOptions optimizer;
  RefinementOptions refinement;
  bool refineLevelStrokes = true;  // paper 3.3.5 refines level-set strokes (hair/feather: no)
  // L of the energy (world units); <= 0: the largest half extent of the field's bounds, so
  // a unit sphere gets L = 1 and the paper's weights.
  double lengthScaleWorld = 0.0;
  // Fixed point of hair/feather: this many times the initial stroke's 3D length before p_1.
  double fixedPointSpacing = 1.0;
  std::size_t maxInputPoints = 100000;  // longer strokes are refused (ArgumentError)
};

class StrokeEmbedder {
 public:
  // The field must outlive the embedder.
  explicit StrokeEmbedder(const CanvasField& field, StrokeEmbedderOptions options = {});

  // Embeds a stroke painted in `camera`. Level-set strokes are refined and split at
  // occluding contours; hair and feather strokes stay one piece. Throws ArgumentError for
  // an empty stroke, mismatched pressure, non-finite input or too many points.
  StrokeEmbedding embed(const Camera& camera, const ScreenStroke& stroke, const ToolSettings& tool) const;

  // Re-optimises an embedded piece from its current depths on `field` (the exact field,
  // to polish a stroke embedded on the cache), at most maxIterations L-BFGS iterations.
  DepthOptimizerResult polish(EmbeddedStroke& stroke, const Camera& camera, const CanvasField& field,
                              int maxIterations) const;

  const CanvasField& field() const { return field_; }
  const StrokeEmbedderOptions& options() const { return options_; }
  double lengthScaleWorld() const { return lengthScale_; }

 private:
  StrokeEmbedding embedOnLevel(const Camera& camera, const ScreenStroke& stroke, const ToolSettings& tool,
                               const std::vector<double>& offsets) const;
  StrokeEmbedding embedAcrossLevels(const Camera& camera, const ScreenStroke& stroke, const ToolSettings& tool,
                                    const std::vector<double>& offsets) const;
  void setDepthBounds(const Camera& camera, StrokeProblem& problem) const;
  void optimize(const Camera& camera, EmbeddedStroke& piece) const;

  const CanvasField& field_;
  StrokeEmbedderOptions options_;
  double lengthScale_ = 1.0;
};

}  // namespace overcoat
