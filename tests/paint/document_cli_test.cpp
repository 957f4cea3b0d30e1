// The document commands of the CLI: replaying a saved painting's input, re-embedding after
// a move, exporting OBJ curves (read back) and curves JSON, stats, and their bad input.

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "util/json_reader.h"
#include "paint/painting.h"
#include "overcoat_cli.h"
#include "script_files.h"

using namespace overcoat;

using test::overcoatCli;
using test::paintSphereTools;

TEST_CASE("overcoat paint on a saved painting reproduces its 3D strokes to 1e-9", "[paint][cli][document]") {
  const test::TempFolder folder("cli-replay");
  const std::string first = paintSphereTools(folder);
  const std::string second = folder.file("again.json");
  REQUIRE(overcoatCli("paint " + first + " -o " + second).exitCode == 0);
  const Painting a = loadPainting(first), b = loadPainting(second);
  REQUIRE(a.strokes.size() == b.strokes.size());
  REQUIRE(a.sculpts.size() == b.sculpts.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.strokes.size(); ++i) {
    REQUIRE(a.strokes[i].pointsWorld.size() == b.strokes[i].pointsWorld.size());
    CHECK(a.strokes[i].seq == b.strokes[i].seq);
    for (std::size_t k = 0; k < a.strokes[i].pointsWorld.size(); ++k)
      worst = std::max(worst, (a.strokes[i].pointsWorld[k] - b.strokes[i].pointsWorld[k]).norm());
  }
  CHECK(worst <= 1e-9);
}

TEST_CASE("overcoat reembed after moving the proxy moves the strokes with it and says how far",
          "[paint][cli][document]") {
  const test::TempFolder folder("cli-reembed");
  const std::string painting = paintSphereTools(folder);
  const std::string moved = folder.file("moved.json");
  const test::CommandResult r = overcoatCli("reembed " + painting + " -o " + moved + " --translate 0,0,0.2 --json");
  REQUIRE(r.exitCode == 0);
  const nlohmann::json report = nlohmann::json::parse(r.out);
  CHECK(report["moved"].get<int>() > 0);
  CHECK(report["largest_move"].get<double>() > 0.1);
  const Painting before = loadPainting(painting), after = loadPainting(moved);
  CHECK(after.input.proxies[0].worldFromMesh(2, 3) == 0.2);
  REQUIRE(after.strokes.size() >= 1);
  // The first stroke came toward the camera with the proxy, along its view rays.
  double dz = 0.0;
  for (std::size_t k = 0; k < after.strokes[0].pointsWorld.size() && k < before.strokes[0].pointsWorld.size(); ++k)
    dz += after.strokes[0].pointsWorld[k].z() - before.strokes[0].pointsWorld[k].z();
  CHECK(dz / double(after.strokes[0].pointsWorld.size()) > 0.1);

  // Text report; replacing the mesh; dropping sculpts.
  CHECK(overcoatCli("reembed " + painting + " -o " + moved + " --file " + test::dataPath("meshes/box.obj")).out.find("moved") !=
        std::string::npos);
  REQUIRE(overcoatCli("reembed " + painting + " -o " + moved + " --remove-sculpts").exitCode == 0);
  CHECK(loadPainting(moved).sculpts.empty());
}

TEST_CASE("overcoat reembed refuses bad flags and writes nothing", "[paint][cli][document]") {
  const test::TempFolder folder("cli-reembed-bad");
  const std::string painting = paintSphereTools(folder);
  const std::string out = folder.file("out.json");
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"reembed " + painting + " -o " + out, "nothing to change"},
      {"reembed " + painting + " -o " + out + " --translate 1,2", "3 comma-separated"},
      {"reembed " + painting + " -o " + out + " --translate 1,nan,2", "nan"},
      {"reembed " + painting + " -o " + out + " --transform 1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,0", "affine"},
      {"reembed " + painting + " -o " + out + " --transform 0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1", "singular"},
      {"reembed " + painting + " -o " + out + " --proxy nosuch --translate 0,1,0", "nosuch"},
      {"reembed " + painting + " -o " + out + " --file /nonexistent/mesh.obj", "/nonexistent/mesh.obj"},
      {"reembed /nonexistent/p.json -o " + out + " --translate 0,1,0", "/nonexistent/p.json"},
  };
  for (const auto& [args, needle] : bad) {
    const test::CommandResult r = overcoatCli(args);
    CHECK(r.exitCode != 0);
    CHECK((r.out + r.err).find(needle) != std::string::npos);
    CHECK(!std::filesystem::exists(out));
  }
}

