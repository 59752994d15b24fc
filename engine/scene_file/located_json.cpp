#include "scene_file/located_json.hpp"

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
    frames_.push_back({object, path_, false, 0, {}});
    done();
    return true;
  }
  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    const size_t start = tokenStart();
    std::string path = childPath(f.path, k);
    if (f.node->contains(k)) {
      TextPosition p = out_.positionOf(start);
      throw SceneFileError(out_.file_, p.line, p.column, path, "duplicate key '" + k + "'");
    }
    out_.keys_[path] = start;
    f.key = k;
    done();
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) {
    json* array = place(json::array(), tokenStart());
    frames_.push_back({array, path_, true, 0, {}});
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
    std::string path;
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

  json* place(json value, size_t start) {
    if (frames_.empty()) {
      path_.clear();
      out_.values_[path_] = start;
      out_.root_ = std::move(value);
      return &out_.root_;
    }
    Frame& f = frames_.back();
    path_ = f.array ? childPath(f.path, f.index++) : childPath(f.path, f.key);
    out_.values_[path_] = start;
    if (f.array) {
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
  std::vector<Frame> frames_;
  std::string path_;
};

LocatedJson LocatedJson::parse(const std::string& text, const std::string& file) {
  LocatedJson out;
  out.file_ = file;
  out.text_ = text;
  size_t consumed = 0;
  LocatingSax sax(out, consumed);
  CountingIterator first{out.text_.data(), &consumed}, last{out.text_.data() + out.text_.size(), &consumed};
  json::sax_parse(first, last, &sax, nlohmann::detail::input_format_t::json, true, false);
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

TextPosition LocatedJson::valueAt(const std::string& path) const {
  auto it = values_.find(path);
  return positionOf(it == values_.end() ? 0 : it->second);
}

TextPosition LocatedJson::keyAt(const std::string& path) const {
  auto it = keys_.find(path);
  return it == keys_.end() ? valueAt(path) : positionOf(it->second);
}

}  // namespace motorka::scenefile
