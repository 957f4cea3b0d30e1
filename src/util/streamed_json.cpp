#include "util/streamed_json.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <memory>
#include <string_view>

#include "util/error.h"

namespace overcoat {
namespace {

using Json = nlohmann::json;

// The file, read a chunk at a time, as the input iterator nlohmann's parser takes. It keeps
// count of lines and columns only for the chunks it has passed, and spells the place of the
// character it is at on demand.
class ChunkedFile {
 public:
  // `progress` (may be null) is stepped after each chunk read, by bytes of the file.
  explicit ChunkedFile(const std::string& path, const InterruptScope* progress = nullptr)
      : path_(path), progress_(progress) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw IoError(path, "", "is a directory, not a file");
    // A device or a pipe (/dev/zero, /dev/stdin) would be read forever: only regular files.
    const auto status = std::filesystem::status(path, ec);
    if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
      throw IoError(path, "", "is not a regular file (a device, pipe or socket)");
    // The buffer before the descriptor, so that nothing thrown after the open leaks it.
    // No bigger than the file (uninitialised: only what read() fills is ever touched).
    const auto bytes = std::filesystem::file_size(path, ec);
    chunkBytes_ = ec ? kChunkBytes : std::clamp<std::size_t>(static_cast<std::size_t>(bytes) + 1, 4096, kChunkBytes);
    fileBytes_ = ec ? 0 : static_cast<std::size_t>(bytes);
    buffer_.reset(new char[chunkBytes_]);
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) throw IoError(path, "", "cannot be opened (missing or unreadable)");
    try {
      refill();
    } catch (...) {
      ::close(fd_);
      throw;
    }
  }
  ~ChunkedFile() { ::close(fd_); }
  ChunkedFile(const ChunkedFile&) = delete;
  ChunkedFile& operator=(const ChunkedFile&) = delete;

  bool atEnd() const { return at_ == size_; }
  // CBOR (RFC 8949) where the first byte opens a map, as a painting's does; JSON text
  // cannot start so.
  bool startsAsCborMap() const { return at_ == 0 && size_ > 0 && (static_cast<unsigned char>(buffer_[0]) & 0xe0) == 0xa0; }
  char current() const { return buffer_[at_]; }
  void advance() {
    if (++at_ == size_) refill();
  }
  // "line L, column C" where `token` last starts before byte `endOffset` of the file, if
  // that is in the chunk at hand or the tail kept of the one before (a token that straddles
  // two chunks); else the chunk's start. The parser's offset may run a few characters past
  // the token's end.
  std::string placeOf(std::size_t endOffset, const std::string& token) const {
    const std::size_t end = endOffset > chunkStart_ ? std::min(endOffset - chunkStart_, size_) : 0;
    // The previous chunk's tail, then the chunk up to `end`.
    std::string text(tail_);
    text.append(buffer_.get(), end);
    const std::size_t found = text.rfind(token);
    const std::size_t fallback = tail_.size() + (end > token.size() ? end - token.size() : 0);
    const std::size_t at = found != std::string::npos ? found : fallback;
    std::size_t line = tailLine_, column = tailColumn_;
    advanceLineAndColumn(text.data(), text.data() + at, line, column);
    return lineAndColumn(line, column);
  }

  // Where the reading is: "line L, column C" in JSON text, "byte N" in CBOR.
  std::string placeHere(bool cbor) const {
    if (cbor) return "byte " + std::to_string(chunkStart_ + at_);
    std::size_t line = linesBefore_, column = columnBefore_;
    advanceLineAndColumn(buffer_.get(), buffer_.get() + std::min(at_, size_), line, column);
    return lineAndColumn(line, column);
  }

  class Iterator {
   public:
    using iterator_category = std::input_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = const char&;
    Iterator() = default;
    explicit Iterator(ChunkedFile* file) : file_(file) {}
    char operator*() const { return file_->current(); }
    Iterator& operator++() {
      file_->advance();
      return *this;
    }
    // Only comparisons with the end are made.
    bool operator==(const Iterator& other) const { return ended() == other.ended(); }
    bool operator!=(const Iterator& other) const { return !(*this == other); }

   private:
    bool ended() const { return !file_ || file_->atEnd(); }
    ChunkedFile* file_ = nullptr;
  };

