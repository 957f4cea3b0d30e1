#pragma once
// The importer child's side of its socket: it reads requests (a path and a triangle limit)
// and answers each with one report (the mesh and its warnings, or the error), until the
// parent closes its end. The parent's side is ImportChild (child_process_import.h); the
// two share the report's layout below. The child runs in a forked copy of a single-threaded
// process, or as the helper executable `overcoat-import` (import_helper_main.cpp).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace overcoat {

// What an importer gives back: the mesh, and what it read past (one line per finding,
// naming the file).
struct ImportedMesh {
  TriangleMesh mesh;
  std::vector<std::string> warnings;
};

// What a child runs for one request: the file, and the most triangles it may read.
using ChildImport = std::function<ImportedMesh(const std::string& path, std::size_t maxTriangles)>;

// First the ready byte below; then per request a report: its length (u64), then one outcome byte and its payload. Mesh: vertex and
// triangle counts (u64), the vertices (3 doubles each), the triangles (3 u32 each), the
// warning count and the warnings (u64 length, then bytes). IoError, FormatError,
// ArgumentError: file, place, problem. Other: a message. OutOfMemory: nothing.
enum class ImportOutcome : std::uint8_t { Mesh = 0, IoError = 1, FormatError = 2, ArgumentError = 3, OutOfMemory = 4, Other = 5 };

// The byte a server sends once, before any report, when it is ready for requests.
inline constexpr std::uint8_t kImportServerReady = 0x5a;

// Serves requests on the connected socket `fd` until the parent closes its end, then exits
// the process (_exit(0)). Crash signals get their default action, so a crash ends the child
// for the parent to report. With extraBytes > 0 the address space is capped at what the
// process maps now plus extraBytes (not under AddressSanitizer, whose shadow memory it
// would break).
[[noreturn]] void serveImports(int fd, const ChildImport& import, std::size_t extraBytes);

}  // namespace overcoat
