#include "model/urdf_loader.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <functional>
#include <algorithm>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "core/error.h"
#include "geometry/mesh_io.h"

namespace anthroplan {

namespace fs = std::filesystem;

namespace {

/// Line numbers and document order of the URDF's elements, and validation urdfdom does not do (it accepts
/// NaN and negative sizes, and reports errors without a line).
struct UrdfDocument {
  std::map<std::string, int> joint_line, link_line;
  std::map<std::string, int> joint_order;  // document position
  struct JointLinks { std::string name, parent, child; int line; };
  std::vector<JointLinks> joint_links;
  std::vector<std::string> notes;  // warnings, "file:line: ..."
};

/// The elements of a URDF <joint>, and the attributes of those urdfdom reads: anything else is a typo that
/// urdfdom would pass over in silence (a misspelt `lower` is a limit of 0).
const std::set<std::string> kJointElements = {"origin", "parent", "child", "axis", "limit", "mimic", "dynamics",
                                              "calibration", "safety_controller"};
const std::map<std::string, std::vector<const char*>> kJointElementAttributes = {
    {"origin", {"xyz", "rpy"}},
    {"parent", {"link"}},
    {"child", {"link"}},
    {"axis", {"xyz"}},
    {"limit", {"lower", "upper", "effort", "velocity"}},
    {"mimic", {"joint", "multiplier", "offset"}},
    {"dynamics", {"damping", "friction"}},
    {"calibration", {"rising", "falling", "reference_position"}},
    {"safety_controller", {"soft_lower_limit", "soft_upper_limit", "k_position", "k_velocity"}}};

/// Throws when element `e` has an attribute not in `allowed`.
void check_attributes(const std::string& path, const TiXmlElement* e, const std::vector<const char*>& allowed) {
  for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    const std::string n = a->Name();
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* x) { return n == x; })) {
      std::string list;
      for (const char* x : allowed) list += (list.empty() ? "" : ", ") + std::string(x);
      throw InputError(path, e->Row(), "<" + std::string(e->Value()) + "> attribute '" + n + "': expected " + list);
    }
  }
}

/// The deepest nesting of elements that TinyXML may parse: it parses recursively, so a deeper file would
/// overflow the stack before it could be rejected (URDFs and SRDFs nest a few levels).
constexpr int kMaxXmlDepth = 64;

/// The entity at text[i] ('&'): one XML defines (the five named ones, or a character reference), else an
/// InputError at `line`. TinyXML reads an undefined one as plain text.
void check_entity(const std::string& path, const std::string& text, size_t i, int line) {
  const size_t end = text.find(';', i);
  const std::string name = end == std::string::npos || end - i > 12 ? "" : text.substr(i + 1, end - i - 1);
  // Digits (decimal, or hexadecimal after "#x") from name[from] on, at least one.
  auto digits_from = [&](size_t from, bool hex) {
    return name.size() > from && std::all_of(name.begin() + static_cast<std::ptrdiff_t>(from), name.end(), [hex](char c) {
             const auto u = static_cast<unsigned char>(c);
             return (hex ? std::isxdigit(u) : std::isdigit(u)) != 0;
           });
  };
  const bool reference = !name.empty() && name[0] == '#';
  const bool hex = reference && name.size() > 1 && name[1] == 'x';
  const bool known = name == "amp" || name == "lt" || name == "gt" || name == "quot" || name == "apos" ||
                     (reference && digits_from(hex ? 2 : 1, hex));
  if (known) return;
  if (name.empty())
    throw InputError(path, line, "a '&' that starts no entity: write '&amp;' for the character itself");
  throw InputError(path, line, "undefined entity '&" + name + ";': XML knows &amp; &lt; &gt; &quot; &apos; and &#...; "
                               "(write '&amp;' for the character '&')");
}

