// From decoded CPMs of both versions to the Gaussians of the transformation: frames, sigmas through the
// confidence DEs, the local metric frame, and the errors that name the field.
#include <gtest/gtest.h>

#include "cpm/confidence.hpp"
#include "cpm/physical.hpp"
#include "cpm/reference/cpm_gaussians.hpp"

using namespace cpm::reference;

namespace {

constexpr double kDeg = std::numbers::pi / 180;
const LocalFrame kLocal(48.7758, 9.1829);  // any origin

/// The sending station's CPM in either version's SI model (the unused one stays empty).
struct Doc {
  int version = 0;
  cpm::physical::v1::Cpm v1;
  cpm::physical::v2::Cpm v2;
};

Doc document(int version, bool vehicle, double east, double north) {
  const auto g = kLocal.to_wgs84(east, north);
  Doc d;
  d.version = version;
  auto fill = [&](auto& c) {
    using Object = typename decltype(c.objects)::value_type;
    c.station_id = 7;
    c.timestamp_ms = 700000000000;
    c.reference_position.latitude_deg = g.latitude_deg;
    c.reference_position.longitude_deg = g.longitude_deg;
    c.reference_position.ellipse95 = cpm::physical::Ellipse95{2.0, 1.0, 30.0};
    Object a;
    a.id = 3;
    a.position = {.x_m = 12.0, .y_m = -4.0, .sigma_m = {0.3, 0.2}};
    a.yaw_deg = 20.0;
    a.yaw_sigma_deg = 2.0;
    Object b;
    b.id = 4;
    b.position = {.x_m = 1.0, .y_m = 2.0, .sigma_m = {0.1, 0.1}};
    c.objects = {a, b};
    if (vehicle) {
      c.originating_vehicle.emplace();
      c.originating_vehicle->heading_deg = 60.0;
      c.originating_vehicle->heading_sigma_deg = 0.5;
    }
  };
  if (version == 1) {
    fill(d.v1);
    d.v1.station_type = *cpm::physical::station_type(vehicle ? "passengerCar" : "roadSideUnit");
  } else {
    fill(d.v2);
    if (!vehicle) d.v2.originating_rsu.emplace();
  }
  return d;
}

cpm::Message message(const Doc& d) {
  auto r = d.version == 1 ? cpm::physical::to_message(d.v1) : cpm::physical::to_message(d.v2);
  EXPECT_TRUE(r) << (r.error ? r.error->to_string() : "");
  // Through the bytes, as a receiver sees it.
  auto e = cpm::encode(*r.message);
  auto m = cpm::decode(*e.bytes);
  EXPECT_TRUE(m.message);
  return *m.message;
}

CpmGaussians gaussians(const cpm::Message& m) {
  auto g = cpm_gaussians(m, kLocal);
  EXPECT_TRUE(g) << (g.error ? g.error->to_string() : "");
  return *g.value;
}

// The ellipse of the document: 95 % semi-axes 2 m and 1 m, the major axis 30 deg from North clockwise
// (60 deg from East), rounded up to 0.01 m by SemiAxisLength.
void expect_ellipse(const Pose& frame) {
  Eigen::SelfAdjointEigenSolver<Mat<2>> es(frame.cov.topLeftCorner<2, 2>());
  EXPECT_NEAR(std::sqrt(es.eigenvalues()(1)) * cpm::confidence::k2_95, 2.0, 0.02);
  EXPECT_NEAR(std::sqrt(es.eigenvalues()(0)) * cpm::confidence::k2_95, 1.0, 0.02);
  const Vec<2> major = es.eigenvectors().col(1);
  EXPECT_NEAR(std::abs(major.dot(Vec<2>(std::cos(60 * kDeg), std::sin(60 * kDeg)))), 1.0, 1e-4);
}

}  // namespace

