// overcoat-import: the importer's child process as its own small executable. importMesh
// starts it with posix_spawn, its socket on a descriptor named on the command line, and it
// serves requests (import_server.h) through assimp until that socket closes.
//   overcoat-import --serve-fd FD --extra-bytes N

#include <charconv>
#include <cstdio>
#include <cstring>
#include <string>

#include "mesh/assimp_import.h"
#include "mesh/import_server.h"

namespace {

bool parseNumber(const char* text, unsigned long long& out) {
  const char* end = text + std::strlen(text);
  const auto [at, error] = std::from_chars(text, end, out);
  return error == std::errc() && at == end && at != text;
}

}  // namespace

int main(int argc, char** argv) {
  unsigned long long fd = 0, extraBytes = 0;
  if (argc != 5 || std::strcmp(argv[1], "--serve-fd") != 0 || !parseNumber(argv[2], fd) || fd > 1024 ||
      std::strcmp(argv[3], "--extra-bytes") != 0 || !parseNumber(argv[4], extraBytes)) {
    std::fprintf(stderr,
                 "overcoat-import: the mesh importer's helper process, started by overcoat's programs\n"
                 "usage: overcoat-import --serve-fd FD --extra-bytes N\n");
    return 2;
  }
  overcoat::serveImports(static_cast<int>(fd), overcoat::importWithAssimp, static_cast<std::size_t>(extraBytes));
}
