// The standards' timing constants and the tolerances cpm-conform applies to them
// (docs/conformance.md explains each tolerance).
#pragma once
#include <cstddef>
#include <cstdint>

namespace cpm::conform::limits {

// TS 103 324 Annex F (the values TR 103 562's rules use too), in milliseconds.
inline constexpr std::int64_t kGenCpmMin = 100;
inline constexpr std::int64_t kGenCpmMax = 1000;
inline constexpr std::int64_t kAddSensorInformation = 1000;
inline constexpr std::int64_t kTypeAPeriod = kGenCpmMax / 2;  // Type-A (VRU) group rule
// Object inclusion thresholds.
inline constexpr double kPositionChange_m = 4.0;
inline constexpr double kSpeedChange_mps = 0.5;
inline constexpr double kDirectionChange_deg = 4.0;
// Below this ground speed a velocity direction is noise: its change triggers nothing.
inline constexpr double kMinSpeedForDirection_mps = 0.5;
inline constexpr int kMaxPerceptionRegions = 8;
// What the DEs' rounding can hide of a change (0.01 m, 0.01 m/s and the direction from rounded
// components): a re-inclusion this close to a threshold counts as triggered.
inline constexpr double kPositionSlack_m = 0.05;
inline constexpr double kSpeedSlack_mps = 0.03;
inline constexpr double kDirectionSlack_deg = 0.5;

// Tolerances (ms): capture timestamps carry channel access and timestamping jitter.
inline constexpr std::int64_t kJitter = 10;
// A generation event can fall up to one T_GenCpmMin after a deadline.
inline constexpr std::int64_t kEventGranularity = kGenCpmMin;
// Reference time vs capture time: the GeoNetworking lifetime of a CPM is at most 1 s.
inline constexpr std::int64_t kTimeOffset = 1000;
// Offsets within this of -5000 ms name UTC used without the 5 leap seconds since 2004.
inline constexpr std::int64_t kLeapSecondSlack = 300;

// Objects and events older than this are forgotten (memory stays bounded by live objects).
inline constexpr std::int64_t kObjectMemory = 10'000;
inline constexpr std::size_t kDefaultMaxSize = 1100;

}  // namespace cpm::conform::limits
