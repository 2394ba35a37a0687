#include "loader/scenario_loader.hpp"

// yaml-cpp 0.7's node/impl.h trips GCC 12's -Wdangling-pointer (a false
// positive inside the library's own code); keep our warnings clean of it.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdangling-pointer"
#endif
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <system_error>
#include <utility>
#include <vector>

namespace uavsim::loader {
namespace {

// The mark of every key path seen while parsing, so that the issues of
// core::ValidateScenario (which knows nothing of YAML) can point into the file.
struct Context {
  std::string source;
  std::map<std::string, YAML::Mark> marks;
};

// A value together with where its key is written and its key path. Errors
// point at the key rather than the value: yaml-cpp gives a null value
// (`key:` with nothing after it) the mark of the next token.
struct Field {
  YAML::Node value;
  YAML::Mark mark;
  std::string path;
};

std::string Where(const std::string& source, const YAML::Mark& mark) {
  const int line = mark.is_null() ? 1 : mark.line + 1;
  const int column = mark.is_null() ? 1 : mark.column + 1;
  return source + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::string OneLine(const std::string& text, std::size_t max_chars = 60);
constexpr std::size_t kNoLimit = static_cast<std::size_t>(-1);

std::string ShownPath(const std::string& path) {
  return path.empty() ? "(document)" : OneLine(path, kNoLimit);
}

std::string ChildPath(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// Keeps "(got ...)" on one short line whatever the value holds; with no
// limit, keeps a key path or a message on one line (a key or an agent name
// may hold a newline or a NUL).
std::string OneLine(const std::string& text, std::size_t max_chars) {
  const std::size_t kMaxChars = max_chars;
  std::string out;
  for (char ch : text) {
    if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\r') {
      out += "\\r";
    } else if (ch == '\t') {
      out += "\\t";
    } else if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) {
      // Other control bytes (a binary file, a NUL) would garble the terminal.
      static const char* const kHex = "0123456789abcdef";
      out += "\\x";
      out += kHex[static_cast<unsigned char>(ch) >> 4];
      out += kHex[static_cast<unsigned char>(ch) & 0xf];
    } else {
      out += ch;
    }
    if (out.size() > kMaxChars) return out.substr(0, kMaxChars) + "...";
  }
  return out;
}

// The value roughly as written; yaml-cpp's emitter would keep the node's block
// style and so span several lines.
std::string Compact(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Scalar:
      return node.Tag() == "!" ? "\"" + node.Scalar() + "\"" : node.Scalar();
    case YAML::NodeType::Sequence: {
      std::string out = "[";
      for (auto it = node.begin(); it != node.end() && out.size() < 80; ++it) {
        out += (out.size() > 1 ? ", " : "") + Compact(*it);
      }
      return out + "]";
    }
    case YAML::NodeType::Map: {
      std::string out = "{";
      for (auto it = node.begin(); it != node.end() && out.size() < 80; ++it) {
        out += (out.size() > 1 ? ", " : "") + Compact(it->first) + ": " + Compact(it->second);
      }
      return out + "}";
    }
    case YAML::NodeType::Undefined: break;
  }
  return "nothing";
}

std::string Describe(const YAML::Node& node) { return OneLine(Compact(node)); }

[[noreturn]] void Fail(const Context& c, const YAML::Mark& mark, const std::string& path,
                       const std::string& what, const std::string& got) {
  throw ConfigError(Where(c.source, mark) + ": " + ShownPath(path) + ": " + OneLine(what, kNoLimit) +
                    " (got " + OneLine(got) + ")");
}

[[noreturn]] void Fail(const Context& c, const Field& f, const std::string& what) {
  Fail(c, f.mark, f.path, what, Describe(f.value));
}

// Reads one mapping: rejects non-mappings, non-scalar keys, duplicate keys and
// keys outside `allowed` up front, before any value is used.
class MapReader {
 public:
  MapReader(Context& c, const Field& f, std::initializer_list<const char*> allowed)
      : c_(c), path_(f.path) {
    if (!f.value.IsMap()) Fail(c_, f, "must be a mapping");
    mark_ = f.value.Mark().is_null() ? f.mark : f.value.Mark();
    for (auto it = f.value.begin(); it != f.value.end(); ++it) {
      const YAML::Node key = it->first;  // copies: *it is a temporary proxy
      const YAML::Node value = it->second;
      if (!key.IsScalar()) Fail(c_, key.Mark(), path_, "keys must be strings", Describe(key));
      const std::string name = key.Scalar();
      const std::string child = ChildPath(path_, name);
      if (entries_.count(name) != 0) Fail(c_, key.Mark(), child, "duplicate key", name);
      bool known = false;
      std::string names;
      for (const char* a : allowed) {
        known = known || name == a;
        names += (names.empty() ? "" : ", ") + std::string(a);
      }
      if (!known) Fail(c_, key.Mark(), child, "unknown key, expected one of: " + names, name);
      entries_.emplace(name, Field{value, key.Mark(), child});
      c_.marks[child] = key.Mark();
    }
  }

