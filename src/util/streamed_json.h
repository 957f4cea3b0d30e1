#pragma once
// Reading a JSON file without holding all of it: the file is read in chunks, and the
// elements of the arrays a caller names (a painting's strokes) can be handed over one by one
// as they close instead of joining the document. A million-stroke painting is several
// gigabytes of JSON; this keeps neither its text nor its whole tree in memory.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "util/interrupter.h"
#include "util/json_reader.h"

namespace overcoat {

// An array to stream, by the object keys that lead to it from the document ({"strokes"},
// {"input", "actions"}).
using JsonKeyPath = std::vector<std::string>;

// Called as each element of a streamed array closes: `array` indexes the caller's list,
// `index` is the element's place in its array, `partial` the document read so far (every
// member before the array's is complete). Returns whether it took the element; one it did
// not take joins the document as usual. May throw (FormatError) to stop the reading.
using JsonElementHandler =
    std::function<bool(std::size_t array, std::size_t index, nlohmann::json& element, const nlohmann::json& partial)>;

// Reads `path` as readJsonFile does (the same IoError and FormatError), streaming the
// elements of `arrays` through `onElement`. A file whose first byte opens a CBOR map is read
// as CBOR (RFC 8949), the binary encoding of the same document (util/document_writer.h).
// `interrupter` (may be null) is asked after each chunk, with the share of the file read,
// and stops the reading with InterruptedError.
nlohmann::json readJsonFileStreamed(const std::string& path, const std::vector<JsonKeyPath>& arrays,
                                    const JsonElementHandler& onElement, Interrupter* interrupter = nullptr);

// The string value of the document's (JSON or CBOR) top-level "format" member, read no further than it
// ("" when the document is not an object or has no such string before its end). Throws
// readJsonFile's IoError, and its FormatError for malformed JSON before the member.
std::string jsonFileFormat(const std::string& path);

}  // namespace overcoat
