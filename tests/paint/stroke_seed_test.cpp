#include <catch2/catch.hpp>

#include <set>

#include "embed/level_jitter.h"
#include "paint/input_script.h"
#include "paint/stroke_seed.h"
#include "script_files.h"

using namespace overcoat;

namespace {

// A fuzzy level-set stroke without a seed of its own, its points shifted by `dx` pixels.
nlohmann::json fuzzyStroke(double dx) {
  return {{"type", "stroke"}, {"camera", "front"}, {"proxy", "ball"}, {"tool", "level_set"}, {"level", 0.0},
          {"jitter", {{"amount", 0.02}}},
          {"brush", {{"color", {1, 0, 0, 1}}, {"width_px", 8}}},
          {"points", {{280 + dx, 240}, {300 + dx, 236}, {320 + dx, 234}}}};
}

// The valid script with `strokes` as its actions.
nlohmann::json scriptWith(const std::vector<nlohmann::json>& strokes) {
  nlohmann::json script = test::validScript();
  script["actions"] = strokes;
  return script;
}

InputScript parse(const nlohmann::json& script) {
  return parseInputScript(script, "script.json", test::dataPath(""), false, "", {});
}

std::vector<std::uint64_t> seedsOf(const InputScript& s) {
  std::vector<std::uint64_t> seeds;
  for (const ScriptAction& a : s.actions) seeds.push_back(a.tool.jitter.seed);
  return seeds;
}

}  // namespace

TEST_CASE("strokes without a seed get their own, reproducibly", "[paint][seed]") {
  // Two identical strokes among them: occurrence tells them apart.
  const nlohmann::json script = scriptWith({fuzzyStroke(0), fuzzyStroke(10), fuzzyStroke(0), fuzzyStroke(25)});
  const std::vector<std::uint64_t> seeds = seedsOf(parse(script));
  CHECK(std::set<std::uint64_t>(seeds.begin(), seeds.end()).size() == seeds.size());
  CHECK(seedsOf(parse(script)) == seeds);
  for (std::uint64_t s : seeds) CHECK(s < (std::uint64_t(1) << 53));  // a JSON round trip keeps it

  // Their offsets really differ: no two strokes share one.
  std::set<double> offsets;
  for (std::uint64_t s : seeds) offsets.insert(levelOffsets({0.02, JitterPer::Stroke, s}, 3).front());
  CHECK(offsets.size() == seeds.size());
}

TEST_CASE("a stroke's seed does not depend on the strokes removed before it", "[paint][seed]") {
  const std::vector<std::uint64_t> all = seedsOf(parse(scriptWith({fuzzyStroke(0), fuzzyStroke(10), fuzzyStroke(25)})));
  const std::vector<std::uint64_t> without = seedsOf(parse(scriptWith({fuzzyStroke(10), fuzzyStroke(25)})));
  CHECK(without == std::vector<std::uint64_t>{all[1], all[2]});
  // Deleting the first of two identical strokes gives the second the first one's seed:
  // the painting then holds one such stroke, as if the second had been painted alone.
  const std::vector<std::uint64_t> twins = seedsOf(parse(scriptWith({fuzzyStroke(0), fuzzyStroke(0)})));
  CHECK(twins[0] == all[0]);
  CHECK(twins[1] != twins[0]);
}

TEST_CASE("an explicit seed wins and the painting's seed changes the derived ones", "[paint][seed]") {
  nlohmann::json explicitSeed = fuzzyStroke(0);
  explicitSeed["jitter"]["seed"] = 77;
  const std::vector<std::uint64_t> seeds = seedsOf(parse(scriptWith({explicitSeed, fuzzyStroke(10)})));
  CHECK(seeds[0] == 77);

  nlohmann::json reseeded = scriptWith({explicitSeed, fuzzyStroke(10)});
  reseeded["seed"] = 2011;
  const std::vector<std::uint64_t> other = seedsOf(parse(reseeded));
  CHECK(other[0] == 77);
  CHECK(other[1] != seeds[1]);
  CHECK(parse(reseeded).seed == 2011);
}

TEST_CASE("derived seeds and the painting's seed survive a save and a load", "[paint][seed]") {
  nlohmann::json script = scriptWith({fuzzyStroke(0), fuzzyStroke(10)});
  script["seed"] = 5;
  const InputScript first = parse(script);
  const nlohmann::json saved = inputScriptToJson(first, [](const ScriptProxy& p) { return p.path; });
  CHECK(saved.at("seed") == 5);
  CHECK(saved.at("actions")[1].at("jitter").at("seed") == first.actions[1].tool.jitter.seed);
  const InputScript again = parse(saved);
  CHECK(seedsOf(again) == seedsOf(first));
  // The default seed is not written: older files save unchanged.
  CHECK_FALSE(inputScriptToJson(parse(scriptWith({fuzzyStroke(0)})), [](const ScriptProxy& p) { return p.path; })
                  .contains("seed"));
}

TEST_CASE("the seeder gives a stroke painted after a delete a seed no other stroke has", "[paint][seed]") {
  // The app's rule (app_document.cpp): seed the new stroke after every stroke still there.
  const InputScript s = parse(scriptWith({fuzzyStroke(0), fuzzyStroke(10), fuzzyStroke(25)}));
  std::vector<ScriptAction> remaining = {s.actions[0], s.actions[2]};  // the middle one deleted
  ScriptAction fresh = parse(scriptWith({fuzzyStroke(40)})).actions[0];
  StrokeSeeder seeder(s.seed);
  std::set<std::uint64_t> taken;
  for (const ScriptAction& a : remaining) taken.insert(seeder.next(a));
  CHECK(taken == std::set<std::uint64_t>{s.actions[0].tool.jitter.seed, s.actions[2].tool.jitter.seed});
  const std::uint64_t seed = seeder.next(fresh);
  CHECK_FALSE(taken.count(seed));
  // Painting the deleted stroke again gives it back its old seed (undo-like), a copy of a
  // remaining stroke a new one.
  StrokeSeeder again(s.seed);
  for (const ScriptAction& a : remaining) again.next(a);
  CHECK(again.next(s.actions[1]) == s.actions[1].tool.jitter.seed);
  CHECK(again.next(s.actions[0]) != s.actions[0].tool.jitter.seed);
}
