#include "render/gltf_export.h"

#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <map>
#include <sstream>

#include "field/proxy_field.h"
#include "render/sculpted_proxy_mesh.h"
#include "render/stroke_ribbons.h"
#include "util/error.h"

namespace overcoat {

namespace {

double linearFromSrgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// Appends `bytes` to the one buffer, 4-byte aligned, as a buffer view; returns its index.
int addView(tinygltf::Model& model, const void* bytes, std::size_t size, int target) {
  std::vector<unsigned char>& data = model.buffers[0].data;
  while (data.size() % 4 != 0) data.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = size;
  view.target = target;
  data.insert(data.end(), static_cast<const unsigned char*>(bytes), static_cast<const unsigned char*>(bytes) + size);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

// A float accessor of `components` per element over `values`; with bounds for POSITION.
int addFloats(tinygltf::Model& model, const std::vector<float>& values, int components, bool bounds) {
  tinygltf::Accessor a;
  a.bufferView = addView(model, values.data(), values.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.count = values.size() / components;
  a.type = components == 3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4;
  if (bounds) {
    a.minValues.assign(components, std::numeric_limits<double>::infinity());
    a.maxValues.assign(components, -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < values.size(); ++i) {
      a.minValues[i % components] = std::min(a.minValues[i % components], double(values[i]));
      a.maxValues[i % components] = std::max(a.maxValues[i % components], double(values[i]));
    }
  }
  model.accessors.push_back(a);
  return static_cast<int>(model.accessors.size()) - 1;
}

int addIndices(tinygltf::Model& model, const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  tinygltf::Accessor a;
  a.bufferView = addView(model, triangles.data(), triangles.size() * sizeof(triangles[0]),
                         TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  a.count = 3 * triangles.size();
  a.type = TINYGLTF_TYPE_SCALAR;
  model.accessors.push_back(a);
  return static_cast<int>(model.accessors.size()) - 1;
}

std::vector<float> flat(const std::vector<Vec3>& v) {
  std::vector<float> out;
  out.reserve(3 * v.size());
  for (const Vec3& p : v)
    for (int k = 0; k < 3; ++k) out.push_back(static_cast<float>(p[k]));
  return out;
}

// A mesh of one triangle primitive; returns its index.
int addMesh(tinygltf::Model& model, const std::string& name, const std::vector<Vec3>& positions,
            const std::vector<Vec3>& normals, const std::vector<Vec4>* colors,
            const std::vector<std::array<std::uint32_t, 3>>& triangles, int material) {
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.material = material;
  primitive.attributes["POSITION"] = addFloats(model, flat(positions), 3, true);
  primitive.attributes["NORMAL"] = addFloats(model, flat(normals), 3, false);
  if (colors) {
    std::vector<float> rgba;
    rgba.reserve(4 * colors->size());
    for (const Vec4& c : *colors) {
      for (int k = 0; k < 3; ++k) rgba.push_back(static_cast<float>(linearFromSrgb(c[k])));
      rgba.push_back(static_cast<float>(std::clamp(c[3], 0.0, 1.0)));
    }
    primitive.attributes["COLOR_0"] = addFloats(model, rgba, 4, false);
  }
  primitive.indices = addIndices(model, triangles);
  tinygltf::Mesh mesh;
  mesh.name = name;
  mesh.primitives.push_back(primitive);
  model.meshes.push_back(mesh);
  return static_cast<int>(model.meshes.size()) - 1;
}

int addMaterial(tinygltf::Model& model, const std::string& name, const std::vector<double>& baseColor, bool unlit) {
  tinygltf::Material m;
  m.name = name;
  m.pbrMetallicRoughness.baseColorFactor = baseColor;
  m.pbrMetallicRoughness.metallicFactor = 0.0;
  m.pbrMetallicRoughness.roughnessFactor = 1.0;
  m.alphaMode = "BLEND";
  m.doubleSided = true;
  if (unlit) m.extensions["KHR_materials_unlit"] = tinygltf::Value(tinygltf::Value::Object{});
  model.materials.push_back(m);
  return static_cast<int>(model.materials.size()) - 1;
}

}  // namespace

GltfExport paintingToGlb(const Painting& painting, const RenderScene& scene, const std::string& source,
                         const GltfExportOptions& options, Interrupter* interrupter) {
  const InterruptScope interrupt(interrupter, "exporting");
  if (painting.strokes.empty()) throw ArgumentError(source, "the painting has no strokes: there is nothing to export");
  if (scene.strokes.size() != painting.strokes.size())
    throw ArgumentError(source, "the render view does not match the painting");

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "OverCoat-VDB";
  model.buffers.resize(1);
  model.extensionsUsed.push_back("KHR_materials_unlit");
  const int paint = addMaterial(model, "paint", {1.0, 1.0, 1.0, 1.0}, true);
  tinygltf::Scene root;
  root.name = "painting";

  // The ribbons of each proxy's strokes, proxies in the order their first stroke was painted.
  std::vector<std::string> order;
  std::map<std::string, RibbonMesh> ribbons;
  std::map<std::string, std::size_t> counts;
  GltfExport out;
  std::vector<Vec3> gradients;
  for (std::size_t i = 0; i < painting.strokes.size(); ++i) {
    const PaintingStroke& stroke = painting.strokes[i];
    if (!ribbons.count(stroke.proxy)) order.push_back(stroke.proxy);
    const RenderProxy* proxy = scene.findProxyField(stroke.proxy);
    gradients.clear();
    if (proxy && proxy->field)
      for (const Vec3& p : stroke.pointsWorld) gradients.push_back(proxy->field->sample(p).gradient);
    appendStrokeRibbon(scene.strokes[i], gradients, ribbons[stroke.proxy]);
    ++counts[stroke.proxy];
    if (i % 256 == 255) interrupt.step(i + 1, painting.strokes.size());
  }
  for (const std::string& proxy : order) {
    const RibbonMesh& mesh = ribbons[proxy];
    if (mesh.triangles.empty()) continue;
    tinygltf::Node node;
    node.name = "strokes " + proxy;
    node.mesh = addMesh(model, node.name, mesh.positionsWorld, mesh.normalsWorld, &mesh.colors, mesh.triangles, paint);
    node.extras = tinygltf::Value(tinygltf::Value::Object{
        {"proxy", tinygltf::Value(proxy)}, {"strokes", tinygltf::Value(static_cast<int>(counts[proxy]))}});
    model.nodes.push_back(node);
    root.nodes.push_back(static_cast<int>(model.nodes.size()) - 1);
    out.strokes += counts[proxy];
    out.triangles += mesh.triangles.size();
    ++out.strokeNodes;
  }

  if (options.withProxies && !scene.proxyFields.empty()) {
    model.extensionsUsed.push_back("KHR_node_visibility");
    const int grey = addMaterial(model, "proxy", {0.55, 0.62, 0.75, 0.4}, false);
    for (const RenderProxy& proxy : scene.proxyFields) {
      if (!proxy.field) continue;
      const PreviewMesh preview = sculptedPreviewMesh(proxy.field->meshDistance().mesh(), *proxy.field);
      tinygltf::Node node;
      node.name = "proxy " + proxy.name;
      node.mesh = addMesh(model, node.name, preview.positionsWorld, preview.normalsWorld, nullptr, preview.triangles, grey);
      node.extensions["KHR_node_visibility"] =
          tinygltf::Value(tinygltf::Value::Object{{"visible", tinygltf::Value(false)}});
      node.extras = tinygltf::Value(tinygltf::Value::Object{{"hidden", tinygltf::Value(true)},
                                                            {"proxy", tinygltf::Value(proxy.name)}});
      model.nodes.push_back(node);
      root.nodes.push_back(static_cast<int>(model.nodes.size()) - 1);
      ++out.proxyNodes;
    }
  }
  model.scenes.push_back(root);
  model.defaultScene = 0;

  std::ostringstream stream;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, stream, false, true))
    throw IoError(source, "", "tinygltf could not write the glTF binary");
  out.glb = stream.str();
  return out;
}

}  // namespace overcoat
