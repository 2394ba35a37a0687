// The error of every configuration file (scenario, checks), and the one way
// its text is made: a place "source:line:column", a key path and a rule,
// with any text from the file escaped by one rule (Escaped below).
//   config/scenarios/s2.yaml:12:5: agents[1].radius_m: must be > 0 (got -2.5)
// The CLI prints ConfigError::what() and exits with code 2.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace uavsim::loader {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Text from a configuration file made safe for a one-line message (the one
// escaping rule of loader/):
//  - printable UTF-8 stays as it is (names such as "60°" read as written);
//  - line feed, carriage return and tab become \n, \r, \t;
//  - other control characters: C0 and DEL become \xhh, C1 (U+0080..U+009F)
//    become \u00hh;
//  - a byte that is not part of valid UTF-8 becomes \xhh.
// With `quote_for_yaml`, '"' and '\\' are escaped as well, and the result is
// the inside of a YAML double-quoted scalar that reads back as `text` (for
// valid UTF-8). Beyond `max_chars` output characters the text is cut at a
// character boundary and "..." appended.
constexpr std::size_t kNoLimit = static_cast<std::size_t>(-1);
std::string Escaped(const std::string& text, std::size_t max_chars = kNoLimit, bool quote_for_yaml = false);

// "source:line:column" (1-based line and column).
std::string Place(const std::string& source, int line, int column);

// The one message shape: "PLACE: KEY.PATH: WHAT" plus " (got GOT)" when `got`
// is given. An empty path is shown as "(document)"; `what` and the path are
// escaped whole, `got` is escaped and cut to 60 characters.
std::string ConfigMessage(const std::string& place, const std::string& path, const std::string& what);
std::string ConfigMessage(const std::string& place, const std::string& path, const std::string& what,
                          const std::string& got);

}  // namespace uavsim::loader
