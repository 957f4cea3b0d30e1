// Sculpting moves the strokes already painted (paper §1): a stroke sculpted over lies on the
// new surface, exactly where painting it after the sculpt would put it; pinned and distant
// strokes stay bit for bit; the report says who moved and how far; the sculpt and the moves
// are one undo.

#include <catch2/catch.hpp>

#include "paint/document_commands.h"
#include "paint/sculpt_carry.h"
#include "paint/script_replay.h"
#include "paint/stroke_displacement.h"
#include "script_files.h"

using namespace overcoat;

namespace {

// The unit sphere from 5 units away: centred at (320, 240), about 134 pixels in radius.
nlohmann::json carryStroke(double yPixels, bool pinned = false) {
  nlohmann::json points = nlohmann::json::array();
  for (int i = 0; i < 12; ++i) points.push_back({270 + 9 * i, yPixels, 1.0});
  nlohmann::json j = {{"type", "stroke"}, {"camera", "front"}, {"proxy", "ball"}, {"tool", "level_set"}, {"level", 0.0},
                      {"brush", {{"color", {1, 0, 0, 1}}, {"width_px", 6}, {"shape", "round"}}}, {"points", points}};
  if (pinned) j["pinned"] = true;
  return j;
}

// A bump 0.1 high and 0.3 wide along the row y = 240.
nlohmann::json carrySculpt() {
  return {{"type", "sculpt"}, {"camera", "front"}, {"proxy", "ball"}, {"level", 0.0}, {"height", 0.1}, {"radius", 0.3},
          {"points", {{280, 240, 1.0}, {320, 240, 1.0}, {360, 240, 1.0}}}};
}

InputScript scriptOf(const std::vector<nlohmann::json>& actions) {
  nlohmann::json j = test::validScript();
  j["actions"] = nlohmann::json(actions);
  return parseInputScript(j, "carry.json", ".", true, "", {});
}

const std::vector<PaintingStroke> piecesOf(const Painting& p, std::size_t action) {
  std::vector<PaintingStroke> pieces;
  for (const PaintingStroke& s : p.strokes)
    if (s.action == action) pieces.push_back(s);
  return pieces;
}

bool samePoints(const std::vector<PaintingStroke>& a, const std::vector<PaintingStroke>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].pointsWorld != b[k].pointsWorld || a[k].widthWorld != b[k].widthWorld) return false;
  return true;
}

// The largest |f - 0| over the stroke's points on the painting's own sculpted exact field.
double largestOffLevel(const Painting& painting, const std::vector<PaintingStroke>& pieces) {
  const auto canvas = canvasOfPainting(painting);
  double worst = 0.0;
  for (const PaintingStroke& s : pieces)
    for (const Vec3& p : s.pointsWorld) worst = std::max(worst, std::abs(canvas->exactField("ball")->sample(p).value));
  return worst;
}

}  // namespace

TEST_CASE("a sculpt carries the strokes under it onto the new surface", "[paint][carry]") {
  for (const FieldMode mode : {FieldMode::Exact, FieldMode::Cached}) {
    ReplayOptions options;
    options.mode = mode;
    INFO((mode == FieldMode::Cached ? "cached" : "exact"));
    // Strokes 0 (under the bump), 1 (the same, pinned), 2 (90 pixels above: outside
    // R + half its width), then the sculpt.
    const ReplayResult carried =
        replayInputScript(scriptOf({carryStroke(240), carryStroke(240, true), carryStroke(150), carrySculpt()}), options);
    const ReplayResult before = replayInputScript(scriptOf({carryStroke(240), carryStroke(240, true), carryStroke(150)}), options);
    // The same stroke painted after the sculpt, on the sculpted field.
    const ReplayResult after = replayInputScript(scriptOf({carrySculpt(), carryStroke(240)}), options);

    const std::vector<PaintingStroke> moved = piecesOf(carried.painting, 0);
    REQUIRE_FALSE(moved.empty());
    CHECK(samePoints(moved, piecesOf(after.painting, 1)));  // bit for bit
    CHECK_FALSE(samePoints(moved, piecesOf(before.painting, 0)));
    // On the sculpted surface; the pinned twin stays buried about 0.1 below it.
    const double movedOff = largestOffLevel(carried.painting, moved);
    const double pinnedOff = largestOffLevel(carried.painting, piecesOf(carried.painting, 1));
    INFO("largest |f| of the carried stroke " << movedOff << ", of the pinned one " << pinnedOff);
    CHECK(movedOff < 2e-3);
    CHECK(pinnedOff > 0.05);
    CHECK(samePoints(piecesOf(carried.painting, 1), piecesOf(before.painting, 1)));
    CHECK(samePoints(piecesOf(carried.painting, 2), piecesOf(before.painting, 2)));

    // The report: the sculpt lists stroke 0 alone, moved by about the bump's height.
    const StrokeReport* sculptReport = nullptr;
    for (const StrokeReport& r : carried.report.strokes)
      if (r.kind == "sculpt" && r.piece == 0) sculptReport = &r;
    REQUIRE(sculptReport);
    REQUIRE(sculptReport->movedStrokes.size() == 1);
    const CarriedStrokeMove& m = sculptReport->movedStrokes[0];
    CHECK(m.action == 0);
    CHECK(sculptReport->reembeddedStrokes == 1);  // not the pinned one, nor the one above
    // The largest move, point by point (the strokes split alike here).
    const std::vector<PaintingStroke> old = piecesOf(before.painting, 0);
    REQUIRE(old.size() == moved.size());
    double largest = 0.0;
    for (std::size_t k = 0; k < old.size(); ++k)
      for (std::size_t i = 0; i < std::min(old[k].pointsWorld.size(), moved[k].pointsWorld.size()); ++i)
        largest = std::max(largest, (old[k].pointsWorld[i] - moved[k].pointsWorld[i]).norm());
    CHECK(m.moved.maxWorld == Approx(largest));
    CHECK(m.moved.maxWorld > 0.05);
    CHECK(m.moved.maxWorld < 0.2);
    CHECK(m.moved.medianWorld > 0.02);
    CHECK(m.moved.medianWorld <= m.moved.maxWorld);
    // Report entries stay numbered in paint order.
    std::size_t strokes = 0;
    for (const StrokeReport& r : carried.report.strokes)
      if (r.kind == "stroke") CHECK(r.index == strokes++);
    CHECK(strokes == carried.painting.strokes.size());
    const nlohmann::json j = paintReportToJson(carried.report);
    CHECK(j["summary"]["moved_strokes"] == 1);
  }
}

