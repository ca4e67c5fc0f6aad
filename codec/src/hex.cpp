#include "cpm/hex.hpp"

#include <cctype>

namespace cpm {

void append_hex(std::string& out, std::span<const std::uint8_t> bytes) {
  static constexpr char digits[] = "0123456789abcdef";
  for (auto b : bytes) {
    out += digits[b >> 4];
    out += digits[b & 15];
  }
}

std::string to_hex(std::span<const std::uint8_t> bytes) {
  std::string s;
  s.reserve(bytes.size() * 2);
  append_hex(s, bytes);
  return s;
}

std::optional<Bytes> from_hex(std::string_view text, std::string* error) {
  Bytes out;
  out.reserve(text.size() / 2);
  int hi = -1;
  std::size_t pos = 0;
  for (unsigned char c : text) {
    ++pos;
    if (std::isspace(c)) continue;
    int v = c >= '0' && c <= '9'   ? c - '0'
            : c >= 'a' && c <= 'f' ? c - 'a' + 10
            : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                   : -1;
    if (v < 0) {
      if (error) *error = "character " + std::to_string(pos) + " is not a hex digit";
      return std::nullopt;
    }
    if (hi < 0) {
      hi = v;
    } else {
      out.push_back(static_cast<std::uint8_t>(hi << 4 | v));
      hi = -1;
    }
  }
  if (hi >= 0) {
    if (error) *error = "hex text with an odd number of digits";
    return std::nullopt;
  }
  return out;
}

}  // namespace cpm
