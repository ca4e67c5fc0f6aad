// The JSON front end of cpm::physical (docs/physical-input.md): a strict
// reader from the JSON document to the typed SI model of its version. It
// checks what is JSON about the document (types, required and unknown members,
// members the version does not carry, array shapes) and leaves every value to
// cpm::physical::to_message, whose errors name the same JSON paths.
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <variant>

#include "cpm/physical.hpp"

namespace cpm::craft {

using PhysicalModel = std::variant<physical::v1::Cpm, physical::v2::Cpm>;

struct PhysicalDocument {
  std::optional<PhysicalModel> model;  ///< set exactly when `error` is not
  std::optional<physical::Error> error;
};

/// Never throws.
PhysicalDocument read_physical(const nlohmann::json& j);

/// read_physical, then cpm::physical::to_message. Never throws.
physical::Result physical_to_message(const nlohmann::json& j);

}  // namespace cpm::craft
