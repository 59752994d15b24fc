#include "scene_file/located_json.hpp"

#include "scene_file/json_depth.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <iterator>
#include <vector>

namespace motorka::scenefile {
namespace {

using json = nlohmann::json;

// Counts the characters the parser has read, so that each SAX event knows how far it got.
struct CountingIterator {
  using iterator_category = std::forward_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  const char* p = nullptr;
  size_t* consumed = nullptr;
  reference operator*() const { return *p; }
  CountingIterator& operator++() {
    ++p;
    ++*consumed;
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator before = *this;
    ++*this;
    return before;
  }
  bool operator==(const CountingIterator& o) const { return p == o.p; }
};

bool isIdentifier(const std::string& key) {
  if (key.empty() || std::isdigit(static_cast<unsigned char>(key[0]))) return false;
  return std::all_of(key.begin(), key.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

}  // namespace

std::string childPath(const std::string& parent, const std::string& key) {
  if (isIdentifier(key)) return parent.empty() ? key : parent + "." + key;
  return parent + "[" + json(key).dump() + "]";
}

std::string childPath(const std::string& parent, size_t index) { return parent + "[" + std::to_string(index) + "]"; }

// Builds the DOM (as nlohmann's own SAX DOM parser does) and records where each value and key began.
class LocatingSax {
 public:
  LocatingSax(LocatedJson& out, const size_t& consumed) : out_(out), consumed_(consumed) {}

  bool null() { return scalar(nullptr); }
  bool boolean(bool v) { return scalar(v); }
  bool number_integer(json::number_integer_t v) { return number(v); }
  bool number_unsigned(json::number_unsigned_t v) { return number(v); }
  bool number_float(json::number_float_t v, const json::string_t&) { return number(v); }
  bool string(json::string_t& v) { return scalar(v); }
  bool binary(json::binary_t& v) { return scalar(json::binary(v)); }
  bool start_object(std::size_t) {
    json* object = place(json::object(), tokenStart());
    frames_.push_back({object, path_, hash_, false, 0, {}});
    done();
    return true;
  }
  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    const size_t start = tokenStart();
    if (f.node->contains(k)) {
      TextPosition p = out_.positionOf(start);
      std::string path = childPath(f.path, k);
      throw SceneFileError(out_.file_, p.line, p.column, path, "duplicate key '" + k + "'");
    }
    out_.keys_.push_back({childHash(f, k), at(start)});
    f.key = k;
    done();
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) {
    json* array = place(json::array(), tokenStart());
    frames_.push_back({array, path_, hash_, true, 0, {}});
    done();
    return true;
  }
  bool end_array() { return close(); }
  bool parse_error(std::size_t position, const std::string& lastToken, const nlohmann::detail::exception& e) {
    size_t offset = std::min(position > 0 ? position - 1 : 0, out_.text_.size());
    // The word the parser stumbled on, without the separators it read before it.
    std::string word = lastToken.substr(std::min(lastToken.size(), lastToken.find_last_of(" \t\r\n,:[{") + 1));
    std::string message = e.what();
    if (e.id == 406) {
      offset = position >= lastToken.size() ? position - lastToken.size() : 0;
      message = "not a finite number (" + lastToken + " does not fit a double)";
    } else if (!word.empty() && (word[0] == 'N' || word[0] == 'I' || word[0] == 'i' || word.rfind("-I", 0) == 0)) {
      message = "not a finite number: JSON has no NaN or Infinity (an infinite far plane is written \"infinite\")";
    } else if (size_t c = message.find("column "); c != std::string::npos && message.find(": ", c) != std::string::npos) {
      message = message.substr(message.find(": ", c) + 2);
    }
    TextPosition p = out_.positionOf(offset);
    std::string path = frames_.empty() ? "" : frames_.back().path;
    if (!frames_.empty() && !frames_.back().array && !frames_.back().key.empty()) path = childPath(path, frames_.back().key);
    throw SceneFileError(out_.file_, p.line, p.column, path, message);
  }

 private:
  struct Frame {
    json* node;
    std::string path;  // only containers have their path spelled out: it is what errors name
    uint64_t hash;     // pathHash(path)
    bool array;
    size_t index;
    std::string key;
  };

  // The first character of the token just read: the parser has read past everything before it,
  // and between two tokens there is only white space, ':' and ','.
  size_t tokenStart() const {
    size_t i = lastEnd_;
    const std::string& t = out_.text_;
    while (i < t.size() && (std::isspace(static_cast<unsigned char>(t[i])) || t[i] == ':' || t[i] == ',')) ++i;
    return i;
  }
  void done() { lastEnd_ = consumed_; }

  // The line and column of `offset`, counted on from the last one asked for: tokens begin in
  // the order they are read, so the whole text is counted once.
  TextPosition at(size_t offset) {
    const std::string& t = out_.text_;
    for (offset = std::min(offset, t.size()); counted_ < offset; ++counted_) {
      if (t[counted_] == '\n') {
        ++position_.line;
        position_.column = 1;
      } else if ((static_cast<unsigned char>(t[counted_]) & 0xC0) != 0x80) {
        ++position_.column;  // columns count characters, not UTF-8 continuation bytes
      }
    }
    return position_;
  }

  // The hash of the path of `f`'s next child (childPath's spelling, hashed on from f's).
  static uint64_t childHash(const Frame& f, const std::string& key) {
    if (!isIdentifier(key)) return extendPathHash(f.hash, "[" + json(key).dump() + "]");
    return extendPathHash(f.path.empty() ? f.hash : extendPathHash(f.hash, "."), key);
  }
  static uint64_t childHash(const Frame& f, size_t index) { return extendPathHash(f.hash, "[" + std::to_string(index) + "]"); }

  json* place(json value, size_t start) {
    const bool container = value.is_structured();
    if (frames_.empty()) {
      path_.clear();
      hash_ = pathHash("");
      out_.values_.push_back({hash_, at(start)});
      out_.root_ = std::move(value);
      return &out_.root_;
    }
    Frame& f = frames_.back();
    hash_ = f.array ? childHash(f, f.index) : childHash(f, f.key);
    if (container) path_ = f.array ? childPath(f.path, f.index) : childPath(f.path, f.key);
    out_.values_.push_back({hash_, at(start)});
    if (f.array) {
      ++f.index;
      f.node->push_back(std::move(value));
      return &f.node->back();
    }
    json& slot = (*f.node)[f.key];
    slot = std::move(value);
    f.key.clear();
    return &slot;
  }

  template <class T>
  bool scalar(T&& v) {
    place(json(std::forward<T>(v)), tokenStart());
    done();
    return true;
  }
  // A number is the one token the parser reads one character past (and puts back).
  template <class T>
  bool number(T v) {
    size_t start = tokenStart(), end = start;
    const std::string& t = out_.text_;
    while (end < t.size() && (std::isdigit(static_cast<unsigned char>(t[end])) || std::strchr("+-.eE", t[end]))) ++end;
    place(json(v), start);
    lastEnd_ = end;
    return true;
  }
  bool close() {
    frames_.pop_back();
    done();
    return true;
  }

  LocatedJson& out_;
  const size_t& consumed_;
  size_t lastEnd_ = 0;
  size_t counted_ = 0;
  TextPosition position_;
  std::vector<Frame> frames_;
  std::string path_;  // the last container placed, and its hash
  uint64_t hash_ = 0;
};

LocatedJson LocatedJson::parse(const std::string& text, const std::string& file) {
  if (const auto deep = findDepthExcess(text)) {
    throw SceneFileError(file, deep->line, deep->column, "",
                         "arrays and objects nested deeper than " + std::to_string(kMaxJsonDepth) + " levels (the most motorka reads)");
  }
  LocatedJson out;
  out.file_ = file;
  out.text_ = text;
  size_t consumed = 0;
  LocatingSax sax(out, consumed);
  CountingIterator first{out.text_.data(), &consumed}, last{out.text_.data() + out.text_.size(), &consumed};
  json::sax_parse(first, last, &sax, nlohmann::detail::input_format_t::json, true, false);
  auto byHash = [](const Located& a, const Located& b) { return a.hash < b.hash; };
  std::sort(out.values_.begin(), out.values_.end(), byHash);
  std::sort(out.keys_.begin(), out.keys_.end(), byHash);
  return out;
}

TextPosition LocatedJson::positionOf(size_t offset) const {
  TextPosition p;
  offset = std::min(offset, text_.size());
  for (size_t i = 0; i < offset; ++i) {
    if (text_[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) {
      ++p.column;  // columns count characters, not UTF-8 continuation bytes
    }
  }
  return p;
}

const TextPosition* LocatedJson::lookUp(const std::vector<Located>& list, const std::string& path) {
  const uint64_t h = pathHash(path);
  auto it = std::lower_bound(list.begin(), list.end(), h, [](const Located& a, uint64_t b) { return a.hash < b; });
  return it != list.end() && it->hash == h ? &it->at : nullptr;
}

TextPosition LocatedJson::valueAt(const std::string& path) const {
  const TextPosition* p = lookUp(values_, path);
  return p ? *p : TextPosition{};
}

TextPosition LocatedJson::keyAt(const std::string& path) const {
  const TextPosition* p = lookUp(keys_, path);
  return p ? *p : valueAt(path);
}

uint64_t extendPathHash(uint64_t hash, std::string_view more) {
  for (unsigned char c : more) hash = (hash ^ c) * 0x100000001b3ull;  // FNV-1a, which hashes on from a prefix's hash
  return hash;
}

uint64_t pathHash(std::string_view path) { return extendPathHash(0xcbf29ce484222325ull, path); }

}  // namespace motorka::scenefile