  std::optional<Field> Get(const char* key) const {
    const auto it = entries_.find(key);
    if (it == entries_.end()) return std::nullopt;
    return it->second;
  }

  Field Need(const char* key) const {
    const auto it = entries_.find(key);
    if (it == entries_.end()) {
      throw ConfigError(Where(c_.source, mark_) + ": " + ShownPath(ChildPath(path_, key)) +
                        ": missing required key");
    }
    return it->second;
  }

 private:
  Context& c_;
  std::string path_;
  YAML::Mark mark_;
  std::map<std::string, Field> entries_;
};

Field Element(Context& c, const Field& f, std::size_t index) {
  const YAML::Node node = f.value[index];
  Field e{node, node.Mark().is_null() ? f.mark : node.Mark(),
          f.path + "[" + std::to_string(index) + "]"};
  c.marks[e.path] = e.mark;
  return e;
}

// A number must be written as one: a quoted "2.5" is a string.
bool IsPlainScalar(const YAML::Node& node) {
  return node.IsScalar() && (node.Tag() == "?" || node.Tag() == "tag:yaml.org,2002:float" ||
                             node.Tag() == "tag:yaml.org,2002:int");
}

double Number(const Context& c, const Field& f) {
  if (!IsPlainScalar(f.value)) Fail(c, f, "must be a number");
  const std::string& text = f.value.Scalar();
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+' && end - begin > 1 && begin[1] != '-') ++begin;
  std::string lower;
  for (const char* p = begin; p != end; ++p) lower += static_cast<char>(std::tolower(*p));
  if (lower == ".nan" || lower == ".inf" || lower == "-.inf") Fail(c, f, "must be finite");
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) Fail(c, f, "is out of the range of a double");
  if (ec != std::errc() || ptr != end) Fail(c, f, "must be a number");
  if (!std::isfinite(value)) Fail(c, f, "must be finite");
  return value;
}

double Positive(const Context& c, const Field& f) {
  const double v = Number(c, f);
  if (!(v > 0.0)) Fail(c, f, "must be > 0");
  return v;
}

double NonNegative(const Context& c, const Field& f) {
  const double v = Number(c, f);
  if (!(v >= 0.0)) Fail(c, f, "must be >= 0");
  return v;
}

int IntegerIn(const Context& c, const Field& f, int lo, int hi) {
  if (!IsPlainScalar(f.value)) Fail(c, f, "must be an integer");
  const std::string& text = f.value.Scalar();
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (end - begin > 1 && *begin == '+' && begin[1] != '-') ++begin;
  long long value = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::invalid_argument || ptr != end) Fail(c, f, "must be an integer");
  if (ec != std::errc() || value < lo || value > hi) {
    Fail(c, f, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<int>(value);
}

std::uint64_t Unsigned(const Context& c, const Field& f) {
  if (!IsPlainScalar(f.value)) Fail(c, f, "must be an unsigned integer");
  const std::string& text = f.value.Scalar();
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (end - begin > 1 && *begin == '+') ++begin;
  std::uint64_t value = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) Fail(c, f, "is out of the range of a 64-bit unsigned integer");
  if (ec != std::errc() || ptr != end) Fail(c, f, "must be an unsigned integer");
  return value;
}

