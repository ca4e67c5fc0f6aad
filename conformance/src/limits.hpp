// The tolerances cpm-conform applies to the standard's values (docs/conformance.md explains
// each); the values themselves (T_GenCpmMin, the inclusion thresholds, ...) are cpm::rules'.
#pragma once
#include <cstddef>
#include <cstdint>

#include "cpm/rules.hpp"

namespace cpm::conform::limits {

// What the DEs' rounding can hide of a change (0.01 m, 0.01 m/s and the direction from rounded
// components): a re-inclusion this close to a threshold counts as triggered.
inline constexpr double kPositionSlack_m = 0.05;
inline constexpr double kSpeedSlack_mps = 0.03;
inline constexpr double kDirectionSlack_deg = 0.5;

// Tolerances (ms): capture timestamps carry channel access and timestamping jitter.
inline constexpr std::int64_t kJitter = 10;
// A generation event can fall up to one T_GenCpmMin after a deadline.
inline constexpr std::int64_t kEventGranularity = rules::kGenCpmMin_ms;
// Reference time vs capture time: the GeoNetworking lifetime of a CPM is at most 1 s.
inline constexpr std::int64_t kTimeOffset = 1000;
// Offsets within this of -5000 ms name UTC used without the 5 leap seconds since 2004.
inline constexpr std::int64_t kLeapSecondSlack = 300;

// Objects and events older than this are forgotten (memory stays bounded by live objects).
inline constexpr std::int64_t kObjectMemory = 10'000;
inline constexpr std::size_t kDefaultMaxSize = 1100;

}  // namespace cpm::conform::limits
