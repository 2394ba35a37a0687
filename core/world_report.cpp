#include "core/world_report.hpp"

#include <array>
#include <charconv>
#include <cstdio>
#include <map>
#include <system_error>

namespace uavsim::core {
namespace {

constexpr const char* kHex = "0123456789abcdef";

bool NeedsQuotes(const std::string& v) {
  if (v.empty()) return true;
  for (char ch : v) {
    const auto u = static_cast<unsigned char>(ch);
    if (u <= 0x20 || u == 0x7f || ch == '=' || ch == '"' || ch == '\\') return true;
  }
  return false;
}

std::string Number(double v) {
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), r.ptr);
}

template <typename T>
bool ParseUnsigned(const std::string& text, T& out, int base = 10) {
  if (text.empty() || text[0] == '+' || text[0] == '-') return false;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), out, base);
  return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

bool ParseDouble(const std::string& text, double& out) {
  if (text.empty()) return false;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
  return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

bool ParseHex16(const std::string& text, std::uint64_t& out) {
  return text.size() == 16 && ParseUnsigned(text, out, 16);
}

template <typename T>
bool ParseRatio(const std::string& text, T& a, T& b) {
  const std::size_t slash = text.find('/');
  return slash != std::string::npos && ParseUnsigned(text.substr(0, slash), a) &&
         ParseUnsigned(text.substr(slash + 1), b);
}

// "KIND key=value key=value ..." -> the values by key; nullopt if the line
// is of another kind, a value is malformed or a key repeats.
std::optional<std::map<std::string, std::string>> KeyValues(const std::string& line, const std::string& kind) {
  if (line.compare(0, kind.size() + 1, kind + " ") != 0) return std::nullopt;
  std::map<std::string, std::string> kv;
  std::size_t i = kind.size() + 1;
  while (i < line.size()) {
    if (line[i] == ' ') {
      ++i;
      continue;
    }
    const std::size_t eq = line.find('=', i);
    if (eq == std::string::npos) return std::nullopt;
    const std::string key = line.substr(i, eq - i);
    if (key.empty() || key.find(' ') != std::string::npos) return std::nullopt;
    std::size_t end = eq + 1;
    if (end < line.size() && line[end] == '"') {
      for (++end; end < line.size() && line[end] != '"'; ++end) {
        if (line[end] == '\\') ++end;
      }
      if (end >= line.size()) return std::nullopt;  // open quote
      ++end;
    } else {
      end = std::min(line.find(' ', end), line.size());
    }
    const std::optional<std::string> value = UnquoteReportValue(line.substr(eq + 1, end - eq - 1));
    if (!value || !kv.emplace(key, *value).second) return std::nullopt;
    i = end;
  }
  return kv;
}

}  // namespace

bool WorldOutcomeReport::operator==(const WorldOutcomeReport& o) const {
  return run_id == o.run_id && scenario == o.scenario && seed == o.seed && steps == o.steps &&
         duration_s == o.duration_s && collisions == o.collisions && waypoints_reached == o.waypoints_reached &&
         waypoints_total == o.waypoints_total && lost == o.lost && end == o.end && state_hash == o.state_hash &&
         wall_s == o.wall_s && steps_per_s == o.steps_per_s && rejected == o.rejected;
}

bool WorldJoinFailedReport::operator==(const WorldJoinFailedReport& o) const {
  return agents == o.agents && agents_wanted == o.agents_wanted && monitors == o.monitors &&
         monitors_wanted == o.monitors_wanted;
}

WorldOutcomeReport OutcomeReportOf(const Outcome& o, std::uint64_t run_id, std::uint32_t lost, double wall_s,
                                   std::uint64_t rejected) {
  WorldOutcomeReport r;
  r.run_id = run_id;
  r.scenario = o.scenario;
  r.seed = o.seed;
  r.steps = o.steps;
  r.duration_s = o.duration_s;
  r.collisions = o.collisions;
  r.waypoints_reached = o.waypoints_reached;
  r.waypoints_total = o.waypoints_total;
  r.lost = lost;
  r.end = ToString(o.end_reason);
  r.state_hash = o.state_hash;
  r.wall_s = wall_s;
  r.steps_per_s = wall_s > 0 ? static_cast<double>(o.steps) / wall_s : 0.0;
  r.rejected = rejected;
  return r;
}