 private:
  static constexpr std::size_t kChunkBytes = 1 << 20;
  // The next chunk; at the end of the file the last one stays (at_ == size_), so that
  // placeOf can still find a token in it.
  void refill() {
    // Lines and columns, for placeOf and placeHere: where the old chunk's tail starts and
    // where the chunk ends (memchr finds the newlines).
    const std::size_t keep = std::min(size_, kTailBytes);
    std::size_t lines = linesBefore_, column = columnBefore_;
    const char* chunk = buffer_.get();
    advanceLineAndColumn(chunk, chunk + (size_ - keep), lines, column);
    const std::size_t tailLine = lines, tailColumn = column;
    std::string tail(chunk + (size_ - keep), keep);  // before read() writes over it
    advanceLineAndColumn(chunk + (size_ - keep), chunk + size_, lines, column);
    ssize_t n = 0;
    do n = ::read(fd_, buffer_.get(), chunkBytes_);
    while (n < 0 && errno == EINTR);
    if (n < 0) throw IoError(path_, "", "cannot be read");
    if (n == 0) return;  // the end: the buffer is as it was
    tail_ = std::move(tail);
    tailLine_ = tailLine;
    tailColumn_ = tailColumn;
    linesBefore_ = lines;
    columnBefore_ = column;
    chunkStart_ += size_;
    at_ = 0;
    size_ = static_cast<std::size_t>(n);
    if (progress_) progress_->step(std::min(chunkStart_ + size_, fileBytes_), fileBytes_);
  }
  // Enough for any number a painting writes; a longer token that straddles two chunks gets
  // the place of its part in the later one.
  static constexpr std::size_t kTailBytes = 1024;
  // Moves (line, column), both from 0, over the text [from, to): memchr finds the newlines.
  static void advanceLineAndColumn(const char* from, const char* to, std::size_t& line, std::size_t& column) {
    const char* lastNewline = nullptr;
    while (const void* found = std::memchr(from, '\n', static_cast<std::size_t>(to - from))) {
      lastNewline = static_cast<const char*>(found);
      ++line;
      from = lastNewline + 1;
    }
    column = lastNewline ? static_cast<std::size_t>(to - lastNewline - 1) : column + static_cast<std::size_t>(to - from);
  }
  static std::string lineAndColumn(std::size_t line, std::size_t column) {
    return "line " + std::to_string(line + 1) + ", column " + std::to_string(column + 1);
  }
  std::string path_;
  const InterruptScope* progress_ = nullptr;
  std::size_t fileBytes_ = 0;
  int fd_ = -1;
  std::unique_ptr<char[]> buffer_;
  std::size_t chunkBytes_ = kChunkBytes;
  std::size_t at_ = 0, size_ = 0;
  std::size_t chunkStart_ = 0;  // offset of the chunk at hand in the file
  std::size_t linesBefore_ = 0, columnBefore_ = 0;  // at the chunk's start
  std::string tail_;                                  // the previous chunk's last bytes
  std::size_t tailLine_ = 0, tailColumn_ = 0;         // where they start
};

// The parser's error as FormatError. Its text loses the "[json.exception.parse_error.101] "
// prefix; a number beyond double's range (fuzz finding: "1e999"), which nlohmann reports
// with no place, gets the place where it starts.
[[noreturn]] void throwParseError(const std::string& path, const ChunkedFile& file, bool cbor, std::size_t endOffset,
                                  const std::string& token, const nlohmann::detail::exception& e) {
  if (e.id == 406) {
    throw FormatError(path, file.placeOf(endOffset, token),
                      "not valid JSON: the number " + token + " is beyond double precision's range");
  }
  const std::string message = e.what();
  const auto at = message.find("] ");
  // A file is read as CBOR by its first byte (0xa0-0xbf): say so, for a damaged JSON file.
  throw FormatError(path, "", std::string(cbor ? "not valid CBOR (its first byte opens a CBOR map): " : "not valid JSON: ") +
                                  (at == std::string::npos ? message : message.substr(at + 2)));
}

// Whether `text` is well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, at most
// U+10FFFF).
bool isUtf8(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t length = 0;
    unsigned char low = 0x80, high = 0xbf;  // the second byte's range
    if (c >= 0xc2 && c <= 0xdf) length = 2;
    else if (c >= 0xe0 && c <= 0xef) {
      length = 3;
      if (c == 0xe0) low = 0xa0;   // overlong
      if (c == 0xed) high = 0x9f;  // surrogates
    } else if (c >= 0xf0 && c <= 0xf4) {
      length = 4;
      if (c == 0xf0) low = 0x90;   // overlong
      if (c == 0xf4) high = 0x8f;  // beyond U+10FFFF
    } else {
      return false;
    }
    if (i + length > n || s[i + 1] < low || s[i + 1] > high) return false;
    for (std::size_t k = 2; k < length; ++k)
      if (s[i + k] < 0x80 || s[i + k] > 0xbf) return false;
    i += length;
  }
  return true;
}

