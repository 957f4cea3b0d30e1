#pragma once
// Writes a JSON document piece by piece into a DurableFile, never holding it whole, as JSON
// text or as CBOR (RFC 8949: the same document in binary, about half the size and read
// several times faster; nlohmann's own encoding of each value). Large arrays go element by
// element; in JSON text each element is one compact line, everything else is indented as
// dump(1) indents it.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "util/durable_file.h"

namespace overcoat {

enum class DocumentEncoding { Json, Cbor };

// Cbor for a path whose extension is ".cbor" (any case), else Json.
DocumentEncoding documentEncodingFor(const std::string& path);

class DocumentWriter {
 public:
  DocumentWriter(DurableFile& file, DocumentEncoding encoding) : file_(file), encoding_(encoding) {}
  DocumentWriter(const DocumentWriter&) = delete;
  DocumentWriter& operator=(const DocumentWriter&) = delete;

  // An object or array of exactly `size` members or elements (CBOR states it up front).
  void beginObject(std::size_t members);
  void beginArray(std::size_t elements);
  void end();
  // The next member's key (inside an object), then its value: a value, or begin...end.
  void key(const std::string& name);
  void value(const nlohmann::json& value);
  // Hands everything written so far to the file; the document must be complete.
  void finish();

 private:
  struct Open {
    bool object = false;
    std::size_t size = 0, written = 0;
  };
  void beforeValue();  // the comma, newline and indent in JSON text; counts the member
  void cborHead(std::uint8_t major, std::uint64_t argument);
  void add(std::string_view bytes);

  DurableFile& file_;
  DocumentEncoding encoding_;
  std::vector<Open> open_;
  bool afterKey_ = false;
  std::string buffer_;
};

}  // namespace overcoat