/// What TinyXML lets pass in the text of an XML file, checked before it parses it: elements nested deeper than
/// kMaxXmlDepth (its recursion), entities XML does not define (read as text), and attributes with no space
/// between them (`name="a"type="b"`, read as two). Each an InputError with its line. Comments, CDATA,
/// declarations and processing instructions are skipped; quoted attribute values may hold '>'.
void check_xml_text(const std::string& path, const std::string& text) {
  int depth = 0, line = 1;
  auto skip_to = [&](size_t& i, const char* end) {
    const size_t j = text.find(end, i);
    const size_t stop = j == std::string::npos ? text.size() : j + std::strlen(end);
    line += static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(i), text.begin() + static_cast<std::ptrdiff_t>(stop), '\n'));
    i = stop;
  };
  for (size_t i = 0; i < text.size();) {
    if (text[i] == '\n') ++line;
    if (text[i] == '&') check_entity(path, text, i, line);
    if (text[i] != '<') {
      ++i;
      continue;
    }
    if (text.compare(i, 4, "<!--") == 0) skip_to(i, "-->");
    else if (text.compare(i, 9, "<![CDATA[") == 0) skip_to(i, "]]>");
    else if (text.compare(i, 2, "<?") == 0) skip_to(i, "?>");
    else if (text.compare(i, 2, "<!") == 0) skip_to(i, ">");
    else if (text.compare(i, 2, "</") == 0) {
      --depth;
      skip_to(i, ">");
    } else {
      // A start tag: up to its '>' outside quotes; "/>" closes it at once. After an attribute's value, a
      // space, '/' or '>'.
      size_t j = i + 1;
      char quote = 0;
      for (; j < text.size() && (quote || text[j] != '>'); ++j) {
        if (text[j] == '\n') ++line;
        if (quote && text[j] == '&') check_entity(path, text, j, line);
        if (quote ? text[j] == quote : (text[j] == '"' || text[j] == '\'')) {
          if (quote && j + 1 < text.size() && !std::isspace(static_cast<unsigned char>(text[j + 1])) &&
              text[j + 1] != '/' && text[j + 1] != '>')
            throw InputError(path, line, "no space after an attribute's value, before '" + text.substr(j + 1, 1) +
                                         "': attributes are separated by spaces");
          quote = quote ? 0 : text[j];
        }
      }
      if (!(j > i + 1 && j < text.size() && text[j - 1] == '/') && ++depth > kMaxXmlDepth)
        throw InputError(path, line, "XML elements nested deeper than " + std::to_string(kMaxXmlDepth) + " levels");
      i = j + 1;
    }
  }
}

void check_numbers(const std::string& path, const TiXmlElement* e, const char* attribute, size_t count,
                   bool positive, double max_abs = std::numeric_limits<double>::infinity()) {
  const char* text = e->Attribute(attribute);
  if (!text) return;
  std::istringstream in(text);
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0')
      throw InputError(path, e->Row(), std::string("<") + e->Value() + "> " + attribute + ": '" + token +
                                           "' is not a number");
    if (!std::isfinite(v))
      throw InputError(path, e->Row(), std::string("<") + e->Value() + "> " + attribute + ": non-finite value '" +
                                           token + "'");
    if (positive && !(v > 0))
      throw InputError(path, e->Row(), std::string("<") + e->Value() + "> " + attribute +
                                           ": dimensions must be positive, got " + token);
    if (std::abs(v) > max_abs)
      throw InputError(path, e->Row(), std::string("<") + e->Value() + "> " + attribute + ": " + token +
                                           " is beyond the largest length allowed, 1e4 m");
    values.push_back(v);
  }
  if (count && values.size() != count)
    throw InputError(path, e->Row(), std::string("<") + e->Value() + "> " + attribute + ": expected " +
                                         std::to_string(count) + " numbers, got " + std::to_string(values.size()));
}

void require_attribute(const std::string& path, const TiXmlElement* e, const char* attribute) {
  if (!e->Attribute(attribute))
    throw InputError(path, e->Row(), std::string("<") + e->Value() + "> needs the attribute '" + attribute + "'");
}

