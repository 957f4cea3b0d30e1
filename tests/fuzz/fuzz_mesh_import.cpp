// libFuzzer target: mesh import with validation and the distance structure on top.
// The first byte picks the format (by extension), the rest is the file's content.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "field/mesh_distance.h"
#include "mesh/child_process_import.h"
#include "mesh/mesh_import.h"
#include "mesh/mesh_validation.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* kExtensions[] = {".obj", ".off", ".ply", ".stl", ".gltf", ".glb", ".fbx"};
  const std::string path = "/tmp/overcoat_fuzz_mesh_" + std::to_string(::getpid()) + kExtensions[data[0] % 7];
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
  } else {
    return 0;
  }
  // One long-lived importer helper for all inputs (a child per input cost 35 ms of the 40 under
  // ASan); a crash or hang in it still costs only that input, and the next starts a fresh one.
  static const std::shared_ptr<overcoat::ImportChild> assimpChild = overcoat::makeAssimpChild();
  try {
    overcoat::MeshImportOptions options;
    options.maxTriangles = 200000;  // the fuzzer's memory cap, not the product's
    options.assimpChild = assimpChild;
    // A child that hangs is killed and the file refused. Short here: inputs are at most
    // 16 KiB, which assimp reads in milliseconds, and a hang costs the fuzzer only this.
    options.importerSeconds = 1.0;
    overcoat::TriangleMesh mesh = overcoat::importMesh(path, options);
    const overcoat::MeshReport report = overcoat::prepareProxyMesh(mesh);
    if (report.degenerate < report.triangles && mesh.triangles.size() < 5000) {
      const overcoat::MeshDistance distance(mesh);
      (void)distance.query(overcoat::Vec3(0.1, 0.2, 0.3));
    }
  } catch (const overcoat::Error&) {
    // A clear, typed refusal is a correct answer to a bad file.
  }
  std::remove(path.c_str());
  return 0;
}
