// The tolerances cpm-conform applies to the standard's values (docs/conformance.md lists each
// with its reason, from catalogue.cpp); the values themselves (T_GenCpmMin, the inclusion
// thresholds, ...) are cpm::rules'.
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

// Times (ms). A generation event's time is its reference time on the capture clock when the
// reference time is within kTimeOffset of the capture time (TimestampIts), else its capture time.
// TimestampIts counts whole milliseconds: two reference times are this far from exact.
inline constexpr std::int64_t kClockResolution = 1;
// Between two events whose times are reference times: rounding and processing.
inline constexpr std::int64_t kJitter = 10;
// Between two events of which one has only a capture time: DCC gate keeping and queues delay a
// frame, not the next one, by up to about one T_GenCpmMin.
inline constexpr std::int64_t kQueueing = rules::kGenCpmMin_ms;
// A generation event can fall up to one T_GenCpmMin after a deadline.
inline constexpr std::int64_t kEventGranularity = rules::kGenCpmMin_ms;
// The longest silence any configuration allows: generation events every T_GenCpm <= T_GenCpmMax,
// and a CPM due at latest T_AddSensorInformation after the last.
inline constexpr std::int64_t kLongestSilence = rules::kAddSensorInformation_ms + rules::kGenCpmMax_ms;
// An object confirmed by the sender's tracker after an event may have been first detected (its
// objectAge) up to one perception cycle before it.
inline constexpr std::int64_t kDetectionLatency = rules::kGenCpmMin_ms;
// Reference time vs capture time: the GeoNetworking lifetime of a CPM is at most 1 s.
inline constexpr std::int64_t kTimeOffset = 1000;
// Offsets within this of -5000 ms name UTC used without the 5 leap seconds since 2004.
inline constexpr std::int64_t kLeapSecondSlack = 300;
// messageRateRange against the observed rate: the rate over a capture is an estimate.
inline constexpr double kRateSlack = 0.2;
// An object identifier that moves this much further than its speeds explain has moved to
// another object (measurement noise and a 10 m/s^2 acceleration are allowed for besides).
inline constexpr double kIdJump_m = 5.0;
inline constexpr double kMaxAcceleration_mps2 = 10.0;

// An object is inside or outside an area (CPMn-FMT-015) only this far from its edge: positions
// are of the object's reference point, with their errors, and objects have extent.
inline constexpr double kAreaMargin_m = 2.0;
// A free space addendum below this freeSpaceConfidence (percent) says too little to contradict.
inline constexpr std::int64_t kFreeSpaceConfidence = 50;

// Objects and events older than this are forgotten (memory stays bounded by live objects).
inline constexpr std::int64_t kObjectMemory = 10'000;

}  // namespace cpm::conform::limits
