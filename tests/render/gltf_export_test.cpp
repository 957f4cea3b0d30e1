// `overcoat export --format gltf` driven as a user would, read back with tinygltf.
#include <tiny_gltf.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "paint/painting.h"
#include "render/gltf_export.h"
#include "overcoat_cli.h"
#include "util/error.h"

using namespace overcoat;
using test::overcoatCli;
using test::paintSphereTools;
namespace fs = std::filesystem;

namespace {

const tinygltf::Accessor& accessor(const tinygltf::Model& m, const tinygltf::Primitive& p, const std::string& name) {
  REQUIRE(p.attributes.count(name) == 1);
  return m.accessors[p.attributes.at(name)];
}

}  // namespace

TEST_CASE("overcoat export --format gltf writes ribbons that tinygltf reads back", "[render][gltf][cli]") {
  const test::TempFolder folder("gltf");
  const std::string painting = paintSphereTools(folder);
  const Painting p = loadPainting(painting);
  REQUIRE(p.strokes.size() > 3);
  const std::string glb = folder.file("painting.glb");
  REQUIRE(overcoatCli("export " + painting + " --format gltf -o " + glb + " --with-proxies").exitCode == 0);

  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  REQUIRE(loader.LoadBinaryFromFile(&model, &err, &warn, glb));
  CHECK(err.empty());
  REQUIRE(model.scenes.size() == 1);
  // One node for the strokes on "ball", one hidden node for its proxy.
  REQUIRE(model.nodes.size() == 2);
  const tinygltf::Node& strokes = model.nodes[0];
  CHECK(strokes.name == "strokes ball");
  CHECK(strokes.extras.Get("strokes").GetNumberAsInt() == static_cast<int>(p.strokes.size()));
  const tinygltf::Primitive& prim = model.meshes[strokes.mesh].primitives.at(0);
  std::size_t vertices = 0, triangles = 0;
  Aabb expected;
  double widest = 0.0;
  for (const PaintingStroke& s : p.strokes) {
    const std::size_t n = s.pointsWorld.size();
    vertices += n == 1 ? 4 : 2 * n;
    triangles += n == 1 ? 2 : 2 * (n - 1);
    for (std::size_t i = 0; i < n; ++i) {
      expected.extend(s.pointsWorld[i]);
      widest = std::max(widest, s.widthWorld[i]);
    }
  }
  const tinygltf::Accessor& position = accessor(model, prim, "POSITION");
  CHECK(position.count == vertices);
  CHECK(accessor(model, prim, "NORMAL").count == vertices);
  CHECK(accessor(model, prim, "COLOR_0").count == vertices);
  CHECK(accessor(model, prim, "COLOR_0").type == TINYGLTF_TYPE_VEC4);
  CHECK(model.accessors[prim.indices].count == 3 * triangles);
  // The bounds hold every stroke point and reach no further than half the widest stroke.
  REQUIRE(position.minValues.size() == 3);
  for (int k = 0; k < 3; ++k) {
    CHECK(position.minValues[k] <= expected.lo[k] + 1e-6);
    CHECK(position.maxValues[k] >= expected.hi[k] - 1e-6);
    CHECK(position.minValues[k] >= expected.lo[k] - 0.5 * widest - 1e-6);
    CHECK(position.maxValues[k] <= expected.hi[k] + 0.5 * widest + 1e-6);
  }
  const tinygltf::Material& paint = model.materials[prim.material];
  CHECK(paint.alphaMode == "BLEND");
  CHECK(paint.extensions.count("KHR_materials_unlit") == 1);

  const tinygltf::Node& proxy = model.nodes[1];
  CHECK(proxy.name == "proxy ball");
  CHECK(proxy.extras.Get("hidden").Get<bool>());
  REQUIRE(proxy.extensions.count("KHR_node_visibility") == 1);
  CHECK_FALSE(proxy.extensions.at("KHR_node_visibility").Get("visible").Get<bool>());
  CHECK(accessor(model, model.meshes[proxy.mesh].primitives.at(0), "POSITION").count >= 642);  // data/meshes/sphere.obj

  // Without --with-proxies, the strokes alone.
  REQUIRE(overcoatCli("export " + painting + " --format gltf -o " + glb + " -q").exitCode == 0);
  tinygltf::Model plain;
  REQUIRE(loader.LoadBinaryFromFile(&plain, &err, &warn, glb));
  CHECK(plain.nodes.size() == 1);
}

TEST_CASE("overcoat export --format gltf refuses bad arguments and writes nothing", "[render][gltf][cli]") {
  const test::TempFolder folder("gltf-bad");
  const std::string painting = paintSphereTools(folder);
  const std::string glb = folder.file("out.glb");

  test::CommandResult r = overcoatCli("export " + painting + " --format gltb -o " + glb);
  CHECK(r.exitCode != 0);
  CHECK(r.err.find("gltb not in {obj,json-curves,gltf}") != std::string::npos);
  r = overcoatCli("export " + painting + " --format gltf -o /nonexistent-dir/out.glb");
  CHECK(r.exitCode != 0);
  CHECK(r.err.find("/nonexistent-dir/out.glb") != std::string::npos);
  r = overcoatCli("export " + painting + " --format obj --with-proxies -o " + glb);
  CHECK(r.exitCode != 0);
  CHECK(r.err.find("--with-proxies") != std::string::npos);

  // A painting without strokes: its script has no actions.
  nlohmann::json script = nlohmann::json::parse(test::slurp(test::dataPath("scripts/sphere_tools.json")));
  script["actions"] = nlohmann::json::array();
  script["proxies"][0]["file"] = test::dataPath("meshes/sphere.obj");
  const std::string emptyScript = folder.file("empty_script.json"), empty = folder.file("empty.json");
  std::ofstream(emptyScript) << script.dump();
  REQUIRE(overcoatCli("paint " + emptyScript + " -o " + empty + " --quiet").exitCode == 0);
  r = overcoatCli("export " + empty + " --format gltf -o " + glb);
  CHECK(r.exitCode != 0);
  CHECK(r.err.find(empty) != std::string::npos);
  CHECK(r.err.find("no strokes") != std::string::npos);

  // A proxy file gone: the message names it.
  fs::copy_file(test::dataPath("meshes/sphere.obj"), folder.file("ball.obj"));
  nlohmann::json movable = nlohmann::json::parse(test::slurp(painting));
  movable["proxies"][0]["file"] = folder.file("ball.obj");
  movable["input"]["proxies"][0]["file"] = folder.file("ball.obj");
  const std::string moved = folder.file("moved.json");
  std::ofstream(moved) << movable.dump();
  fs::remove(folder.file("ball.obj"));
  r = overcoatCli("export " + moved + " --format gltf -o " + glb);
  CHECK(r.exitCode != 0);
  CHECK(r.err.find("ball.obj") != std::string::npos);
  CHECK_FALSE(fs::exists(glb));
}
