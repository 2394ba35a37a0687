// JSON text helpers shared by every JSON the project writes (run files,
// Foxglove scene messages, the live server's control messages).
// JsonQuoted: the string as a JSON string literal, double-quoted, with '"'
// and '\' escaped and control bytes below 0x20 as \u00hh; other bytes,
// UTF-8 included, pass through unchanged. Never throws.
#pragma once

#include <string>

namespace uavsim::record {

std::string JsonQuoted(const std::string& s);

}  // namespace uavsim::record
