#include "cli/checks_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <map>

#include "loader/scenario_loader.hpp"

namespace uavsim::cli {
namespace {

using loader::ConfigError;

struct Field {
  YAML::Node value;
  YAML::Mark mark;  // of the key: a null value has the mark of the next token
  std::string path;
};

std::string Where(const std::string& source, const YAML::Mark& mark) {
  const int line = mark.is_null() ? 1 : mark.line + 1;
  const int column = mark.is_null() ? 1 : mark.column + 1;
  return source + ":" + std::to_string(line) + ":" + std::to_string(column);
}

// One short line of printable text: control bytes (a binary file) become spaces.
std::string Printable(std::string text, std::size_t max_chars = 60) {
  for (char& c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  }
  return text.size() > max_chars ? text.substr(0, max_chars) + "..." : text;
}

std::string Describe(const YAML::Node& node) {
  std::string out;
  switch (node.Type()) {
    case YAML::NodeType::Null: out = "null"; break;
    case YAML::NodeType::Scalar: out = node.Tag() == "!" ? "\"" + node.Scalar() + "\"" : node.Scalar(); break;
    case YAML::NodeType::Sequence: out = "a sequence"; break;
    case YAML::NodeType::Map: out = "a mapping"; break;
    case YAML::NodeType::Undefined: out = "nothing"; break;
  }
  return Printable(out);
}

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& path, const std::string& what,
                         const std::string& got) const {
    throw ConfigError(Where(source_, mark) + ": " + (path.empty() ? "(document)" : Printable(path, 200)) + ": " +
                      what + " (got " + Printable(got) + ")");
  }
  [[noreturn]] void Fail(const Field& f, const std::string& what) const { Fail(f.mark, f.path, what, Describe(f.value)); }

  // The entries of a mapping; rejects non-scalar and duplicate keys, and keys
  // outside `allowed` (unless it is empty).
  std::vector<Field> Entries(const Field& f, const std::vector<std::string>& allowed) const {
    if (!f.value.IsMap()) Fail(f, "must be a mapping");
    std::vector<Field> out;
    std::map<std::string, bool> seen;
    for (auto it = f.value.begin(); it != f.value.end(); ++it) {
      const YAML::Node key = it->first;
      const YAML::Node value = it->second;
      if (!key.IsScalar()) Fail(key.Mark(), f.path, "keys must be strings", Describe(key));
      const std::string name = key.Scalar();
      const std::string child = f.path.empty() ? name : f.path + "." + name;
      if (seen[name]) Fail(key.Mark(), child, "duplicate key", name);
      seen[name] = true;
      if (!allowed.empty()) {
        std::string names;
        bool known = false;
        for (const std::string& a : allowed) {
          known = known || a == name;
          names += (names.empty() ? "" : ", ") + a;
        }
        if (!known) Fail(key.Mark(), child, "unknown key, expected one of: " + names, name);
      }
      out.push_back({value, key.Mark(), child});
    }
    return out;
  }

  static bool IsPlain(const YAML::Node& n) {
    return n.IsScalar() && (n.Tag() == "?" || n.Tag() == "tag:yaml.org,2002:float" || n.Tag() == "tag:yaml.org,2002:int" ||
                            n.Tag() == "tag:yaml.org,2002:bool");
  }