void check_geometry(const std::string& path, const TiXmlElement* geometry) {
  const TiXmlElement* g = geometry->FirstChildElement();
  if (!g) throw InputError(path, geometry->Row(), "empty <geometry>: expected box, cylinder, sphere or mesh");
  if (g->NextSiblingElement())
    throw InputError(path, g->NextSiblingElement()->Row(), "more than one shape in one <geometry>: use one <collision> per shape");
  const std::string kind = g->Value();
  if (kind == "box") {
    require_attribute(path, g, "size");
    check_numbers(path, g, "size", 3, true, kMaxLength_m);
  } else if (kind == "cylinder") {
    require_attribute(path, g, "radius");
    require_attribute(path, g, "length");
    check_numbers(path, g, "radius", 1, true, kMaxLength_m);
    check_numbers(path, g, "length", 1, true, kMaxLength_m);
  } else if (kind == "sphere") {
    require_attribute(path, g, "radius");
    check_numbers(path, g, "radius", 1, true, kMaxLength_m);
  } else if (kind == "mesh") {
    require_attribute(path, g, "filename");
    check_numbers(path, g, "scale", 3, false, kMaxLength_m);
  } else {
    throw InputError(path, g->Row(), "unknown geometry <" + kind + ">: expected box, cylinder, sphere or mesh");
  }
}

/// Parses an XML file whose root must be <robot> (URDF, SRDF); returns that root.
const TiXmlElement* load_robot_xml(const std::string& path, TiXmlDocument& doc) {
  // Read once: checked for its depth, then parsed from the same text.
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  reject_nul_bytes(path, text, "XML text");
  if (text.find('<') == std::string::npos) throw InputError(path, 1, "not XML (no element): expected a <robot> document");
  check_xml_text(path, text);
  doc.Parse(text.c_str());
  if (doc.Error())
    throw InputError(path, doc.ErrorRow(), std::string("malformed XML: ") + doc.ErrorDesc());
  const TiXmlElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Value()) != "robot")
    throw InputError(path, robot ? robot->Row() : 0, "expected a <robot> root element");
  if (const TiXmlElement* second = robot->NextSiblingElement())
    throw InputError(path, second->Row(), "a second root element <" + std::string(second->Value()) + ">: an XML document has one");
  return robot;
}

