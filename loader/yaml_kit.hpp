// The strict-YAML reading kit of loader/ (internal: only loader/'s sources
// include it, so yaml-cpp stays private to the library). One parsed file is
// a Reader: the text guard and the one-document rule run first, then every
// value is type- and range-checked before use, and every failure throws
// ConfigError in the one message shape
//   source:line:column: key.path: rule (got value)
// A position points at the key rather than the value (yaml-cpp gives a null
// value, `key:` with nothing after it, the mark of the next token).
#pragma once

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

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "loader/config_error.hpp"

namespace uavsim::loader::kit {

// A value together with where its key is written and its key path.
struct Field {
  YAML::Node value;
  YAML::Mark mark;
  std::string path;
};

// "source:line:column: (yaml): syntax error: MESSAGE" for a yaml-cpp exception.
std::string YamlSyntaxError(const std::string& source, const YAML::Mark& mark, const std::string& msg);

// A scalar that may be read as a number: plain, or tagged !!int / !!float
// (a quoted "2.5" is a string).
bool IsPlainNumber(const YAML::Node& node);

// A value roughly as written, on one line ("[1, 2]", "{a: 1}", "\"60\"" for a
// quoted scalar, "null").
std::string Describe(const YAML::Node& node);

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}
  const std::string& source() const { return source_; }

  // The text guard (CheckConfigText), exactly one YAML document, then the
  // parse; the root as a Field with the empty path ("(document)").
  // No document: "source:1:1: (document): must be a mapping (got an empty
  // document)"; more than one: at the second's start, "(document): must be a
  // single YAML document (got more than one)".
  Field Parse(const std::string& text);

  // "source:line:column" of a mark (1:1 for a null mark).
  std::string Where(const YAML::Mark& mark) const;

  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& path, const std::string& what,
                         const std::string& got) const;
  [[noreturn]] void Fail(const Field& f, const std::string& what) const;

  // Scalars. A number must be written as one: a quoted "2.5" is a string;
  // YAML's .nan/.inf and anything out of range of the type are errors.
  double Number(const Field& f) const;
  double Positive(const Field& f) const;     // > 0
  double NonNegative(const Field& f) const;  // >= 0
  int IntegerIn(const Field& f, int lo, int hi) const;
  std::uint64_t Unsigned(const Field& f) const;
  bool Bool(const Field& f) const;  // true | false
  std::string String(const Field& f) const;
  std::string NonEmptyString(const Field& f) const;
  // One of `values`, by its core::ToString name (found by ADL).
  template <typename E>
  E Enum(const Field& f, const std::vector<E>& values) const;

  // Element `index` of a sequence field, with the path "path[index]".
  Field Element(const Field& seq, std::size_t index);
  // [x, y, z] of three numbers.
  Eigen::Vector3d Vector3(const Field& f);

  // Key paths seen while reading, so that checks made later on plain structs
  // (core::ValidateScenario) can point into the file: the mark of `path`, or
  // of its nearest enclosing key that is written (an issue's key may be one
  // the file leaves to its default).
  void Note(const std::string& path, const YAML::Mark& mark) { marks_[path] = mark; }
  YAML::Mark MarkOf(std::string path) const;

 private:
  std::string source_;
  std::map<std::string, YAML::Mark> marks_;
};

// One mapping: rejects non-mappings, non-scalar keys, duplicate keys and keys
// outside `allowed` (unless `allowed` is empty: any key) up front, before any
// value is used.
class MapReader {
 public:
  struct Entry {
    std::string key;
    Field field;
  };
  MapReader(Reader& r, const Field& f, const std::vector<std::string>& allowed);
  std::optional<Field> Get(const std::string& key) const;
  // "missing required key" at the mapping's position.
  Field Need(const std::string& key) const;
  const std::vector<Entry>& entries() const { return entries_; }  // in file order

 private:
  Reader& r_;
  std::string path_;
  YAML::Mark mark_;
  std::vector<Entry> entries_;
  std::map<std::string, std::size_t> index_;  // key -> entries_ index
};

template <typename E>
E Reader::Enum(const Field& f, const std::vector<E>& values) const {
  const std::string text = String(f);
  std::string names;
  for (E v : values) {
    if (text == ToString(v)) return v;
    names += (names.empty() ? "" : ", ") + std::string(ToString(v));
  }
  Fail(f, "must be one of: " + names);
}

}  // namespace uavsim::loader::kit
