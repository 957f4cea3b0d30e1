#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <random>

#include "temp_folder.h"
#include "util/error.h"
#include "util/streamed_json.h"

using namespace overcoat;
using Json = nlohmann::json;

namespace {

void writeBytes(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

std::string cborBytes(const Json& j) {
  const std::vector<std::uint8_t> bytes = Json::to_cbor(j);
  return {bytes.begin(), bytes.end()};
}

// A random value of every JSON kind, nested up to `depth`.
Json randomValue(std::mt19937_64& rng, int depth) {
  const int kind = static_cast<int>(rng() % (depth > 0 ? 8 : 6));
  switch (kind) {
    case 0: return nullptr;
    case 1: return rng() % 2 == 0;
    case 2: return static_cast<std::int64_t>(rng()) >> (rng() % 60);
    case 3: return std::ldexp(static_cast<double>(rng() % 1000000) - 5e5, static_cast<int>(rng() % 80) - 40);
    case 4: return rng() >> (rng() % 64);
    case 5: return std::string(rng() % 12, static_cast<char>('a' + rng() % 26)) + "\"\\\n\u00e9";
    case 6: {
      Json a = Json::array();
      for (int i = static_cast<int>(rng() % 6); i > 0; --i) a.push_back(randomValue(rng, depth - 1));
      return a;
    }
    default: {
      Json o = Json::object();
      for (int i = static_cast<int>(rng() % 6); i > 0; --i) o["k" + std::to_string(rng() % 9)] = randomValue(rng, depth - 1);
      return o;
    }
  }
}

}  // namespace

TEST_CASE("a streamed read with nothing taken is nlohmann's own parse, JSON text and CBOR", "[util][json]") {
  const test::TempFolder folder("streamed-json");
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    Json doc = Json::object();
    doc["items"] = Json::array();
    for (int i = static_cast<int>(rng() % 5); i > 0; --i) doc["items"].push_back(randomValue(rng, 4));
    doc["rest"] = randomValue(rng, 4);
    const std::string text = doc.dump(trial % 2 == 0 ? -1 : 1), path = folder.file("d.json");
    writeBytes(path, text);
    const auto keepAll = [](std::size_t, std::size_t, Json&, const Json&) { return false; };
    CHECK(readJsonFileStreamed(path, {{"items"}}, keepAll) == Json::parse(text));
    CHECK(readJsonFile(path) == Json::parse(text));
    writeBytes(path, cborBytes(doc));
    CHECK(readJsonFileStreamed(path, {{"items"}}, keepAll) == doc);
  }
}

TEST_CASE("streamed elements come in order with the document read so far, across chunks", "[util][json]") {
  const test::TempFolder folder("streamed-elements");
  // Over 3 MB, so elements straddle the 1 MB chunks.
  Json doc = {{"format", "test"}, {"head", {{"a", 1}, {"b", {1, 2, 3}}}}, {"inner", {{"list", Json::array()}}}};
  Json items = Json::array();
  for (int i = 0; i < 20000; ++i) items.push_back({{"i", i}, {"values", std::vector<double>(12, i * 0.1)}, {"name", "x"}});
  doc["items"] = items;
  for (int i = 0; i < 5; ++i) doc["inner"]["list"].push_back(i);
  for (const bool cbor : {false, true}) {
    const std::string path = folder.file(cbor ? "e.cbor" : "e.json");
    writeBytes(path, cbor ? cborBytes(doc) : doc.dump());
    std::vector<Json> seen;
    std::vector<std::size_t> arrays, indices;
    const Json read = readJsonFileStreamed(path, {{"items"}, {"inner", "list"}},
                                           [&](std::size_t array, std::size_t index, Json& element, const Json& partial) {
                                             // Members before the array are complete ("format" < "head" < ...).
                                             CHECK(partial.at("head") == doc["head"]);
                                             arrays.push_back(array);
                                             indices.push_back(index);
                                             seen.push_back(element);
                                             return array == 0;  // the inner list stays in the document
                                           });
    REQUIRE(seen.size() == 20005);
    Json expected = doc;
    expected["items"] = Json::array();
    CHECK(read == expected);
    std::size_t item = 0, inner = 0;
    for (std::size_t k = 0; k < seen.size(); ++k) {
      if (arrays[k] == 0) {
        CHECK(indices[k] == item);
        CHECK(seen[k] == doc["items"][item++]);
      } else {
        CHECK(indices[k] == inner);
        CHECK(seen[k] == doc["inner"]["list"][inner++]);
      }
    }
    CHECK(item == 20000);
    CHECK(inner == 5);
  }
}

