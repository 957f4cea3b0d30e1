#include "app/recovery_store.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "util/durable_file.h"
#include "util/error.h"

namespace overcoat::app {
namespace fs = std::filesystem;
namespace {

constexpr int kKeptAutosaves = 3;  // autosave.json, .1.json, .2.json

std::string autosaveName(int i) { return i == 0 ? "autosave.json" : "autosave." + std::to_string(i) + ".json"; }

bool processAlive(long pid) {
  if (pid <= 0) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

std::string localTime(fs::file_time_type t) {
  const auto sys = std::chrono::time_point_cast<std::chrono::system_clock::duration>(
      t - fs::file_time_type::clock::now() + std::chrono::system_clock::now());
  const std::time_t tt = std::chrono::system_clock::to_time_t(sys);
  std::tm tm{};
  localtime_r(&tt, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", &tm);
  return buf;
}

}  // namespace

RecoveryStore::RecoveryStore(const std::string& stateDir)
    : root_((fs::path(stateDir) / "recovery").string()),
      folder_((fs::path(root_) / std::to_string(static_cast<long>(::getpid()))).string()) {
  std::error_code ec;
  fs::remove_all(folder_, ec);  // a dead session that had our pid
  fs::create_directories(folder_, ec);
  if (!fs::is_directory(folder_)) throw IoError(folder_, "", "cannot create the recovery folder: " + ec.message());
}

RecoveryStore::~RecoveryStore() {
  std::error_code ec;
  fs::remove_all(folder_, ec);
}

void RecoveryStore::autosave(const Painting& painting, const std::string& sourcePath) {
  std::error_code ec;
  for (int i = kKeptAutosaves - 1; i > 0; --i) {
    const fs::path from = fs::path(folder_) / autosaveName(i - 1);
    if (fs::exists(from)) fs::rename(from, fs::path(folder_) / autosaveName(i), ec);
  }
  savePainting(painting, (fs::path(folder_) / autosaveName(0)).string());
  writeFileDurably((fs::path(folder_) / "source.txt").string(), sourcePath);
}

std::vector<RecoveryCandidate> RecoveryStore::crashedSessions() const {
  std::vector<std::pair<fs::file_time_type, RecoveryCandidate>> found;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(root_, ec)) {
    if (!e.is_directory() || e.path() == fs::path(folder_)) continue;
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos || name.size() > 9) continue;
    if (processAlive(std::stol(name))) continue;  // another running app
    for (int i = 0; i < kKeptAutosaves; ++i) {
      const fs::path p = e.path() / autosaveName(i);
      if (!fs::is_regular_file(p)) continue;
      RecoveryCandidate c;
      c.folder = e.path().string();
      c.autosavePath = p.string();
      std::ifstream source(e.path() / "source.txt");
      std::getline(source, c.sourcePath);
      const fs::file_time_type t = fs::last_write_time(p, ec);
      c.savedAt = localTime(t);
      found.emplace_back(t, std::move(c));
      break;
    }
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<RecoveryCandidate> out;
  for (auto& f : found) out.push_back(std::move(f.second));
  return out;
}

void RecoveryStore::discard(const RecoveryCandidate& candidate) {
  std::error_code ec;
  fs::remove_all(candidate.folder, ec);
}

}  // namespace overcoat::app
