#include "scene/yaml_reader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <yaml-cpp/eventhandler.h>
#include <sstream>
#include <map>

#include "core/error.h"
#include "geometry/shape.h"

namespace anthroplan::yaml {

File::File(std::string path) : path_(std::move(path)) {
  std::ifstream in(path_, std::ios::binary);
  if (!std::filesystem::is_regular_file(path_) || !in) throw InputError(path_, 0, "cannot open file (missing or not a file)");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  reject_nul_bytes(path_, text, "YAML text");
  std::vector<YAML::Node> documents;
  try {
    check_events(text);
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw InputError(path_, e.mark.line >= 0 ? e.mark.line + 1 : 0, "malformed YAML: " + e.msg);
  }
  std::vector<YAML::Node> given;
  for (const YAML::Node& d : documents)
    if (d.IsDefined() && !d.IsNull()) given.push_back(d);
  if (given.empty()) throw InputError(path_, 0, "empty YAML document");
  root_ = given.front();
}

namespace {

/// Walks a YAML text's parse events before it is loaded: a second document (whose content would be ignored,
/// and what it says lost without a word), a key given twice in any map (yaml-cpp keeps the first, Python
/// the last: the same file would say two things), and text after a document that yaml-cpp's loader would
/// read as empty documents without end (a stray comma after a closing bracket: yaml-cpp 0.7, issue 1040).
class EventCheck : public YAML::EventHandler {
 public:
  explicit EventCheck(const std::string& path) : path_(path) {}
  int documents = 0;      // with content
  bool content = false;   // in the current document
  YAML::Mark start;       // the current document's start

  void OnDocumentStart(const YAML::Mark& mark) override {
    content = false;
    start = mark;
    frames_.clear();
  }
  void OnDocumentEnd() override {
    if (content && ++documents > 1)
      throw InputError(path_, first_line_ + 1, "a second YAML document (or text after the first): expected one");
  }
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override {
    if (!frames_.empty()) node(mark, nullptr);  // a null document ("---" with nothing after it) is empty
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string& value) override {
    node(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark, nullptr);
    frames_.push_back({false, true, {}});
  }
  void OnSequenceEnd() override { frames_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark, nullptr);
    frames_.push_back({true, true, {}});
  }
  void OnMapEnd() override { frames_.pop_back(); }

 private:
  struct Frame {
    bool map;
    bool key_next;                      // in a map: the next node is a key
    std::map<std::string, int> keys;    // scalar keys seen, with their lines
  };
  /// A node starts: in a map, a key or a value in turn; a scalar key seen before is an error.
  void node(const YAML::Mark& mark, const std::string* scalar) {
    if (!content) first_line_ = mark.line;
    content = true;
    if (frames_.empty() || !frames_.back().map) return;
    Frame& f = frames_.back();
    if (f.key_next && scalar) {
      const auto [it, fresh] = f.keys.emplace(*scalar, mark.line + 1);
      if (!fresh)
        throw InputError(path_, mark.line + 1, "duplicate key '" + scalar->substr(0, 60) + "' (the first at line " +
                                                   std::to_string(it->second) + ")");
    }
    f.key_next = !f.key_next;
  }
  const std::string& path_;
  std::vector<Frame> frames_;
  int first_line_ = 0;
};

}  // namespace

void File::check_events(const std::string& text) const {
  std::istringstream in(text);
  YAML::Parser parser(in);
  EventCheck check(path_);
  int empty_in_a_row = 0;
  while (parser.HandleNextDocument(check)) {
    // An empty document that starts where the one before did: the parser makes no progress.
    empty_in_a_row = check.content ? 0 : empty_in_a_row + 1;
    if (empty_in_a_row > 8)
      throw InputError(path_, check.start.line + 1, "malformed YAML: text after the end of the document (a stray "
                                                    "',' or ']' after its last bracket?)");
  }
}

void File::fail(const YAML::Node& at, const std::string& what) const { throw InputError(path_, line(at), what); }

void File::expect_map(const YAML::Node& n, std::initializer_list<const char*> allowed, const std::string& where) const {
  if (!n.IsMap()) fail(n, where + ": expected a map");
  std::set<std::string> seen;
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    if (!seen.insert(key).second) fail(kv.first, "duplicate key '" + key + "' in " + where);
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      fail(kv.first, "unknown key '" + key + "' in " + where + "; expected one of: " + list);
    }
  }
}

void File::expect_sequence(const YAML::Node& n, const std::string& where) const {
  if (!n.IsSequence()) fail(n, where + ": expected a list");
}

