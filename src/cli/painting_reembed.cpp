#include "cli/painting_reembed.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include "paint/document_commands.h"
#include "paint/script_replay.h"
#include "util/error.h"

namespace overcoat::cli {
namespace {

// How far each stroke of the old actions moved in the new ones (world units).
std::vector<StrokeMove> strokeMoves(const std::vector<DocumentAction>& before, const std::vector<DocumentAction>& after) {
  std::vector<StrokeMove> moves;
  for (std::size_t a = 0; a < before.size(); ++a) {
    const auto& oldPieces = before[a].pieces;
    const auto& newPieces = after[a].pieces;
    if (oldPieces.empty()) continue;
    if (oldPieces.size() != newPieces.size()) {
      // Split differently: compare each old point with the nearest new one.
      StrokeMove m{a, 0, 0.0, 0.0, true};
      std::size_t n = 0;
      for (const PaintingStroke& o : oldPieces)
        for (const Vec3& p : o.pointsWorld) {
          double best = std::numeric_limits<double>::infinity();
          for (const PaintingStroke& s : newPieces)
            for (const Vec3& q : s.pointsWorld) best = std::min(best, (p - q).norm());
          if (!std::isfinite(best)) best = 0.0;
          m.maxMoveWorld = std::max(m.maxMoveWorld, best);
          m.meanMoveWorld += best;
          ++n;
        }
      if (n) m.meanMoveWorld /= double(n);
      moves.push_back(m);
      continue;
    }
    for (std::size_t k = 0; k < oldPieces.size(); ++k) {
      const auto& p = oldPieces[k].pointsWorld;
      const auto& q = newPieces[k].pointsWorld;
      StrokeMove m{a, k, 0.0, 0.0, p.size() != q.size()};
      // Points correspond through the input: compare along the shorter list.
      const std::size_t n = std::min(p.size(), q.size());
      for (std::size_t i = 0; i < n; ++i) {
        const double d = (p[i] - q[i]).norm();
        m.maxMoveWorld = std::max(m.maxMoveWorld, d);
        m.meanMoveWorld += d;
      }
      if (n) m.meanMoveWorld /= double(n);
      moves.push_back(m);
    }
  }
  return moves;
}

}  // namespace

ReembedOutcome reembedPainting(Document& doc, const ProxyChange& change, const std::string& paintingFile,
                               const std::function<void(std::size_t, std::size_t)>& progress) {
  if (change.file.empty() && !change.worldFromMesh && !change.translateWorld && !change.removeSculpts)
    throw ArgumentError("reembed", "nothing to change: give --file, --transform, --translate or --remove-sculpts");
  if (change.worldFromMesh) {
    const std::string problem = transformProblem(*change.worldFromMesh);
    if (!problem.empty()) throw ArgumentError("--transform", problem);
  }
  if (!change.file.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(change.file, ec))
      throw IoError(change.file, "", "cannot be opened (missing, a directory or unreadable)");
  }
  const DocumentState& state = doc.state();
  std::string name = change.proxy;
  if (name.empty()) {
    if (state.proxies.size() != 1)
      throw ArgumentError("--proxy", "the painting has " + std::to_string(state.proxies.size()) +
                                         " proxies; name the one to change");
    name = state.proxies[0].name;
  }
  if (!state.findProxy(name)) throw ArgumentError("--proxy", "the painting has no proxy '" + name + "'");

  DocumentState changed = state;
  ScriptProxy& proxy = *changed.findProxy(name);
  if (!change.file.empty()) {
    proxy.file = change.file;
    proxy.path = std::filesystem::absolute(change.file).lexically_normal().string();
    proxy.missing = false;
  }
  if (change.worldFromMesh) proxy.worldFromMesh = *change.worldFromMesh;
  if (change.translateWorld) {
    Mat4 t = Mat4::Identity();
    t.block<3, 1>(0, 3) = *change.translateWorld;
    proxy.worldFromMesh = t * proxy.worldFromMesh;
  }
  if (change.removeSculpts) {
    for (DocumentAction& a : changed.actions)
      if (a.input.proxy == name) a.sculpts.clear();
    // The sculpt actions themselves go: re-embedding would add them back.
    std::erase_if(changed.actions, [&](const DocumentAction& a) {
      return a.input.proxy == name && a.input.type == ActionType::Sculpt;
    });
  }

  ReplayOptions options;
  options.mode = change.cached || state.embedding == "cached" ? FieldMode::Cached : FieldMode::Exact;
  changed.embedding = options.mode == FieldMode::Cached ? "cached" : "exact";
  std::vector<DocumentAction> actions = reembedActions(changed, paintingFile, options, progress);

  ReembedOutcome outcome{name, strokeMoves(changed.actions, actions)};
  doc.execute(replaceCanvasCommand("Re-embed '" + name + "'", changed.proxies, std::move(actions)));
  return outcome;
}

nlohmann::json reembedOutcomeJson(const ReembedOutcome& outcome, const std::string& output) {
  std::size_t moved = 0;
  double largest = 0.0;
  nlohmann::json list = nlohmann::json::array();
  for (const StrokeMove& m : outcome.moves) {
    if (m.maxMoveWorld > 1e-9) ++moved;
    largest = std::max(largest, m.maxMoveWorld);
    list.push_back({{"action", m.action},
                    {"piece", m.piece},
                    {"max_move", m.maxMoveWorld},
                    {"mean_move", m.meanMoveWorld},
                    {"resplit", m.resplit}});
  }
  return {{"output", output},
          {"proxy", outcome.proxy},
          {"strokes", outcome.moves.size()},
          {"moved", moved},
          {"largest_move", largest},
          {"moves", list}};
}

}  // namespace overcoat::cli
