#include "loader/config_text.hpp"

#include <array>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>
#include <system_error>
#include <vector>

#include "loader/config_error.hpp"
#include "loader/yaml_kit.hpp"

namespace uavsim::loader {
namespace {

std::string CommaError(const std::string& source, int line, int column) {
  return ConfigMessage(Place(source, line, column), "(yaml)", "syntax error: ',' outside a flow collection");
}

}  // namespace

Utf8Sequence DecodeUtf8(const std::string& text, std::size_t i) {
  // The lead byte gives the length; no overlong forms, no surrogates,
  // nothing above U+10FFFF.
  Utf8Sequence s;
  s.bad_byte = i;
  const auto b = static_cast<unsigned char>(text[i]);
  if (b < 0x80) {
    s.length = 1;
    s.code_point = b;
    return s;
  }
  std::size_t n = 0;
  std::uint32_t cp = 0;
  if (b >= 0xC2 && b <= 0xDF) {
    n = 2;
    cp = b & 0x1Fu;
  } else if (b >= 0xE0 && b <= 0xEF) {
    n = 3;
    cp = b & 0x0Fu;
  } else if (b >= 0xF0 && b <= 0xF4) {
    n = 4;
    cp = b & 0x07u;
  } else {
    return s;
  }
  if (i + n > text.size()) {
    s.truncated = true;
    return s;
  }
  for (std::size_t k = 1; k < n; ++k) {
    const auto cb = static_cast<unsigned char>(text[i + k]);
    if ((cb & 0xC0) != 0x80) {
      s.bad_byte = i + k;
      return s;
    }
    cp = (cp << 6) | (cb & 0x3Fu);
  }
  const bool overlong = (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000);
  if (overlong || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) return s;
  s.length = n;
  s.code_point = cp;
  return s;
}

void CheckConfigText(const std::string& text, const std::string& source_name) {
  int line = 1;
  int column = 1;
  const auto fail = [&](const std::string& what, unsigned char byte) {
    static const char* const kHex = "0123456789abcdef";
    throw ConfigError(ConfigMessage(Place(source_name, line, column), "(text)", what,
                                    std::string("byte 0x") + kHex[byte >> 4] + kHex[byte & 0xf]));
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
    const Utf8Sequence seq = DecodeUtf8(text, i);
    if (seq.length == 0) {
      fail(seq.truncated ? "not UTF-8 text (truncated sequence)" : "not UTF-8 text",
           static_cast<unsigned char>(text[seq.bad_byte]));
    }
    i += seq.length;
    ++column;
  }
  // yaml-cpp 0.7 loops without end, allocating, on a line whose first token
  // is ',' outside a flow collection (found by fuzzing: e.g. " a: 1\n,").
  // Refuse it here as a syntax error. A light scan: flow depth, quoted
  // scalars and block scalars (| and >) are followed; comments skipped.
  int depth = 0;          // [ { nesting
  char quote = 0;         // open ' or " spanning lines
  int block_indent = -1;  // inside a block scalar: indentation of its parent line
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
      throw ConfigError(CommaError(source_name, line, static_cast<int>(indent + 1)));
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
          throw ConfigError(CommaError(source_name, line, static_cast<int>(k - start + 1)));
        }
      }
      // A tag, anchor or alias followed by ',' ("!x ,", "&a ,") loops the same way.
      // Only where a node starts: first on the line or after ':', '-' or '?'
      // (not inside a plain scalar such as "see *note*, ok").
      const std::size_t before = k == start ? std::string::npos : text.find_last_not_of(" \t", k - 1);
      const bool node_start =
          before == std::string::npos || before < start || std::strchr(":-?", text[before]) != nullptr;
      if (depth == 0 && (ch == '!' || ch == '&' || ch == '*') && node_start &&
          (k == start || text[k - 1] == ' ' || text[k - 1] == '\t')) {
        std::size_t t = k + 1;
        while (t < end && text[t] != ' ' && text[t] != '\t' && text[t] != ',') ++t;
        while (t < end && (text[t] == ' ' || text[t] == '\t')) ++t;
        if (t < end && text[t] == ',') {
          throw ConfigError(CommaError(source_name, line, static_cast<int>(t - start + 1)));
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
    throw ConfigError(kit::YamlSyntaxError(source_name, e.mark, e.msg));
  }
  return d;
}

std::string ReadConfigFile(const std::string& path) {
  constexpr std::size_t kMaxConfigBytes = std::size_t{64} << 20;
  errno = 0;
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  const int open_errno = errno;
  if (!file) {
    throw ConfigError(
        ConfigMessage(Place(path, 1, 1), "(file)", "cannot open: " + std::generic_category().message(open_errno)));
  }
  std::string text;
  std::array<char, 1 << 16> buf{};
  std::size_t n = 0;
  errno = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), file.get())) > 0) {
    text.append(buf.data(), n);
    // Bounds the memory a wrong path (say /dev/zero) can take.
    if (text.size() > kMaxConfigBytes) {
      throw ConfigError(
          ConfigMessage(Place(path, 1, 1), "(file)",
                        "larger than " + std::to_string(kMaxConfigBytes >> 20) + " MiB, not a configuration file"));
    }
  }
  const int read_errno = errno;
  if (std::ferror(file.get()) != 0) {
    throw ConfigError(
        ConfigMessage(Place(path, 1, 1), "(file)", "cannot read: " + std::generic_category().message(read_errno)));
  }
  return text;
}

}  // namespace uavsim::loader
