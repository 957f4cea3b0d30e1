#include "mesh/child_process_import.h"

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <new>
#include <sstream>
#include <vector>

#include "util/error.h"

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

// What the child reports first (one byte), then the payload.
enum class Outcome : std::uint8_t { Mesh = 0, IoError = 1, FormatError = 2, ArgumentError = 3, OutOfMemory = 4, Other = 5 };

// The child's side: everything goes into one buffer, written in one go at the end.
class Message {
 public:
  void byte(std::uint8_t b) { bytes_.push_back(static_cast<char>(b)); }
  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void text(const std::string& s) {
    u64(s.size());
    raw(s.data(), s.size());
  }
  void raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// The parent's side: reads what Message wrote; any shortfall is a broken report.
class Reader {
 public:
  Reader(const std::string& bytes, const std::string& path) : bytes_(bytes), path_(path) {}
  std::uint8_t byte() {
    std::uint8_t b;
    raw(&b, 1);
    return b;
  }
  std::uint64_t u64() {
    std::uint64_t v;
    raw(&v, sizeof v);
    return v;
  }
  std::string text() {
    const std::uint64_t n = u64();
    need(n);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  void raw(void* p, std::size_t n) {
    need(n);
    std::memcpy(p, bytes_.data() + at_, n);
    at_ += n;
  }
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) throw FormatError(path_, "", "the importer's child process sent a broken report");
  }

 private:
  const std::string& bytes_;
  const std::string& path_;
  std::size_t at_ = 0;
};

void writeAll(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the parent stopped listening (timed out): nothing left to do
    done += static_cast<std::size_t>(n);
  }
}

// Bytes of address space this process has mapped now (/proc/self/statm, first field).
std::size_t mappedBytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  statm >> pages;
  return pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

[[noreturn]] void runChild(int fd, const std::function<TriangleMesh()>& import, const ChildImportLimits& limits) {
  // A crash in the importer kills the child with its signal, for the parent to report;
  // without this a sanitizer's or libFuzzer's handler would report it as our own.
  for (const int sig : {SIGPIPE, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::signal(sig, SIG_DFL);
  if (limits.extraBytes > 0 && !kAddressSanitizer) {
    const rlim_t cap = static_cast<rlim_t>(mappedBytes() + limits.extraBytes);
    const rlimit limit{cap, cap};
    ::setrlimit(RLIMIT_AS, &limit);
  }
  Message m;
  try {
    const TriangleMesh mesh = import();
    m.byte(static_cast<std::uint8_t>(Outcome::Mesh));
    m.u64(mesh.vertices.size());
    m.u64(mesh.triangles.size());
    for (const Vec3& v : mesh.vertices) m.raw(v.data(), 3 * sizeof(double));
    for (const auto& t : mesh.triangles) m.raw(t.data(), 3 * sizeof(std::uint32_t));
  } catch (const Error& e) {
    const Outcome o = dynamic_cast<const IoError*>(&e)         ? Outcome::IoError
                      : dynamic_cast<const ArgumentError*>(&e) ? Outcome::ArgumentError
                                                               : Outcome::FormatError;
    m = Message();
    m.byte(static_cast<std::uint8_t>(o));
    m.text(e.file());
    m.text(e.where());
    m.text(e.problem());
  } catch (const std::bad_alloc&) {
    m = Message();
    m.byte(static_cast<std::uint8_t>(Outcome::OutOfMemory));
  } catch (const std::exception& e) {
    m = Message();
    m.byte(static_cast<std::uint8_t>(Outcome::Other));
    m.text(e.what());
  } catch (...) {
    m = Message();
    m.byte(static_cast<std::uint8_t>(Outcome::Other));
    m.text("an unknown exception");
  }
  writeAll(fd, m.bytes());
  ::close(fd);
  ::_exit(0);  // no atexit handlers, no flushing of the parent's buffered output
}

std::string secondsText(double s) {
  std::ostringstream o;
  o << s;
  return o.str();
}

}  // namespace

TriangleMesh importInChildProcess(const std::string& path, const std::function<TriangleMesh()>& import,
                                  const ChildImportLimits& limits) {
  if (!(limits.seconds > 0.0) || !std::isfinite(limits.seconds))
    throw ArgumentError("importInChildProcess", "the time limit must be a positive number of seconds");
  int fds[2];
  if (::pipe(fds) != 0) throw IoError(path, "", std::string("cannot create a pipe for the importer: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw IoError(path, "", std::string("cannot start the importer's child process: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    runChild(fds[1], import, limits);
  }
  ::close(fds[1]);

  // Read until the child closes the pipe or the time is up.
  std::string bytes;
  bool timedOut = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limits.seconds);
  char buffer[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timedOut = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // closed: the child is done (or died)
    bytes.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (timedOut) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timedOut)
    throw FormatError(path, "", "the importer (assimp) did not finish within " + secondsText(limits.seconds) +
                                    " s; the file is probably malformed");
  if (WIFSIGNALED(status))
    throw FormatError(path, "", "the importer (assimp) crashed reading it (signal " + std::to_string(WTERMSIG(status)) +
                                    "); the file is probably malformed");
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    throw FormatError(path, "", "the importer (assimp) exited with status " + std::to_string(WEXITSTATUS(status)) +
                                    " reading it; the file is probably malformed");
  if (bytes.empty()) throw FormatError(path, "", "the importer (assimp) stopped without a result");

  Reader r(bytes, path);
  switch (static_cast<Outcome>(r.byte())) {
    case Outcome::Mesh: {
      TriangleMesh mesh;
      const std::uint64_t nv = r.u64(), nt = r.u64();
      r.need(nv > bytes.size() || nt > bytes.size() ? bytes.size() + 1
                                                    : nv * 3 * sizeof(double) + nt * 3 * sizeof(std::uint32_t));
      mesh.vertices.resize(nv);
      mesh.triangles.resize(nt);
      for (Vec3& v : mesh.vertices) r.raw(v.data(), 3 * sizeof(double));
      for (auto& t : mesh.triangles) r.raw(t.data(), 3 * sizeof(std::uint32_t));
      return mesh;
    }
    case Outcome::IoError: {
      const std::string file = r.text(), where = r.text(), problem = r.text();
      throw IoError(file, where, problem);
    }
    case Outcome::FormatError: {
      const std::string file = r.text(), where = r.text(), problem = r.text();
      throw FormatError(file, where, problem);
    }
    case Outcome::ArgumentError: {
      r.text();
      const std::string where = r.text(), problem = r.text();
      throw ArgumentError(where, problem);
    }
    case Outcome::OutOfMemory:
      throw FormatError(path, "", "the importer (assimp) ran out of its memory budget reading it");
    case Outcome::Other:
      throw FormatError(path, "", "the importer (assimp) failed: " + r.text());
  }
  throw FormatError(path, "", "the importer's child process sent a broken report");
}

}  // namespace overcoat