UrdfDocument read_document(const std::string& path) {
  TiXmlDocument doc;
  const TiXmlElement* robot = load_robot_xml(path, doc);
  UrdfDocument d;
  int order = 0;
  std::map<std::string, std::pair<std::string, std::string>> parent_of;  // child link -> (parent link, joint)
  for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string kind = e->Value();
    const char* name = e->Attribute("name");
    if (kind == "joint") {
      if (!name) throw InputError(path, e->Row(), "<joint> without a name");
      const char* type = e->Attribute("type");
      const std::string t = type ? type : "";
      if (t != "revolute" && t != "continuous" && t != "prismatic" && t != "fixed")
        throw InputError(path, e->Row(), "joint '" + std::string(name) + "' has type '" + t +
                                             "': expected revolute, continuous, prismatic or fixed");
      d.joint_order[name] = order++;
      // The joints must make a tree of the links: one parent per link, no joint from a link to itself.
      const TiXmlElement* pe = e->FirstChildElement("parent");
      const TiXmlElement* ce = e->FirstChildElement("child");
      const char* parent = pe ? pe->Attribute("link") : nullptr;
      const char* child = ce ? ce->Attribute("link") : nullptr;
      if (parent && child) {
        if (std::string(parent) == child)
          throw InputError(path, e->Row(), "joint '" + std::string(name) + "' has link '" + child +
                                               "' as both its parent and its child");
        const auto [it, fresh] = parent_of.emplace(child, std::make_pair(std::string(parent), std::string(name)));
        if (!fresh)
          throw InputError(path, e->Row(), "link '" + std::string(child) + "' is the child of joints '" +
                                               it->second.second + "' and '" + name + "': a link has one parent");
      }
      check_attributes(path, e, {"name", "type"});
      if (!d.joint_line.emplace(name, e->Row()).second)
        throw InputError(path, e->Row(), "a second joint named '" + std::string(name) + "' (the first: line " +
                                             std::to_string(d.joint_line[name]) + ")");
      std::set<std::string> children;
      for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string ck = c->Value();
        // Elements urdfdom does not read (a misspelt <limits>, a simulator's <gazebo>) are said, with their line.
        if (!kJointElements.count(ck)) {
          d.notes.push_back(path + ":" + std::to_string(c->Row()) + ": joint '" + std::string(name) +
                            "': element <" + ck + "> is not URDF's (origin, parent, child, axis, limit, mimic, "
                            "dynamics, calibration, safety_controller), ignored");
          continue;
        }
        if (!children.insert(ck).second)
          throw InputError(path, c->Row(), "joint '" + std::string(name) + "': a second <" + ck + ">");
        if (const auto known = kJointElementAttributes.find(ck); known != kJointElementAttributes.end())
          check_attributes(path, c, known->second);
        if (ck == "mimic" && t == "fixed")
          throw InputError(path, c->Row(), "joint '" + std::string(name) + "': <mimic> on a fixed joint");
        if (ck == "limit" && t != "fixed")
          for (const char* required : {"effort", "velocity"})
            if (!c->Attribute(required))
              throw InputError(path, c->Row(), "joint '" + std::string(name) + "': <limit> needs " + required);
        if (ck == "origin") { check_numbers(path, c, "xyz", 3, false, kMaxLength_m); check_numbers(path, c, "rpy", 3, false); }
        else if (ck == "axis") check_numbers(path, c, "xyz", 3, false);
        else if (ck == "limit") {
          for (const char* a : {"lower", "upper", "effort", "velocity"}) check_numbers(path, c, a, 1, false);
          double lo = 0, hi = 0;
          if (c->QueryDoubleAttribute("lower", &lo) == TIXML_SUCCESS &&
              c->QueryDoubleAttribute("upper", &hi) == TIXML_SUCCESS && lo > hi && t != "continuous")
            throw InputError(path, c->Row(), "joint '" + std::string(name) + "': lower limit " + std::to_string(lo) +
                                                 " above upper limit " + std::to_string(hi));
        } else if (ck == "mimic") {
          check_numbers(path, c, "multiplier", 1, false);
          check_numbers(path, c, "offset", 1, false);
        }
      }
      if ((t == "revolute" || t == "prismatic") && !children.count("limit"))
        throw InputError(path, e->Row(), "joint '" + std::string(name) + "' (" + t +
                                             ") needs <limit lower upper effort velocity>");
      for (const char* end : {"parent", "child"})
        if (!children.count(end)) throw InputError(path, e->Row(), "joint '" + std::string(name) + "' needs <" + end + " link=...>");
      d.joint_links.push_back({name, parent ? parent : "", child ? child : "", e->Row()});
    } else if (kind == "link") {
      if (!name) throw InputError(path, e->Row(), "<link> without a name");
      if (!d.link_line.emplace(name, e->Row()).second)
        throw InputError(path, e->Row(), "a second link named '" + std::string(name) + "' (the first: line " +
                                             std::to_string(d.link_line[name]) + ")");
      for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string ck = c->Value();
        if (ck != "collision" && ck != "visual") continue;
        if (const TiXmlElement* o = c->FirstChildElement("origin")) {
          check_numbers(path, o, "xyz", 3, false, kMaxLength_m);
          check_numbers(path, o, "rpy", 3, false);
        }
        if (ck == "collision") {
          const TiXmlElement* g = c->FirstChildElement("geometry");
          if (!g) throw InputError(path, c->Row(), "<collision> without <geometry>");
          check_geometry(path, g);
        }
      }
    }
  }
  if (d.link_line.empty()) throw InputError(path, robot->Row(), "the URDF has no <link>");
  for (const auto& j : d.joint_links)
    for (const std::string& l : {j.parent, j.child})
      if (!l.empty() && !d.link_line.count(l))
        throw InputError(path, j.line, "joint '" + j.name + "' names link '" + l + "', which the URDF does not have");
  // One root: every other link the child of a joint.
  std::vector<std::string> roots;
  for (const auto& [link, line] : d.link_line)
    if (!parent_of.count(link)) roots.push_back(link);
  if (roots.size() > 1) {
    std::sort(roots.begin(), roots.end(), [&](const std::string& x, const std::string& y) { return d.link_line[x] < d.link_line[y]; });
    throw InputError(path, d.link_line[roots[1]], "links '" + roots[0] + "' and '" + roots[1] +
                                                      "' are both roots (the child of no joint): a URDF is one tree");
  }
  // Following parents from any link must end at a root, not come back round.
  for (const auto& [link, up] : parent_of) {
    std::set<std::string> seen{link};
    for (auto it = parent_of.find(up.first); it != parent_of.end(); it = parent_of.find(it->second.first))
      if (!seen.insert(it->first).second)
        throw InputError(path, d.joint_line[it->second.second], "the joints form a cycle through link '" +
                                                                    it->first + "' (joint '" + it->second.second + "')");
  }
  return d;
}

