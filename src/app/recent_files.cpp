#include "app/recent_files.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "util/durable_file.h"

namespace overcoat::app {

RecentFiles::RecentFiles(std::string file, std::size_t maxEntries) : file_(std::move(file)), maxEntries_(maxEntries) {
  std::ifstream in(file_);
  if (!in) return;
  const nlohmann::json json = nlohmann::json::parse(in, nullptr, false);
  if (!json.is_object() || !json.contains("recent") || !json["recent"].is_array()) return;
  for (const nlohmann::json& p : json["recent"])
    if (p.is_string() && paths_.size() < maxEntries_) paths_.push_back(p.get<std::string>());
}

void RecentFiles::add(const std::string& path) {
  const std::string absolute = std::filesystem::absolute(path).lexically_normal().string();
  paths_.erase(std::remove(paths_.begin(), paths_.end(), absolute), paths_.end());
  paths_.insert(paths_.begin(), absolute);
  if (paths_.size() > maxEntries_) paths_.resize(maxEntries_);
  write();
}

void RecentFiles::remove(const std::string& path) {
  paths_.erase(std::remove(paths_.begin(), paths_.end(), path), paths_.end());
  write();
}

void RecentFiles::write() const {
  writeFileDurably(file_, nlohmann::json{{"recent", paths_}}.dump(2) + "\n");
}

}  // namespace overcoat::app
