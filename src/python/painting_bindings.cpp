// overcoat.Painting and overcoat.paint: paintings as numpy arrays, replayed, saved and
// re-embedded through the same functions as `overcoat paint` and `overcoat reembed`.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include "cli/painting_reembed.h"
#include "cli/script_source.h"
#include "embed/embed_tool.h"
#include "paint/script_replay.h"
#include "python/json_to_python.h"
#include "python/module_parts.h"
#include "python/numpy_arrays.h"
#include "python/python_errors.h"
#include "python/python_interrupter.h"

namespace py = pybind11;

namespace overcoat::python {
namespace {

using PaintingPtr = std::shared_ptr<PaintingObject>;

std::string folderOf(const std::string& path) {
  const std::string folder = std::filesystem::path(path).parent_path().string();
  return folder.empty() ? "." : folder;
}

py::dict strokeDict(const PaintingStroke& s) {
  py::array_t<double> sPixels({static_cast<py::ssize_t>(s.sPixels.size()), py::ssize_t{2}});
  for (std::size_t i = 0; i < s.sPixels.size(); ++i) {
    sPixels.mutable_data()[2 * i] = s.sPixels[i].x();
    sPixels.mutable_data()[2 * i + 1] = s.sPixels[i].y();
  }
  py::array_t<double> color(py::ssize_t{4});
  std::copy(s.brush.color.begin(), s.brush.color.end(), color.mutable_data());
  py::dict d;
  d["action"] = s.action;
  d["piece"] = s.piece;
  d["pieces"] = s.pieces;
  d["seq"] = s.seq;
  d["proxy"] = s.proxy;
  d["camera"] = s.camera;
  d["tool"] = toolName(s.tool.tool);
  d["level"] = s.tool.level;
  d["end_level"] = s.tool.crossesLevels() ? py::object(py::float_(s.tool.endLevel)) : py::object(py::none());
  d["color"] = color;
  d["brush_shape"] = s.brush.shape;
  d["brush_tip"] = s.brush.tip;  // "" when the shape is drawn
  d["points"] = pointsArray(s.pointsWorld);
  d["rays"] = pointsArray(s.rays);
  d["widths"] = valuesArray(s.widthWorld);
  d["pressure"] = valuesArray(s.pressure);
  d["screen_pixels"] = sPixels;
  return d;
}

py::dict sculptDict(const PaintingSculpt& s) {
  py::dict d;
  d["action"] = s.action;
  d["proxy"] = s.proxy;
  d["points"] = pointsArray(s.pointsWorld);
  d["radius"] = s.radius;
  d["amplitude"] = s.amplitude;
  d["height"] = s.height;
  d["level"] = s.level;
  return d;
}

// The painting's strokes or sculpts (`member`) as dicts, read under the painting's lock.
template <typename Member, typename Convert>
py::list paintingList(const PaintingObject& p, Member member, Convert convert) {
  const auto lock = lockPainting(p);
  const Painting painting = p.document->painting();
  py::list out;
  for (const auto& item : painting.*member) out.append(convert(item));
  return out;
}

PaintingPtr loadPaintingObject(const std::filesystem::path& path) {
  auto out = std::make_shared<PaintingObject>();
  PythonInterrupter interrupter;  // Ctrl+C stops the reading
  interrupter.run([&] {
    out->document = std::make_unique<Document>(loadDocument(path.string(), &interrupter));
    out->folder = folderOf(path.string());
  });
  return out;
}

PaintingPtr paint(const std::filesystem::path& input, const std::string& mode) {
  if (mode != "exact" && mode != "cached") throwValueError("mode", "must be 'exact' or 'cached', got '" + mode + "'");
  auto out = std::make_shared<PaintingObject>();
  PythonInterrupter interrupter;  // Ctrl+C stops the replay after the action at hand
  interrupter.run([&] {
    const InputScript script = cli::loadScriptOrPaintingInput(input.string());
    ReplayOptions options;
    options.mode = mode == "cached" ? FieldMode::Cached : FieldMode::Exact;
    const ReplayResult result = replayInputScript(script, options, &interrupter);
    out->document = std::make_unique<Document>(result.painting);
    out->report = paintReportToJson(result.report);
  });
  return out;
}

py::dict reembed(PaintingObject& p, std::optional<std::string> proxy, std::optional<std::filesystem::path> file,
                 std::optional<std::vector<double>> transform, std::optional<std::vector<double>> translate,
                 bool removeSculpts, bool cached) {
  cli::ProxyChange change;
  change.proxy = proxy.value_or("");
  change.file = file ? file->string() : "";
  if (transform) {
    if (transform->size() != 16) throwValueError("transform", "expected 16 numbers (column-major 4x4)");
    change.worldFromMesh = Eigen::Map<const Mat4>(transform->data());
  }
  if (translate) {
    if (translate->size() != 3) throwValueError("translate", "expected 3 numbers");
    change.translateWorld = Vec3((*translate)[0], (*translate)[1], (*translate)[2]);
  }
  change.removeSculpts = removeSculpts;
  change.cached = cached;
  nlohmann::json outcome;
  PythonInterrupter interrupter;  // Ctrl+C stops the re-embed; the painting stays as it was
  interrupter.run([&] {
    const auto lock = lockPainting(p);
    const std::string name = p.document->path().empty() ? "painting" : p.document->path();
    outcome = cli::reembedOutcomeJson(cli::reembedPainting(*p.document, change, name, &interrupter), p.document->path());
  });
  py::dict d = toPython(outcome).cast<py::dict>();
  d.attr("pop")("output");  // nothing was written: save() writes
  return d;
}

}  // namespace

void bindPainting(py::module_& m) {
  py::class_<PaintingObject, PaintingPtr>(m, "Painting", R"doc(
A painting (format overcoat-painting): its input, proxies, cameras, sculpt strokes and
embedded paint strokes in paint order, editable as `overcoat reembed` edits it.)doc")
      .def_static("load", &loadPaintingObject, py::arg("path"),
                  "Loads a painting file. Raises IoError, or FormatError naming the JSON path and the problem.")
      .def_property_readonly(
          "strokes",
          [](const PaintingObject& p) { return paintingList(p, &Painting::strokes, strokeDict); },
          R"doc(The paint strokes in paint order, one dict per piece: action, piece, pieces, seq,
proxy, camera, tool ("level_set", "hair", "feather"), level, end_level (None for level sets),
color (4,) RGBA, brush_shape, brush_tip (the tip image's path, "" for none), points (N, 3) world units, rays (N, 3), widths (N,) world units,
pressure (N,), screen_pixels (N, 2).)doc")
      .def_property_readonly(
          "sculpts",
          [](const PaintingObject& p) { return paintingList(p, &Painting::sculpts, sculptDict); },
          "The sculpt strokes in order: dicts of action, proxy, points (N, 3), radius, amplitude (K), height, level.")
      .def_property_readonly(
          "report",
          [](const PaintingObject& p) { return p.report ? toPython(*p.report) : py::object(py::none()); },
          "The replay's report (the REPORT.json of `overcoat paint --report`) for a painting from paint(); else None.")
      .def_property_readonly(
          "embedding",
          [](const PaintingObject& p) {
            const auto lock = lockPainting(p);
            return p.document->state().embedding;
          },
          "\"exact\" or \"cached\": the field the strokes were embedded on.")
      .def_property_readonly(
          "cameras",
          [](const PaintingObject& p) {
            const auto lock = lockPainting(p);
            std::vector<std::string> names;
            for (const ScriptCamera& c : p.document->state().cameras) names.push_back(c.name);
            return names;
          },
          "The camera names, in order.")
      .def_property_readonly(
          "proxies",
          [](const PaintingObject& p) {
            const auto lock = lockPainting(p);
            py::list out;
            for (const ScriptProxy& s : p.document->state().proxies)
              out.append(py::dict(py::arg("name") = s.name, py::arg("file") = s.file, py::arg("path") = s.path,
                                  py::arg("visible") = s.visible, py::arg("missing") = s.missing));
            return out;
          },
          "The proxies: dicts of name, file (as written), path (resolved), visible, missing.")
      .def(
          "to_json",
          [](const PaintingObject& p) {
            const auto lock = lockPainting(p);
            return toPython(paintingToJson(p.document->painting(), p.folder));
          },
          "The painting as the dict its file holds (proxy files relative to its folder).")
      .def(
          "save",
          [](PaintingObject& p, const std::filesystem::path& path) {
            py::gil_scoped_release release;
            const auto lock = lockPainting(p);
            saveDocument(*p.document, path.string());
            p.folder = folderOf(path.string());
          },
          py::arg("path"), "Saves atomically (a temporary file, then a rename). Raises IoError.")
      .def("reembed", &reembed, py::arg("proxy") = py::none(), py::arg("file") = py::none(),
           py::arg("transform") = py::none(), py::arg("translate") = py::none(), py::arg("remove_sculpts") = false,
           py::arg("cached") = false,
           R"doc(As `overcoat reembed`: replaces the proxy's mesh (file), sets its transform (16 numbers,
column-major) or moves it (translate, world units), or drops its sculpts, then embeds every
stroke again from its 2D input. Returns the dict `overcoat reembed --json` prints, without
"output" (call save() to write). Raises ArgumentError, naming the CLI flag, for nothing to
change, an unknown proxy or a bad transform.)doc")
      .def("__len__",
           [](const PaintingObject& p) {
             const auto lock = lockPainting(p);
             return p.document->painting().strokes.size();
           })
      .def("__repr__", [](const PaintingObject& p) {
        const auto lock = lockPainting(p);
        const Painting painting = p.document->painting();
        return "<overcoat.Painting: " + std::to_string(painting.strokes.size()) + " strokes, " +
               std::to_string(painting.sculpts.size()) + " sculpts, " + painting.embedding + ">";
      });

  m.def("paint", &paint, py::arg("input_script"), py::arg("mode") = "exact",
        R"doc(Replays an input script (format overcoat-input), or the input a painting was made from,
as `overcoat paint` does: mode "exact" embeds on the exact field, "cached" on the sparse cache.
Returns the Painting, with .report. Raises FormatError naming the script and the JSON path.)doc");
}

}  // namespace overcoat::python