std::string String(const Context& c, const Field& f) {
  if (!f.value.IsScalar()) Fail(c, f, "must be a string");
  return f.value.Scalar();
}

std::string NonEmptyString(const Context& c, const Field& f) {
  std::string s = String(c, f);
  if (s.empty()) Fail(c, f, "must not be empty");
  return s;
}

template <typename E>
E Enum(const Context& c, const Field& f, std::initializer_list<E> values) {
  const std::string text = String(c, f);
  std::string names;
  for (E v : values) {
    if (text == core::ToString(v)) return v;
    names += (names.empty() ? "" : ", ") + std::string(core::ToString(v));
  }
  Fail(c, f, "must be one of: " + names);
}

Eigen::Vector3d Vector3(Context& c, const Field& f) {
  if (!f.value.IsSequence() || f.value.size() != 3) {
    Fail(c, f, "must be a sequence of 3 numbers [x, y, z]");
  }
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i) v[static_cast<Eigen::Index>(i)] = Number(c, Element(c, f, i));
  return v;
}

void ReadSensor(Context& c, const Field& f, core::SensorConfig& s) {
  const MapReader r(c, f, {"range_m", "camera_sigma_rad", "range_sigma_m", "airspeed_sigma_mps",
                           "position_sigma_m", "confidence_k"});
  if (auto x = r.Get("range_m")) s.range_m = Positive(c, *x);
  if (auto x = r.Get("camera_sigma_rad")) s.camera_sigma_rad = NonNegative(c, *x);
  if (auto x = r.Get("range_sigma_m")) s.range_sigma_m = NonNegative(c, *x);
  if (auto x = r.Get("airspeed_sigma_mps")) s.airspeed_sigma_mps = NonNegative(c, *x);
  if (auto x = r.Get("position_sigma_m")) s.position_sigma_m = NonNegative(c, *x);
  if (auto x = r.Get("confidence_k")) s.confidence_k = Positive(c, *x);
}

void ReadEstimator(Context& c, const Field& f, core::EstimatorConfig& e) {
  using M = core::VelocityEstimatorMode;
  const MapReader r(c, f, {"mode", "window_samples", "rel_accel_bound_mps2"});
  if (auto x = r.Get("mode")) e.mode = Enum(c, *x, {M::kPaperDifference, M::kSetMembership});
  if (auto x = r.Get("window_samples")) e.window_samples = IntegerIn(c, *x, 1, 100);
  if (auto x = r.Get("rel_accel_bound_mps2")) e.rel_accel_bound_mps2 = NonNegative(c, *x);
}

void ReadAvoidance(Context& c, const Field& f, core::AvoidanceConfig& a) {
  using core::AvoidanceMode;
  using core::CorrectionForm;
  using core::EmptyIntersectionPolicy;
  using core::IntersectionSpace;
  using core::ThreatTrigger;
  const MapReader r(c, f, {"mode", "trigger", "safety_factor", "intersection_space", "empty_policy",
                           "correction", "head_on_fraction", "tau_horizon_s"});
  if (auto x = r.Get("mode")) {
    a.mode = Enum(c, *x, {AvoidanceMode::kOff, AvoidanceMode::kPoint, AvoidanceMode::kInterval});
  }
  if (auto x = r.Get("trigger")) {
    a.trigger = Enum(c, *x, {ThreatTrigger::kSup, ThreatTrigger::kMid, ThreatTrigger::kInf});
  }
  if (auto x = r.Get("safety_factor")) a.safety_factor = NonNegative(c, *x);
  if (auto x = r.Get("intersection_space")) {
    a.intersection_space = Enum(c, *x, {IntersectionSpace::kVector, IntersectionSpace::kAngle});
  }
  if (auto x = r.Get("empty_policy")) {
    a.empty_policy =
        Enum(c, *x, {EmptyIntersectionPolicy::kStop, EmptyIntersectionPolicy::kSkip});
  }
  if (auto x = r.Get("correction")) {
    a.correction = Enum(c, *x, {CorrectionForm::kLiteral, CorrectionForm::kConservative});
  }
  if (auto x = r.Get("head_on_fraction")) a.head_on_fraction = NonNegative(c, *x);
  if (auto x = r.Get("tau_horizon_s")) a.tau_horizon_s = Positive(c, *x);
}