TEST_CASE("which strokes a sculpt reaches: its proxy, before it, unpinned, within R and half the width",
          "[paint][carry]") {
  DocumentState state;
  state.proxies.push_back(ScriptProxy{});
  state.proxies.back().name = "ball";
  state.proxies.push_back(ScriptProxy{});
  state.proxies.back().name = "other";
  const auto stroke = [](const std::string& proxy, Vec3 p, double width, bool pinned) {
    DocumentAction a;
    a.input.type = ActionType::Stroke;
    a.input.proxy = proxy;
    a.input.pinned = pinned;
    PaintingStroke s;
    s.pointsWorld = {p, p + Vec3(0.01, 0, 0)};
    s.widthWorld = {width, width};
    a.pieces.push_back(s);
    return a;
  };
  // Kernel: the segment (0,0,0)-(1,0,0), R = 0.5.
  state.actions.push_back(stroke("ball", Vec3(0.5, 0.55, 0), 0.2, false));   // 0.55 < 0.5 + 0.1: reached
  state.actions.push_back(stroke("ball", Vec3(0.5, 0.65, 0), 0.2, false));   // 0.65 > 0.6: not
  state.actions.push_back(stroke("ball", Vec3(1.45, 0, 0), 0.0, false));     // past the end, within R
  state.actions.push_back(stroke("ball", Vec3(0.5, 0.1, 0), 0.2, true));     // pinned
  state.actions.push_back(stroke("other", Vec3(0.5, 0.1, 0), 0.2, false));   // another proxy
  DocumentAction sculpt;
  sculpt.input.type = ActionType::Sculpt;
  sculpt.input.proxy = "ball";
  PaintingSculpt k;
  k.pointsWorld = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  k.radius = 0.5;
  k.amplitude = 0.1;
  sculpt.sculpts.push_back(k);
  state.actions.push_back(sculpt);
  state.actions.push_back(stroke("ball", Vec3(0.5, 0, 0), 0.2, false));      // after the sculpt
  CHECK(strokesReachedBySculpt(state, 5) == std::vector<std::size_t>{0, 2});

  // Seen from above, a stroke 3 below the kernel is reached through its rays; one whose
  // rays pass 2 to the side is not.
  ScriptCamera above;
  above.name = "above";
  above.camera.eye = Vec3(0.5, 5, 0);
  above.camera.target = Vec3(0.5, 0, 0);
  above.camera.up = Vec3(0, 0, 1);
  state.cameras.push_back(above);
  for (const double x : {0.5, 2.5}) {
    DocumentAction behind = stroke("ball", Vec3(x, -3, 0), 0.0, false);
    behind.input.camera = "above";
    for (const Vec3& p : behind.pieces[0].pointsWorld) behind.pieces[0].rays.push_back((p - above.camera.eye).normalized());
    state.actions.insert(state.actions.begin() + 5, behind);
  }
  // Now: 0..4 as before, 5 (x = 2.5), 6 (x = 0.5), the sculpt at 7.
  CHECK(strokesReachedBySculpt(state, 7) == std::vector<std::size_t>{0, 2, 6});
  // The same through an orthographic view; and a margin (a cache's voxel diagonal) reaches
  // stroke 1, 0.05 beyond R plus half its width.
  for (ScriptCamera& c : state.cameras)
    if (c.name == "above") {
      c.camera.projection = Projection::Orthographic;
      c.camera.orthoHeight = 4.0;
    }
  for (std::size_t a : {5, 6})
    for (Vec3& r : state.actions[a].pieces[0].rays) r = Vec3(0, -1, 0);
  CHECK(strokesReachedBySculpt(state, 7) == std::vector<std::size_t>{0, 2, 6});
  CHECK(strokesReachedBySculpt(state, 7, 0.06) == std::vector<std::size_t>{0, 1, 2, 6});
  CHECK_THROWS_AS(strokesReachedBySculpt(state, 0), ArgumentError);
}

