// overcoat.Mesh: load a proxy mesh and read its report and arrays.

#include <pybind11/numpy.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include "cli/canvas_source.h"
#include "python/json_to_python.h"
#include "python/module_parts.h"
#include "python/numpy_arrays.h"

namespace py = pybind11;

namespace overcoat::python {

void bindMesh(py::module_& m) {
  py::class_<MeshObject, std::shared_ptr<MeshObject>>(m, "Mesh", R"doc(
A proxy mesh: imported (OBJ and OFF by our readers, every other format through assimp),
validated and oriented outward, as `overcoat info` and every command use it.)doc")
      .def_static(
          "load",
          [](const std::filesystem::path& path) {
            auto mesh = std::make_shared<MeshObject>();
            mesh->path = path.string();
            mesh->name = cli::proxyNameOfMeshFile(mesh->path);
            py::gil_scoped_release release;
            mesh->inspected = cli::inspectMesh(mesh->path);
            return mesh;
          },
          py::arg("path"),
          R"doc(Loads a mesh file. Raises IoError (cannot be read) or FormatError (naming the place
and the problem).)doc")
      .def(
          "info", [](const MeshObject& mesh) { return toPython(cli::meshReportJson(mesh.path, mesh.inspected.report)); },
          "The validation report: the dict `overcoat info --json` prints, key for key.")
      .def_property_readonly(
          "vertices", [](const MeshObject& mesh) { return pointsArray(mesh.inspected.mesh.vertices); },
          "(V, 3) float64 array of vertex positions, world units (a copy).")
      .def_property_readonly(
          "triangles",
          [](const MeshObject& mesh) {
            const auto& tris = mesh.inspected.mesh.triangles;
            py::array_t<std::uint32_t> out({static_cast<py::ssize_t>(tris.size()), py::ssize_t{3}});
            std::uint32_t* data = out.mutable_data();
            for (std::size_t t = 0; t < tris.size(); ++t)
              for (int k = 0; k < 3; ++k) data[3 * t + k] = tris[t][k];
            return out;
          },
          "(T, 3) uint32 array of vertex indices, counter-clockwise seen from outside (a copy).")
      .def_readonly("path", &MeshObject::path, "The file, as given.")
      .def_readonly("name", &MeshObject::name, "The proxy name a field of this mesh gets: the file's stem.")
      .def("__repr__", [](const MeshObject& mesh) {
        return "<overcoat.Mesh '" + mesh.path + "': " + std::to_string(mesh.inspected.mesh.vertices.size()) +
               " vertices, " + std::to_string(mesh.inspected.mesh.triangles.size()) + " triangles>";
      });
}

}  // namespace overcoat::python
