// `overcoat compare MESH_OR_PAINTING [--proxy NAME] [--voxel H] [--band W] [--level L]
// [--samples N] [--seed S] [--json]`: the sparse cache against the exact field in the band
// around level L (error, sign flips, speed), and its memory and fill time against the same
// band built eagerly by OpenVDB (cli/field_comparison.h).

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/canvas_source.h"
#include "cli/cli_command.h"
#include "cli/field_comparison.h"
#include "util/progress_bar.h"

namespace overcoat::cli {
namespace {

struct CompareFlags {
  std::string source;
  std::string proxy;
  FieldComparisonOptions options;
  bool json = false;
  bool quiet = false;
};

void printText(const nlohmann::json& j) {
  const auto d = [&](const char* key) { return j[key].get<double>(); };
  const nlohmann::json& err = j["error_voxels"];
  std::printf("compare %s (proxy '%s'): level %g, band %g voxels, voxel %g, %zu samples (seed %llu)\n",
              j["source"].get<std::string>().c_str(), j["proxy"].get<std::string>().c_str(), d("level"),
              d("band_voxels"), d("voxel_size"), j["samples"].get<std::size_t>(),
              static_cast<unsigned long long>(j["seed"].get<std::uint64_t>()));
  std::printf("  error (voxels)   p50 %.3g  p99 %.3g  max %.3g  (tolerance %g)\n", err["p50"].get<double>(),
              err["p99"].get<double>(), err["max"].get<double>(), d("tolerance_voxels"));
  std::printf("  sign flips       %zu (%zu where |f - level| > tolerance)\n", j["sign_flips"].get<std::size_t>(),
              j["sign_flips_beyond_tolerance"].get<std::size_t>());
  std::printf("  exact            %.3f us/sample (one thread, random order)\n", d("exact_us"));
  std::printf("  cached, warm     %.3f us/sample (%.1fx); batch of all %.3f us/sample\n", d("cached_us"), d("speedup"),
              d("cached_batch_us"));
  std::printf("  lazy cache       %llu leaves, %.2f MB, filled in %.3f s; %.1f%% of samples exact at features\n",
              static_cast<unsigned long long>(j["lazy_leaves"].get<std::uint64_t>()), d("lazy_bytes") / 1e6,
              d("lazy_fill_s"), 100.0 * d("feature_fallback_share"));
  if (!j["eager_bytes"].is_null()) {
    const nlohmann::json& band = j["eager_band_voxels"];
    const nlohmann::json& eagerErr = j["eager_error_voxels"];
    std::printf("  eager band       %zu leaves, %.2f MB, built in %.3f s (meshToSignedDistanceField, %.2f voxels out,"
                " %.2f in); error p99 %.3g max %.3g voxels%s\n",
                j["eager_leaves"].get<std::size_t>(), d("eager_bytes") / 1e6, d("eager_build_s"),
                band["exterior"].get<double>(), band["interior"].get<double>(), eagerErr["p99"].get<double>(),
                eagerErr["max"].get<double>(), j["eager_matches_field"].get<bool>() ? "" : " (proxy mesh only: no sculpts)");
  } else {
    std::printf("  eager band       not built: %s, and OpenVDB grows bands from the surface\n",
                j["eager_skipped"].get<std::string>().c_str());
  }
}

}  // namespace

CommandRegistration registerCompareCommand(CLI::App& parent) {
  auto opt = std::make_shared<CompareFlags>();
  CLI::App* app = parent.add_subcommand(
      "compare", "Compare the sparse cache with the exact field in a band (error, speed, memory vs eager OpenVDB)");
  app->add_option("MESH_OR_PAINTING", opt->source, "Proxy mesh file, or a painting (.json) with its sculpts")->required();
  app->add_option("--proxy", opt->proxy, "Proxy to compare (default: the only one)");
  CLI::Option* voxel =
      app->add_option("--voxel", opt->options.voxelWorld, "Voxel size, world units (default: bbox diagonal / 256)");
  app->add_option("--band", opt->options.bandVoxels, "Band half-width around the level, voxels (default 3)");
  app->add_option("--level", opt->options.level, "Level whose band is sampled, field units (default 0)");
  app->add_option("--samples", opt->options.samples, "Number of random points in the band (default 10000)");
  app->add_option("--seed", opt->options.seed, "Random seed (default 1)");
  app->add_flag("--json", opt->json, "Print one JSON object");
  addQuietFlag(*app, opt->quiet);
  return {app, [opt, voxel]() {
            const bool voxelGiven = voxel->count() > 0;
            checkFieldComparisonOptions(opt->options, voxelGiven);  // before anything is loaded
            const std::unique_ptr<CanvasSource> source = loadCanvasSource(opt->source, opt->proxy);
            // Six phases, each a step of the bar: cold fill, exact, cached, batch, errors, eager.
            ProgressBar bar("comparing", 6, opt->quiet);
            const nlohmann::json j = compareFields(*source->field, opt->source, source->name, opt->options,
                                                   voxelGiven, [&](int k) { bar.update(k); });
            bar.finish();
            if (opt->json)
              std::cout << j.dump(2) << "\n";
            else
              printText(j);
            return 0;
          }};
}

}  // namespace overcoat::cli