TEST_CASE("the sculpt and the strokes it moved are one undo, restored bit for bit", "[paint][carry]") {
  const Painting painted = replayInputScript(scriptOf({carryStroke(240), carryStroke(150)})).painting;
  Document doc(painted);
  const std::string before = paintingToJson(doc.painting(), "/tmp").dump();
  DocumentCanvas canvas;
  canvas.sync(doc.state());
  const InputScript script = scriptOf({carrySculpt()});
  doc.execute(addActionCommand(embedAction(canvas, doc.state(), script.actions[0]).action));
  canvas.sync(doc.state());
  const std::vector<std::size_t> reached = strokesReachedBySculpt(doc.state(), 2);
  REQUIRE(reached == std::vector<std::size_t>{0});
  std::vector<StrokePieces> pieces;
  for (CarriedStroke& c : carryStrokes(canvas, doc.state(), reached)) pieces.push_back({c.action, c.embedded.pieces});
  doc.amendLast(replacePiecesCommand(std::move(pieces)));
  const std::string after = paintingToJson(doc.painting(), "/tmp").dump();
  CHECK(after != before);
  CHECK(doc.undoNames().size() == 1);

  REQUIRE(doc.undo());
  CHECK(paintingToJson(doc.painting(), "/tmp").dump() == before);
  CHECK_FALSE(doc.canUndo());
  REQUIRE(doc.redo());
  CHECK(paintingToJson(doc.painting(), "/tmp").dump() == after);
  CHECK(doc.modified());
}

TEST_CASE("pinning is a command, saved with the painting, and undone", "[paint][carry]") {
  Document doc(replayInputScript(scriptOf({carryStroke(240), carryStroke(150)})).painting);
  doc.execute(setPinnedCommand({1, 1}, true));
  CHECK(doc.undoNames().back() == "Pin stroke");
  CHECK(doc.state().actions[1].input.pinned);
  CHECK_FALSE(doc.state().actions[0].input.pinned);
  const test::TempFolder folder("carry-pin");
  const std::string path = folder.file("p.json");
  saveDocument(doc, path);
  const Painting loaded = loadPainting(path);
  CHECK(loaded.input.actions[1].pinned);
  CHECK_FALSE(loaded.input.actions[0].pinned);
  doc.undo();
  CHECK_FALSE(doc.state().actions[1].input.pinned);
  CHECK_THROWS_AS(doc.execute(setPinnedCommand({7}, true)), ArgumentError);
}

TEST_CASE("stroke displacement: corresponding points by index, else the nearest", "[paint][carry]") {
  PaintingStroke a, b;
  a.pointsWorld = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)};
  b.pointsWorld = {Vec3(0, 0, 0.1), Vec3(1, 0, 0.4), Vec3(2, 0, 0.2), Vec3(3, 0, 0.3)};
  const StrokeDisplacement d = strokeDisplacement({a}, {b});
  CHECK(d.maxWorld == Approx(0.4));
  CHECK(d.medianWorld == Approx(0.25));  // of 0.1, 0.2, 0.3, 0.4
  CHECK(d.meanWorld == Approx(0.25));
  CHECK_FALSE(d.resplit);
  // Odd and skewed: the median is the middle move, not the mean.
  PaintingStroke h = a;
  h.pointsWorld = {Vec3(0, 0, 0.1), Vec3(1, 0, 0.1), Vec3(2, 0, 2.0)};
  PaintingStroke three = a;
  three.pointsWorld.resize(3);
  const StrokeDisplacement skewed = strokeDisplacement({three}, {h});
  CHECK(skewed.medianWorld == Approx(0.1));
  CHECK(skewed.meanWorld == Approx(2.2 / 3));
  CHECK(skewed.maxWorld == Approx(2.0));
  // A stroke with no pieces left counts as split differently.
  CHECK(strokeDisplacement({a}, {}).resplit);
  // Split in two: each old point against the nearest new one.
  PaintingStroke c = b, e = b;
  c.pointsWorld.resize(2);
  e.pointsWorld.erase(e.pointsWorld.begin(), e.pointsWorld.begin() + 2);
  const StrokeDisplacement split = strokeDisplacement({a}, {c, e});
  CHECK(split.resplit);
  CHECK(split.maxWorld == Approx(0.4));
  const std::vector<StrokeDisplacement> perPiece = pieceDisplacements({a}, {c, e});
  REQUIRE(perPiece.size() == 1);
  CHECK(perPiece[0].resplit);
  CHECK(pieceDisplacements({}, {b}).empty());
}
