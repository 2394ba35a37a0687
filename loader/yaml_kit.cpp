#include "loader/yaml_kit.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

#include "loader/config_text.hpp"

namespace uavsim::loader::kit {
namespace {

std::string ChildPath(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

bool IsPlainBool(const YAML::Node& node) {
  return node.IsScalar() && (node.Tag() == "?" || node.Tag() == "tag:yaml.org,2002:bool");
}

// The text of a number with a leading '+' dropped (std::from_chars takes none).
std::pair<const char*, const char*> Digits(const std::string& text) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (end - begin > 1 && *begin == '+' && begin[1] != '-') ++begin;
  return {begin, end};
}

}  // namespace

bool IsPlainNumber(const YAML::Node& node) {
  return node.IsScalar() &&
         (node.Tag() == "?" || node.Tag() == "tag:yaml.org,2002:float" || node.Tag() == "tag:yaml.org,2002:int");
}

std::string YamlSyntaxError(const std::string& source, const YAML::Mark& mark, const std::string& msg) {
  const int line = mark.is_null() ? 1 : mark.line + 1;
  const int column = mark.is_null() ? 1 : mark.column + 1;
  return ConfigMessage(Place(source, line, column), "(yaml)", "syntax error: " + Escaped(msg, 60));
}

// yaml-cpp's emitter would keep the node's block style and so span lines.
std::string Describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Scalar: return node.Tag() == "!" ? "\"" + node.Scalar() + "\"" : node.Scalar();
    case YAML::NodeType::Sequence: {
      std::string out = "[";
      for (auto it = node.begin(); it != node.end() && out.size() < 80; ++it) {
        out += (out.size() > 1 ? ", " : "") + Describe(*it);
      }
      return out + "]";
    }
    case YAML::NodeType::Map: {
      std::string out = "{";
      for (auto it = node.begin(); it != node.end() && out.size() < 80; ++it) {
        out += (out.size() > 1 ? ", " : "") + Describe(it->first) + ": " + Describe(it->second);
      }
      return out + "}";
    }
    case YAML::NodeType::Undefined: break;
  }
  return "nothing";
}

Field Reader::Parse(const std::string& text) {
  CheckConfigText(text, source_);
  const YamlDocuments docs = CountYamlDocuments(text, source_);
  if (docs.count == 0) {
    throw ConfigError(ConfigMessage(Place(source_, 1, 1), "", "must be a mapping", "an empty document"));
  }
  if (docs.count > 1) {
    throw ConfigError(ConfigMessage(Place(source_, docs.second_line, docs.second_column), "",
                                    "must be a single YAML document", "more than one"));
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(YamlSyntaxError(source_, e.mark, e.msg));
  }
  Note("", root.Mark());
  return Field{root, root.Mark(), ""};
}

std::string Reader::Where(const YAML::Mark& mark) const {
  return mark.is_null() ? Place(source_, 1, 1) : Place(source_, mark.line + 1, mark.column + 1);
}

void Reader::Fail(const YAML::Mark& mark, const std::string& path, const std::string& what,
                  const std::string& got) const {
  throw ConfigError(ConfigMessage(Where(mark), path, what, got));
}

void Reader::Fail(const Field& f, const std::string& what) const { Fail(f.mark, f.path, what, Describe(f.value)); }

double Reader::Number(const Field& f) const {
  if (!IsPlainNumber(f.value)) Fail(f, "must be a number");
  const auto [begin, end] = Digits(f.value.Scalar());
  std::string lower;
  for (const char* p = begin; p != end; ++p) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(*p)));
  // YAML's spellings of NaN and infinity (from_chars knows only "nan" and "inf").
  if (lower == ".nan" || lower == ".inf" || lower == "-.inf") Fail(f, "must be finite");
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) Fail(f, "is out of the range of a double");
  if (ec != std::errc() || ptr != end) Fail(f, "must be a number");
  if (!std::isfinite(value)) Fail(f, "must be finite");
  return value;
}

double Reader::Positive(const Field& f) const {
  const double v = Number(f);
  if (!(v > 0.0)) Fail(f, "must be > 0");
  return v;
}

double Reader::NonNegative(const Field& f) const {
  const double v = Number(f);
  if (!(v >= 0.0)) Fail(f, "must be >= 0");
  return v;
}

