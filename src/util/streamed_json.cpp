#include "util/streamed_json.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <iterator>
#include <memory>

#include "util/error.h"

namespace overcoat {
namespace {

using Json = nlohmann::json;

// The file, read a chunk at a time, as the input iterator nlohmann's parser takes. It keeps
// count of lines and columns only for the chunks it has passed, and spells the place of the
// character it is at on demand.
class ChunkedFile {
 public:
  explicit ChunkedFile(const std::string& path) : path_(path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw IoError(path, "", "is a directory, not a file");
    // A device or a pipe (/dev/zero, /dev/stdin) would be read forever: only regular files.
    const auto status = std::filesystem::status(path, ec);
    if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
      throw IoError(path, "", "is not a regular file (a device, pipe or socket)");
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) throw IoError(path, "", "cannot be opened (missing or unreadable)");
    buffer_ = std::make_unique<char[]>(kChunkBytes);
    refill();
  }
  ~ChunkedFile() { ::close(fd_); }
  ChunkedFile(const ChunkedFile&) = delete;
  ChunkedFile& operator=(const ChunkedFile&) = delete;

  bool atEnd() const { return at_ == size_; }
  char current() const { return buffer_[at_]; }
  void advance() {
    if (++at_ == size_) refill();
  }
  // "line L, column C" of the byte at `offset` from the file's start, if it is in the chunk
  // at hand (else the chunk's start).
  std::string placeOf(std::size_t offset) const {
    const std::size_t at = offset > chunkStart_ ? std::min(offset - chunkStart_, size_) : 0;
    std::size_t line = linesBefore_, column = columnBefore_;
    for (std::size_t i = 0; i < at; ++i) {
      if (buffer_[i] == '\n') ++line, column = 0;
      else ++column;
    }
    return "line " + std::to_string(line + 1) + ", column " + std::to_string(column + 1);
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
  void refill() {
    for (std::size_t i = 0; i < size_; ++i) {
      if (buffer_[i] == '\n') ++linesBefore_, columnBefore_ = 0;
      else ++columnBefore_;
    }
    chunkStart_ += size_;
    at_ = size_ = 0;
    for (;;) {
      const ssize_t n = ::read(fd_, buffer_.get(), kChunkBytes);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) throw IoError(path_, "", "cannot be read");
      size_ = static_cast<std::size_t>(n);
      return;
    }
  }
  std::string path_;
  int fd_ = -1;
  std::unique_ptr<char[]> buffer_;
  std::size_t at_ = 0, size_ = 0;
  std::size_t chunkStart_ = 0;  // offset of the chunk at hand in the file
  std::size_t linesBefore_ = 0, columnBefore_ = 0;
};

// The parser's error as FormatError. Its text loses the "[json.exception.parse_error.101] "
// prefix; a number beyond double's range (fuzz finding: "1e999"), which nlohmann reports
// with no place, gets the place where it starts.
[[noreturn]] void throwParseError(const std::string& path, const ChunkedFile& file, std::size_t endOffset,
                                  const std::string& token, const nlohmann::detail::exception& e) {
  if (e.id == 406) {
    const std::size_t start = endOffset > token.size() ? endOffset - token.size() : 0;
    throw FormatError(path, file.placeOf(start),
                      "not valid JSON: the number " + token + " is beyond double precision's range");
  }
  const std::string message = e.what();
  const auto at = message.find("] ");
  throw FormatError(path, "", "not valid JSON: " + (at == std::string::npos ? message : message.substr(at + 2)));
}

// Builds the document from the parser's events, as nlohmann's own DOM parser does, except
// for the elements of the streamed arrays: each is built on its own and offered to the
// handler when it closes.
class StreamingBuilder final : public nlohmann::json_sax<Json> {
 public:
  StreamingBuilder(const std::string& path, const ChunkedFile& file, const std::vector<JsonKeyPath>& arrays,
                   const JsonElementHandler& onElement)
      : path_(path), file_(file), arrays_(arrays), onElement_(onElement) {}

  Json& document() { return root_; }

  bool null() override { return scalar(nullptr); }
  bool boolean(bool v) override { return scalar(v); }
  bool number_integer(number_integer_t v) override { return scalar(v); }
  bool number_unsigned(number_unsigned_t v) override { return scalar(v); }
  bool number_float(number_float_t v, const string_t&) override { return scalar(v); }
  bool string(string_t& v) override { return scalar(std::move(v)); }
  bool binary(binary_t& v) override { return scalar(Json::binary(std::move(v))); }
  bool start_object(std::size_t) override { return open(Json::object()); }
  bool start_array(std::size_t) override { return open(Json::array()); }
  bool key(string_t& k) override {
    frames_.back().key = std::move(k);
    return true;
  }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t offset, const std::string& token, const nlohmann::detail::exception& e) override {
    throwParseError(path_, file_, offset, token, e);
  }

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

  const std::string& path_;
  const ChunkedFile& file_;
  const std::vector<JsonKeyPath>& arrays_;
  const JsonElementHandler& onElement_;
  Json root_, element_;
  std::vector<Frame> frames_;
  std::size_t elementDepth_ = 0;  // depth inside the element being built (0: none)
};

// Reads events only until the top-level "format" member's value.
class FormatSniffer final : public nlohmann::json_sax<Json> {
 public:
  FormatSniffer(const std::string& path, const ChunkedFile& file) : path_(path), file_(file) {}
  std::string format;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t& v) override {
    if (depth_ == 1 && atFormat_) {
      format = v;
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
  bool parse_error(std::size_t offset, const std::string& token, const nlohmann::detail::exception& e) override {
    throwParseError(path_, file_, offset, token, e);
  }

 private:
  bool value() {
    // The document is not an object, or its format is not a string: stop.
    return !(depth_ == 0 || (depth_ == 1 && atFormat_));
  }
  bool open(bool object) {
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
  const std::string& path_;
  const ChunkedFile& file_;
  int depth_ = 0;
  bool atFormat_ = false;
};

}  // namespace

Json readJsonFileStreamed(const std::string& path, const std::vector<JsonKeyPath>& arrays,
                          const JsonElementHandler& onElement) {
  ChunkedFile file(path);
  StreamingBuilder builder(path, file, arrays, onElement);
  Json::sax_parse(ChunkedFile::Iterator(&file), ChunkedFile::Iterator(), &builder);
  return std::move(builder.document());
}

std::string jsonFileFormat(const std::string& path) {
  ChunkedFile file(path);
  FormatSniffer sniffer(path, file);
  Json::sax_parse(ChunkedFile::Iterator(&file), ChunkedFile::Iterator(), &sniffer);
  return sniffer.format;
}

}  // namespace overcoat
