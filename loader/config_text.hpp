// The text guard of every configuration file, run before yaml-cpp sees a
// byte: reading the file (bounded), checking that it is UTF-8 text, and
// counting its YAML documents without yaml-cpp 0.7's LoadAll (which can loop
// without end). Every failure throws ConfigError in the one message shape
// (loader/config_error.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace uavsim::loader {

// The whole text of a configuration file. A file that cannot be opened or
// read throws ConfigError "path:1:1: (file): cannot open: reason" (or
// "cannot read"), so that every configuration error has the same shape; so
// does a file larger than 64 MiB (no scenario is that large).
std::string ReadConfigFile(const std::string& path);

// Throws ConfigError "source:line:column: (text): ..." unless `text` is UTF-8
// without control characters other than tab, line feed and carriage return
// (as YAML requires). Run before the YAML parser: yaml-cpp 0.7 can exhaust
// memory on some malformed byte sequences (found by fuzzing). Also refuses,
// as "(yaml): syntax error: ',' outside a flow collection", the stray commas
// on which yaml-cpp 0.7 loops without end.
void CheckConfigText(const std::string& text, const std::string& source_name);

// How many YAML documents `text` holds: 0, 1 or 2 (two or more), and where
// the second starts (1-based). Reads at most two documents: yaml-cpp 0.7's
// LoadAll can loop without end, allocating, on a stray token (a ',' where a
// node starts, found by fuzzing), so the loaders never call it. Throws
// ConfigError "source:line:column: (yaml): syntax error: ..." on bad YAML.
struct YamlDocuments {
  int count = 0;
  int second_line = 0;
  int second_column = 0;
};
YamlDocuments CountYamlDocuments(const std::string& text, const std::string& source_name);

// One UTF-8 sequence at text[i] (i < text.size()): its length in bytes and
// code point, or length 0 if it is not valid UTF-8 (overlong forms,
// surrogates and code points above U+10FFFF are not), with the offending
// byte and whether the text ends inside the sequence.
struct Utf8Sequence {
  std::size_t length = 0;
  std::uint32_t code_point = 0;
  std::size_t bad_byte = 0;
  bool truncated = false;
};
Utf8Sequence DecodeUtf8(const std::string& text, std::size_t i);

}  // namespace uavsim::loader
