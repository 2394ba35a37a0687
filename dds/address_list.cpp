#include "dds/address_list.hpp"

#include <cctype>

namespace uavsim::dds {

namespace {

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

[[noreturn]] void Fail(const std::string& entry, const std::string& what) {
  throw AddressError("\"" + entry + "\" " + what + " (got " + entry + ")");
}

void CheckIpv4(const std::string& entry, const std::string& host) {
  int octets = 0;
  std::size_t i = 0;
  bool all_zero = true;
  while (true) {
    std::size_t j = i;
    while (j < host.size() && host[j] != '.') ++j;
    const std::string part = host.substr(i, j - i);
    if (part.empty() || part.size() > 3) Fail(entry, "is not an IPv4 address (an octet is empty or too long)");
    const int value = std::stoi(part);
    if (value > 255) Fail(entry, "is not an IPv4 address (an octet is above 255)");
    if (value != 0) all_zero = false;
    ++octets;
    if (j == host.size()) break;
    i = j + 1;
  }
  if (octets != 4) Fail(entry, "is not an IPv4 address (it needs 4 octets, a.b.c.d)");
  if (all_zero) Fail(entry, "is not an address another host can reach (0.0.0.0 means any)");
}

void CheckHostName(const std::string& entry, const std::string& host) {
  if (host.size() > 253) Fail(entry, "is not a host name (longer than 253 characters)");
  std::size_t label = 0;
  for (std::size_t k = 0; k <= host.size(); ++k) {
    if (k == host.size() || host[k] == '.') {
      if (label == 0) Fail(entry, "is not a host name (empty label)");
      if (label > 63) Fail(entry, "is not a host name (a label is longer than 63 characters)");
      if (host[k - label] == '-' || host[k - 1] == '-') {
        Fail(entry, "is not a host name (a label starts or ends with '-')");
      }
      label = 0;
      continue;
    }
    const auto c = static_cast<unsigned char>(host[k]);
    if (!std::isalnum(c) && c != '-' && c != '_') {
      Fail(entry, std::string("is not an IPv4 address or host name (character '") + host[k] + "')");
    }
    ++label;
  }
}

HostPort ParseEntry(const std::string& entry, std::uint16_t default_port) {
  if (entry.empty()) throw AddressError("empty entry in the address list (got \"\")");
  if (entry.find('[') != std::string::npos || entry.find(':') != entry.rfind(':')) {
    Fail(entry, "looks like an IPv6 address; only IPv4 addresses and host names are supported");
  }
  HostPort out;
  const auto colon = entry.find(':');
  out.host = entry.substr(0, colon);
  out.port = default_port;
  if (colon != std::string::npos) {
    const std::string port = entry.substr(colon + 1);
    if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos) {
      Fail(entry, "has no valid port after ':' (expected 1..65535)");
    }
    const long value = std::stol(port);
    if (value < 1 || value > 65535) Fail(entry, "has a port outside 1..65535");
    out.port = static_cast<std::uint16_t>(value);
  }
  if (out.host.empty()) Fail(entry, "has no host before ':'");
  if (LooksLikeIpv4(out.host)) {
    CheckIpv4(entry, out.host);
  } else {
    CheckHostName(entry, out.host);
  }
  return out;
}

}  // namespace

bool LooksLikeIpv4(const std::string& host) {
  return !host.empty() && host.find_first_not_of("0123456789.") == std::string::npos;
}

std::vector<HostPort> ParseAddressList(const std::string& text, std::uint16_t default_port) {
  if (Trim(text).empty()) throw AddressError("empty address list (got \"" + text + "\")");
  std::vector<HostPort> out;
  std::size_t i = 0;
  while (true) {
    const auto j = text.find(',', i);
    out.push_back(ParseEntry(Trim(text.substr(i, j == std::string::npos ? std::string::npos : j - i)), default_port));
    if (j == std::string::npos) break;
    i = j + 1;
  }
  return out;
}

std::string ToString(const HostPort& address) {
  return address.port == 0 ? address.host : address.host + ":" + std::to_string(address.port);
}

}  // namespace uavsim::dds