void ReadControl(Context& c, const Field& f, core::ControlConfig& k) {
  const MapReader r(c, f, {"kp", "kd", "max_roll_accel_radps2", "max_pitch_accel_radps2",
                           "max_yaw_accel_radps2", "max_rate_radps", "max_pitch_rad"});
  if (auto x = r.Get("kp")) k.kp = NonNegative(c, *x);
  if (auto x = r.Get("kd")) k.kd = NonNegative(c, *x);
  if (auto x = r.Get("max_roll_accel_radps2")) k.max_roll_accel_radps2 = Positive(c, *x);
  if (auto x = r.Get("max_pitch_accel_radps2")) k.max_pitch_accel_radps2 = Positive(c, *x);
  if (auto x = r.Get("max_yaw_accel_radps2")) k.max_yaw_accel_radps2 = Positive(c, *x);
  if (auto x = r.Get("max_rate_radps")) k.max_rate_radps = Positive(c, *x);
  if (auto x = r.Get("max_pitch_rad")) k.max_pitch_rad = Positive(c, *x);
}

core::AlgorithmConfig ReadAlgorithm(Context& c, const Field& f) {
  const MapReader r(c, f, {"preset", "sensor", "estimator", "avoidance", "control"});
  core::AlgorithmConfig a;
  // The preset sets every default first, whatever the key order in the file.
  if (auto x = r.Get("preset")) {
    const auto preset = core::PresetConfig(String(c, *x));
    if (!preset) {
      std::string names;
      for (const auto& n : core::PresetNames()) names += (names.empty() ? "" : ", ") + n;
      Fail(c, *x, "unknown preset, expected one of: " + names);
    }
    a = *preset;
  }
  if (auto x = r.Get("sensor")) ReadSensor(c, *x, a.sensor);
  if (auto x = r.Get("estimator")) ReadEstimator(c, *x, a.estimator);
  if (auto x = r.Get("avoidance")) ReadAvoidance(c, *x, a.avoidance);
  if (auto x = r.Get("control")) ReadControl(c, *x, a.control);
  return a;
}

core::AgentSpec ReadAgent(Context& c, const Field& f) {
  const MapReader r(c, f, {"name", "radius_m", "speed_mps", "position_enu_m", "velocity_enu_mps",
                           "waypoints_enu_m"});
  core::AgentSpec a;
  a.name = NonEmptyString(c, r.Need("name"));
  if (auto x = r.Get("radius_m")) a.radius_m = Positive(c, *x);
  if (auto x = r.Get("speed_mps")) a.speed_mps = Positive(c, *x);
  a.position_enu_m = Vector3(c, r.Need("position_enu_m"));
  // A zero direction is left to core::ValidateScenario, which owns the threshold.
  a.velocity_enu_mps = Vector3(c, r.Need("velocity_enu_mps"));
  const Field waypoints = r.Need("waypoints_enu_m");
  if (!waypoints.value.IsSequence() || waypoints.value.size() == 0) {
    Fail(c, waypoints, "must be a non-empty sequence of [x, y, z]");
  }
  for (std::size_t i = 0; i < waypoints.value.size(); ++i) {
    a.waypoints_enu_m.push_back(Vector3(c, Element(c, waypoints, i)));
  }
  return a;
}