TEST_CASE("overcoat export writes OBJ polylines that read back as the strokes, and curves JSON",
          "[paint][cli][document]") {
  const test::TempFolder folder("cli-export");
  const std::string painting = paintSphereTools(folder);
  const Painting p = loadPainting(painting);
  const std::string obj = folder.file("curves.obj");
  REQUIRE(overcoatCli("export " + painting + " --format obj -o " + obj).exitCode == 0);

  // Read the OBJ back: objects, vertices and polyline elements.
  std::ifstream in(obj);
  std::vector<Vec3> vertices;
  std::vector<std::vector<long>> lines;
  std::size_t objects = 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "o") ++objects;
    if (tag == "v") {
      Vec3 v;
      s >> v.x() >> v.y() >> v.z();
      vertices.push_back(v);
    }
    if (tag == "l" || tag == "p") {
      lines.emplace_back();
      for (long i; s >> i;) lines.back().push_back(i);
    }
  }
  REQUIRE(objects == p.strokes.size());
  REQUIRE(lines.size() == p.strokes.size());
  for (std::size_t k = 0; k < p.strokes.size(); ++k) {
    REQUIRE(lines[k].size() == p.strokes[k].pointsWorld.size());
    for (std::size_t i = 0; i < lines[k].size(); ++i) {
      REQUIRE(lines[k][i] >= 1);
      REQUIRE(static_cast<std::size_t>(lines[k][i]) <= vertices.size());
      CHECK((vertices[lines[k][i] - 1] - p.strokes[k].pointsWorld[i]).norm() == 0.0);  // 17 digits round-trip
    }
  }

  const std::string curves = folder.file("curves.json");
  REQUIRE(overcoatCli("export " + painting + " --format json-curves -o " + curves).exitCode == 0);
  const nlohmann::json c = readJsonFile(curves);
  CHECK(c["format"] == "overcoat-curves");
  REQUIRE(c["curves"].size() == p.strokes.size());
  CHECK(c["curves"][0]["points"].size() == p.strokes[0].pointsWorld.size());
  CHECK(c["curves"][0]["widths"].size() == p.strokes[0].pointsWorld.size());
  CHECK(c["curves"][0]["color"].size() == 4);

  CHECK(overcoatCli("export " + painting + " --format svg -o " + curves).exitCode != 0);
  CHECK(overcoatCli("export " + painting + " --format obj -o /nonexistent-dir/x.obj").err.find("/nonexistent-dir/x.obj") !=
        std::string::npos);
}

TEST_CASE("overcoat stats counts proxies, strokes, sculpts, points and splats", "[paint][cli][document]") {
  const test::TempFolder folder("cli-stats");
  const std::string painting = paintSphereTools(folder);
  const Painting p = loadPainting(painting);
  const test::CommandResult r = overcoatCli("stats " + painting + " --json");
  REQUIRE(r.exitCode == 0);
  const nlohmann::json s = nlohmann::json::parse(r.out);
  std::size_t points = 0;
  for (const PaintingStroke& st : p.strokes) points += st.pointsWorld.size();
  CHECK(s["proxies"] == p.input.proxies.size());
  CHECK(s["strokes"] == p.strokes.size());
  CHECK(s["sculpts"] == p.sculpts.size());
  CHECK(s["points"] == points);
  CHECK(s["splats"].get<std::size_t>() > points);  // splats are stamped between the points
  CHECK(s["bbox"].size() == 2);
  CHECK(nlohmann::json::parse(overcoatCli("stats " + painting + " --json --size 320x200").out)["splat_size"][0] == 320);
  CHECK(overcoatCli("stats " + painting).out.find("splats") != std::string::npos);
  CHECK(overcoatCli("stats " + painting + " --size 0x10").exitCode != 0);
  CHECK(overcoatCli("stats " + painting + " --camera nosuch").err.find("nosuch") != std::string::npos);
}

TEST_CASE("a progress bar shows on a terminal, not with --quiet nor on a pipe", "[paint][cli]") {
  const test::TempFolder folder("cli-progress");
  const std::string paint = std::string(OVERCOAT_CLI) + " paint " + test::dataPath("scripts/sphere_tools.json") +
                            " -o " + folder.file("p.json");
  // `script` runs the command on a pseudo-terminal; the bar's one-second delay is set to 0.
  const auto onTerminal = [&](const std::string& extra) {
    return test::runCommand("OVERCOAT_PROGRESS_AFTER_MS=0 script -qec '" + paint + extra + "' /dev/null").out;
  };
  CHECK(onTerminal("").find("painting [") != std::string::npos);
  CHECK(onTerminal(" --quiet").find("painting [") == std::string::npos);
  const test::CommandResult piped = test::runCommand("OVERCOAT_PROGRESS_AFTER_MS=0 " + paint);
  CHECK(piped.exitCode == 0);
  CHECK(piped.err.find("painting [") == std::string::npos);
}