TEST_CASE("the streamed reader's errors name the file and the place", "[util][json]") {
  const test::TempFolder folder("streamed-errors");
  const std::string path = folder.file("bad.json");
  writeBytes(path, "{\n \"a\": [1, 2,\n   -1e999, 3]\n}\n");
  CHECK_THROWS_WITH(readJsonFile(path), Catch::Contains(path) && Catch::Contains("line 3, column 4") &&
                                            Catch::Contains("the number -1e999 is beyond double precision's range"));
  // The place is exact past the first chunk too.
  std::string big = "[" + std::string(1500000, ' ') + "\n\n  1e999]";
  writeBytes(path, big);
  CHECK_THROWS_WITH(readJsonFile(path), Catch::Contains("line 3, column 3"));
  // A number that straddles the first 1 MB chunk's end: "1e9" in it, "99" in the next.
  const std::size_t chunk = std::size_t(1) << 20;
  std::string straddling = "[\n\n" + std::string(chunk - 3 - 3, ' ') + "1e999]";
  REQUIRE(straddling.substr(chunk - 3, 3) == "1e9");
  writeBytes(path, straddling + std::string(1000, ' '));
  CHECK_THROWS_WITH(readJsonFile(path), Catch::Contains("line 3, column " + std::to_string(chunk - 3 - 3 + 1)) &&
                                            Catch::Contains("the number 1e999"));
  writeBytes(path, "{\"a\": [1, 2");
  CHECK_THROWS_WITH(readJsonFile(path), Catch::Contains("not valid JSON") && Catch::Contains("line 1, column 12"));
  writeBytes(path, "");
  CHECK_THROWS_WITH(readJsonFile(path), Catch::Contains("not valid JSON"));
  // CBOR is read where streaming is asked for, JSON text only by readJsonFile.
  std::string cbor = cborBytes({{"format", "x"}, {"list", {1, 2, 3}}});
  writeBytes(path, cbor);
  CHECK(readJsonFileStreamed(path, {}, {}) == Json({{"format", "x"}, {"list", {1, 2, 3}}}));
  CHECK_THROWS_WITH(readJsonFile(path), Catch::Contains("not valid JSON"));
  writeBytes(path, cbor.substr(0, cbor.size() - 2));
  CHECK_THROWS_WITH(readJsonFileStreamed(path, {}, {}), Catch::Contains("not valid CBOR") && Catch::Contains(path));
  CHECK_THROWS_AS(readJsonFile(folder.file("missing.json")), IoError);
  CHECK_THROWS_WITH(readJsonFile(folder.file("")), Catch::Contains("is a directory"));
  // A handler's error stops the reading.
  writeBytes(path, R"({"items": [1, 2, 3]})");
  CHECK_THROWS_WITH(readJsonFileStreamed(path, {{"items"}},
                                         [&](std::size_t, std::size_t index, Json&, const Json&) -> bool {
                                           if (index == 1) throw FormatError(path, "items[1]", "refused");
                                           return true;
                                         }),
                    Catch::Contains("items[1]") && Catch::Contains("refused"));
}

TEST_CASE("the format is read without reading further", "[util][json]") {
  const test::TempFolder folder("json-format");
  const std::string path = folder.file("f.json");
  writeBytes(path, R"({"actions": [[1, 2], {"format": "inner"}], "format": "overcoat-input", "x": [})");
  CHECK(jsonFileFormat(path) == "overcoat-input");  // the malformed tail is never reached
  writeBytes(path, cborBytes({{"format", "overcoat-painting"}, {"strokes", {1, 2}}}));
  CHECK(jsonFileFormat(path) == "overcoat-painting");
  writeBytes(path, R"({"format": 3, "x": 1})");
  CHECK(jsonFileFormat(path).empty());
  writeBytes(path, R"([{"format": "no"}])");
  CHECK(jsonFileFormat(path).empty());
  writeBytes(path, R"({"x": {"format": "nested"}})");
  CHECK(jsonFileFormat(path).empty());
  writeBytes(path, R"({"x": [1, )");
  CHECK_THROWS_WITH(jsonFileFormat(path), Catch::Contains("not valid JSON"));
}

TEST_CASE("a streamed read tells its interrupter the share of the file read, and stops when asked", "[util][json]") {
  const test::TempFolder folder("streamed-interrupted");
  // About 3 MB: three 1 MB chunks, each a step.
  Json doc = {{"format", "test"}, {"items", Json::array()}};
  for (int i = 0; i < 20000; ++i) doc["items"].push_back({{"i", i}, {"values", std::vector<double>(12, i * 0.1)}});
  const std::string path = folder.file("big.json");
  writeBytes(path, doc.dump());
  struct Recorder : Interrupter {
    std::vector<int> percents;
    std::size_t stopAt = 0;  // stop when asked this many times (0: never)
    int starts = 0, ends = 0;
    void start(const char*) override { ++starts; }
    bool wasInterrupted(int percent) override {
      percents.push_back(percent);
      return stopAt != 0 && percents.size() >= stopAt;
    }
    void end() override { ++ends; }
  };
  std::size_t taken = 0;
  const auto take = [&](std::size_t, std::size_t, Json&, const Json&) { return ++taken > 0; };

  Recorder whole;
  readJsonFileStreamed(path, {{"items"}}, take, &whole);
  INFO(whole.percents.size() << " steps");
  REQUIRE(whole.percents.size() >= 3);
  CHECK(std::is_sorted(whole.percents.begin(), whole.percents.end()));
  CHECK(whole.percents.front() < 50);
  CHECK(whole.percents.back() == 100);
  CHECK(taken == 20000);
  CHECK((whole.starts == 1 && whole.ends == 1));

  Recorder stopped;
  stopped.stopAt = 2;
  taken = 0;
  CHECK_THROWS_AS(readJsonFileStreamed(path, {{"items"}}, take, &stopped), InterruptedError);
  CHECK(stopped.percents.size() == 2);
  CHECK(taken > 0);
  CHECK(taken < 20000);  // it stopped in the middle of the file
  CHECK((stopped.starts == 1 && stopped.ends == 1));
}