/// What an SRDF says that anthroplan reads (its disabled pairs), and the names of links and joints it refers to
/// anywhere (to tell the user about names the URDF lacks).
struct SrdfDocument {
  std::string robot;
  std::vector<std::pair<std::string, std::string>> disabled;
  struct Reference { bool link; std::string name; int line; };
  std::vector<Reference> references;
  std::set<std::string> virtual_joints;
  /// Top-level elements that are not SRDF's (a misspelt <disable_collisions> disables nothing): file:line notes.
  std::vector<std::string> unknown_elements;
};

/// The top-level elements of an SRDF (MoveIt's format).
const std::set<std::string> kSrdfElements = {"group", "group_state", "end_effector", "virtual_joint", "passive_joint",
                                             "disable_collisions", "enable_collisions", "disable_default_collisions",
                                             "link_sphere_approximation", "joint_property"};

SrdfDocument read_srdf(const std::string& path) {
  if (!fs::is_regular_file(path)) throw InputError(path, 0, "cannot open SRDF file (missing or not a file)");
  TiXmlDocument doc;
  const TiXmlElement* robot = load_robot_xml(path, doc);
  SrdfDocument s;
  if (const char* n = robot->Attribute("name")) s.robot = n;
  for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string kind = e->Value();
    if (kind == "link" || kind == "joint")
      throw InputError(path, e->Row(), "<" + kind + "> at the top level: this is a URDF, expected an SRDF (MoveIt's "
                                       "groups and disabled collisions)");
    if (!kSrdfElements.count(kind))
      s.unknown_elements.push_back(path + ":" + std::to_string(e->Row()) + ": unknown SRDF element <" + kind + ">, ignored");
  }
  for (const TiXmlElement* e = robot->FirstChildElement("disable_collisions"); e;
       e = e->NextSiblingElement("disable_collisions")) {
    const char* a = e->Attribute("link1");
    const char* b = e->Attribute("link2");
    if (!a || !b) throw InputError(path, e->Row(), "<disable_collisions> needs link1 and link2");
    s.disabled.emplace_back(a, b);
  }
  // Link and joint names in the elements of the SRDF format (groups, chains, virtual and passive joints, end
  // effectors, group states, disabled pairs).
  std::function<void(const TiXmlElement*)> walk = [&](const TiXmlElement* e) {
    const std::string kind = e->Value();
    for (const char* a : {"link1", "link2", "base_link", "tip_link", "child_link", "parent_link"})
      if (const char* v = e->Attribute(a)) s.references.push_back({true, v, e->Row()});
    if (const char* v = e->Attribute("name")) {
      if (kind == "link") s.references.push_back({true, v, e->Row()});
      if (kind == "joint" || kind == "passive_joint") s.references.push_back({false, v, e->Row()});
      if (kind == "virtual_joint") s.virtual_joints.insert(v);  // the SRDF's own: a joint name too
    }
    for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) walk(c);
  };
  for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) walk(e);
  return s;
}

Pose to_pose(const urdf::Pose& p) {
  Pose X = Pose::Identity();
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  X.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  X.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  return X;
}

}  // namespace

