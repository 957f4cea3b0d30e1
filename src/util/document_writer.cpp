#include "util/document_writer.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "util/error.h"

namespace overcoat {

DocumentEncoding documentEncodingFor(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".cbor" ? DocumentEncoding::Cbor : DocumentEncoding::Json;
}

void DocumentWriter::add(std::string_view bytes) {
  buffer_ += bytes;
  if (buffer_.size() >= (4u << 20)) {
    file_.write(buffer_);
    buffer_.clear();
  }
}

// RFC 8949 §3: the major type in the top three bits, the argument in the fewest bytes.
void DocumentWriter::cborHead(std::uint8_t major, std::uint64_t argument) {
  char head[9];
  std::size_t n = 0;
  const auto type = static_cast<std::uint8_t>(major << 5);
  if (argument < 24) {
    head[n++] = static_cast<char>(type | argument);
  } else {
    const int bytes = argument <= 0xff ? 1 : argument <= 0xffff ? 2 : argument <= 0xffffffffu ? 4 : 8;
    head[n++] = static_cast<char>(type | (bytes == 1 ? 24 : bytes == 2 ? 25 : bytes == 4 ? 26 : 27));
    for (int i = bytes - 1; i >= 0; --i) head[n++] = static_cast<char>((argument >> (8 * i)) & 0xff);
  }
  add(std::string_view(head, n));
}

void DocumentWriter::beforeValue() {
  if (open_.empty()) return;
  Open& parent = open_.back();
  if (parent.object && !afterKey_) throw std::logic_error("DocumentWriter: an object member needs its key first");
  if (!parent.object) {
    if (parent.written == parent.size) throw std::logic_error("DocumentWriter: more elements than the array's size");
    ++parent.written;
    if (encoding_ == DocumentEncoding::Json)
      add((parent.written > 1 ? ",\n" : "\n") + std::string(open_.size(), ' '));
  }
  afterKey_ = false;
}

void DocumentWriter::key(const std::string& name) {
  if (open_.empty() || !open_.back().object || afterKey_) throw std::logic_error("DocumentWriter: a key outside an object");
  Open& parent = open_.back();
  if (parent.written == parent.size) throw std::logic_error("DocumentWriter: more members than the object's size");
  ++parent.written;
  if (encoding_ == DocumentEncoding::Json) {
    add((parent.written > 1 ? ",\n" : "\n") + std::string(open_.size(), ' ') + nlohmann::json(name).dump() + ": ");
  } else {
    cborHead(3, name.size());
    add(name);
  }
  afterKey_ = true;
}

void DocumentWriter::beginObject(std::size_t members) {
  beforeValue();
  if (encoding_ == DocumentEncoding::Json) add("{");
  else cborHead(5, members);
  open_.push_back({true, members, 0});
}

void DocumentWriter::beginArray(std::size_t elements) {
  beforeValue();
  if (encoding_ == DocumentEncoding::Json) add("[");
  else cborHead(4, elements);
  open_.push_back({false, elements, 0});
}

void DocumentWriter::end() {
  if (open_.empty()) throw std::logic_error("DocumentWriter: end() with nothing open");
  const Open closing = open_.back();
  if (closing.written != closing.size) throw std::logic_error("DocumentWriter: fewer members than stated");
  open_.pop_back();
  if (encoding_ == DocumentEncoding::Json)
    add(std::string(closing.size > 0 ? "\n" + std::string(open_.size(), ' ') : "") + (closing.object ? "}" : "]"));
}

void DocumentWriter::value(const nlohmann::json& value) {
  // Elements of an array are one line each; members keep dump(1)'s layout, indented.
  const bool element = !open_.empty() && !open_.back().object;
  beforeValue();
  if (encoding_ == DocumentEncoding::Cbor) {
    const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(value);
    add(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
    return;
  }
  if (element) {
    add(value.dump());
    return;
  }
  const std::string indent(open_.size(), ' ');
  std::string text;
  for (const char c : value.dump(1)) {
    text += c;
    if (c == '\n') text += indent;
  }
  add(text);
}

void DocumentWriter::finish() {
  if (!open_.empty()) throw std::logic_error("DocumentWriter: finish() with the document still open");
  if (encoding_ == DocumentEncoding::Json) buffer_ += "\n";
  file_.write(buffer_);
  buffer_.clear();
}

}  // namespace overcoat
