// `overcoat reembed PAINTING.json -o OUT.json [--proxy NAME] [--file NEW.obj | --transform M
// | --translate X,Y,Z] [--remove-sculpts] [--cached] [--json] [--quiet]`: the non-destructive
// edit. Replaces or moves a proxy, or drops its sculpts, then embeds every stroke again from
// its stored 2D input, and reports the strokes that moved and how far. Nothing is written
// unless the whole re-embed succeeded.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/cli_command.h"
#include "util/durable_file.h"
#include "paint/document.h"
#include "paint/document_commands.h"
#include "paint/script_replay.h"
#include "render/render_flags.h"
#include "util/error.h"
#include "util/progress_bar.h"

namespace overcoat::cli {
namespace {

struct StrokeMove {
  std::size_t action = 0, piece = 0;
  double maxMoveWorld = 0.0, meanMoveWorld = 0.0;
  bool resplit = false;  // the number of pieces changed: compared as a whole polyline
};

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

CommandRegistration registerReembedCommand(CLI::App& parent) {
  struct Options {
    std::string painting, output, proxy, file, transform, translate;
    bool removeSculpts = false, cached = false, json = false, quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand(
      "reembed", "Replace or move a proxy, or drop its sculpts, and embed every stroke again from its 2D input");
  app->add_option("PAINTING", opt->painting, "Painting (JSON, format overcoat-painting)")->required();
  app->add_option("-o,--output", opt->output, "Painting to write")->required();
  app->add_option("--proxy", opt->proxy, "The proxy to change (needed when the painting has several)");
  CLI::Option* file = app->add_option("--file", opt->file, "Replace the proxy's mesh with this file");
  CLI::Option* transform = app->add_option(
      "--transform", opt->transform, "New world-from-mesh transform: 16 comma-separated numbers, column-major");
  CLI::Option* translate =
      app->add_option("--translate", opt->translate, "Move the proxy by X,Y,Z world units (after its transform)");
  transform->excludes(translate);
  app->add_flag("--remove-sculpts", opt->removeSculpts, "Drop every sculpt stroke on the proxy");
  app->add_flag("--cached", opt->cached, "Embed on the sparse cache (default: as the painting was embedded)");
  app->add_flag("--json", opt->json, "Print the moved strokes as JSON");
  addQuietFlag(*app, opt->quiet);
  (void)file;
  return {app, [opt]() {
            if (opt->file.empty() && opt->transform.empty() && opt->translate.empty() && !opt->removeSculpts)
              throw ArgumentError("reembed", "nothing to change: give --file, --transform, --translate or --remove-sculpts");
            std::optional<Mat4> newTransform;
            if (!opt->transform.empty()) {
              const std::vector<double> v = parseNumberList(opt->transform, 16, "--transform");
              newTransform = Eigen::Map<const Mat4>(v.data());
              const std::string problem = transformProblem(*newTransform);
              if (!problem.empty()) throw ArgumentError("--transform", problem);
            }
            std::optional<Vec3> shift;
            if (!opt->translate.empty()) {
              const std::vector<double> v = parseNumberList(opt->translate, 3, "--translate");
              shift = Vec3(v[0], v[1], v[2]);
            }
            if (!opt->file.empty()) {
              std::error_code ec;
              if (!std::filesystem::is_regular_file(opt->file, ec))
                throw IoError(opt->file, "", "cannot be opened (missing, a directory or unreadable)");
            }

            Document doc = loadDocument(opt->painting);
            const DocumentState& state = doc.state();
            std::string name = opt->proxy;
            if (name.empty()) {
              if (state.proxies.size() != 1)
                throw ArgumentError("--proxy", "the painting has " + std::to_string(state.proxies.size()) +
                                                   " proxies; name the one to change");
              name = state.proxies[0].name;
            }
            if (!state.findProxy(name)) throw ArgumentError("--proxy", "the painting has no proxy '" + name + "'");

            DocumentState changed = state;
            ScriptProxy& proxy = *changed.findProxy(name);
            if (!opt->file.empty()) {
              proxy.file = opt->file;
              proxy.path = std::filesystem::absolute(opt->file).lexically_normal().string();
              proxy.missing = false;
            }
            if (newTransform) proxy.worldFromMesh = *newTransform;
            if (shift) {
              Mat4 t = Mat4::Identity();
              t.block<3, 1>(0, 3) = *shift;
              proxy.worldFromMesh = t * proxy.worldFromMesh;
            }
            if (opt->removeSculpts)
              for (DocumentAction& a : changed.actions)
                if (a.input.proxy == name) a.sculpts.clear();
            if (opt->removeSculpts)  // the sculpt actions themselves go: re-embedding would add them back
              std::erase_if(changed.actions, [&](const DocumentAction& a) {
                return a.input.proxy == name && a.input.type == ActionType::Sculpt;
              });

            ReplayOptions options;
            options.mode = opt->cached || state.embedding == "cached" ? FieldMode::Cached : FieldMode::Exact;
            changed.embedding = options.mode == FieldMode::Cached ? "cached" : "exact";
            ProgressBar bar("re-embedding", changed.actions.size(), opt->quiet);
            std::vector<DocumentAction> actions = reembedActions(
                changed, opt->painting, options, [&](std::size_t done, std::size_t) { bar.update(done); });
            bar.finish();

            const std::vector<StrokeMove> moves = strokeMoves(changed.actions, actions);
            doc.execute(replaceCanvasCommand("Re-embed '" + name + "'", changed.proxies, std::move(actions)));
            saveDocument(doc, opt->output);

            std::size_t moved = 0;
            double largest = 0.0;
            nlohmann::json list = nlohmann::json::array();
            for (const StrokeMove& m : moves) {
              if (m.maxMoveWorld > 1e-9) ++moved;
              largest = std::max(largest, m.maxMoveWorld);
              list.push_back({{"action", m.action},
                              {"piece", m.piece},
                              {"max_move", m.maxMoveWorld},
                              {"mean_move", m.meanMoveWorld},
                              {"resplit", m.resplit}});
            }
            if (opt->json) {
              std::cout << nlohmann::json{{"output", opt->output},
                                          {"proxy", name},
                                          {"strokes", moves.size()},
                                          {"moved", moved},
                                          {"largest_move", largest},
                                          {"moves", list}}
                               .dump(1)
                        << "\n";
            } else {
              std::printf("%s: re-embedded %zu actions on '%s'; %zu of %zu strokes moved, the farthest by %.6g world "
                          "units\n",
                          opt->output.c_str(), doc.state().actions.size(), name.c_str(), moved, moves.size(), largest);
              for (const StrokeMove& m : moves)
                if (m.maxMoveWorld > 1e-9)
                  std::printf("  action %zu piece %zu: max %.6g, mean %.6g%s\n", m.action, m.piece, m.maxMoveWorld,
                              m.meanMoveWorld, m.resplit ? " (split differently)" : "");
            }
            return 0;
          }};
}

}  // namespace overcoat::cli