// A SAX handler over one file whose parse errors are FormatErrors naming it.
class FileSax : public nlohmann::json_sax<Json> {
 public:
  FileSax(const std::string& path, const ChunkedFile& file, bool cbor) : path_(path), file_(file), cbor_(cbor) {}
  bool parse_error(std::size_t offset, const std::string& token, const nlohmann::detail::exception& e) override {
    throwParseError(path_, file_, cbor_, offset, token, e);
  }

 protected:
  // nlohmann reads CBOR recursively, a call per level, so a file nested a million deep
  // would overflow the stack; JSON text it reads without recursion. Our documents are a
  // few levels deep.
  void opening(std::size_t depth) const {
    if (cbor_ && depth >= kMaxCborDepth)
      throw FormatError(path_, "", "not valid CBOR: nested deeper than " + std::to_string(kMaxCborDepth) + " levels");
  }
  [[noreturn]] void fail(const std::string& problem) const {
    throw FormatError(path_, file_.placeHere(cbor_), std::string(cbor_ ? "not valid CBOR: " : "not valid JSON: ") + problem);
  }
  // JSON text's reader refuses a string that is not UTF-8; CBOR's does not check its text
  // strings, which JSON text could then not write (a painting converted or saved again).
  void checkText(const std::string& text) const {
    if (cbor_ && !isUtf8(text)) fail("a text string that is not UTF-8");
  }

 private:
  static constexpr std::size_t kMaxCborDepth = 512;
  const std::string& path_;
  const ChunkedFile& file_;
  const bool cbor_;
};

// Builds the document from the parser's events, as nlohmann's own DOM parser does, except
// for the elements of the streamed arrays: each is built on its own and offered to the
// handler when it closes.
class StreamingBuilder final : public FileSax {
 public:
  StreamingBuilder(const std::string& path, const ChunkedFile& file, bool cbor, const std::vector<JsonKeyPath>& arrays,
                   const JsonElementHandler& onElement, Json& document)
      : FileSax(path, file, cbor), arrays_(arrays), onElement_(onElement), document_(document) {}

  void done() { document_ = std::move(root_); }

  bool null() override { return scalar(nullptr); }
  bool boolean(bool v) override { return scalar(v); }
  bool number_integer(number_integer_t v) override { return scalar(v); }
  bool number_unsigned(number_unsigned_t v) override { return scalar(v); }
  bool number_float(number_float_t v, const string_t&) override { return scalar(v); }
  bool string(string_t& v) override {
    checkText(v);
    return scalar(std::move(v));
  }
  bool binary(binary_t& v) override { return scalar(Json::binary(std::move(v))); }
  bool start_object(std::size_t) override { return open(Json::object()); }
  bool start_array(std::size_t) override { return open(Json::array()); }
  bool key(string_t& k) override {
    checkText(k);
    // JSON leaves a repeated key to the reader; nlohmann keeps the last, and a streamed
    // array would add up: neither is what the writer meant.
    if (frames_.back().value->contains(k)) fail("the key '" + k + "' appears twice in one object");
    frames_.back().key = std::move(k);
    return true;
  }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

 private:
  struct Frame {
    Json* value = nullptr;
    std::string key;                         // an object's member being read
    int streamed = -1;                       // which of arrays_ this array is; -1: none
    std::size_t elements = 0;                // a streamed array's elements so far
  };

