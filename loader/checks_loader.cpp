// The checks schema of `uavsim check`, on loader/'s reading kit.
#include "loader/checks_loader.hpp"

#include <cctype>

#include "loader/config_error.hpp"
#include "loader/config_text.hpp"
#include "loader/yaml_kit.hpp"

namespace uavsim::loader {
namespace {

using kit::Field;
using kit::MapReader;
using kit::Reader;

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

void ReadClearance(Reader& r, const Field& f, Checks& c) {
  if (!f.value.IsMap()) {
    if (!kit::IsPlainNumber(f.value))
      r.Fail(f, "must be a number (every pair) or a mapping {A1-A2: 3.0, default: 2.0}");
    c.min_clearance_default_m = r.Number(f);
    return;
  }
  const MapReader m(r, f, {});  // any key: agent pairs
  for (const MapReader::Entry& e : m.entries()) {
    if (e.key == "default") {
      c.min_clearance_default_m = r.Number(e.field);
      continue;
    }
    const std::size_t dash = e.key.find('-');
    if (dash == std::string::npos || dash == 0 || dash + 1 == e.key.size()) {
      r.Fail(e.field.mark, e.field.path, "must be 'default' or a pair of agent names 'A1-A2'", e.key);
    }
    c.min_clearance_pairs.push_back(
        {e.key, r.Number(e.field), r.Where(e.field.mark) + ": " + Escaped(e.field.path, 200)});
  }
  if (!c.min_clearance_default_m && c.min_clearance_pairs.empty()) r.Fail(f, "must name a pair or 'default'");
}

}  // namespace

Checks LoadChecksText(const std::string& text, const std::string& source_name) {
  Reader r(source_name);
  const Field doc = r.Parse(text);
  const MapReader m(r, doc,
                    {"no_collision", "min_clearance_m", "waypoints_reached_by_s", "state_hash",
                     "max_compute_us_per_step", "end_reason", "max_collided_runs"});
  if (m.entries().empty()) r.Fail(doc, "must hold at least one check");
  Checks c;
  c.source = source_name;
  for (const MapReader::Entry& e : m.entries()) {  // in file order: the first bad key is reported
    const Field& x = e.field;
    if (e.key == "no_collision") c.no_collision = r.Bool(x);
    if (e.key == "min_clearance_m") ReadClearance(r, x, c);
    if (e.key == "waypoints_reached_by_s") c.waypoints_reached_by_s = r.Positive(x);
    if (e.key == "state_hash") c.state_hash = HashText(r, x);
    if (e.key == "max_compute_us_per_step") c.max_compute_us_per_step = r.Positive(x);
    if (e.key == "max_collided_runs") c.max_collided_runs = r.Unsigned(x);
    if (e.key == "end_reason") {
      const std::string v = r.String(x);
      if (v != "all_arrived" && v != "time_limit" && v != "no_active_agents" && v != "aborted") {
        r.Fail(x, "must be one of: all_arrived, time_limit, no_active_agents, aborted");
      }
      c.end_reason = v;
    }
  }
  return c;
}

Checks LoadChecksFile(const std::string& path) { return LoadChecksText(ReadConfigFile(path), path); }

}  // namespace uavsim::loader
