#include "paint/script_replay.h"

#include <chrono>

#include "paint/sculpt_carry.h"
#include "util/error.h"

namespace overcoat {
namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::string actionPath(std::size_t i) { return "actions[" + std::to_string(i) + "]"; }

// Embeds `actions` one after another onto `state` (whose actions start empty), sculpts
// going into the canvas as they come, each carrying the strokes before it that it reaches
// (paint/sculpt_carry.h). Reports go to `reports` when given.
void embedAll(DocumentState& state, const std::vector<ScriptAction>& actions, const std::string& file,
              DocumentCanvas& canvas, std::vector<StrokeReport>* reports, Interrupter* interrupter) {
  const InterruptScope interrupt(interrupter, "painting");
  canvas.sync(state);
  for (std::size_t i = 0; i < state.proxies.size(); ++i) {
    const std::string error = canvas.error(state.proxies[i].name);
    if (!error.empty()) throw FormatError(file, "proxies[" + std::to_string(i) + "].file", error);
  }
  if (canvas.options().mode == FieldMode::Cached) {
    // Every level the script paints on, up front: the cache never has to widen mid-way.
    for (const ScriptProxy& p : state.proxies) canvas.addLevels(p.name, actionLevels(actions, p.name));
  }

  std::vector<std::vector<StrokeReport>> actionReports;  // a carried stroke's are replaced
  for (std::size_t ai = 0; ai < actions.size(); ++ai) {
    const auto actionStart = std::chrono::steady_clock::now();
    ActionEmbedding embedded;
    try {
      embedded = embedAction(canvas, state, actions[ai]);
    } catch (const ArgumentError& e) {
      throw FormatError(file, actionPath(ai), e.problem());
    }
    const bool sculpted = !embedded.action.sculpts.empty();
    state.actions.push_back(std::move(embedded.action));
    actionReports.push_back(std::move(embedded.reports));
    if (sculpted) {
      canvas.syncAppended(state);  // the kernel goes into the exact field and the cache
      const auto start = std::chrono::steady_clock::now();
      std::vector<CarriedStroke> carried;
      try {
        carried = carryStrokes(canvas, state, strokesReachedBySculpt(state, ai, carryMarginWorld(canvas, actions[ai].proxy)));
      } catch (const ArgumentError& e) {
        throw FormatError(file, actionPath(ai), "moving the strokes under the sculpt: " + std::string(e.what()));
      }
      StrokeReport& sculptReport = actionReports.back().front();
      sculptReport.reembeddedStrokes = carried.size();
      for (CarriedStroke& c : carried) {
        if (c.moved.maxWorld > 0.0 || c.moved.resplit) sculptReport.movedStrokes.push_back({c.action, c.moved});
        state.actions[c.action] = std::move(c.embedded);
        // The stroke's own time stays its action's; its re-embedding is the sculpt's carry.
        const double strokeMs = actionReports[c.action].empty() ? 0.0 : actionReports[c.action].front().milliseconds;
        for (StrokeReport& r : c.reports) r.milliseconds = strokeMs;
        actionReports[c.action] = std::move(c.reports);
      }
      sculptReport.carryMilliseconds = millisecondsSince(start);
    }
    // The action's time as the painter waits for it: a sculpt's kernel going into the field
    // and the strokes it carries included. (The cache applies the kernel at its next query:
    // in the carry when strokes are carried, else in the next action's time.)
    const double actionMs = millisecondsSince(actionStart);
    for (StrokeReport& r : actionReports.back()) r.milliseconds = actionMs;
    interrupt.step(ai + 1, actions.size());
  }
  if (!reports) return;
  std::size_t strokes = 0, sculpts = 0;
  for (std::size_t ai = 0; ai < actionReports.size(); ++ai)
    for (StrokeReport& r : actionReports[ai]) {
      r.action = ai;
      r.index = r.kind == "stroke" ? strokes++ : sculpts++;
      reports->push_back(std::move(r));
    }
}

}  // namespace

ReplayResult replayInputScript(const InputScript& script, const ReplayOptions& options,
                               Interrupter* interrupter) {
  const auto start = std::chrono::steady_clock::now();
  DocumentState state;
  state.embedding = options.mode == FieldMode::Cached ? "cached" : "exact";
  state.proxies = script.proxies;
  state.cameras = script.cameras;

  ReplayResult result;
  result.report.input = script.file;
  result.report.mode = state.embedding;
  DocumentCanvas canvas(options);
  embedAll(state, script.actions, script.file, canvas, &result.report.strokes, interrupter);

  result.painting = paintingOf(state);
  result.painting.input.file = script.file;
  for (const ScriptProxy& p : state.proxies)
    if (const FieldCache* cache = canvas.cache(p.name))
      result.report.caches.push_back({p.name, cache->voxelSize(), cache->toleranceVoxels(), cache->stats()});
  result.report.milliseconds = millisecondsSince(start);
  return result;
}

std::vector<DocumentAction> reembedActions(const DocumentState& state, const std::string& file,
                                           const ReplayOptions& options,
                                           Interrupter* interrupter) {
  DocumentState fresh;
  fresh.embedding = state.embedding;
  fresh.proxies = state.proxies;
  fresh.cameras = state.cameras;
  fresh.settings = state.settings;
  std::vector<ScriptAction> actions;
  for (const DocumentAction& a : state.actions) actions.push_back(a.input);
  DocumentCanvas canvas(options);
  embedAll(fresh, actions, file, canvas, nullptr, interrupter);
  return fresh.actions;
}

}  // namespace overcoat
