// libFuzzer target: what `overcoat export --format gltf --with-proxies` does with a fuzzed
// painting over tiny proxies (data/meshes box.obj, star.obj): its render view, the proxies'
// fields, the ribbons and the .glb. What is written must read back with tinygltf as the
// export reports it: its nodes, its triangles, finite positions inside their bounds.

#include <tiny_gltf.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "fuzz_scratch.h"
#include "paint/painting.h"
#include "render/gltf_export.h"
#include "render/render_scene.h"
#include "util/error.h"

namespace {

// The export's time bound under ASan and coverage, not the product's limits.
constexpr std::size_t kMaxStrokes = 16, kMaxPointsPerStroke = 64, kMaxSculpts = 4;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "glTF export: %s\n", what);
  std::abort();
}

// The export read back: every node's mesh has one triangle primitive whose positions are
// finite and inside the accessor's bounds; returns the triangles of the stroke nodes.
std::size_t checkReadBack(const std::string& glb, std::size_t nodes) {
  tinygltf::Model model;
  tinygltf::TinyGLTF reader;
  std::string error, warning;
  if (!reader.LoadBinaryFromMemory(&model, &error, &warning, reinterpret_cast<const unsigned char*>(glb.data()),
                                   static_cast<unsigned int>(glb.size())))
    fail(("tinygltf does not read it back: " + error).c_str());
  if (model.nodes.size() != nodes || model.scenes.size() != 1 || model.scenes[0].nodes.size() != nodes)
    fail("the nodes are not the ones reported");
  std::size_t strokeTriangles = 0;
  for (const tinygltf::Node& node : model.nodes) {
    if (node.mesh < 0 || static_cast<std::size_t>(node.mesh) >= model.meshes.size()) fail("a node without its mesh");
    for (const tinygltf::Primitive& primitive : model.meshes[node.mesh].primitives) {
      const tinygltf::Accessor& positions = model.accessors.at(primitive.attributes.at("POSITION"));
      const tinygltf::BufferView& view = model.bufferViews.at(positions.bufferView);
      const std::vector<unsigned char>& bytes = model.buffers.at(view.buffer).data;
      if (view.byteOffset + positions.count * 3 * sizeof(float) > bytes.size()) fail("positions beyond the buffer");
      for (std::size_t i = 0; i < 3 * positions.count; ++i) {
        float x;
        std::memcpy(&x, bytes.data() + view.byteOffset + i * sizeof(float), sizeof x);
        if (!std::isfinite(x) || x < positions.minValues.at(i % 3) || x > positions.maxValues.at(i % 3))
          fail("a position that is not finite or outside its bounds");
      }
      const tinygltf::Accessor& indices = model.accessors.at(primitive.indices);
      if (indices.count % 3 != 0) fail("an index count that is not whole triangles");
      if (node.name.rfind("strokes ", 0) == 0) strokeTriangles += indices.count / 3;
    }
  }
  return strokeTriangles;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const overcoat::fuzz::Scratch scratch("gltf_export", {"box.obj", "star.obj"});
  const std::string path = scratch.write("painting.json", data, size);
  if (path.empty()) return 0;
  overcoat::Painting painting;
  try {
    painting = overcoat::loadPainting(path);
  } catch (const overcoat::Error&) {
    return 0;
  }
  if (painting.strokes.size() > kMaxStrokes || painting.sculpts.size() > kMaxSculpts) return 0;
  for (const overcoat::PaintingStroke& s : painting.strokes)
    if (s.pointsWorld.size() > kMaxPointsPerStroke) return 0;
  for (const overcoat::PaintingSculpt& s : painting.sculpts)
    if (s.pointsWorld.size() > kMaxPointsPerStroke) return 0;
  // Only the tiny proxies and tips in the scratch folder: any other file here could be large.
  for (const overcoat::ScriptProxy& p : painting.input.proxies)
    if (std::filesystem::path(p.path).parent_path() != scratch.folder() || p.path == path) return 0;
  for (const overcoat::PaintingStroke& s : painting.strokes)
    if (!s.brush.tip.empty() && std::filesystem::path(s.brush.tip).parent_path() != scratch.folder()) return 0;
  overcoat::GltfExport glb;
  try {
    overcoat::RenderScene scene = overcoat::renderSceneFromPainting(painting, path, /*allowMissingTips=*/true);
    overcoat::attachPaintingProxies(scene, painting);
    overcoat::GltfExportOptions options;
    options.withProxies = size % 2 == 1;
    glb = overcoat::paintingToGlb(painting, scene, path, options);
  } catch (const overcoat::Error&) {
    return 0;  // refused with a message naming the painting
  }
  if (glb.strokes > painting.strokes.size()) fail("more strokes exported than painted");
  if (checkReadBack(glb.glb, glb.strokeNodes + glb.proxyNodes) != glb.triangles) fail("the triangles are not the ones reported");
  return 0;
}