TEST(LocalFrame, RoundTripsAndConvergenceMatchesTheNorthDirection) {
  for (auto [e, n] : {std::pair{0.0, 0.0}, {5000.0, 0.0}, {-3000.0, 4000.0}}) {
    const auto g = kLocal.to_wgs84(e, n);
    const auto l = kLocal.to_local(g.latitude_deg, g.longitude_deg);
    EXPECT_NEAR(l.xy(0), e, 1e-6);
    EXPECT_NEAR(l.xy(1), n, 1e-6);
    // The point's North, seen in the local frame, is 90 deg + convergence from the local x axis.
    const auto up = kLocal.to_local(g.latitude_deg + 1e-5, g.longitude_deg);
    const double north = std::atan2(up.xy(1) - l.xy(1), up.xy(0) - l.xy(0));
    EXPECT_NEAR(north, std::numbers::pi / 2 + l.convergence, 1e-6);
  }
  // 5 km East at 48.8 deg N the meridian turns by about dlon * sin(lat): ~0.05 deg, not nothing; its
  // North leans West (towards the pole on the origin's meridian), so the point's East turns counter-clockwise.
  const auto g = kLocal.to_wgs84(5000, 0);
  EXPECT_NEAR(kLocal.to_local(g.latitude_deg, g.longitude_deg).convergence,
              (g.longitude_deg - 9.1829) * kDeg * std::sin(48.7758 * kDeg), 2e-6);
}

TEST(CpmGaussians, V1VehicleObjectsAreInItsFrame) {
  const auto g = gaussians(message(document(1, true, 30, 40)));
  EXPECT_EQ(g.version, 1);
  EXPECT_EQ(g.station, cpm::OriginatingStation::vehicle);
  EXPECT_NEAR(g.frame.mean(0), 30, 0.01);  // Latitude / Longitude 1e-7 deg
  EXPECT_NEAR(g.frame.mean(1), 40, 0.01);
  EXPECT_NEAR(g.frame.mean(2), 30 * kDeg, 1e-4);  // yaw 90 - heading 60
  // HeadingConfidence: 1.96 * 0.5 = 0.98 deg -> code 10 (1.0 deg) -> sigma 1.0 / 1.96
  EXPECT_NEAR(std::sqrt(g.frame.cov(2, 2)), 1.0 / 1.96 * kDeg, 1e-9);
  expect_ellipse(g.frame);
  ASSERT_EQ(g.objects.size(), 2u);
  const auto& o = g.objects[0];
  EXPECT_EQ(o.id, 3);
  EXPECT_EQ(o.path, "cpm.cpmParameters.perceivedObjectContainer[0]");
  EXPECT_NEAR(o.pose.mean(0), 12, 1e-9);
  EXPECT_NEAR(o.pose.mean(1), -4, 1e-9);
  EXPECT_NEAR(o.pose.mean(2), 20 * kDeg, 1e-9);
  // DistanceConfidence 0.01 m: 1.96 * 0.3 = 0.588 -> 0.59; 1.96 * 0.2 = 0.392 -> 0.40
  EXPECT_NEAR(std::sqrt(o.pose.cov(0, 0)), 0.59 / 1.96, 1e-9);
  EXPECT_NEAR(std::sqrt(o.pose.cov(1, 1)), 0.40 / 1.96, 1e-9);
  EXPECT_NEAR(std::sqrt(o.pose.cov(2, 2)), 4.0 / 1.96 * kDeg, 1e-9);  // AngleConfidence 3.92 -> 4.0 deg
  EXPECT_EQ(o.pose.cov(0, 1), 0);
  // No yaw: known to be unknown.
  EXPECT_FALSE(g.objects[1].yaw_known);
  EXPECT_NEAR(std::sqrt(g.objects[1].pose.cov(2, 2)), std::numbers::pi, 1e-9);
}

TEST(CpmGaussians, V2VehicleObjectsAreEastNorthWithItsHeadingError) {
  const auto g = gaussians(message(document(2, true, 30, 40)));
  EXPECT_EQ(g.version, 2);
  EXPECT_NEAR(g.frame.mean(2), 0, 1e-5);  // East/North (convergence ~ 1e-6 rad 30 m from the origin)
  EXPECT_NEAR(std::sqrt(g.frame.cov(2, 2)), 1.0 / 1.96 * kDeg, 1e-9);  // Wgs84AngleConfidence, as v1
  expect_ellipse(g.frame);
  EXPECT_EQ(g.objects[0].path, "payload.cpmContainers[1].containerData.perceivedObjects[0]");
  // CoordinateConfidence 0.01 m, as v1's DistanceConfidence.
  EXPECT_NEAR(std::sqrt(g.objects[0].pose.cov(0, 0)), 0.59 / 1.96, 1e-9);
}

