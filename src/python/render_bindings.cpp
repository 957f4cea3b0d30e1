// overcoat.render: a still of a painting as a numpy image, headless (OSMesa, or EGL), by
// the renderer `overcoat render` uses.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <charconv>

#include "python/module_parts.h"
#include "python/python_errors.h"
#include "render/gl_context.h"
#include "render/orbit_camera.h"
#include "render/painting_renderer.h"
#include "render/png_writer.h"
#include "cli/render_flags.h"
#include "render/render_scene.h"

namespace py = pybind11;

namespace overcoat::python {
namespace {

// Numbers joined by `separator` in their shortest exact form, as the flag parsers take them.
std::string joined(const std::vector<double>& values, char separator) {
  std::string out;
  for (double v : values) {
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
    if (!out.empty()) out += separator;
    out.append(buffer, end);
  }
  return out;
}

py::array_t<std::uint8_t> render(const PaintingObject& painting, std::optional<std::string> camera,
                                 std::optional<std::pair<int, int>> size, std::optional<std::vector<double>> orbit,
                                 std::optional<std::vector<double>> background, bool showProxies, bool showCenterlines,
                                 bool hideStrokes, std::optional<double> depthOffset,
                                 std::optional<std::string> splatOrder) {
  // The flag parsers check each value, named as the argument is here.
  RenderFlags flags;
  if (size) flags.sizePixels = parseImageSize(std::to_string(size->first) + "x" + std::to_string(size->second), "size");
  if (camera && orbit) throwValueError("orbit", "give camera or orbit, not both");
  flags.camera = camera.value_or("");
  if (background) flags.options.background = parseBackground(joined(*background, ','), "background");
  if (depthOffset) flags.options.depthOffset = parseDepthOffset(joined({*depthOffset}, ','), "depth_offset");
  if (splatOrder) flags.options.splatOrder = parseSplatOrderFlag(*splatOrder, "splat_order");
  flags.options.showProxies = showProxies;
  flags.options.showCenterlines = showCenterlines;
  flags.options.showStrokes = !hideStrokes;
  std::optional<OrbitSpec> orbitSpec;
  if (orbit) orbitSpec = parseOrbit(joined(*orbit, ','), "orbit");

  RgbaImage image;
  {
    py::gil_scoped_release release;
    RenderScene scene;
    {
      const auto lock = lockPainting(painting);
      const Painting content = painting.document->painting();
      scene = renderSceneFromPainting(content, painting.document->path());
      if (flags.options.showProxies) attachPaintingProxies(scene, content);
    }
    Camera view = chooseCamera(scene, flags, "camera");
    if (orbitSpec) view = orbitCamera(scene, view, *orbitSpec);
    std::unique_ptr<GlContext> context = createHeadlessContext();
    PaintingRenderer renderer(*context, scene);
    image = unpremultiplied(renderer.render(view, flags.options));
  }
  py::array_t<std::uint8_t> out({static_cast<py::ssize_t>(image.height), static_cast<py::ssize_t>(image.width),
                                 py::ssize_t{4}});
  std::copy(image.pixels.begin(), image.pixels.end(), out.mutable_data());
  return out;
}

}  // namespace

void bindRender(py::module_& m) {
  m.def("render", &render, py::arg("painting"), py::arg("camera") = py::none(), py::arg("size") = py::none(),
        py::arg("orbit") = py::none(), py::arg("background") = py::none(), py::arg("show_proxies") = false,
        py::arg("show_centerlines") = false, py::arg("hide_strokes") = false, py::arg("depth_offset") = py::none(),
        py::arg("splat_order") = py::none(),
        R"doc(Renders a still of `painting` headless, as `overcoat render` does, and returns it as an
(h, w, 4) uint8 array, rows top to bottom, straight alpha: the pixels the CLI's PNG holds.

camera: a camera name (default: the painting's first); orbit: (azimuth_deg, elevation_deg[,
distance]) about the painting's centre instead; size: (width, height) pixels (default: the
camera's); background: (r, g, b[, a]) in 0..1; depth_offset: C of eq. 10, world units;
splat_order: "painting_ray" (eq. 10) or "view_axis" (default: the painting's).
Raises ArgumentError naming the argument for a bad value.)doc");
}

}  // namespace overcoat::python