core::Scenario ReadScenario(Context& c, const YAML::Node& root) {
  const Field doc{root, root.Mark(), ""};
  c.marks[""] = root.Mark();
  const MapReader r(c, doc, {"name", "description", "dt_s", "duration_s", "waypoint_tolerance_m",
                             "seed", "algorithm", "perturbation", "agents"});
  core::Scenario s;
  s.name = NonEmptyString(c, r.Need("name"));
  if (auto x = r.Get("description")) s.description = String(c, *x);
  if (auto x = r.Get("dt_s")) s.dt_s = Positive(c, *x);
  if (auto x = r.Get("duration_s")) s.duration_s = Positive(c, *x);
  if (auto x = r.Get("waypoint_tolerance_m")) s.waypoint_tolerance_m = NonNegative(c, *x);
  if (auto x = r.Get("seed")) s.default_seed = Unsigned(c, *x);
  if (auto x = r.Get("algorithm")) s.algorithm = ReadAlgorithm(c, *x);
  if (auto x = r.Get("perturbation")) {
    const MapReader p(c, *x, {"position_sigma_m", "velocity_sigma_mps"});
    if (auto y = p.Get("position_sigma_m")) s.perturbation.position_sigma_m = NonNegative(c, *y);
    if (auto y = p.Get("velocity_sigma_mps")) {
      s.perturbation.velocity_sigma_mps = NonNegative(c, *y);
    }
  }
  const Field agents = r.Need("agents");
  if (!agents.value.IsSequence() || agents.value.size() == 0) {
    Fail(c, agents, "must be a non-empty sequence of agents");
  }
  for (std::size_t i = 0; i < agents.value.size(); ++i) {
    s.agents.push_back(ReadAgent(c, Element(c, agents, i)));
  }
  return s;
}

// An issue's key may be one the file leaves to its default (or a whole
// agent): point at the nearest enclosing key that is written.
YAML::Mark MarkOf(const Context& c, std::string path) {
  for (;;) {
    const auto it = c.marks.find(path);
    if (it != c.marks.end()) return it->second;
    if (path.empty()) return YAML::Mark::null_mark();
    const std::size_t cut = path.back() == ']' ? path.rfind('[') : path.rfind('.');
    path.erase(cut == std::string::npos ? 0 : cut);
  }
}

void Validate(const Context& c, const core::Scenario& s) {
  const std::vector<core::ScenarioIssue> issues = core::ValidateScenario(s);
  if (issues.empty()) return;
  std::string what;
  for (const auto& issue : issues) {
    if (!what.empty()) what += "\n";
    what += Where(c.source, MarkOf(c, issue.key_path)) + ": " + ShownPath(issue.key_path) + ": " +
            OneLine(issue.message, kNoLimit);
  }
  throw ConfigError(what);
}

// Shortest text that reads back as the same double (std::to_chars guarantees it).
std::string Num(double v) {
  std::array<char, 64> buf{};
  const auto result = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), result.ptr);
}

std::string Vec(const Eigen::Vector3d& v) {
  return "[" + Num(v.x()) + ", " + Num(v.y()) + ", " + Num(v.z()) + "]";
}

std::string Quoted(const std::string& s) {
  static const char* const kHex = "0123456789ABCDEF";
  std::string out = "\"";
  for (char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 0xf];
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

}  // namespace

