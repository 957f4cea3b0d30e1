#pragma once
// Strict reading of one JSON document: every value knows its file and its JSON path
// (e.g. actions[3].points[2]), so every problem is reported as "FILE: PATH: problem"
// (DESIGN.md §8). Unknown keys, wrong types, missing keys and non-finite numbers are errors.

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include <Eigen/Core>

namespace overcoat {

// Reads `path` as JSON (util/streamed_json.cpp: a chunk at a time). Throws IoError (missing, a directory or device, unreadable) or FormatError
// (malformed: the message gives line and column), naming the file.
nlohmann::json readJsonFile(const std::string& path);

// A reader of a value inside the document points at the reader it came from, so that its
// path is spelled only when a problem is reported: a reader must not outlive its parent
// (declare it in the parent's scope, as every caller does).
class JsonReader {
 public:
  // value must outlive the reader; path is its JSON path ("" for the document itself).
  JsonReader(const nlohmann::json& value, std::string file, std::string path);

  const nlohmann::json& value() const { return value_; }
  std::string path() const;
  const std::string& file() const;

  // Throws FormatError(file, path, problem).
  [[noreturn]] void fail(const std::string& problem) const;

  // Object access. member() fails on a missing key; both fail if this is not an object.
  JsonReader member(const std::string& key) const;
  std::optional<JsonReader> optionalMember(const std::string& key) const;
  bool has(const std::string& key) const;
  // Fails, naming the key, when the object has a key outside `allowed`.
  void allowOnly(std::initializer_list<const char*> allowed) const;

  // Array access: the size (failing outside [minSize, maxSize]) and element i.
  std::size_t arraySize(std::size_t minSize = 0, std::size_t maxSize = static_cast<std::size_t>(-1)) const;
  JsonReader element(std::size_t i) const;

  // Typed values. number() fails for non-numbers and (for safety) non-finite values;
  // numberIn() also for values outside [lo, hi]; integer() for non-integral values.
  double number() const;
  double numberIn(double lo, double hi) const;
  long long integer(long long lo, long long hi) const;
  std::string string() const;
  // One of `choices`, else fails listing them.
  std::string choice(std::initializer_list<const char*> choices) const;
  bool boolean() const;
  // [x, y, z] of finite numbers.
  Eigen::Vector3d vec3() const;
  // The same, each number in [lo, hi].
  Eigen::Vector3d vec3In(double lo, double hi) const;
  // An array of exactly n finite numbers.
  std::vector<double> numbers(std::size_t n) const;
  // The same, each number in [lo, hi].
  std::vector<double> numbersIn(std::size_t n, double lo, double hi) const;

 private:
  // A member (key points at the key the parent's object holds) or an element.
  JsonReader(const nlohmann::json& value, const JsonReader* parent, const std::string* key, std::size_t index)
      : value_(value), parent_(parent), key_(key), index_(index) {}
  void requireObject() const;
  const nlohmann::json& value_;
  const JsonReader* parent_ = nullptr;  // null for the document's own reader
  const std::string* key_ = nullptr;    // a member's key; null for an array element
  std::size_t index_ = 0;               // an element's index
  std::string file_, path_;             // the document's reader only
};

}  // namespace overcoat
