// JSON written as text as it is produced, laid out exactly as nlohmann's dump(2) (or, compact,
// dump()) lays out the same document, for the large and regular ones (index.json's entries
// and the cache file's records: a ship has a hundred thousand of each), where building the
// tree, dumping and destroying it cost more than the compile.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace weldc {

class JsonText {
 public:
  // Starts a document nested `depth` levels deep in one that dump(2) writes: its lines after
  // the first are indented for that depth.
  explicit JsonText(int depth = 0) : depth_(depth) {}
  // A document on one line, as dump() writes it: no spaces, no new lines.
  static JsonText compact() {
    JsonText out;
    out.compact_ = true;
    return out;
  }

  void begin_object() { open('{'); }
  void end_object() { close('}'); }
  void begin_array() { open('['); }
  void end_array() { close(']'); }
  // The next member's name, inside an object.
  void key(std::string_view name);

  void value(std::string_view text);
  void value(const char* text) { value(std::string_view(text)); }
  void value(double number);  // as dump() writes a double: 125.0, 0.017169, null for NaN
  void value(bool) = delete;   // not a number written as 1.0: boolean() says it is one
  void boolean(bool b);
  void count(std::uint64_t n);  // an unsigned integer, as dump() writes one: 712
  void null();
  // A value already written as dump() writes it, such as a tree's own dump().
  void dumped(std::string_view json);

  // Room for `bytes` of text, for a document whose size is about known: grown once.
  void reserve(size_t bytes) { text_.reserve(bytes); }

  // The text so far: the whole document once every container is closed.
  const std::string& text() const { return text_; }

 private:
  // Before a value: a comma and a new line in an array, nothing after a key.
  void before_value();
  // A comma if `comma`, then (unless compact) a new line and the depth's indentation.
  void separate(bool comma);
  void open(char bracket);
  void close(char bracket);

  std::string text_;
  int depth_;
  std::vector<char> empty_;  // per open container: nothing in it yet
  bool after_key_ = false;
  bool compact_ = false;
};

}  // namespace weldc