void CheckConfigText(const std::string& text, const std::string& source_name) {
  int line = 1;
  int column = 1;
  const auto fail = [&](const std::string& what, unsigned char byte) {
    static const char* const kHex = "0123456789abcdef";
    throw ConfigError(source_name + ":" + std::to_string(line) + ":" + std::to_string(column) + ": (text): " +
                      what + " (got byte 0x" + kHex[byte >> 4] + kHex[byte & 0xf] + ")");
  };
  std::size_t i = 0;
  // A byte order mark is allowed at the start.
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) i = 3;
  while (i < text.size()) {
    const auto b = static_cast<unsigned char>(text[i]);
    if (b < 0x80) {
      if ((b < 0x20 && b != '\t' && b != '\n' && b != '\r') || b == 0x7f) fail("control character", b);
      ++i;
      if (b == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
      continue;
    }
    // Multi-byte UTF-8: the lead byte gives the length; no overlong forms,
    // no surrogates, nothing above U+10FFFF.
    std::size_t n = 0;
    std::uint32_t cp = 0;
    if (b >= 0xC2 && b <= 0xDF) {
      n = 2;
      cp = b & 0x1F;
    } else if (b >= 0xE0 && b <= 0xEF) {
      n = 3;
      cp = b & 0x0F;
    } else if (b >= 0xF0 && b <= 0xF4) {
      n = 4;
      cp = b & 0x07;
    } else {
      fail("not UTF-8 text", b);
    }
    if (i + n > text.size()) fail("not UTF-8 text (truncated sequence)", b);
    for (std::size_t k = 1; k < n; ++k) {
      const auto cb = static_cast<unsigned char>(text[i + k]);
      if ((cb & 0xC0) != 0x80) fail("not UTF-8 text", cb);
      cp = (cp << 6) | (cb & 0x3F);
    }
    const bool overlong = (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000);
    if (overlong || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) fail("not UTF-8 text", b);
    i += n;
    ++column;
  }
  // yaml-cpp 0.7 loops without end, allocating, on a line whose first token
  // is ',' outside a flow collection (found by fuzzing: e.g. " a: 1\n,").
  // Refuse it here as a syntax error. A light scan: flow depth, quoted
  // scalars and block scalars (| and >) are followed; comments skipped.
  int depth = 0;             // [ { nesting
  char quote = 0;            // open ' or " spanning lines
  int block_indent = -1;     // inside a block scalar: indentation of its parent line
  line = 1;
  for (std::size_t start = 0; start < text.size(); ++line) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::size_t first = text.find_first_not_of(" \t\r", start);
    const int indent = static_cast<int>((first < end ? first : end) - start);
    if (block_indent >= 0) {
      if (first >= end || indent > block_indent) {
        start = end + 1;
        continue;
      }
      block_indent = -1;
    }
    if (quote == 0 && depth == 0 && first < end && text[first] == ',') {
      throw ConfigError(source_name + ":" + std::to_string(line) + ":" + std::to_string(indent + 1) +
                        ": (yaml): syntax error: ',' outside a flow collection");
    }
    std::size_t last = std::string::npos;  // last significant character of the line
    for (std::size_t k = start; k < end; ++k) {
      const char ch = text[k];
      if (quote != 0) {
        if (quote == '"' && ch == '\\') {
          ++k;
        } else if (ch == quote) {
          if (quote == '\'' && k + 1 < end && text[k + 1] == '\'') {
            ++k;
          } else {
            quote = 0;
          }
        }
        last = k;
        continue;
      }
      if (ch == '#' && (k == start || text[k - 1] == ' ' || text[k - 1] == '\t')) break;
      // Outside a flow collection a ',' is only ever part of a plain scalar
      // ("a, b"); a plain scalar cannot start with one. So a ',' right after
      // the line's indentation, a closing bracket or quote, or an indicator
      // ("- ", ": ", "? ") is a syntax error, and the one yaml-cpp loops on.
      if (depth == 0 && ch == ',') {
        const std::size_t prev = k == start ? std::string::npos : text.find_last_not_of(" \t\r", k - 1);
        const bool none = prev == std::string::npos || prev < start;
        const bool closer = !none && std::strchr("]}\"'", text[prev]) != nullptr;
        const bool indicator = !none && std::strchr(":-?", text[prev]) != nullptr && prev + 1 < k &&
                               (text[prev + 1] == ' ' || text[prev + 1] == '\t');
        if (none || closer || indicator) {
          throw ConfigError(source_name + ":" + std::to_string(line) + ":" + std::to_string(k - start + 1) +
                            ": (yaml): syntax error: ',' outside a flow collection");
        }
      }
      // A tag, anchor or alias followed by ',' ("!x ,", "&a ,") loops the same way.
      // Only where a node starts: first on the line or after ':', '-' or '?'
      // (not inside a plain scalar such as "see *note*, ok").
      const std::size_t before = k == start ? std::string::npos : text.find_last_not_of(" \t", k - 1);
      const bool node_start = before == std::string::npos || before < start ||
                              std::strchr(":-?", text[before]) != nullptr;
      if (depth == 0 && (ch == '!' || ch == '&' || ch == '*') && node_start &&
          (k == start || text[k - 1] == ' ' || text[k - 1] == '\t')) {
        std::size_t t = k + 1;
        while (t < end && text[t] != ' ' && text[t] != '\t' && text[t] != ',') ++t;
        while (t < end && (text[t] == ' ' || text[t] == '\t')) ++t;
        if (t < end && text[t] == ',') {
          throw ConfigError(source_name + ":" + std::to_string(line) + ":" + std::to_string(t - start + 1) +
                            ": (yaml): syntax error: ',' outside a flow collection");
        }
      }
      if ((ch == '"' || ch == '\'') && (k == start || std::strchr(" \t[{,:-?", text[k - 1]) != nullptr)) {
        quote = ch;
      } else if (ch == '[' || ch == '{') {
        ++depth;
      } else if ((ch == ']' || ch == '}') && depth > 0) {
        --depth;
      }
      if (ch != ' ' && ch != '\t' && ch != '\r') last = k;
    }
    if (quote == 0 && depth == 0 && last != std::string::npos) {
      // "key: |", "- >-", "|2": a block scalar follows.
      std::size_t k = last;
      while (k > start && (std::isdigit(static_cast<unsigned char>(text[k])) || text[k] == '-' || text[k] == '+')) --k;
      if ((text[k] == '|' || text[k] == '>') && (k == start || text[k - 1] == ' ' || text[k - 1] == '\t')) {
        block_indent = indent;
      }
    }
    start = end + 1;
  }
}

