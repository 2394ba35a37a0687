#include "loader/config_error.hpp"

#include <cstdint>

#include "loader/config_text.hpp"

namespace uavsim::loader {
namespace {

constexpr const char* kHex = "0123456789abcdef";

std::string HexByte(const char* prefix, unsigned value) {
  std::string out = prefix;
  out += kHex[(value >> 4) & 0xf];
  out += kHex[value & 0xf];
  return out;
}

}  // namespace

std::string Escaped(const std::string& text, std::size_t max_chars, bool quote_for_yaml) {
  std::string out;
  std::size_t chars = 0;
  for (std::size_t i = 0; i < text.size();) {
    if (chars == max_chars) return out + "...";
    const auto b = static_cast<unsigned char>(text[i]);
    std::string piece;
    std::size_t used = 1;
    if (b >= 0x80) {
      const Utf8Sequence seq = DecodeUtf8(text, i);
      const std::size_t n = seq.length;
      const std::uint32_t cp = seq.code_point;
      if (n == 0) {
        piece = HexByte("\\x", b);
      } else if (cp <= 0x9F) {
        piece = HexByte("\\u00", cp);  // C1 control
        used = n;
      } else {
        piece = text.substr(i, n);
        used = n;
      }
    } else if (b == '\n') {
      piece = "\\n";
    } else if (b == '\r') {
      piece = "\\r";
    } else if (b == '\t') {
      piece = "\\t";
    } else if (b < 0x20 || b == 0x7f) {
      piece = HexByte("\\x", b);
    } else if (quote_for_yaml && (b == '"' || b == '\\')) {
      piece = std::string("\\") + static_cast<char>(b);
    } else {
      piece = std::string(1, static_cast<char>(b));
    }
    out += piece;
    i += used;
    ++chars;
  }
  return out;
}

std::string Place(const std::string& source, int line, int column) {
  return source + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::string ConfigMessage(const std::string& place, const std::string& path, const std::string& what) {
  return place + ": " + (path.empty() ? std::string("(document)") : Escaped(path, 200)) + ": " + Escaped(what);
}

std::string ConfigMessage(const std::string& place, const std::string& path, const std::string& what,
                          const std::string& got) {
  return ConfigMessage(place, path, what) + " (got " + Escaped(got, 60) + ")";
}

}  // namespace uavsim::loader
