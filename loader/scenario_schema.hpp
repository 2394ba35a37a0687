// The keys of the scenario's flat option structs (algorithm.sensor,
// .estimator, .avoidance, .control, .process_noise, and perturbation), each declared once
// with its name, member, range rule and written form; the scenario reader
// (scenario_loader.cpp) and the writer (scenario_writer.cpp) both walk these
// tables, so a key cannot be read but not written, or the other way round.
// Internal to loader/. How to add a key: see scenario_schema.cpp.
#pragma once

#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/scenario.hpp"
#include "loader/yaml_kit.hpp"

namespace uavsim::loader::schema {

template <typename S>
struct Key {
  std::string name;
  std::function<void(const kit::Reader&, const kit::Field&, S&)> read;
  std::function<std::string(const S&)> write;
};

// The shortest text that reads back as the same double (std::to_chars).
std::string FormatNumber(double v);

enum class Range { kPositive, kNonNegative };  // > 0, >= 0

template <typename S>
Key<S> Real(const char* name, double S::*member, Range range) {
  return {name,
          [member, range](const kit::Reader& r, const kit::Field& f, S& s) {
            s.*member = range == Range::kPositive ? r.Positive(f) : r.NonNegative(f);
          },
          [member](const S& s) { return FormatNumber(s.*member); }};
}

template <typename S>
Key<S> Integer(const char* name, int S::*member, int lo, int hi) {
  return {name,
          [member, lo, hi](const kit::Reader& r, const kit::Field& f, S& s) { s.*member = r.IntegerIn(f, lo, hi); },
          [member](const S& s) { return std::to_string(s.*member); }};
}

// An enum written by its core::ToString name; `values` are the accepted ones
// in the order the error message lists them.
template <typename S, typename E>
Key<S> Choice(const char* name, E S::*member, std::initializer_list<E> values) {
  const std::vector<E> list(values);
  return {name, [member, list](const kit::Reader& r, const kit::Field& f, S& s) { s.*member = r.Enum(f, list); },
          [member](const S& s) { return std::string(core::ToString(s.*member)); }};
}

const std::vector<Key<core::SensorConfig>>& SensorKeys();
const std::vector<Key<core::EstimatorConfig>>& EstimatorKeys();
const std::vector<Key<core::AvoidanceConfig>>& AvoidanceKeys();
const std::vector<Key<core::ControlConfig>>& ControlKeys();
const std::vector<Key<core::ProcessNoiseConfig>>& ProcessNoiseKeys();
const std::vector<Key<core::PerturbationConfig>>& PerturbationKeys();

// Reads the mapping `f` into `out`: a key not in `keys` is an error, a key
// not written keeps the value `out` already has (the default or the preset's).
template <typename S>
void ReadKeys(kit::Reader& r, const kit::Field& f, const std::vector<Key<S>>& keys, S& out) {
  std::vector<std::string> names;
  for (const Key<S>& k : keys) names.push_back(k.name);
  const kit::MapReader m(r, f, names);
  for (const Key<S>& k : keys) {
    if (auto x = m.Get(k.name)) k.read(r, *x, out);
  }
}

// Appends "INDENT name: value\n" for every key, in table order.
template <typename S>
void WriteKeys(std::string& yaml, const std::string& indent, const std::vector<Key<S>>& keys, const S& s) {
  for (const Key<S>& k : keys) yaml += indent + k.name + ": " + k.write(s) + "\n";
}

}  // namespace uavsim::loader::schema