TEST(CpmGaussians, RsuFrameIsEastNorthWithEpsilon) {
  for (int version : {1, 2}) {
    const auto g = gaussians(message(document(version, false, -20, 10)));
    EXPECT_EQ(g.station, cpm::OriginatingStation::rsu) << version;  // v1: stationType alone says so
    EXPECT_NEAR(g.frame.mean(2), 0, 1e-5);
    EXPECT_NEAR(std::sqrt(g.frame.cov(2, 2)), GaussianOptions{}.rsu_heading_sigma_deg * kDeg, 1e-15);
    GaussianOptions wide;
    wide.rsu_heading_sigma_deg = 0.3;
    EXPECT_NEAR(
        std::sqrt(cpm_gaussians(message(document(version, false, -20, 10)), kLocal, wide).value->frame.cov(2, 2)),
        0.3 * kDeg, 1e-15);
  }
}

TEST(CpmGaussians, EllipseWithoutOrientationIsTheCircleOfItsMajorAxis) {
  auto j = document(2, false, 0, 0);
  j.v2.reference_position.ellipse95->semi_major_orientation_deg.reset();
  const auto g = gaussians(message(j));
  EXPECT_NEAR(g.frame.cov(0, 0), g.frame.cov(1, 1), 1e-12);
  EXPECT_NEAR(g.frame.cov(0, 1), 0, 1e-12);
  EXPECT_NEAR(std::sqrt(g.frame.cov(0, 0)) * cpm::confidence::k2_95, 2.0, 0.01);
}

TEST(CpmGaussians, ErrorsNameTheField) {
  {  // position unavailable
    auto m = message(document(1, true, 0, 0));
    std::get<cpm::v1::CPM>(m).cpm.cpmParameters.managementContainer.referencePosition.latitude = 900000001;
    auto r = cpm_gaussians(m, kLocal);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error->path, "cpm.cpmParameters.managementContainer.referencePosition.latitude");
    EXPECT_EQ(r.error->severity, cpm::Severity::Error);
  }
  {  // ellipse unavailable
    auto j = document(2, true, 0, 0);
    j.v2.reference_position.ellipse95.reset();
    auto r = cpm_gaussians(message(j), kLocal);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error->path,
              "payload.managementContainer.referencePosition.positionConfidenceEllipse.semiMajorConfidence");
  }
  {  // v1 vehicle without a heading: its frame is unknown
    auto j = document(1, true, 0, 0);
    j.v1.originating_vehicle->heading_deg.reset();
    auto r = cpm_gaussians(message(j), kLocal);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error->path, "cpm.cpmParameters.stationDataContainer.originatingVehicleContainer.heading.headingValue");
  }
  {  // v2 vehicle whose heading confidence is unavailable
    auto j = document(2, true, 0, 0);
    j.v2.originating_vehicle->heading_sigma_deg.reset();
    auto r = cpm_gaussians(message(j), kLocal);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error->path, "payload.cpmContainers[0].containerData.orientationAngle.confidence");
  }
  {  // v1 without station data that is not an RSU
    auto j = document(1, false, 0, 0);
    j.v1.station_type = *cpm::physical::station_type("passengerCar");
    auto r = cpm_gaussians(message(j), kLocal);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error->path, "cpm.cpmParameters.stationDataContainer");
  }
}

TEST(CpmGaussians, ObjectsWithoutUsableUncertaintyAreSkippedWithAWarning) {
  auto j = document(1, false, 0, 0);
  j.v1.objects[1].position.sigma_m = {0.1, 0.6};  // 1.18 m > 1 m: DistanceConfidence outOfRange
  auto g = gaussians(message(j));
  ASSERT_EQ(g.objects.size(), 1u);
  EXPECT_EQ(g.objects[0].id, 3);
  ASSERT_EQ(g.skipped.size(), 1u);
  EXPECT_EQ(g.skipped[0].severity, cpm::Severity::Warning);
  EXPECT_EQ(g.skipped[0].path, "cpm.cpmParameters.perceivedObjectContainer[1].yDistance");
  EXPECT_NE(g.skipped[0].message.find("out of range"), std::string::npos);

  auto k = document(2, false, 0, 0);
  k.v2.objects[0].position.sigma_m = {std::nullopt, 0.1};
  auto h = gaussians(message(k));
  ASSERT_EQ(h.skipped.size(), 1u);
  EXPECT_EQ(h.skipped[0].path, "payload.cpmContainers[1].containerData.perceivedObjects[0].position.xCoordinate");
  EXPECT_NE(h.skipped[0].message.find("unavailable"), std::string::npos);
}