std::string resolve_mesh_path(const std::string& filename, const std::string& urdf_path,
                              const std::vector<std::string>& package_paths) {
  std::vector<std::string> relative;  // candidates relative to a search directory
  if (filename.rfind("file://", 0) == 0) {
    const std::string p = filename.substr(7);
    if (fs::path(p).is_absolute()) return fs::exists(p) ? p : "";
    relative.push_back(p);
  } else if (filename.rfind("package://", 0) == 0) {
    const std::string rest = filename.substr(10);  // "pkg/path" or "/path"
    if (!rest.empty() && rest[0] == '/') {
      if (fs::exists(rest)) return rest;
      relative.push_back(rest.substr(1));
    } else {
      relative.push_back(rest);                      // <dir>/pkg/path
      const auto slash = rest.find('/');
      if (slash != std::string::npos) relative.push_back(rest.substr(slash + 1));  // <dir>/path (dir is pkg)
    }
  } else if (fs::path(filename).is_absolute()) {
    return fs::exists(filename) ? filename : "";
  } else {
    relative.push_back(filename);
  }
  std::vector<fs::path> dirs;
  for (fs::path d = fs::absolute(urdf_path).parent_path();; d = d.parent_path()) {
    dirs.push_back(d);
    if (d == d.parent_path()) break;
  }
  for (const auto& p : package_paths) dirs.emplace_back(p);
  for (const auto& d : dirs)
    for (const auto& r : relative)
      if (fs::exists(d / r)) return (d / r).lexically_normal().string();
  return "";
}

