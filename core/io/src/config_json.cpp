// JSON configuration text through nlohmann's SAX parser, with positions: the lexer reads the
// text through PositionIterator, so a key event knows where its key ends.
#include "config_json.h"

#include <cstddef>
#include <iterator>
#include <vector>

#include "gaitscope/io/config.h"
#include "gaitscope/params/keys.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace gaitscope::io::config {
namespace {

using Json = nlohmann::ordered_json;

/// A configuration is two levels deep; anything past this is not one (and deep nesting
/// would make later recursive dumps of the value overflow the stack).
constexpr std::size_t kMaxDepth = 64;

/// Iterates over the text and remembers how far the lexer has read.
class PositionIterator {
public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  PositionIterator(const char* at, const char** furthest) : at_(at), furthest_(furthest) {}
  reference operator*() const { return *at_; }
  PositionIterator& operator++() {
    ++at_;
    if (at_ > *furthest_)
      *furthest_ = at_;
    return *this;
  }
  PositionIterator operator++(int) {
    PositionIterator before = *this;
    ++*this;
    return before;
  }
  bool operator==(const PositionIterator& other) const { return at_ == other.at_; }

private:
  const char* at_;
  const char** furthest_;
};

/// "line 3, column 5" (1-based, bytes), or "column 5" for a one-line text.
std::string describePosition(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const std::size_t lineStart = text.rfind('\n', offset == 0 ? 0 : offset - 1);
  const std::size_t column = offset - (lineStart == std::string_view::npos ? 0 : lineStart + 1) + 1;
  if (text.find('\n') == std::string_view::npos)
    return "column " + std::to_string(column);
  std::size_t line = 1;
  for (std::size_t i = 0; i < offset; ++i)
    line += text[i] == '\n' ? 1 : 0;
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

/// Thrown by the handler to stop the parse with a message of ours.
struct Refusal {
  std::string message;
};

/// Builds the document (like nlohmann's own DOM parser) and checks each object's keys.
class DocumentBuilder {
public:
  DocumentBuilder(std::string_view text, const char** furthest, const std::string& basePath)
      : text_(text), furthest_(furthest), basePath_(basePath) {}

  JsonDocument document;
  /// Set when the parser reported a syntax error (its own text, from "at line").
  std::optional<std::string> syntaxError;
  /// Set when a number does not fit in a double.
  std::optional<std::string> overflow;

  bool null() { return store(nullptr); }
  bool boolean(bool value) { return store(value); }
  bool number_integer(std::int64_t value) { return store(value); }
  bool number_unsigned(std::uint64_t value) { return store(value); }
  bool number_float(double value, const std::string& text) {
    if (text.find_first_of(".eE") == std::string::npos)
      document.hugeIntegers[currentPath()] = text;
    return store(value);
  }
  bool string(std::string& value) { return store(value); }
  bool binary(Json::binary_t& value) { return store(value); }

  bool start_object(std::size_t) { return open(Json::object()); }
  bool start_array(std::size_t) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(std::string& name) {
    Frame& frame = frames_.back();
    // The lexer has just read the key's closing quote; its opening quote is the last
    // unescaped one before it.
    const std::size_t closing = static_cast<std::size_t>(*furthest_ - text_.data()) - 1;
    const std::size_t opening = openingQuote(closing);
    const auto [seen, inserted] = frame.keys.emplace(name, opening);
    frame.currentKey = name;
    if (!inserted)
      throw Refusal{"duplicate key \"" + currentPath() + "\" at " +
                    describePosition(text_, opening) + " (first at " +
                    describePosition(text_, seen->second) + "); each key may appear once"};
    slot_ = &(*frame.value)[name];
    return true;
  }

  bool parse_error(std::size_t position, const std::string& token,
                   const nlohmann::detail::exception& error) {
    if (error.id == 406) { // number overflow
      const std::string path = currentPath();
      overflow = "key \"" + path + "\" = " + token;
      if (basePath_.empty()) { // a file: where; a --set shows its whole text already
        const std::size_t start = position >= token.size() ? position - token.size() : 0;
        *overflow += " at " + describePosition(text_, start);
      }
      *overflow += " is too large for a number (a double holds at most about ±1.8e308)";
      if (const ConfigKey* key = findConfigKey(path))
        *overflow += "; allowed: " + describeAllowed(*key);
      return false;
    }
    std::string detail = error.what();
    if (const auto at = detail.find("at line"); at != std::string::npos)
      detail = detail.substr(at);
    syntaxError = detail;
    return false;
  }

private:
  struct Frame {
    Json* value = nullptr;
    std::string name;                        ///< this container's path segment
    std::string currentKey;                  ///< objects: the key being filled
    std::size_t index = 0;                   ///< arrays: the index being filled
    std::map<std::string, std::size_t> keys; ///< objects: key -> offset of its opening quote
  };

  std::size_t openingQuote(std::size_t closing) const {
    for (std::size_t i = closing; i-- > 0;) {
      if (text_[i] != '"')
        continue;
      std::size_t backslashes = 0;
      while (backslashes < i && text_[i - 1 - backslashes] == '\\')
        ++backslashes;
      if (backslashes % 2 == 0)
        return i;
    }
    return 0;
  }

  /// The dotted path of the value being filled: "lean.c1", "body", "x[2]".
  std::string currentPath() const {
    std::string path = basePath_;
    const auto append = [&](const std::string& segment) {
      if (!segment.empty())
        path += (path.empty() || segment.front() == '[' ? "" : ".") + segment;
    };
    for (const Frame& frame : frames_)
      append(frame.name);
    if (!frames_.empty()) {
      const Frame& top = frames_.back();
      append(top.value->is_array() ? "[" + std::to_string(top.index) + "]" : top.currentKey);
    }
    return path;
  }

  /// Where the next value goes: the root, the next array element or the current key.
  Json* place(Json value) {
    if (frames_.empty()) {
      document.value = std::move(value);
      return &document.value;
    }
    Frame& top = frames_.back();
    if (top.value->is_array()) {
      top.value->push_back(std::move(value));
      ++top.index;
      return &top.value->back();
    }
    *slot_ = std::move(value);
    return slot_;
  }

  bool store(Json value) {
    place(std::move(value));
    return true;
  }

  bool open(Json container) {
    if (frames_.size() >= kMaxDepth)
      throw Refusal{"the JSON is nested more than " + std::to_string(kMaxDepth) +
                    " levels deep; allowed: an object of keys, with the groups (\"lean\", "
                    "\"body\") one level down"};
    std::string name;
    if (!frames_.empty()) {
      const Frame& top = frames_.back();
      name = top.value->is_array() ? "[" + std::to_string(top.index) + "]" : top.currentKey;
    }
    Json* value = place(std::move(container));
    Frame frame;
    frame.value = value;
    frame.name = std::move(name);
    frames_.push_back(std::move(frame));
    return true;
  }

  bool close() {
    frames_.pop_back();
    return true;
  }

  std::string_view text_;
  const char** furthest_;
  std::string basePath_;
  std::vector<Frame> frames_;
  Json* slot_ = nullptr;
};

/// The document, or why the text is not JSON (nlohmann's text from "at line").
struct ParseResult {
  std::optional<JsonDocument> document;
  std::string syntaxError;
};

/// Runs the parser. Duplicate keys, overflowing numbers and deep nesting throw UsageError.
ParseResult parse(std::string_view text, const std::string& source, const std::string& basePath) {
  const char* furthest = text.data();
  DocumentBuilder builder(text, &furthest, basePath);
  const PositionIterator begin(text.data(), &furthest), end(text.data() + text.size(), &furthest);
  bool parsed = false;
  try {
    parsed = Json::sax_parse(begin, end, &builder);
  } catch (const Refusal& refusal) {
    throw UsageError(source + ": " + refusal.message);
  }
  if (parsed)
    return {std::move(builder.document), {}};
  if (builder.overflow)
    throw UsageError(source + ": " + *builder.overflow);
  return {std::nullopt, builder.syntaxError.value_or("(unreadable)")};
}

} // namespace

JsonDocument parseJson(std::string_view text, const std::string& source,
                       const std::string& basePath) {
  ParseResult result = parse(text, source, basePath);
  if (!result.document)
    throw UsageError(source + ": malformed JSON " + result.syntaxError);
  return std::move(*result.document);
}

std::optional<JsonDocument> parseJsonValue(std::string_view text, const std::string& source,
                                           const std::string& basePath) {
  return parse(text, source, basePath).document;
}

} // namespace gaitscope::io::config
