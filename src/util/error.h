#pragma once
// Typed errors at library boundaries (STYLE.md tier 2). Each carries the file and the
// place in it, so the CLI can print "FILE: PLACE: problem" without guessing.

#include <stdexcept>
#include <string>

namespace overcoat {

// Base of every error the library throws on purpose.
class Error : public std::runtime_error {
 public:
  Error(std::string file, std::string where, const std::string& problem)
      : std::runtime_error(compose(file, where, problem)),
        file_(std::move(file)), where_(std::move(where)), problem_(problem) {}

  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  const std::string& problem() const { return problem_; }

 private:
  static std::string compose(const std::string& file, const std::string& where,
                             const std::string& problem) {
    std::string s;
    if (!file.empty()) s += file + ": ";
    if (!where.empty()) s += where + ": ";
    return s + problem;
  }
  std::string file_, where_, problem_;
};

// The file cannot be opened, read or written (missing, a directory, permissions).
class IoError : public Error {
 public:
  using Error::Error;
};

// The file was read but its content is wrong (malformed, truncated, bad values).
class FormatError : public Error {
 public:
  using Error::Error;
};

// A caller passed an argument outside its documented range.
class ArgumentError : public Error {
 public:
  ArgumentError(const std::string& where, const std::string& problem)
      : Error("", where, problem) {}
};

}  // namespace overcoat
