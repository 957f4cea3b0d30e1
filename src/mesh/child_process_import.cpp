#include "mesh/child_process_import.h"

#include <poll.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <vector>

#include "mesh/import_wire.h"
#include "util/error.h"

namespace overcoat {
namespace {

// The descriptor the helper finds its socket on.
constexpr int kHelperSocket = 3;

// Reads what the child's ImportMessage wrote; any shortfall is a broken report.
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

TriangleMesh decodeReport(const std::string& bytes, const std::string& path, std::vector<std::string>* warnings) {
  Reader r(bytes, path);
  switch (static_cast<ImportOutcome>(r.byte())) {
    case ImportOutcome::Mesh: {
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
      const std::uint64_t count = r.u64();
      r.need(count > bytes.size() ? bytes.size() + 1 : count * sizeof(std::uint64_t));  // each has its length
      std::vector<std::string> read;  // handed over only when the whole report is sound
      for (std::uint64_t k = 0; k < count; ++k) read.push_back(r.text());
      if (warnings) warnings->insert(warnings->end(), read.begin(), read.end());
      return mesh;
    }
    case ImportOutcome::IoError: {
      const std::string file = r.text(), where = r.text(), problem = r.text();
      throw IoError(file, where, problem);
    }
    case ImportOutcome::FormatError: {
      const std::string file = r.text(), where = r.text(), problem = r.text();
      throw FormatError(file, where, problem);
    }
    case ImportOutcome::ArgumentError: {
      r.text();
      const std::string where = r.text(), problem = r.text();
      throw ArgumentError(where, problem);
    }
    case ImportOutcome::OutOfMemory:
      throw FormatError(path, "", "the importer (assimp) ran out of its memory budget reading it");
    case ImportOutcome::Other:
      throw FormatError(path, "", "the importer (assimp) failed: " + r.text());
  }
  throw FormatError(path, "", "the importer's child process sent a broken report");
}

// Starts `executable --serve-fd 3 --extra-bytes N` with `childEnd` on descriptor 3 (dup2
// clears close-on-exec there), the only descriptor it gets (those above are closed in it,
// close-on-exec or not), and no signal blocked, whatever this thread blocks. Returns 0 and
// the pid, or posix_spawn's error number.
int spawnHelper(const std::string& executable, std::size_t extraBytes, int childEnd, pid_t& pid) {
  posix_spawn_file_actions_t actions;
  int failed = ::posix_spawn_file_actions_init(&actions);
  if (failed != 0) return failed;
  posix_spawnattr_t attributes;
  failed = ::posix_spawnattr_init(&attributes);
  if (failed != 0) {
    ::posix_spawn_file_actions_destroy(&actions);
    return failed;
  }
  sigset_t none;
  ::sigemptyset(&none);
  failed = ::posix_spawn_file_actions_adddup2(&actions, childEnd, kHelperSocket);
  if (failed == 0) failed = ::posix_spawn_file_actions_addclosefrom_np(&actions, kHelperSocket + 1);
  if (failed == 0) failed = ::posix_spawnattr_setsigmask(&attributes, &none);
  if (failed == 0) failed = ::posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  std::vector<std::string> args = {executable, "--serve-fd", std::to_string(kHelperSocket), "--extra-bytes",
                                   std::to_string(extraBytes)};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  if (failed == 0) failed = ::posix_spawn(&pid, executable.c_str(), &actions, &attributes, argv.data(), environ);
  ::posix_spawnattr_destroy(&attributes);
  ::posix_spawn_file_actions_destroy(&actions);
  return failed;
}

}  // namespace

ImportChild::ImportChild(ImportHelper helper, std::size_t extraBytes) : helper_(std::move(helper)), extraBytes_(extraBytes) {
  if (helper_.executable.empty()) throw ArgumentError("ImportChild", "the import helper's executable is not named");
}

ImportChild::ImportChild(ChildImport import, std::size_t extraBytes) : import_(std::move(import)), extraBytes_(extraBytes) {}

ImportChild::~ImportChild() {
  if (pid_ >= 0) reap(false);  // it reads the closed socket as "no more requests" and exits
}

void ImportChild::start(const std::string& path) {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    throw IoError(path, "", std::string("cannot create a socket for the importer: ") + std::strerror(errno));
  pid_t pid = -1;
  int failed = 0;
  if (!helper_.executable.empty()) {
    failed = spawnHelper(helper_.executable, extraBytes_, fds[1], pid);
  } else {
    pid = ::fork();
    if (pid == 0) {
      ::close(fds[0]);
      serveImports(fds[1], import_, extraBytes_);
    }
    failed = pid < 0 ? errno : 0;
  }
  ::close(fds[1]);
  if (failed != 0) {
    ::close(fds[0]);
    if (helper_.executable.empty())
      throw IoError(path, "", std::string("cannot start the importer's child process: ") + std::strerror(failed));
    throw IoError(helper_.executable, "", "cannot start the importer helper for '" + path + "': " + std::strerror(failed));
  }
  pid_ = pid;
  socket_ = fds[0];
  awaitReady(path);
}

void ImportChild::awaitReady(const std::string& path) {
  // Generous: a loaded machine or a sanitized helper can take a second or two to start.
  constexpr int kReadyMilliseconds = 30000;
  pollfd p{socket_, POLLIN, 0};
  std::uint8_t hello = 0;
  int ready = ::poll(&p, 1, kReadyMilliseconds);
  while (ready < 0 && errno == EINTR) ready = ::poll(&p, 1, kReadyMilliseconds);
  ssize_t got = ready > 0 ? ::recv(socket_, &hello, 1, 0) : -1;
  while (got < 0 && ready > 0 && errno == EINTR) got = ::recv(socket_, &hello, 1, 0);
  if (got == 1 && hello == kImportServerReady) return;
  reap(true);
  const std::string who = helper_.executable.empty() ? std::string("the importer's child process") : "the importer helper";
  std::string why = ready == 0 ? "did not get ready within " + std::to_string(kReadyMilliseconds / 1000) + " s"
                               : "stopped before it was ready";
  if (WIFEXITED(status_)) why += " (exit status " + std::to_string(WEXITSTATUS(status_)) + ")";
  if (WIFSIGNALED(status_) && ready != 0) why += " (signal " + std::to_string(WTERMSIG(status_)) + ")";
  throw IoError(helper_.executable.empty() ? path : helper_.executable, "",
                who + " " + why + ", so '" + path + "' was not read");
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

TriangleMesh ImportChild::import(const std::string& path, std::size_t maxTriangles, double seconds,
                                 std::vector<std::string>* warnings) {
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

  ImportMessage request;
  request.text(path);
  request.u64(maxTriangles);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
  std::string report;
  const Received received = sendAllBytes(socket_, request.bytes()) ? receiveReport(socket_, deadline, report) : Received::Closed;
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
  return decodeReport(report, path, warnings);
}

TriangleMesh importInChildProcess(const std::string& path, const std::function<TriangleMesh()>& import,
                                  const ChildImportLimits& limits) {
  ImportChild child([&](const std::string&, std::size_t) { return ImportedMesh{import(), {}}; }, limits.extraBytes);
  return child.import(path, 0, limits.seconds);
}

}  // namespace overcoat
