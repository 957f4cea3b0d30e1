#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "temp_folder.h"
#include "util/document_writer.h"

using namespace overcoat;
using Json = nlohmann::json;

namespace {

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// Writes `doc` piece by piece: objects member by member (in nlohmann's sorted order),
// arrays of `streamed` key element by element, everything else as one value.
void writePieces(DocumentWriter& out, const Json& doc, const std::string& streamed) {
  out.beginObject(doc.size());
  for (const auto& [key, value] : doc.items()) {
    out.key(key);
    if (key == streamed) {
      out.beginArray(value.size());
      for (const Json& e : value) out.value(e);
      out.end();
    } else if (value.is_object()) {
      writePieces(out, value, streamed);
    } else {
      out.value(value);
    }
  }
  out.end();
}

Json sampleDocument(std::size_t elements) {
  Json doc = {{"format", "sample"},
              {"version", 3},
              {"empty", Json::array()},
              {"nested", {{"deep", {{"x", 1.5}, {"items", Json::array()}}}, {"y", "text \"quoted\"\n"}}},
              {"items", Json::array()}};
  for (std::size_t i = 0; i < elements; ++i)
    doc["items"].push_back({{"i", i}, {"p", {0.1 * double(i), -1e-300, 1e300, 0.1}}, {"big", 1ull << 63}, {"neg", -5}});
  return doc;
}

}  // namespace

TEST_CASE("a document written piece by piece is the document: JSON text parses to it, CBOR is nlohmann's bytes",
          "[util][json]") {
  const test::TempFolder folder("document-writer");
  for (const std::size_t elements : {std::size_t(0), std::size_t(1), std::size_t(3), std::size_t(70000)}) {
    const Json doc = sampleDocument(elements);
    for (const DocumentEncoding encoding : {DocumentEncoding::Json, DocumentEncoding::Cbor}) {
      const std::string path = folder.file(encoding == DocumentEncoding::Json ? "d.json" : "d.cbor");
      DurableFile file(path);
      DocumentWriter out(file, encoding);
      writePieces(out, doc, "items");
      out.finish();
      file.commit();
      const std::string bytes = readBytes(path);
      if (encoding == DocumentEncoding::Json) {
        CHECK(Json::parse(bytes) == doc);
        // One element per line.
        if (elements > 1) CHECK(static_cast<std::size_t>(std::count(bytes.begin(), bytes.end(), '\n')) > elements);
      } else {
        const std::vector<std::uint8_t> expected = Json::to_cbor(doc);
        CHECK(bytes == std::string(expected.begin(), expected.end()));
      }
    }
  }
}

TEST_CASE("the document writer refuses a document that does not add up", "[util][json]") {
  const test::TempFolder folder("document-writer-misuse");
  DurableFile file(folder.file("x.json"));
  DocumentWriter out(file, DocumentEncoding::Json);
  out.beginObject(1);
  CHECK_THROWS_AS(out.value(1), std::logic_error);  // a member needs its key
  out.key("a");
  out.beginArray(1);
  out.value(1);
  CHECK_THROWS_AS(out.value(2), std::logic_error);  // more elements than stated
  out.end();
  CHECK_THROWS_AS(out.key("b"), std::logic_error);  // more members than stated
  CHECK_THROWS_AS(out.finish(), std::logic_error);  // still open
  DocumentWriter short_(file, DocumentEncoding::Cbor);
  short_.beginArray(2);
  short_.value(1);
  CHECK_THROWS_AS(short_.end(), std::logic_error);  // fewer than stated
}

TEST_CASE("a path ending in .cbor is written as CBOR", "[util][json]") {
  CHECK(documentEncodingFor("a/b/painting.cbor") == DocumentEncoding::Cbor);
  CHECK(documentEncodingFor("painting.CBOR") == DocumentEncoding::Cbor);
  CHECK(documentEncodingFor("painting.json") == DocumentEncoding::Json);
  CHECK(documentEncodingFor("painting") == DocumentEncoding::Json);
  CHECK(documentEncodingFor("cbor") == DocumentEncoding::Json);
}