Figure load_figure(const FigureSource& source, std::vector<std::string>* warnings) {
  const std::string& path = source.urdf_path;
  if (!fs::is_regular_file(path)) throw InputError(path, 0, "cannot open URDF file (missing or not a file)");
  const UrdfDocument doc = read_document(path);
  if (warnings) warnings->insert(warnings->end(), doc.notes.begin(), doc.notes.end());
  std::ifstream in(path);
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // urdfdom reports through console_bridge, naming its own source file and line (which read like the URDF's):
  // its messages are taken into ours instead.
  struct Collect : console_bridge::OutputHandler {
    std::string errors;
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
      if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors += (errors.empty() ? "" : "; ") + text;
    }
  } collect;
  struct Restore {
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    ~Restore() { console_bridge::useOutputHandler(previous); }
  } restore;
  console_bridge::useOutputHandler(&collect);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model)
    throw InputError(path, 0, "urdfdom rejected the URDF" + (collect.errors.empty() ? std::string(" (a malformed element)")
                                                                                  : ": " + collect.errors));
  auto line_of_link = [&](const std::string& n) { auto it = doc.link_line.find(n); return it == doc.link_line.end() ? 0 : it->second; };
  auto line_of_joint = [&](const std::string& n) { auto it = doc.joint_line.find(n); return it == doc.joint_line.end() ? 0 : it->second; };

  std::vector<Link> links;
  std::vector<Body> bodies;
  std::vector<Joint> joints;
  std::map<std::string, std::shared_ptr<const TriangleMesh>> mesh_cache;

  auto add_link = [&](const urdf::LinkConstSharedPtr& ul, int body, const Pose& X_BL) {
    Link L;
    L.name = ul->name;
    L.body = body;
    L.X_BL = X_BL;
    for (const auto& c : ul->collision_array) {
      if (!c || !c->geometry) continue;
      PlacedShape ps;
      ps.X_FS = to_pose(c->origin);
      switch (c->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(*c->geometry);
          ps.shape = Shape::box(Vec3(b.dim.x, b.dim.y, b.dim.z));
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
          ps.shape = Shape::cylinder(cy.radius, cy.length);
          break;
        }
        case urdf::Geometry::SPHERE:
          ps.shape = Shape::sphere(static_cast<const urdf::Sphere&>(*c->geometry).radius);
          break;
        case urdf::Geometry::MESH: {
          const auto& m = static_cast<const urdf::Mesh&>(*c->geometry);
          const std::string file = resolve_mesh_path(m.filename, path, source.package_paths);
          if (file.empty())
            throw InputError(path, line_of_link(ul->name), "link '" + ul->name + "': collision mesh '" + m.filename +
                                                               "' not found (searched the URDF's directory, its parents and the package paths)");
          const Vec3 scale(m.scale.x, m.scale.y, m.scale.z);
          std::ostringstream key;
          key << std::setprecision(17) << file << "|" << scale.x() << "," << scale.y() << "," << scale.z();
          auto it = mesh_cache.find(key.str());
          if (it == mesh_cache.end()) {
            try {
              it = mesh_cache.emplace(key.str(), std::make_shared<const TriangleMesh>(load_mesh(file, scale))).first;
            } catch (const InputError& e) {  // the URDF's line too: the fault may be its scale as well as the mesh
              throw InputError(path, line_of_link(ul->name), "link '" + ul->name + "': collision mesh: " + e.what());
            }
          }
          ps.shape = Shape::from_mesh(it->second, file);
          break;
        }
      }
      L.collision.push_back(std::move(ps));
    }
    links.push_back(std::move(L));
    bodies[body].links.push_back(static_cast<int>(links.size()) - 1);
  };

  // Virtual base joints: world -> [base_x] -> [base_y] -> [base_z] -> [base_yaw] -> root body.
  struct BaseAxis { const char* name; JointType type; Vec3 axis; double lo, hi; };
  std::vector<BaseAxis> base_axes;
  const BaseSpec& base = source.base;
  if (base.type != BaseSpec::Type::fixed) {
    base_axes.push_back({"base_x", JointType::prismatic, Vec3::UnitX(), base.x_lo, base.x_hi});
    base_axes.push_back({"base_y", JointType::prismatic, Vec3::UnitY(), base.y_lo, base.y_hi});
    if (base.type == BaseSpec::Type::planar_z)
      base_axes.push_back({"base_z", JointType::prismatic, Vec3::UnitZ(), base.z_lo, base.z_hi});
    base_axes.push_back({"base_yaw", JointType::revolute, Vec3::UnitZ(), base.yaw_lo, base.yaw_hi});
  }
  int parent_body = -1;
  for (size_t i = 0; i < base_axes.size(); ++i) {
    bodies.push_back(Body{});
    const int child = static_cast<int>(bodies.size()) - 1;
    Joint J;
    J.name = base_axes[i].name;
    J.type = base_axes[i].type;
    J.parent_body = parent_body;
    J.child_body = child;
    J.X_PJ = i == 0 ? base.origin : Pose::Identity();
    J.axis = base_axes[i].axis;
    J.lower = base_axes[i].lo;
    J.upper = base_axes[i].hi;
    J.is_base = true;
    bodies[child].parent_joint = static_cast<int>(joints.size());
    joints.push_back(J);
    parent_body = child;
  }
  int root_body = parent_body;
  if (root_body < 0) {  // fixed base: the root body sits at the origin
    bodies.push_back(Body{});
    root_body = 0;  // a fixed base's origin is folded into the root link's X_BL
  }

  // Depth-first over the URDF tree, children in document order. Fixed joints fold into the parent body.
  std::map<std::string, int> joint_index;  // URDF joint name -> index in joints
  std::vector<std::pair<int, std::string>> mimics;  // joint index, leader name
  std::function<void(const urdf::LinkConstSharedPtr&, int, const Pose&)> visit =
      [&](const urdf::LinkConstSharedPtr& ul, int body, const Pose& X_BL) {
        add_link(ul, body, X_BL);
        std::vector<urdf::JointSharedPtr> children = ul->child_joints;
        std::sort(children.begin(), children.end(), [&](const auto& a, const auto& b) {
          return doc.joint_order.at(a->name) < doc.joint_order.at(b->name);
        });
        for (const auto& uj : children) {
          const auto child = model->getLink(uj->child_link_name);
          const Pose X_PJ = to_pose(uj->parent_to_joint_origin_transform);
          if (uj->type == urdf::Joint::FIXED) {
            visit(child, body, X_BL * X_PJ);
            continue;
          }
          Joint J;
          J.name = uj->name;
          J.parent_body = body;
          J.X_PJ = X_BL * X_PJ;
          Vec3 axis(uj->axis.x, uj->axis.y, uj->axis.z);
          if (axis.norm() < 1e-12)
            throw InputError(path, line_of_joint(uj->name), "joint '" + uj->name + "' has a zero axis");
          J.axis = axis.normalized();
          if (uj->type == urdf::Joint::REVOLUTE || uj->type == urdf::Joint::PRISMATIC) {
            J.type = uj->type == urdf::Joint::REVOLUTE ? JointType::revolute : JointType::prismatic;
            if (!uj->limits)
              throw InputError(path, line_of_joint(uj->name), "joint '" + uj->name + "' needs a <limit lower upper>");
            J.lower = uj->limits->lower;
            J.upper = uj->limits->upper;
            if (!(J.lower <= J.upper))
              throw InputError(path, line_of_joint(uj->name), "joint '" + uj->name + "': lower limit " +
                                                                  std::to_string(J.lower) + " above upper limit " +
                                                                  std::to_string(J.upper));
          } else if (uj->type == urdf::Joint::CONTINUOUS) {
            J.type = JointType::continuous;
            J.lower = -M_PI;
            J.upper = M_PI;
            if (uj->limits && uj->limits->lower < uj->limits->upper) {
              J.lower = uj->limits->lower;
              J.upper = uj->limits->upper;
            }
          } else {
            throw InputError(path, line_of_joint(uj->name), "joint '" + uj->name +
                                                                "': expected revolute, continuous, prismatic or fixed");
          }
          if (uj->limits && uj->limits->velocity > 0) J.velocity = uj->limits->velocity;
          bodies.push_back(Body{});
          const int child_body = static_cast<int>(bodies.size()) - 1;
          J.child_body = child_body;
          bodies[child_body].parent_joint = static_cast<int>(joints.size());
          joint_index[J.name] = static_cast<int>(joints.size());
          if (uj->mimic) {
            J.mimic_multiplier = uj->mimic->multiplier;
            J.mimic_offset = uj->mimic->offset;
            mimics.emplace_back(static_cast<int>(joints.size()), uj->mimic->joint_name);
            J.mimic_leader = -2;  // resolved below
          }
          joints.push_back(J);
          visit(child, child_body, Pose::Identity());
        }
      };
  const Pose X_root = base.type == BaseSpec::Type::fixed ? base.origin : Pose::Identity();
  visit(model->getRoot(), root_body, X_root);

  for (const auto& [j, leader] : mimics) {
    auto it = joint_index.find(leader);
    if (it == joint_index.end())
      throw InputError(path, line_of_joint(joints[j].name), "joint '" + joints[j].name + "' mimics '" + leader +
                                                                "', which is not a movable joint of the figure");
    joints[j].mimic_leader = it->second;
  }
  // A mimic of a mimic resolves through the chain (kinematics.cpp); a cycle of mimics is an error.
  for (const auto& [j, leader] : mimics) {
    int k = j;
    for (size_t steps = 0; joints[k].mimic_leader >= 0; ++steps) {
      if (steps > joints.size())
        throw InputError(path, line_of_joint(joints[j].name), "joint '" + joints[j].name + "': mimic cycle");
      k = joints[k].mimic_leader;
    }
  }

  std::vector<std::pair<std::string, std::string>> disabled;
  if (!source.srdf_path.empty()) {
    const SrdfDocument srdf = read_srdf(source.srdf_path);
    // As MoveIt: an SRDF written for another robot is an error; names the URDF lacks are ignored, and said.
    if (!srdf.robot.empty() && srdf.robot != model->getName())
      throw InputError(source.srdf_path, 0, "the SRDF is for robot '" + srdf.robot + "', the URDF (" + path +
                                                ") describes '" + model->getName() + "'");
    std::set<std::string> link_names, joint_names;
    for (const auto& [name, link] : model->links_) link_names.insert(name);
    for (const auto& [name, joint] : model->joints_) joint_names.insert(name);
    joint_names.insert(srdf.virtual_joints.begin(), srdf.virtual_joints.end());
    int unknown = 0;
    const SrdfDocument::Reference* first = nullptr;
    for (const auto& r : srdf.references)
      if (!(r.link ? link_names : joint_names).count(r.name) && ++unknown == 1) first = &r;
    if (unknown && warnings)
      warnings->push_back(source.srdf_path + ": " + std::to_string(unknown) + " references to links or joints the URDF does not have, ignored (the first, line " +
                          std::to_string(first->line) + ": " + (first->link ? "link '" : "joint '") + first->name + "')");
    if (warnings) warnings->insert(warnings->end(), srdf.unknown_elements.begin(), srdf.unknown_elements.end());
    disabled = srdf.disabled;
  }
  return Figure(model->getName(), std::move(links), std::move(bodies), std::move(joints), disabled);
}

}  // namespace anthroplan
