#pragma once
/// A minimal JSON writer for the files anthroplan writes (result records, Cspace dumps): values appended in
/// order, commas and nesting handled, doubles with 17 significant digits (round-trip), non-finite as null.
/// Internal to lib/io.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace anthroplan {

class Json {
 public:
  Json& begin_object() { value_prefix(); out_ << '{'; first_.push_back(true); return *this; }
  Json& end_object() { out_ << '}'; first_.pop_back(); return *this; }
  Json& begin_array() { value_prefix(); out_ << '['; first_.push_back(true); return *this; }
  Json& end_array() { out_ << ']'; first_.pop_back(); return *this; }
  Json& key(const std::string& k) {
    comma();
    string_literal(k);
    out_ << ':';
    after_key_ = true;
    return *this;
  }
  Json& value(const std::string& s) { value_prefix(); string_literal(s); return *this; }
  Json& value(const char* s) { return value(std::string(s)); }
  Json& value(double v) {
    value_prefix();
    if (!std::isfinite(v)) { out_ << "null"; return *this; }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    out_ << buf;
    return *this;
  }
  Json& value(int64_t v) { value_prefix(); out_ << v; return *this; }
  Json& value(int v) { return value(static_cast<int64_t>(v)); }
  Json& value(uint64_t v) { value_prefix(); out_ << v; return *this; }
  Json& value(bool v) { value_prefix(); out_ << (v ? "true" : "false"); return *this; }
  Json& null() { value_prefix(); out_ << "null"; return *this; }
  std::string str() const { return out_.str(); }

 private:
  void comma() {
    if (!first_.empty()) {
      if (!first_.back()) out_ << ',';
      first_.back() = false;
    }
  }
  void value_prefix() {
    if (after_key_) after_key_ = false;
    else comma();
  }
  void string_literal(const std::string& s) {
    out_ << '"';
    for (unsigned char c : s) {
      if (c == '"' || c == '\\') out_ << '\\' << c;
      else if (c < 0x20) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", c); out_ << b; }
      else out_ << c;
    }
    out_ << '"';
  }
  std::ostringstream out_;
  std::vector<bool> first_;
  bool after_key_ = false;
};

}  // namespace anthroplan
