#include "cli/painting_reembed.h"

#include <filesystem>

#include "paint/document_commands.h"
#include "paint/script_replay.h"
#include "util/error.h"

namespace overcoat::cli {
namespace {

// How far each stroke of the old actions moved in the new ones (world units).
std::vector<StrokeMove> strokeMoves(const std::vector<DocumentAction>& before, const std::vector<DocumentAction>& after) {
  std::vector<StrokeMove> moves;
  for (std::size_t a = 0; a < before.size(); ++a) {
    const std::vector<StrokeDisplacement> pieces = pieceDisplacements(before[a].pieces, after[a].pieces);
    // One entry a piece when the stroke kept its pieces, else one for the whole stroke.
    for (std::size_t k = 0; k < pieces.size(); ++k) moves.push_back({a, k, pieces[k]});
  }
  return moves;
}

}  // namespace

ReembedOutcome reembedPainting(Document& doc, const ProxyChange& change, const std::string& paintingFile,
                               Interrupter* interrupter) {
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
  std::vector<DocumentAction> actions = reembedActions(changed, paintingFile, options, interrupter);

  ReembedOutcome outcome{name, strokeMoves(changed.actions, actions)};
  doc.execute(replaceCanvasCommand("Re-embed '" + name + "'", changed.proxies, std::move(actions)));
  return outcome;
}

nlohmann::json reembedOutcomeJson(const ReembedOutcome& outcome, const std::string& output) {
  std::size_t moved = 0;
  double largest = 0.0;
  nlohmann::json list = nlohmann::json::array();
  for (const StrokeMove& m : outcome.moves) {
    if (m.moved.maxWorld > 1e-9) ++moved;
    largest = std::max(largest, m.moved.maxWorld);
    list.push_back({{"action", m.action},
                    {"piece", m.piece},
                    {"max_move", m.moved.maxWorld},
                    {"median_move", m.moved.medianWorld},
                    {"mean_move", m.moved.meanWorld},
                    {"resplit", m.moved.resplit}});
  }
  return {{"output", output},
          {"proxy", outcome.proxy},
          {"strokes", outcome.moves.size()},
          {"moved", moved},
          {"largest_move", largest},
          {"moves", list}};
}

}  // namespace overcoat::cli