int Reader::IntegerIn(const Field& f, int lo, int hi) const {
  if (!IsPlainNumber(f.value)) Fail(f, "must be an integer");
  const auto [begin, end] = Digits(f.value.Scalar());
  long long value = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::invalid_argument || ptr != end) Fail(f, "must be an integer");
  if (ec != std::errc() || value < lo || value > hi) {
    Fail(f, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<int>(value);
}

std::uint64_t Reader::Unsigned(const Field& f) const {
  if (!IsPlainNumber(f.value)) Fail(f, "must be an unsigned integer");
  const std::string& text = f.value.Scalar();
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (end - begin > 1 && *begin == '+') ++begin;  // "+-1" is then refused by from_chars
  std::uint64_t value = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) Fail(f, "is out of the range of a 64-bit unsigned integer");
  if (ec != std::errc() || ptr != end) Fail(f, "must be an unsigned integer");
  return value;
}

bool Reader::Bool(const Field& f) const {
  if (IsPlainBool(f.value) && f.value.Scalar() == "true") return true;
  if (IsPlainBool(f.value) && f.value.Scalar() == "false") return false;
  Fail(f, "must be true or false");
}

std::string Reader::String(const Field& f) const {
  if (!f.value.IsScalar()) Fail(f, "must be a string");
  return f.value.Scalar();
}

std::string Reader::NonEmptyString(const Field& f) const {
  std::string s = String(f);
  if (s.empty()) Fail(f, "must not be empty");
  return s;
}

Field Reader::Element(const Field& seq, std::size_t index) {
  const YAML::Node node = seq.value[index];
  Field e{node, node.Mark().is_null() ? seq.mark : node.Mark(), seq.path + "[" + std::to_string(index) + "]"};
  Note(e.path, e.mark);
  return e;
}

Eigen::Vector3d Reader::Vector3(const Field& f) {
  if (!f.value.IsSequence() || f.value.size() != 3) Fail(f, "must be a sequence of 3 numbers [x, y, z]");
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i) v[static_cast<Eigen::Index>(i)] = Number(Element(f, i));
  return v;
}

YAML::Mark Reader::MarkOf(std::string path) const {
  for (;;) {
    const auto it = marks_.find(path);
    if (it != marks_.end()) return it->second;
    if (path.empty()) return YAML::Mark::null_mark();
    const std::size_t cut = path.back() == ']' ? path.rfind('[') : path.rfind('.');
    path.erase(cut == std::string::npos ? 0 : cut);
  }
}

MapReader::MapReader(Reader& r, const Field& f, const std::vector<std::string>& allowed) : r_(r), path_(f.path) {
  if (!f.value.IsMap()) r_.Fail(f, "must be a mapping");
  mark_ = f.value.Mark().is_null() ? f.mark : f.value.Mark();
  std::string names;
  for (const std::string& a : allowed) names += (names.empty() ? "" : ", ") + a;
  for (auto it = f.value.begin(); it != f.value.end(); ++it) {
    const YAML::Node key = it->first;  // copies: *it is a temporary proxy
    const YAML::Node value = it->second;
    if (!key.IsScalar()) r_.Fail(key.Mark(), path_, "keys must be strings", Describe(key));
    const std::string name = key.Scalar();
    const std::string child = ChildPath(path_, name);
    if (index_.count(name) != 0) r_.Fail(key.Mark(), child, "duplicate key", name);
    bool known = allowed.empty();
    for (const std::string& a : allowed) known = known || name == a;
    if (!known) r_.Fail(key.Mark(), child, "unknown key, expected one of: " + names, name);
    index_.emplace(name, entries_.size());
    entries_.push_back({name, Field{value, key.Mark(), child}});
    r_.Note(child, key.Mark());
  }
}

std::optional<Field> MapReader::Get(const std::string& key) const {
  const auto it = index_.find(key);
  if (it == index_.end()) return std::nullopt;
  return entries_[it->second].field;
}

Field MapReader::Need(const std::string& key) const {
  if (auto f = Get(key)) return *f;
  throw ConfigError(ConfigMessage(r_.Where(mark_), ChildPath(path_, key), "missing required key"));
}

}  // namespace uavsim::loader::kit
