#include "mesh/import_server.h"

#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <new>

#include "mesh/import_wire.h"
#include "util/error.h"

// Sanitizer builds define it; elsewhere the weak reference stays null.
extern "C" void __sanitizer_set_death_callback(void (*callback)(void)) __attribute__((weak));

namespace overcoat {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

// The child's blocking read of exactly n bytes; false when the parent closed its end.
bool receiveAll(int fd, void* out, std::size_t n) {
  char* p = static_cast<char*>(out);
  while (n > 0) {
    const ssize_t got = ::recv(fd, p, n, 0);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    p += got;
    n -= static_cast<std::size_t>(got);
  }
  return true;
}

// Bytes of address space this process has mapped now (/proc/self/statm, first field).
std::size_t mappedBytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  statm >> pages;
  return pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

// One request in the child: the mesh, or the error, as a report for the parent.
std::string importReport(const ChildImport& import, const std::string& path, std::size_t maxTriangles) {
  ImportMessage m;
  try {
    const ImportedMesh imported = import(path, maxTriangles);
    const TriangleMesh& mesh = imported.mesh;
    m.byte(static_cast<std::uint8_t>(ImportOutcome::Mesh));
    m.u64(mesh.vertices.size());
    m.u64(mesh.triangles.size());
    for (const Vec3& v : mesh.vertices) m.raw(v.data(), 3 * sizeof(double));
    for (const auto& t : mesh.triangles) m.raw(t.data(), 3 * sizeof(std::uint32_t));
    m.u64(imported.warnings.size());
    for (const std::string& w : imported.warnings) m.text(w);
  } catch (const Error& e) {
    const ImportOutcome o = dynamic_cast<const IoError*>(&e)         ? ImportOutcome::IoError
                      : dynamic_cast<const ArgumentError*>(&e) ? ImportOutcome::ArgumentError
                                                               : ImportOutcome::FormatError;
    m = ImportMessage();
    m.byte(static_cast<std::uint8_t>(o));
    m.text(e.file());
    m.text(e.where());
    m.text(e.problem());
  } catch (const std::bad_alloc&) {
    m = ImportMessage();
    m.byte(static_cast<std::uint8_t>(ImportOutcome::OutOfMemory));
  } catch (const std::exception& e) {
    m = ImportMessage();
    m.byte(static_cast<std::uint8_t>(ImportOutcome::Other));
    m.text(e.what());
  } catch (...) {
    m = ImportMessage();
    m.byte(static_cast<std::uint8_t>(ImportOutcome::Other));
    m.text("an unknown exception");
  }
  return m.bytes();
}

}  // namespace

[[noreturn]] void serveImports(int fd, const ChildImport& import, std::size_t extraBytes) {
  // A crash in the importer kills the child with its signal, for the parent to report;
  // without this a sanitizer's or libFuzzer's handler would report it as our own.
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  ::sigemptyset(&dfl.sa_mask);
  for (const int sig : {SIGPIPE, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::sigaction(sig, &dfl, nullptr);
  // Likewise a sanitizer's report on the importer ends the child without libFuzzer's death
  // callback, which would save the input as a crash of the fuzz target.
  if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(nullptr);
  if (extraBytes > 0 && !kAddressSanitizer) {
    const rlim_t cap = static_cast<rlim_t>(mappedBytes() + extraBytes);
    const rlimit limit{cap, cap};
    ::setrlimit(RLIMIT_AS, &limit);
  }
  // Ready: the parent tells a helper that cannot run (a missing library, another version's
  // command line) from a file that crashed it by whether this byte came.
  ImportMessage hello;
  hello.byte(kImportServerReady);
  if (!sendAllBytes(fd, hello.bytes())) ::_exit(0);
  for (;;) {
    std::uint64_t pathBytes = 0, maxTriangles = 0;
    if (!receiveAll(fd, &pathBytes, sizeof pathBytes)) break;
    std::string path(pathBytes, '\0');
    if (!receiveAll(fd, path.data(), path.size()) || !receiveAll(fd, &maxTriangles, sizeof maxTriangles)) break;
    const std::string report = importReport(import, path, static_cast<std::size_t>(maxTriangles));
    ImportMessage length;  // sent apart: the report can be most of the child's memory budget
    length.u64(report.size());
    if (!sendAllBytes(fd, length.bytes()) || !sendAllBytes(fd, report)) break;
  }
  ::close(fd);
  ::_exit(0);  // no atexit handlers, no flushing of the parent's buffered output
}

}  // namespace overcoat
