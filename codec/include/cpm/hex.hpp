// Hex text of byte strings, as the tools print and read them.
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "cpm/model_support.hpp"

namespace cpm {

/// Lower-case, no separators: "0201...".
std::string to_hex(std::span<const std::uint8_t> bytes);
void append_hex(std::string& out, std::span<const std::uint8_t> bytes);

/// Hex digits with any white space between them; nullopt (and `error` set) for
/// another character or an odd number of digits.
std::optional<Bytes> from_hex(std::string_view text, std::string* error = nullptr);

}  // namespace cpm