YAML::Node File::required(const YAML::Node& parent, const char* key, const std::string& where) const {
  const YAML::Node n = parent[key];
  if (!n.IsDefined()) fail(parent, where + ": missing key '" + key + "'");
  return n;
}

double File::number(const YAML::Node& n, const std::string& what) const {
  if (!n.IsScalar()) fail(n, what + ": expected a number");
  const std::string s = n.Scalar();
  // A quoted scalar is a string ("1.5" in JSON), and strtod's other spellings (hex, "inf") are not YAML's or
  // JSON's numbers.
  if (n.Tag() == "!") fail(n, what + ": '" + s + "' is a quoted string, expected a number");
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end == s.c_str() || *end != '\0' || s.find_first_not_of("0123456789+-.eE") != std::string::npos) {
    // YAML spellings of special values
    if (s == ".nan" || s == ".NaN" || s == ".NAN" || s == ".inf" || s == "-.inf" || s == ".Inf" || s == "-.Inf")
      fail(n, what + ": non-finite value '" + s + "'");
    fail(n, what + ": '" + s + "' is not a number");
  }
  if (!std::isfinite(v)) fail(n, what + ": non-finite value '" + s + "'");
  return v;
}

std::string File::string(const YAML::Node& n, const std::string& what) const {
  if (!n.IsScalar()) fail(n, what + ": expected a string");
  // An escaped NUL ("\u0000") would cut a path or a name short where it is used.
  if (n.Scalar().find('\0') != std::string::npos) fail(n, what + ": a NUL character in a string");
  return n.Scalar();
}

bool File::boolean(const YAML::Node& n, const std::string& what) const {
  if (n.IsScalar()) {
    const std::string s = n.Scalar();
    if (s == "true" || s == "True" || s == "1") return true;
    if (s == "false" || s == "False" || s == "0") return false;
  }
  fail(n, what + ": expected true or false");
}

std::vector<double> File::numbers(const YAML::Node& n, const std::string& what, int count) const {
  if (!n.IsSequence()) fail(n, what + ": expected a list of numbers");
  std::vector<double> v;
  for (const auto& x : n) v.push_back(number(x, what));
  if (count >= 0 && static_cast<int>(v.size()) != count)
    fail(n, what + ": expected " + std::to_string(count) + " numbers, got " + std::to_string(v.size()));
  return v;
}

std::vector<std::string> File::strings(const YAML::Node& n, const std::string& what) const {
  if (!n.IsSequence()) fail(n, what + ": expected a list of strings");
  std::vector<std::string> v;
  for (const auto& x : n) v.push_back(string(x, what));
  return v;
}

Vec3 File::vec3(const YAML::Node& n, const std::string& what) const {
  if (n.IsMap()) {
    expect_map(n, {"x", "y", "z"}, what);
    return Vec3(number(required(n, "x", what), what + ".x"), number(required(n, "y", what), what + ".y"),
                number(required(n, "z", what), what + ".z"));
  }
  const auto v = numbers(n, what, 3);
  return Vec3(v[0], v[1], v[2]);
}

Pose File::pose(const YAML::Node& n, const std::string& what) const {
  expect_map(n, {"position", "orientation"}, what);
  Pose X = Pose::Identity();
  if (n["position"]) {
    X.translation() = vec3(n["position"], what + " position");
    if (!(X.translation().cwiseAbs().maxCoeff() <= kMaxLength_m))
      fail(n["position"], what + " position: a coordinate beyond 1e4 m");
  }
  if (const YAML::Node o = n["orientation"]) {
    Eigen::Vector4d q;
    if (o.IsMap()) {
      expect_map(o, {"x", "y", "z", "w"}, what + " orientation");
      q = Eigen::Vector4d(number(required(o, "x", what), "x"), number(required(o, "y", what), "y"),
                          number(required(o, "z", what), "z"), number(required(o, "w", what), "w"));
    } else {
      const auto v = numbers(o, what + " orientation (quaternion x y z w)", 4);
      q = Eigen::Vector4d(v[0], v[1], v[2], v[3]);
    }
    if (q.norm() < 1e-9) fail(o, what + " orientation: zero quaternion");
    q.normalize();
    X.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).toRotationMatrix();
  }
  return X;
}

std::string File::relative_path(const YAML::Node& n, const std::string& what) const {
  const std::string p = string(n, what);
  if (p.empty()) fail(n, what + ": empty path");
  const std::filesystem::path fp(p);
  if (fp.is_absolute()) return p;
  return (std::filesystem::path(path_).parent_path() / fp).lexically_normal().string();
}

}  // namespace anthroplan::yaml
