// v1 OffsetPoint (TR 103 562): DSRC node offsets in cm, East and North of the reference position,
// in a CHOICE of widths. Shared by physical (sensorPositionOffset) and translate (areas).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <variant>

#include "cpm/v1/model.hpp"

namespace cpm::physical::detail {

/// Offset-B10 .. Offset-B16 bounds of the six alternatives (node-XY1..6, node-Z1..6).
inline constexpr std::int64_t kNodeBound[6] = {512, 1024, 2048, 4096, 8192, 32768};

/// The alternative (0..5) that the offsets fit, the smallest as DSRC encoders choose; nullopt beyond ±327.68 m.
inline std::optional<std::size_t> node_width(std::int64_t a, std::int64_t b = 0) {
  for (std::size_t k = 0; k < 6; ++k)
    if (a >= -kNodeBound[k] && a < kNodeBound[k] && b >= -kNodeBound[k] && b < kNodeBound[k]) return k;
  return std::nullopt;
}

/// Offsets that fit (node_width) as the smallest node-XY alternative.
inline cpm::v1::NodeOffsetPointXY node_xy(std::int64_t x, std::int64_t y) {
  switch (node_width(x, y).value_or(5)) {
    case 0: return cpm::v1::NodeOffsetPointXY_node_XY1{x, y};
    case 1: return cpm::v1::NodeOffsetPointXY_node_XY2{x, y};
    case 2: return cpm::v1::NodeOffsetPointXY_node_XY3{x, y};
    case 3: return cpm::v1::NodeOffsetPointXY_node_XY4{x, y};
    case 4: return cpm::v1::NodeOffsetPointXY_node_XY5{x, y};
    default: return cpm::v1::NodeOffsetPointXY_node_XY6{x, y};
  }
}

inline cpm::v1::NodeOffsetPointZ node_z(std::int64_t z) {
  switch (node_width(z).value_or(5)) {
    case 0: return cpm::v1::NodeOffsetPointZ{std::in_place_index<0>, z};
    case 1: return cpm::v1::NodeOffsetPointZ{std::in_place_index<1>, z};
    case 2: return cpm::v1::NodeOffsetPointZ{std::in_place_index<2>, z};
    case 3: return cpm::v1::NodeOffsetPointZ{std::in_place_index<3>, z};
    case 4: return cpm::v1::NodeOffsetPointZ{std::in_place_index<4>, z};
    default: return cpm::v1::NodeOffsetPointZ{std::in_place_index<5>, z};
  }
}

/// x, y in cm; nullopt for node-LatLon and regional (which OffsetPoint's constraint excludes).
inline std::optional<std::array<std::int64_t, 2>> node_xy_cm(const cpm::v1::NodeOffsetPointXY& p) {
  return std::visit(
      [](const auto& a) -> std::optional<std::array<std::int64_t, 2>> {
        if constexpr (requires {
                        a.x;
                        a.y;
                      })
          return std::array<std::int64_t, 2>{a.x, a.y};
        return std::nullopt;
      },
      p);
}

inline std::int64_t node_z_cm(const cpm::v1::NodeOffsetPointZ& z) {
  return std::visit([](std::int64_t v) { return v; }, z);
}

/// The ASN.1 names of the alternatives, for field paths.
inline const char* node_xy_name(const cpm::v1::NodeOffsetPointXY& p) {
  static constexpr const char* names[] = {"node-XY1", "node-XY2", "node-XY3",    "node-XY4",
                                          "node-XY5", "node-XY6", "node-LatLon", "regional"};
  return names[p.index()];
}
inline const char* node_z_name(const cpm::v1::NodeOffsetPointZ& z) {
  static constexpr const char* names[] = {"node-Z1", "node-Z2", "node-Z3", "node-Z4", "node-Z5", "node-Z6"};
  return names[z.index()];
}

}  // namespace cpm::physical::detail