std::string QuoteReportValue(const std::string& value) {
  if (!NeedsQuotes(value)) return value;
  std::string out = "\"";
  for (char ch : value) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\r') {
      out += "\\r";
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

std::optional<std::string> UnquoteReportValue(const std::string& text) {
  if (text.empty() || text[0] != '"') return text;
  if (text.size() < 2 || text.back() != '"') return std::nullopt;
  std::string out;
  for (std::size_t i = 1; i + 1 < text.size(); ++i) {
    if (text[i] != '\\') {
      if (text[i] == '"') return std::nullopt;
      out += text[i];
      continue;
    }
    if (++i + 1 >= text.size()) return std::nullopt;  // a backslash before the closing quote
    switch (text[i]) {
      case '"': out += '"'; break;
      case '\\': out += '\\'; break;
      case 'n': out += '\n'; break;
      case 'r': out += '\r'; break;
      case 't': out += '\t'; break;
      case 'x': {
        unsigned byte = 0;
        if (i + 3 >= text.size() || !ParseUnsigned(text.substr(i + 1, 2), byte, 16)) return std::nullopt;
        out += static_cast<char>(byte);
        i += 2;
        break;
      }
      default: return std::nullopt;
    }
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> ReportFields(const WorldOutcomeReport& r) {
  return {{"run", Hex16(r.run_id)},
          {"scenario", r.scenario},
          {"seed", std::to_string(r.seed)},
          {"steps", std::to_string(r.steps)},
          {"duration_s", Number(r.duration_s)},
          {"collisions", std::to_string(r.collisions)},
          {"waypoints", std::to_string(r.waypoints_reached) + "/" + std::to_string(r.waypoints_total)},
          {"lost", std::to_string(r.lost)},
          {"end", r.end},
          {"state_hash", Hex16(r.state_hash)},
          {"wall_s", Number(r.wall_s)},
          {"steps_per_s", Number(r.steps_per_s)},
          {"rejected", std::to_string(r.rejected)}};
}

std::string FormatReport(const WorldOutcomeReport& r) {
  std::string line = "outcome";
  for (const auto& [key, value] : ReportFields(r)) line += " " + key + "=" + QuoteReportValue(value);
  return line;
}

std::string FormatReport(const WorldProgressReport& r) {
  return "progress " + std::to_string(r.step) + " " + std::to_string(r.total);
}

std::string FormatReport(const WorldJoinFailedReport& r) {
  return "join-failed agents=" + std::to_string(r.agents) + "/" + std::to_string(r.agents_wanted) +
         " monitors=" + std::to_string(r.monitors) + "/" + std::to_string(r.monitors_wanted);
}

std::optional<WorldOutcomeReport> ParseOutcomeReport(const std::string& line) {
  const auto kv = KeyValues(line, "outcome");
  if (!kv) return std::nullopt;
  const auto get = [&kv](const char* key) -> const std::string* {
    const auto it = kv->find(key);
    return it == kv->end() ? nullptr : &it->second;
  };
  for (const char* key : {"run", "scenario", "seed", "steps", "duration_s", "collisions", "waypoints", "lost", "end",
                          "state_hash", "wall_s", "steps_per_s", "rejected"}) {
    if (get(key) == nullptr) return std::nullopt;
  }
  WorldOutcomeReport r;
  r.scenario = *get("scenario");
  r.end = *get("end");
  const bool ok = ParseHex16(*get("run"), r.run_id) && ParseUnsigned(*get("seed"), r.seed) &&
                  ParseUnsigned(*get("steps"), r.steps) && ParseDouble(*get("duration_s"), r.duration_s) &&
                  ParseUnsigned(*get("collisions"), r.collisions) &&
                  ParseRatio(*get("waypoints"), r.waypoints_reached, r.waypoints_total) &&
                  ParseUnsigned(*get("lost"), r.lost) && ParseHex16(*get("state_hash"), r.state_hash) &&
                  ParseDouble(*get("wall_s"), r.wall_s) && ParseDouble(*get("steps_per_s"), r.steps_per_s) &&
                  ParseUnsigned(*get("rejected"), r.rejected);
  if (!ok) return std::nullopt;
  return r;
}

std::optional<WorldProgressReport> ParseProgressReport(const std::string& line) {
  if (line.compare(0, 9, "progress ") != 0) return std::nullopt;
  const std::size_t space = line.find(' ', 9);
  if (space == std::string::npos) return std::nullopt;
  WorldProgressReport r;
  if (!ParseUnsigned(line.substr(9, space - 9), r.step) || !ParseUnsigned(line.substr(space + 1), r.total)) {
    return std::nullopt;
  }
  return r;
}

std::optional<WorldJoinFailedReport> ParseJoinFailedReport(const std::string& line) {
  const auto kv = KeyValues(line, "join-failed");
  if (!kv || kv->count("agents") == 0 || kv->count("monitors") == 0) return std::nullopt;
  WorldJoinFailedReport r;
  if (!ParseRatio(kv->at("agents"), r.agents, r.agents_wanted) ||
      !ParseRatio(kv->at("monitors"), r.monitors, r.monitors_wanted)) {
    return std::nullopt;
  }
  return r;
}

std::string FormatRunSummary(const WorldOutcomeReport& r) {
  char buf[128];
  std::string out = "outcome: " + QuoteReportValue(r.scenario) + " seed " + std::to_string(r.seed) + ": " +
                    std::to_string(r.steps) + " steps (";
  std::snprintf(buf, sizeof buf, "%.3f", r.duration_s);
  out += std::string(buf) + " s simulated), " + std::to_string(r.collisions) + " collisions, way-points " +
         std::to_string(r.waypoints_reached) + "/" + std::to_string(r.waypoints_total) + ", " + std::to_string(r.lost) +
         " lost, end " + r.end + "\n";
  out += "state hash: " + Hex16(r.state_hash) + "\n";
  std::snprintf(buf, sizeof buf, "wall time: %.3f s (%.1f steps/s)\n", r.wall_s, r.steps_per_s);
  return out + buf;
}

}  // namespace uavsim::core
