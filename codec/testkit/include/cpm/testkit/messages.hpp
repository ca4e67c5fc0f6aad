// Small hand-built v2 messages for the codec's tests (container and dialect tests).
#pragma once
#include <cstdint>

#include "cpm/codec.hpp"

namespace cpm::testkit {

/// Header and management container of station 4242 (Munich), no cpmContainers yet.
inline v2::CollectivePerceptionMessage v2_station() {
  v2::CollectivePerceptionMessage m;
  m.header = {2, 14, 4242};
  m.payload.managementContainer.referenceTime = 600000000000LL;
  auto& rp = m.payload.managementContainer.referencePosition;
  rp.latitude = 481234567;
  rp.longitude = 115678901;
  rp.positionConfidenceEllipse = {100, 50, 900};
  rp.altitude = {50000, v2::AltitudeConfidence::alt_001_00};
  return m;
}

/// A perceived object with an id, a time and a position with confidences.
inline v2::PerceivedObject v2_object(std::int64_t id) {
  v2::PerceivedObject o;
  o.objectId = id;
  o.measurementDeltaTime = -20;
  o.position.xCoordinate = {1234, v2::CoordinateConfidence{10}};
  o.position.yCoordinate = {-5678, v2::CoordinateConfidence{20}};
  return o;
}

}  // namespace cpm::testkit
