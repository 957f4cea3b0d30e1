#include "util/json_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "util/error.h"

namespace overcoat {

JsonReader::JsonReader(const nlohmann::json& value, std::string file, std::string path)
    : value_(value), file_(std::move(file)), path_(std::move(path)) {}

const std::string& JsonReader::file() const { return parent_ ? parent_->file() : file_; }

std::string JsonReader::path() const {
  if (!parent_) return path_;
  std::string path = parent_->path();
  if (!key_) return path + "[" + std::to_string(index_) + "]";
  return path.empty() ? *key_ : path + "." + *key_;
}

void JsonReader::fail(const std::string& problem) const {
  const std::string where = path();
  throw FormatError(file(), where.empty() ? "(document)" : where, problem);
}

namespace {
const char* typeName(const nlohmann::json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  if (v.is_binary()) return "a byte string";
  return "an object";
}
}  // namespace

void JsonReader::requireObject() const {
  if (!value_.is_object()) fail(std::string("expected an object, found ") + typeName(value_));
}

JsonReader JsonReader::member(const std::string& key) const {
  requireObject();
  const auto it = value_.find(key);
  if (it == value_.end()) fail("missing key '" + key + "'");
  return {*it, this, &it.key(), 0};
}

std::optional<JsonReader> JsonReader::optionalMember(const std::string& key) const {
  requireObject();
  const auto it = value_.find(key);
  if (it == value_.end()) return std::nullopt;
  return JsonReader(*it, this, &it.key(), 0);
}

bool JsonReader::has(const std::string& key) const {
  requireObject();
  return value_.contains(key);
}

void JsonReader::allowOnly(std::initializer_list<const char*> allowed) const {
  requireObject();
  for (auto it = value_.begin(); it != value_.end(); ++it) {
    bool known = false;
    for (const char* k : allowed) known = known || it.key() == k;
    if (!known) {
      std::string list;
      for (const char* k : allowed) list += std::string(list.empty() ? "" : ", ") + k;
      JsonReader(*it, this, &it.key(), 0)
          .fail("unknown key '" + it.key() + "' (expected one of: " + list + ")");
    }
  }
}

std::size_t JsonReader::arraySize(std::size_t minSize, std::size_t maxSize) const {
  if (!value_.is_array()) fail(std::string("expected an array, found ") + typeName(value_));
  const std::size_t n = value_.size();
  if (n < minSize || n > maxSize) {
    std::ostringstream os;
    os << "expected an array of ";
    if (minSize == maxSize)
      os << minSize;
    else if (maxSize == static_cast<std::size_t>(-1))
      os << "at least " << minSize;
    else
      os << minSize << " to " << maxSize;
    os << " elements, found " << n;
    fail(os.str());
  }
  return n;
}

JsonReader JsonReader::element(std::size_t i) const {
  return {value_.at(i), this, nullptr, i};
}

double JsonReader::number() const {
  if (!value_.is_number()) fail(std::string("expected a number, found ") + typeName(value_));
  const double v = value_.get<double>();
  if (!std::isfinite(v)) fail("the number is not finite");
  return v;
}

double JsonReader::numberIn(double lo, double hi) const {
  const double v = number();
  if (v < lo || v > hi) {
    std::ostringstream os;
    os << "expected a number in [" << lo << ", " << hi << "], found " << v;
    fail(os.str());
  }
  return v;
}

long long JsonReader::integer(long long lo, long long hi) const {
  const double v = number();
  if (std::floor(v) != v) fail("expected an integer, found " + value_.dump());
  if (v < static_cast<double>(lo) || v > static_cast<double>(hi)) {
    std::ostringstream os;
    os << "expected an integer in [" << lo << ", " << hi << "], found " << value_.dump();
    fail(os.str());
  }
  if (value_.is_number_unsigned()) return static_cast<long long>(value_.get<unsigned long long>());
  if (value_.is_number_integer()) return value_.get<long long>();
  return static_cast<long long>(v);
}

std::string JsonReader::string() const {
  if (!value_.is_string()) fail(std::string("expected a string, found ") + typeName(value_));
  return value_.get<std::string>();
}

std::string JsonReader::choice(std::initializer_list<const char*> choices) const {
  const std::string s = string();
  std::string list;
  for (const char* c : choices) {
    if (s == c) return s;
    list += std::string(list.empty() ? "" : ", ") + "'" + c + "'";
  }
  fail("unknown value '" + s + "' (expected one of: " + list + ")");
}

bool JsonReader::boolean() const {
  if (!value_.is_boolean()) fail(std::string("expected true or false, found ") + typeName(value_));
  return value_.get<bool>();
}

// Unbounded, the checks of number(): finite numbers only.
Eigen::Vector3d JsonReader::vec3() const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  return vec3In(-inf, inf);
}

Eigen::Vector3d JsonReader::vec3In(double lo, double hi) const {
  arraySize(3, 3);
  return {element(0).numberIn(lo, hi), element(1).numberIn(lo, hi), element(2).numberIn(lo, hi)};
}

std::vector<double> JsonReader::numbers(std::size_t n) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  return numbersIn(n, -inf, inf);
}

std::vector<double> JsonReader::numbersIn(std::size_t n, double lo, double hi) const {
  arraySize(n, n);
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = element(i).numberIn(lo, hi);
  return out;
}

}  // namespace overcoat
