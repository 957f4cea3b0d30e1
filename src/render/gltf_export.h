#pragma once
// A painting as glTF 2.0 binary (.glb), for Blender, three.js and other tools: the strokes
// as ribbon meshes (stroke_ribbons.h) with vertex colour and alpha, one node per proxy's
// strokes, and optionally the (sculpted) proxies as hidden meshes. Written with tinygltf.
//
// Colours: the painting's are display (sRGB) values; COLOR_0 holds them linear, as glTF
// defines vertex colours. The stroke material is unlit (KHR_materials_unlit), blended and
// double-sided, so a viewer shows the paint's own colours. A proxy node is marked hidden
// with KHR_node_visibility and with extras.hidden (core glTF has no visibility flag).

#include <cstddef>
#include <string>

#include "paint/painting.h"
#include "render/render_scene.h"
#include "util/interrupter.h"

namespace overcoat {

struct GltfExportOptions {
  bool withProxies = false;  // the visible proxies' sculpted meshes, as hidden nodes
};

struct GltfExport {
  std::string glb;               // the file's bytes
  std::size_t strokes = 0, triangles = 0, strokeNodes = 0, proxyNodes = 0;
};

// `scene` is `painting`'s render view with its proxy fields attached (attachPaintingProxies):
// their gradients orient the ribbons, and with withProxies their meshes come along. A
// stroke on a proxy with no field faces its painting view. Throws ArgumentError naming
// `source` when the painting has no strokes, and InterruptedError when `interrupter` (may be
// null; asked after every 256 strokes) says stop.
GltfExport paintingToGlb(const Painting& painting, const RenderScene& scene, const std::string& source,
                         const GltfExportOptions& options = {}, Interrupter* interrupter = nullptr);

}  // namespace overcoat
