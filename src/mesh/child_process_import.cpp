#include "mesh/child_process_import.h"

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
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

// Sends all of `bytes`; false if the other end is gone. MSG_NOSIGNAL: a closed end is an
// answer (EPIPE), not a SIGPIPE.
bool sendAll(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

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
  Message m;
  try {
    const TriangleMesh mesh = import(path, maxTriangles);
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
  return m.bytes();
}

// The child: answers requests (path, triangle limit) until the parent closes its end.
[[noreturn]] void serve(int fd, const ChildImport& import, std::size_t extraBytes) {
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
  for (;;) {
    std::uint64_t pathBytes = 0, maxTriangles = 0;
    if (!receiveAll(fd, &pathBytes, sizeof pathBytes)) break;
    std::string path(pathBytes, '\0');
    if (!receiveAll(fd, path.data(), path.size()) || !receiveAll(fd, &maxTriangles, sizeof maxTriangles)) break;
    const std::string report = importReport(import, path, static_cast<std::size_t>(maxTriangles));
    Message length;  // sent apart: the report can be most of the child's memory budget
    length.u64(report.size());
    if (!sendAll(fd, length.bytes()) || !sendAll(fd, report)) break;
  }
  ::close(fd);
  ::_exit(0);  // no atexit handlers, no flushing of the parent's buffered output
}

std::string secondsText(double s) {
  std::ostringstream o;
  o << s;
  return o.str();
}

enum class Received { Done, Closed, TimedOut };

// The parent's read of the child's report (its length, then its bytes), until `deadline`.
Received receiveReport(int fd, std::chrono::steady_clock::time_point deadline, std::string& report) {
  char length[sizeof(std::uint64_t)];
  std::size_t lengthBytes = 0;
  std::uint64_t expected = 0;
  report.clear();
  char buffer[1 << 16];
  for (;;) {
    if (lengthBytes == sizeof length && report.size() == expected) return Received::Done;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return Received::TimedOut;
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (ready <= 0) continue;  // EINTR or no data yet: look at the clock again
    // Never past the report: grown as it arrives, never reserved from the length, so a
    // broken child cannot make us allocate.
    const std::size_t want = lengthBytes < sizeof length
                                 ? sizeof length - lengthBytes
                                 : static_cast<std::size_t>(std::min<std::uint64_t>(sizeof buffer, expected - report.size()));
    const ssize_t n = ::recv(fd, buffer, want, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return Received::Closed;  // the child died (or closed) before its report was whole
    if (lengthBytes < sizeof length) {
      std::memcpy(length + lengthBytes, buffer, static_cast<std::size_t>(n));
      lengthBytes += static_cast<std::size_t>(n);
      if (lengthBytes == sizeof length) std::memcpy(&expected, length, sizeof expected);
    } else {
      report.append(buffer, static_cast<std::size_t>(n));
    }
  }
}

TriangleMesh decodeReport(const std::string& bytes, const std::string& path) {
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
      // The child checked them; a child whose heap the importer corrupted (an ASan finding
      // in assimp, docs/hardening.md) could still send anything, and the caller indexes with them.
      for (const auto& t : mesh.triangles)
        for (const std::uint32_t v : t)
          if (v >= nv) throw FormatError(path, "", "the importer's child process sent a vertex index out of range");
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

}  // namespace

ImportChild::ImportChild(ChildImport import, std::size_t extraBytes) : import_(std::move(import)), extraBytes_(extraBytes) {}

ImportChild::~ImportChild() {
  if (pid_ >= 0) reap(false);  // it reads the closed socket as "no more requests" and exits
}

void ImportChild::start(const std::string& path) {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    throw IoError(path, "", std::string("cannot create a socket for the importer: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw IoError(path, "", std::string("cannot start the importer's child process: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    serve(fds[1], import_, extraBytes_);
  }
  ::close(fds[1]);
  pid_ = pid;
  socket_ = fds[0];
}

void ImportChild::reap(bool kill) {
  if (kill) ::kill(pid_, SIGKILL);
  ::close(socket_);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  status_ = status;
  pid_ = -1;
  socket_ = -1;
}

TriangleMesh ImportChild::import(const std::string& path, std::size_t maxTriangles, double seconds) {
  if (!(seconds > 0.0) || !std::isfinite(seconds))
    throw ArgumentError("ImportChild::import", "the time limit must be a positive number of seconds");
  const std::lock_guard<std::mutex> lock(mutex_);
  // A child that died between requests (killed from outside) is replaced, not blamed for this file.
  int status = 0;
  if (pid_ >= 0 && ::waitpid(pid_, &status, WNOHANG) == pid_) {
    ::close(socket_);
    pid_ = -1;
    socket_ = -1;
  }
  if (pid_ < 0) start(path);

  Message request;
  request.text(path);
  request.u64(maxTriangles);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
  std::string report;
  const Received received = sendAll(socket_, request.bytes()) ? receiveReport(socket_, deadline, report) : Received::Closed;
  if (received == Received::TimedOut) {
    reap(true);
    throw FormatError(path, "", "the importer (assimp) did not finish within " + secondsText(seconds) +
                                    " s; the file is probably malformed");
  }
  if (received == Received::Closed) {
    reap(false);
    if (WIFSIGNALED(status_))
      throw FormatError(path, "", "the importer (assimp) crashed reading it (signal " + std::to_string(WTERMSIG(status_)) +
                                      "); the file is probably malformed");
    if (WIFEXITED(status_) && WEXITSTATUS(status_) != 0)
      throw FormatError(path, "", "the importer (assimp) exited with status " + std::to_string(WEXITSTATUS(status_)) +
                                      " reading it; the file is probably malformed");
    throw FormatError(path, "", "the importer (assimp) stopped without a result");
  }
  return decodeReport(report, path);
}

TriangleMesh importInChildProcess(const std::string& path, const std::function<TriangleMesh()>& import,
                                  const ChildImportLimits& limits) {
  ImportChild child([&](const std::string&, std::size_t) { return import(); }, limits.extraBytes);
  return child.import(path, 0, limits.seconds);
}

}  // namespace overcoat