namespace {

// Notes where each document starts; builds nothing.
class DocumentMarks : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

YamlDocuments CountYamlDocuments(const std::string& text, const std::string& source_name) {
  YamlDocuments d;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentMarks marks;
    while (d.count < 2 && parser.HandleNextDocument(marks)) ++d.count;
    if (d.count == 2 && marks.starts.size() >= 2) {
      d.second_line = marks.starts[1].line + 1;
      d.second_column = marks.starts[1].column + 1;
    }
  } catch (const YAML::Exception& e) {
    throw ConfigError(Where(source_name, e.mark) + ": (yaml): syntax error: " + OneLine(e.msg));
  }
  return d;
}

core::Scenario LoadScenarioText(const std::string& text, const std::string& source_name) {
  CheckConfigText(text, source_name);
  Context c{source_name, {}};
  const YamlDocuments docs = CountYamlDocuments(text, source_name);
  if (docs.count == 0) {
    throw ConfigError(source_name + ":1:1: (document): must be a mapping (got an empty document)");
  }
  if (docs.count > 1) {
    throw ConfigError(source_name + ":" + std::to_string(docs.second_line) + ":" +
                      std::to_string(docs.second_column) +
                      ": (document): must be a single YAML document (got more than one)");
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(Where(source_name, e.mark) + ": (yaml): syntax error: " + OneLine(e.msg));
  }
  core::Scenario s;
  try {
    s = ReadScenario(c, root);
  } catch (const YAML::Exception& e) {  // not expected: every node is type-checked before use
    throw ConfigError(Where(source_name, e.mark) + ": (yaml): " + OneLine(e.msg));
  }
  Validate(c, s);
  return s;
}

std::string ReadConfigFile(const std::string& path) {
  constexpr std::size_t kMaxConfigBytes = std::size_t{64} << 20;
  errno = 0;
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                             &std::fclose);
  const int open_errno = errno;
  if (!file) {
    throw ConfigError(path + ":1:1: (file): cannot open: " +
                      std::generic_category().message(open_errno));
  }
  std::string text;
  std::array<char, 1 << 16> buf{};
  std::size_t n = 0;
  errno = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), file.get())) > 0) {
    text.append(buf.data(), n);
    // Bounds the memory a wrong path (say /dev/zero) can take.
    if (text.size() > kMaxConfigBytes) {
      throw ConfigError(path + ":1:1: (file): larger than " + std::to_string(kMaxConfigBytes >> 20) +
                        " MiB, not a configuration file");
    }
  }
  const int read_errno = errno;
  if (std::ferror(file.get()) != 0) {
    throw ConfigError(path + ":1:1: (file): cannot read: " +
                      std::generic_category().message(read_errno));
  }
  return text;
}

