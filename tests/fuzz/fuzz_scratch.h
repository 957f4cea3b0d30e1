#pragma once
// A per-process scratch folder for the fuzz targets: the loaders read files, so each input
// is written to a file there first. Tiny proxy meshes are copied in so scripts can name them.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <string>

namespace overcoat::fuzz {

class Scratch {
 public:
  // Meshes from data/meshes copied into the folder under their own names.
  explicit Scratch(const char* name, std::initializer_list<const char*> meshes = {})
      : folder_(std::filesystem::temp_directory_path() /
                (std::string("overcoat_fuzz_") + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(folder_);
    for (const char* mesh : meshes)
      std::filesystem::copy_file(std::filesystem::path(OVERCOAT_DATA_DIR) / "meshes" / mesh, folder_ / mesh,
                                 std::filesystem::copy_options::overwrite_existing);
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(folder_, ec);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  const std::filesystem::path& folder() const { return folder_; }

  // Writes the bytes to folder/name and returns the path ("" if it cannot be written).
  std::string write(const std::string& name, const std::uint8_t* data, std::size_t size) const {
    const std::string path = (folder_ / name).string();
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return "";
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    return path;
  }

 private:
  std::filesystem::path folder_;
};

}  // namespace overcoat::fuzz