  double Number(const Field& f) const {
    if (!IsPlain(f.value)) Fail(f, "must be a number");
    const std::string& t = f.value.Scalar();
    const char* b = t.data();
    const char* e = b + t.size();
    if (e - b > 1 && *b == '+' && b[1] != '-') ++b;
    std::string lower;
    for (const char* p = b; p != e; ++p) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(*p)));
    // YAML's spellings of NaN and infinity (from_chars knows only "nan" and "inf").
    if (lower == ".nan" || lower == ".inf" || lower == "-.inf") Fail(f, "must be finite");
    double v = 0.0;
    const auto r = std::from_chars(b, e, v);
    if (r.ec == std::errc::result_out_of_range) Fail(f, "is out of the range of a double");
    if (r.ec != std::errc() || r.ptr != e) Fail(f, "must be a number");
    if (!std::isfinite(v)) Fail(f, "must be finite");
    return v;
  }

  double Positive(const Field& f) const {
    const double v = Number(f);
    if (!(v > 0.0)) Fail(f, "must be > 0");
    return v;
  }

  std::uint64_t Unsigned(const Field& f) const {
    if (!IsPlain(f.value)) Fail(f, "must be an unsigned integer");
    const std::string& t = f.value.Scalar();
    const char* b = t.data();
    const char* e = b + t.size();
    if (e - b > 1 && *b == '+') ++b;
    std::uint64_t v = 0;
    const auto r = std::from_chars(b, e, v);
    if (r.ec == std::errc::result_out_of_range) Fail(f, "is out of the range of a 64-bit unsigned integer");
    if (r.ec != std::errc() || r.ptr != e) Fail(f, "must be an unsigned integer");
    return v;
  }

  bool Bool(const Field& f) const {
    if (IsPlain(f.value) && f.value.Scalar() == "true") return true;
    if (IsPlain(f.value) && f.value.Scalar() == "false") return false;
    Fail(f, "must be true or false");
  }

  std::string String(const Field& f) const {
    if (!f.value.IsScalar()) Fail(f, "must be a string");
    return f.value.Scalar();
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

std::string HashText(const Reader& r, const Field& f) {
  std::string h = r.String(f);
  bool ok = h.size() == 16;
  for (char& c : h) {
    ok = ok && std::isxdigit(static_cast<unsigned char>(c));
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  if (!ok) r.Fail(f, "must be 16 hex digits, e.g. \"6429645d15c2606a\"");
  return h;
}

void ReadClearance(const Reader& r, const Field& f, Checks& c) {
  if (!f.value.IsMap()) {
    if (!Reader::IsPlain(f.value)) r.Fail(f, "must be a number (every pair) or a mapping {A1-A2: 3.0, default: 2.0}");
    c.min_clearance_default_m = r.Number(f);
    return;
  }
  for (const Field& e : r.Entries(f, {})) {
    const std::string key = e.path.substr(f.path.size() + 1);
    if (key == "default") {
      c.min_clearance_default_m = r.Number(e);
      continue;
    }
    const std::size_t dash = key.find('-');
    if (dash == std::string::npos || dash == 0 || dash + 1 == key.size()) {
      r.Fail(e.mark, e.path, "must be 'default' or a pair of agent names 'A1-A2'", key);
    }
    c.min_clearance_pairs.push_back({key, r.Number(e), Where(r.source(), e.mark) + ": " + Printable(e.path, 200)});
  }
  if (!c.min_clearance_default_m && c.min_clearance_pairs.empty()) r.Fail(f, "must name a pair or 'default'");
}

}  // namespace

Checks LoadChecksText(const std::string& text, const std::string& source_name) {
  loader::CheckConfigText(text, source_name);
  const Reader r(source_name);
  YAML::Node root;
  // Not YAML::LoadAll: it can loop without end on a stray token (yaml-cpp 0.7).
  const loader::YamlDocuments docs = loader::CountYamlDocuments(text, source_name);
  if (docs.count != 1) {
    throw ConfigError(source_name + ":1:1: (document): must be one YAML document (got " +
                      (docs.count == 0 ? std::string("0") : std::string("more than one")) + ")");
  }
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(Where(source_name, e.mark) + ": (yaml): syntax error: " + Printable(e.msg));
  }
  Checks c;
  c.source = source_name;
  const Field doc{root, root.Mark(), ""};
  const std::vector<Field> entries =
      r.Entries(doc, {"no_collision", "min_clearance_m", "waypoints_reached_by_s", "state_hash",
                      "max_compute_us_per_step", "end_reason", "max_collided_runs"});
  if (entries.empty()) r.Fail(doc, "must hold at least one check");
  for (const Field& e : entries) {
    if (e.path == "no_collision") c.no_collision = r.Bool(e);
    if (e.path == "min_clearance_m") ReadClearance(r, e, c);
    if (e.path == "waypoints_reached_by_s") c.waypoints_reached_by_s = r.Positive(e);
    if (e.path == "state_hash") c.state_hash = HashText(r, e);
    if (e.path == "max_compute_us_per_step") c.max_compute_us_per_step = r.Positive(e);
    if (e.path == "max_collided_runs") c.max_collided_runs = r.Unsigned(e);
    if (e.path == "end_reason") {
      const std::string v = r.String(e);
      if (v != "all_arrived" && v != "time_limit" && v != "no_active_agents" && v != "aborted") {
        r.Fail(e, "must be one of: all_arrived, time_limit, no_active_agents, aborted");
      }
      c.end_reason = v;
    }
  }
  return c;
}

Checks LoadChecksFile(const std::string& path) { return LoadChecksText(loader::ReadConfigFile(path), path); }

}  // namespace uavsim::cli