core::Scenario LoadScenarioFile(const std::string& path) {
  return LoadScenarioText(ReadConfigFile(path), path);
}

std::string ScenarioToYaml(const core::Scenario& s) {
  const core::AlgorithmConfig& a = s.algorithm;
  std::string y;
  const auto line = [&y](const std::string& indent, const char* key, const std::string& value) {
    y += indent + key + ":" + (value.empty() ? "" : " " + value) + "\n";
  };
  line("", "name", Quoted(s.name));
  line("", "description", Quoted(s.description));
  line("", "dt_s", Num(s.dt_s));
  line("", "duration_s", Num(s.duration_s));
  line("", "waypoint_tolerance_m", Num(s.waypoint_tolerance_m));
  line("", "seed", std::to_string(s.default_seed));
  line("", "algorithm", "");
  line("  ", "sensor", "");
  line("    ", "range_m", Num(a.sensor.range_m));
  line("    ", "camera_sigma_rad", Num(a.sensor.camera_sigma_rad));
  line("    ", "range_sigma_m", Num(a.sensor.range_sigma_m));
  line("    ", "airspeed_sigma_mps", Num(a.sensor.airspeed_sigma_mps));
  line("    ", "position_sigma_m", Num(a.sensor.position_sigma_m));
  line("    ", "confidence_k", Num(a.sensor.confidence_k));
  line("  ", "estimator", "");
  line("    ", "mode", core::ToString(a.estimator.mode));
  line("    ", "window_samples", std::to_string(a.estimator.window_samples));
  line("    ", "rel_accel_bound_mps2", Num(a.estimator.rel_accel_bound_mps2));
  line("  ", "avoidance", "");
  line("    ", "mode", core::ToString(a.avoidance.mode));
  line("    ", "trigger", core::ToString(a.avoidance.trigger));
  line("    ", "safety_factor", Num(a.avoidance.safety_factor));
  line("    ", "intersection_space", core::ToString(a.avoidance.intersection_space));
  line("    ", "empty_policy", core::ToString(a.avoidance.empty_policy));
  line("    ", "correction", core::ToString(a.avoidance.correction));
  line("    ", "head_on_fraction", Num(a.avoidance.head_on_fraction));
  line("    ", "tau_horizon_s", Num(a.avoidance.tau_horizon_s));
  line("  ", "control", "");
  line("    ", "kp", Num(a.control.kp));
  line("    ", "kd", Num(a.control.kd));
  line("    ", "max_roll_accel_radps2", Num(a.control.max_roll_accel_radps2));
  line("    ", "max_pitch_accel_radps2", Num(a.control.max_pitch_accel_radps2));
  line("    ", "max_yaw_accel_radps2", Num(a.control.max_yaw_accel_radps2));
  line("    ", "max_rate_radps", Num(a.control.max_rate_radps));
  line("    ", "max_pitch_rad", Num(a.control.max_pitch_rad));
  line("", "perturbation", "");
  line("  ", "position_sigma_m", Num(s.perturbation.position_sigma_m));
  line("  ", "velocity_sigma_mps", Num(s.perturbation.velocity_sigma_mps));
  line("", "agents", s.agents.empty() ? "[]" : "");
  for (const core::AgentSpec& agent : s.agents) {
    line("  - ", "name", Quoted(agent.name));
    line("    ", "radius_m", Num(agent.radius_m));
    line("    ", "speed_mps", Num(agent.speed_mps));
    line("    ", "position_enu_m", Vec(agent.position_enu_m));
    line("    ", "velocity_enu_mps", Vec(agent.velocity_enu_mps));
    line("    ", "waypoints_enu_m", agent.waypoints_enu_m.empty() ? "[]" : "");
    for (const Eigen::Vector3d& w : agent.waypoints_enu_m) y += "      - " + Vec(w) + "\n";
  }
  return y;
}

}  // namespace uavsim::loader