  // Where a new value goes: the document, the element being built, or a new element.
  Json* place(Json&& value) {
    if (frames_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Frame& parent = frames_.back();
    if (parent.streamed >= 0 && elementDepth_ == 0) {
      element_ = std::move(value);
      return &element_;
    }
    Json& container = *parent.value;
    if (container.is_object()) {
      Json& member = container[parent.key];
      member = std::move(value);
      return &member;
    }
    container.push_back(std::move(value));
    return &container.back();
  }

  int streamedArrayHere() const {
    if (elementDepth_ > 0) return -1;
    for (std::size_t a = 0; a < arrays_.size(); ++a) {
      if (arrays_[a].size() != frames_.size()) continue;
      bool same = true;
      for (std::size_t d = 0; d < frames_.size() && same; ++d)
        same = frames_[d].value->is_object() && frames_[d].key == arrays_[a][d];
      if (same) return static_cast<int>(a);
    }
    return -1;
  }

  bool scalar(Json&& value) {
    const bool startsElement = !frames_.empty() && frames_.back().streamed >= 0 && elementDepth_ == 0;
    place(std::move(value));
    if (startsElement) offer();
    return true;
  }

  bool open(Json&& value) {
    opening(frames_.size());
    const int streamed = value.is_array() ? streamedArrayHere() : -1;
    const bool inElement = elementDepth_ > 0 || (!frames_.empty() && frames_.back().streamed >= 0);
    Frame frame;
    frame.value = place(std::move(value));
    frame.streamed = streamed;
    frames_.push_back(std::move(frame));
    if (inElement) ++elementDepth_;
    return true;
  }

  bool close() {
    frames_.pop_back();
    if (elementDepth_ > 0 && --elementDepth_ == 0) offer();
    return true;
  }

  // The element just completed, to the handler; back into its array if not taken.
  void offer() {
    Frame& array = frames_.back();
    const std::size_t index = array.elements++;
    if (!onElement_(static_cast<std::size_t>(array.streamed), index, element_, root_))
      array.value->push_back(std::move(element_));
    element_ = Json();
  }

  const std::vector<JsonKeyPath>& arrays_;
  const JsonElementHandler& onElement_;
  Json& document_;
  Json root_, element_;
  std::vector<Frame> frames_;
  std::size_t elementDepth_ = 0;  // depth inside the element being built (0: none)
};

// Reads events only until the top-level "format" member's value.
class FormatSniffer final : public FileSax {
 public:
  FormatSniffer(const std::string& path, const ChunkedFile& file, bool cbor, std::string& format)
      : FileSax(path, file, cbor), format_(format) {}
  void done() {}

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t& v) override {
    if (depth_ == 1 && atFormat_) {
      format_ = v;
      return false;  // found: read no further
    }
    return value();
  }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(true); }
  bool start_array(std::size_t) override { return open(false); }
  bool key(string_t& k) override {
    atFormat_ = depth_ == 1 && k == "format";
    return true;
  }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

 private:
  bool value() {
    // The document is not an object, or its format is not a string: stop.
    return !(depth_ == 0 || (depth_ == 1 && atFormat_));
  }
  bool open(bool object) {
    opening(static_cast<std::size_t>(depth_));
    if (depth_ == 0 && !object) return false;
    if (depth_ == 1 && atFormat_) return false;
    ++depth_;
    atFormat_ = false;
    return true;
  }
  bool close() {
    --depth_;
    atFormat_ = false;
    return depth_ > 0;
  }
  std::string& format_;
  int depth_ = 0;
  bool atFormat_ = false;
};

// Reads the file into the handler's events; CBOR too where allowCbor and it starts as one.
template <typename Handler, typename... Args>
void parseFile(const std::string& path, bool allowCbor, ChunkedFile& file, Args&&... args) {
  const bool cbor = allowCbor && file.startsAsCborMap();
  Handler handler(path, file, cbor, std::forward<Args>(args)...);
  Json::sax_parse(ChunkedFile::Iterator(&file), ChunkedFile::Iterator(), &handler,
                  cbor ? Json::input_format_t::cbor : Json::input_format_t::json);
  handler.done();
}

Json readStreamed(const std::string& path, const std::vector<JsonKeyPath>& arrays, const JsonElementHandler& onElement,
                  bool allowCbor, Interrupter* interrupter = nullptr) {
  const InterruptScope progress(interrupter, "reading");
  ChunkedFile file(path, interrupter ? &progress : nullptr);
  Json document;
  parseFile<StreamingBuilder>(path, allowCbor, file, arrays, onElement, document);
  return document;
}

}  // namespace

Json readJsonFileStreamed(const std::string& path, const std::vector<JsonKeyPath>& arrays,
                          const JsonElementHandler& onElement, Interrupter* interrupter) {
  return readStreamed(path, arrays, onElement, true, interrupter);
}

Json readJsonFile(const std::string& path) { return readStreamed(path, {}, {}, false); }

std::string jsonFileFormat(const std::string& path) {
  ChunkedFile file(path);
  std::string format;
  parseFile<FormatSniffer>(path, true, file, format);
  return format;
}

}  // namespace overcoat
