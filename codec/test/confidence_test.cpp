// Confidence discretisation (cpm/confidence.hpp): the DE table against the
// modules' text, the view's reading of the same codes, and RapidCheck
// properties over the whole double range (conservative, tight, monotonic,
// idempotent, total) for every 1-D DE, the 95 % position ellipse and the v2
// correlation matrix.
#include "cpm/confidence.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Dense>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "cpm/view.hpp"

namespace cf = cpm::confidence;
using cf::Kind;
using cf::Scale;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRad = std::numbers::pi / 180.0;

/// Order of the codes: regular codes ascending, then outOfRange.
int rank(const Scale& s, int code) { return code == s.out_of_range ? s.max_code - s.min_code + 1 : code - s.min_code; }

// -------------------------------------------------------------- generators --

/// Uniform in [lo, hi) whatever RapidCheck's current size (inRange alone
/// scales the range down in the first cases); still shrinks towards lo.
template <class T>
T pick(T lo, T hi) {
  return *rc::gen::resize(rc::kNominalSize, rc::gen::inRange<T>(lo, hi));
}

/// Any double: every bit pattern (NaN payloads, infinities, subnormals,
/// negatives), the edge constants, and ordinary magnitudes.
rc::Gen<double> any_double() {
  return rc::gen::oneOf(
      rc::gen::map(rc::gen::arbitrary<std::uint64_t>(), [](std::uint64_t b) { return std::bit_cast<double>(b); }),
      rc::gen::element(kNaN, -kNaN, kInf, -kInf, 0.0, -0.0, std::numeric_limits<double>::denorm_min(),
                       std::numeric_limits<double>::min(), std::numeric_limits<double>::max(),
                       std::numeric_limits<double>::lowest(), 1e-300, 1e300, -1.0),
      rc::gen::arbitrary<double>());
}

/// A sigma of interest for `s`: near a bin boundary (a few ulps either side),
/// uniform over the range and a little beyond, or any double at all.
double gen_sigma(const Scale& s) {
  double top = cf::half_width(s, s.max_code);
  switch (pick(0, 4)) {
    case 0: {
      int c = pick(s.min_code, s.max_code + 1);
      double x = cf::half_width(s, c) / cf::k1_95;
      int ulps = pick(-3, 4);
      for (; ulps > 0; --ulps) x = std::nextafter(x, kInf);
      for (; ulps < 0; ++ulps) x = std::nextafter(x, 0.0);
      return x;
    }
    case 1: return pick(0, 1000000) / 1e6 * 1.5 * top / cf::k1_95;
    case 2: return std::abs(*any_double());
    default: return *any_double();
  }
}

const Scale& gen_scale() {
  auto all = cf::all_scales();
  const Scale& s = *all[pick<std::size_t>(0, all.size())];
  RC_TAG(std::string(s.de) + " v" + std::to_string(s.version));
  return s;
}

}  // namespace

// ------------------------------------------------------------ the table --

TEST(ConfidenceTable, EveryEntryIsConsistent) {
  ASSERT_EQ(cf::all_scales().size(), 20u);
  for (const Scale* s : cf::all_scales()) {
    SCOPED_TRACE(std::string(s->de) + " v" + std::to_string(s->version));
    EXPECT_TRUE(s->version == 1 || s->version == 2);
    EXPECT_LE(s->lowest, s->min_code);
    EXPECT_LT(s->min_code, s->max_code);
    EXPECT_EQ(s->out_of_range, s->max_code + 1);  // true of every confidence DE of both versions
    EXPECT_EQ(s->unavailable, s->out_of_range + 1);
    EXPECT_EQ(s->highest, s->unavailable);
    EXPECT_EQ(s->bins != nullptr, s->unit == 0);
    if (s->bins) {
      EXPECT_EQ(s->zero, cf::ZeroCode::first_bin);
      EXPECT_EQ(s->min_code, 0);
      for (int c = s->min_code + 1; c <= s->max_code; ++c) EXPECT_LT(s->bins[c - 1], s->bins[c]);
    } else {
      EXPECT_EQ(s->min_code, 1);
      EXPECT_EQ(s->zero == cf::ZeroCode::outside_range, s->lowest == 1);
    }
  }
}

// The numbers each module states in its text (or named numbers for v1).
TEST(ConfidenceTable, LargestRegularBoundsFromTheModules) {
  EXPECT_DOUBLE_EQ(cf::half_width(cf::v1::kDistanceConfidence, 100), 1.0);         // oneMeter(100)
  EXPECT_DOUBLE_EQ(cf::half_width(cf::v1::kObjectDimensionConfidence, 100), 1.0);  // oneMeter(100)
  EXPECT_DOUBLE_EQ(cf::half_width(cf::v1::kSpeedConfidence, 100), 1.0);            // equalOrWithinOneMeterPerSec(100)
  EXPECT_DOUBLE_EQ(cf::half_width(cf::v1::kHeadingConfidence, 10), 1.0);           // equalOrWithinOneDegree(10)
  EXPECT_DOUBLE_EQ(cf::half_width(cf::v1::kAngleConfidence, 10), 1.0);             // oneDegree(10)
  EXPECT_DOUBLE_EQ(cf::half_width(cf::v2::kCoordinateConfidence, 4094), 40.94);    // 4095: "> 40,94 m"
  EXPECT_DOUBLE_EQ(cf::half_width(cf::v2::kSpeedConfidence, 125), 1.25);           // 126: "> 1,25 m/s"
  EXPECT_DOUBLE_EQ(cf::half_width(cf::v2::kAngleConfidence, 125), 12.5);           // 126: "> 12,5 degrees"
  EXPECT_DOUBLE_EQ(cf::half_width(cf::v2::kAccelerationConfidence, 100), 10.0);    // 101: "> 10 m/s^2"
  EXPECT_DOUBLE_EQ(cf::half_width(cf::v2::kObjectDimensionConfidence, 30), 3.0);   // 31: "> 3,0 m"
  EXPECT_DOUBLE_EQ(cf::half_width(cf::v2::kSemiAxisLength, 4093), 40.93);
  EXPECT_DOUBLE_EQ(cf::half_width(cf::v2::kLongitudinalLanePositionConfidence, 1021), 102.1);  // 1022: "> 102,1 m"
  EXPECT_DOUBLE_EQ(cf::half_width(cf::v2::kAltitudeConfidence, 13), 200.0);                    // alt-200-00
  EXPECT_DOUBLE_EQ(cf::half_width(cf::v1::kYawRateConfidence, 6), 100.0);                      // degSec-100-00
  EXPECT_DOUBLE_EQ(cf::half_width(cf::v2::kAngularSpeedConfidence, 5), 50.0);                  // degSec-50
  EXPECT_TRUE(std::isnan(cf::half_width(cf::v2::kCoordinateConfidence, 4095)));
}

// ------------------------------------------------------ 1-D, by example --

TEST(Confidence1D, CoordinateConfidenceExamples) {
  const auto& s = cf::v2::kCoordinateConfidence;
  EXPECT_EQ(cf::to_code(s, 0.0), 1);  // zero: the smallest code, "<= 0.01 m"
  EXPECT_EQ(cf::to_code(s, 1e-300), 1);
  EXPECT_EQ(cf::to_code(s, 0.5), 98);     // 0.98 m
  EXPECT_EQ(cf::to_code(s, 0.25), 49);    // 0.49 m exactly
  EXPECT_EQ(cf::to_code(s, 0.2501), 50);  // 0.490196 m -> 0.50 m
  EXPECT_EQ(cf::to_code_half_width(s, 40.94), 4094);
  EXPECT_EQ(cf::to_code_half_width(s, 40.9401), 4095);  // outOfRange
  EXPECT_EQ(cf::to_code(s, 1e6), 4095);
  EXPECT_EQ(cf::to_code(s, std::numeric_limits<double>::max()), 4095);  // 1.96 sigma overflows: still out of range
  EXPECT_EQ(cf::to_code(s, kNaN), 4096);
  EXPECT_EQ(cf::to_code(s, -0.1), 4096);
  EXPECT_EQ(cf::to_code(s, kInf), 4096);
  EXPECT_EQ(cf::to_code(s, -0.0), 1);  // -0 compares equal to 0: a zero sigma
}

TEST(Confidence1D, VersionDifferences) {
  // 0.6 m of object distance: v1 DistanceConfidence tops out at 1 m, v2 CoordinateConfidence at 40.94 m.
  EXPECT_EQ(cf::to_code(cf::v1::kDistanceConfidence, 0.6), 101);  // 1.176 m: outOfRange
  EXPECT_EQ(cf::to_code(cf::v2::kCoordinateConfidence, 0.6), 118);
  // Object dimension: v1 0.01 m units, v2 0.1 m units.
  EXPECT_EQ(cf::to_code(cf::v1::kObjectDimensionConfidence, 0.1), 20);  // 0.196 m -> 0.20 m
  EXPECT_EQ(cf::to_code(cf::v2::kObjectDimensionConfidence, 0.1), 2);   // 0.196 m -> 0.2 m
  EXPECT_EQ(cf::to_code(cf::v2::kObjectDimensionConfidence, 0.11), 3);  // 0.2156 m -> 0.3 m
  // Acceleration is the same scale in both versions.
  EXPECT_EQ(cf::to_code(cf::v1::kAccelerationConfidence, 1.0), 20);
  EXPECT_EQ(cf::to_code(cf::v2::kAccelerationConfidence, 1.0), 20);
}

TEST(Confidence1D, AltitudeBins) {
  const auto& s = cf::v1::kAltitudeConfidence;
  EXPECT_EQ(cf::to_code_half_width(s, 0.0), 0);  // alt-000-01
  EXPECT_EQ(cf::to_code_half_width(s, 0.01), 0);
  EXPECT_EQ(cf::to_code_half_width(s, 0.011), 1);  // alt-000-02
  EXPECT_EQ(cf::to_code_half_width(s, 0.3), 5);    // alt-000-50
  EXPECT_EQ(cf::to_code_half_width(s, 0.5), 5);
  EXPECT_EQ(cf::to_code_half_width(s, 0.5000001), 6);
  EXPECT_EQ(cf::to_code_half_width(s, 200), 13);  // alt-200-00
  EXPECT_EQ(cf::to_code_half_width(s, 200.001), 14);
  EXPECT_EQ(cf::to_code(s, kNaN), 15);
  EXPECT_EQ(static_cast<cpm::v1::AltitudeConfidence>(cf::to_code(s, 2.0)), cpm::v1::AltitudeConfidence::alt_005_00);
  EXPECT_EQ(static_cast<cpm::v2::AltitudeConfidence>(cf::to_code(cf::v2::kAltitudeConfidence, 2.0)),
            cpm::v2::AltitudeConfidence::alt_005_00);
  auto b = cf::from_code(s, 6);  // alt-001-00: (0.5, 1] m
  EXPECT_EQ(b.kind, Kind::value);
  EXPECT_DOUBLE_EQ(b.half_width95, 1.0);
  EXPECT_DOUBLE_EQ(b.half_width95_above, 0.5);
  EXPECT_EQ(static_cast<cpm::v2::AngularSpeedConfidence>(cf::to_code_half_width(cf::v2::kAngularSpeedConfidence, 3)),
            cpm::v2::AngularSpeedConfidence::degSec_05);
  EXPECT_EQ(static_cast<cpm::v1::YawRateConfidence>(cf::to_code_half_width(cf::v1::kYawRateConfidence, 0.07)),
            cpm::v1::YawRateConfidence::degSec_000_10);
}

TEST(Confidence1D, FromCodeKinds) {
  const auto& s = cf::v2::kSpeedConfidence;
  auto v = cf::from_code(s, 7);
  EXPECT_EQ(v.kind, Kind::value);
  EXPECT_DOUBLE_EQ(v.half_width95, 0.07);
  EXPECT_DOUBLE_EQ(v.half_width95_above, 0.06);
  EXPECT_LE(cf::k1_95 * v.sigma_upper, v.half_width95);
  EXPECT_NEAR(v.sigma_upper, 0.07 / 1.96, 1e-15);
  EXPECT_NEAR(v.variance_upper(), (0.07 / 1.96) * (0.07 / 1.96), 1e-15);
  EXPECT_DOUBLE_EQ(cf::from_code(s, 1).half_width95_above, 0.0);  // the smallest code includes 0

  auto o = cf::from_code(s, 126);
  EXPECT_EQ(o.kind, Kind::out_of_range);
  EXPECT_EQ(o.half_width95, kInf);
  EXPECT_EQ(o.sigma_upper, kInf);
  EXPECT_DOUBLE_EQ(o.half_width95_above, 1.25);

  auto u = cf::from_code(s, 127);
  EXPECT_EQ(u.kind, Kind::unavailable);
  EXPECT_EQ(u.sigma_upper, kInf);
  EXPECT_EQ(u.half_width95_above, 0.0);

  EXPECT_EQ(cf::from_code(s, 0).kind, Kind::invalid);  // outside (1..127)
  EXPECT_EQ(cf::from_code(s, 128).kind, Kind::invalid);
  EXPECT_EQ(cf::from_code(s, -5).kind, Kind::invalid);
  // Codes 0 with no meaning, or reserved by the module.
  EXPECT_EQ(cf::from_code(cf::v1::kDistanceConfidence, 0).kind, Kind::invalid);      // unnamed
  EXPECT_EQ(cf::from_code(cf::v2::kAccelerationConfidence, 0).kind, Kind::invalid);  // "shall not be used"
  EXPECT_EQ(cf::from_code(cf::v2::kSemiAxisLength, 0).kind, Kind::invalid);          // doNotUse(0)
  EXPECT_EQ(cf::from_code(cf::v1::kAltitudeConfidence, 0).kind, Kind::value);        // alt-000-01
  EXPECT_STREQ(cf::to_string(Kind::out_of_range), "outOfRange");
}

// Every regular code of every DE: idempotent, and the bound is tight.
TEST(Confidence1D, EveryCodeRoundTrips) {
  for (const Scale* s : cf::all_scales()) {
    SCOPED_TRACE(std::string(s->de) + " v" + std::to_string(s->version));
    for (int c = s->lowest - 2; c <= s->highest + 2; ++c) {
      auto b = cf::from_code(*s, c);
      EXPECT_EQ(b.kind != Kind::invalid, cf::is_defined_code(*s, c)) << c;
      if (b.kind != Kind::value) continue;
      ASSERT_EQ(cf::to_code(*s, b.sigma_upper), c);
      ASSERT_EQ(cf::to_code_half_width(*s, b.half_width95), c);
      // just above the bound: the next code
      int next = c == s->max_code ? s->out_of_range : c + 1;
      ASSERT_EQ(cf::to_code_half_width(*s, std::nextafter(b.half_width95, kInf)), next);
    }
  }
}

// The codec's SI view reads the same codes as the same half-widths.
TEST(Confidence1D, AgreesWithTheView) {
  auto same = [](const Scale& s, int code, const std::optional<double>& view_conf) {
    auto b = cf::from_code(s, code);
    SCOPED_TRACE(std::string(s.de) + " v" + std::to_string(s.version) + " code " + std::to_string(code));
    if (b.kind == Kind::unavailable) {
      EXPECT_FALSE(view_conf.has_value());
    } else {
      ASSERT_TRUE(view_conf.has_value());
      EXPECT_EQ(*view_conf, b.half_width95);  // bit-identical (oor: both +inf)
    }
  };
  auto defined = [](const Scale& s) {
    std::vector<int> v;
    for (int c = s.lowest; c <= s.highest; ++c)
      if (cf::is_defined_code(s, c)) v.push_back(c);
    return v;
  };
  {
    using namespace cpm::v1;
    for (int c : defined(cf::v1::kDistanceConfidence)) {
      CPM m;
      PerceivedObject o;
      o.xDistance = {100, c};
      m.cpm.cpmParameters.perceivedObjectContainer = PerceivedObjectContainer{o};
      same(cf::v1::kDistanceConfidence, c, cpm::view(m).objects.at(0).x_m->conf95);
    }
    for (int c : defined(cf::v1::kSpeedConfidence)) {
      CPM m;
      PerceivedObject o;
      o.xSpeed = {100, c};
      m.cpm.cpmParameters.perceivedObjectContainer = PerceivedObjectContainer{o};
      same(cf::v1::kSpeedConfidence, c, cpm::view(m).objects.at(0).vx_mps->conf95);
    }
    for (int c : defined(cf::v1::kAccelerationConfidence)) {
      CPM m;
      PerceivedObject o;
      o.xAcceleration = LongitudinalAcceleration{10, c};
      m.cpm.cpmParameters.perceivedObjectContainer = PerceivedObjectContainer{o};
      same(cf::v1::kAccelerationConfidence, c, cpm::view(m).objects.at(0).ax_mps2->conf95);
    }
    for (int c : defined(cf::v1::kAngleConfidence)) {
      CPM m;
      PerceivedObject o;
      o.yawAngle = CartesianAngle{100, c};
      m.cpm.cpmParameters.perceivedObjectContainer = PerceivedObjectContainer{o};
      same(cf::v1::kAngleConfidence, c, cpm::view(m).objects.at(0).yaw_deg->conf95);
    }
    for (int c : defined(cf::v1::kObjectDimensionConfidence)) {
      CPM m;
      PerceivedObject o;
      o.planarObjectDimension1 = ObjectDimension{10, c};
      m.cpm.cpmParameters.perceivedObjectContainer = PerceivedObjectContainer{o};
      same(cf::v1::kObjectDimensionConfidence, c, cpm::view(m).objects.at(0).size_x_m->conf95);
    }
    for (int c : defined(cf::v1::kHeadingConfidence)) {
      CPM m;
      OriginatingVehicleContainer ov;
      ov.heading = {100, c};
      m.cpm.cpmParameters.stationDataContainer = ov;
      same(cf::v1::kHeadingConfidence, c, cpm::view(m).heading_deg->conf95);
    }
    for (int c : defined(cf::v1::kSemiAxisLength)) {
      CPM m;
      m.cpm.cpmParameters.managementContainer.referencePosition.positionConfidenceEllipse = {c, c, 0};
      same(cf::v1::kSemiAxisLength, c, cpm::view(m).reference_position.semi_major_m);
    }
    for (int c : defined(cf::v1::kAltitudeConfidence)) {
      CPM m;
      m.cpm.cpmParameters.managementContainer.referencePosition.altitude = {100, static_cast<AltitudeConfidence>(c)};
      same(cf::v1::kAltitudeConfidence, c, cpm::view(m).reference_position.altitude_m->conf95);
    }
  }
  {
    using namespace cpm::v2;
    auto with_object = [](const PerceivedObject& o) {
      CollectivePerceptionMessage m;
      PerceivedObjectContainer poc;
      poc.perceivedObjects = {o};
      m.payload.cpmContainers.push_back({5, poc});
      return cpm::view(m).objects.at(0);
    };
    for (int c : defined(cf::v2::kCoordinateConfidence)) {
      PerceivedObject o;
      o.position.xCoordinate = {100, c};
      same(cf::v2::kCoordinateConfidence, c, with_object(o).x_m->conf95);
    }
    for (int c : defined(cf::v2::kSpeedConfidence)) {
      PerceivedObject o;
      o.velocity = VelocityCartesian{{100, c}, {100, c}, std::nullopt};
      same(cf::v2::kSpeedConfidence, c, with_object(o).vx_mps->conf95);
    }
    for (int c : defined(cf::v2::kAccelerationConfidence)) {
      PerceivedObject o;
      o.acceleration = AccelerationCartesian{{10, c}, {10, c}, std::nullopt};
      same(cf::v2::kAccelerationConfidence, c, with_object(o).ax_mps2->conf95);
    }
    for (int c : defined(cf::v2::kAngleConfidence)) {
      PerceivedObject o;
      o.angles = EulerAnglesWithConfidence{{100, c}, std::nullopt, std::nullopt};
      same(cf::v2::kAngleConfidence, c, with_object(o).yaw_deg->conf95);
    }
    for (int c : defined(cf::v2::kObjectDimensionConfidence)) {
      PerceivedObject o;
      o.objectDimensionX = ObjectDimension{10, c};
      same(cf::v2::kObjectDimensionConfidence, c, with_object(o).size_x_m->conf95);
    }
    for (int c : defined(cf::v2::kAngularSpeedConfidence)) {
      PerceivedObject o;
      o.zAngularVelocity = CartesianAngularVelocityComponent{10, static_cast<AngularSpeedConfidence>(c)};
      same(cf::v2::kAngularSpeedConfidence, c, with_object(o).yaw_rate_deg_per_s->conf95);
    }
    for (int c : defined(cf::v2::kWgs84AngleConfidence)) {
      CollectivePerceptionMessage m;
      OriginatingVehicleContainer ov;
      ov.orientationAngle = {100, c};
      m.payload.cpmContainers.push_back({1, ov});
      same(cf::v2::kWgs84AngleConfidence, c, cpm::view(m).heading_deg->conf95);
    }
    for (int c : defined(cf::v2::kSemiAxisLength)) {
      CollectivePerceptionMessage m;
      m.payload.managementContainer.referencePosition.positionConfidenceEllipse = {c, c, 0};
      same(cf::v2::kSemiAxisLength, c, cpm::view(m).reference_position.semi_minor_m);
    }
    for (int c : defined(cf::v2::kAltitudeConfidence)) {
      CollectivePerceptionMessage m;
      m.payload.managementContainer.referencePosition.altitude = {100, static_cast<AltitudeConfidence>(c)};
      same(cf::v2::kAltitudeConfidence, c, cpm::view(m).reference_position.altitude_m->conf95);
    }
  }
}

// ------------------------------------------------------ 1-D properties --

// Total: any double gives a defined code of the DE, without throwing.
RC_GTEST_PROP(ConfidenceProperties, TotalOverEveryDouble, ()) {
  const Scale& s = gen_scale();
  double x = *any_double();
  int c = cf::to_code(s, x);
  RC_ASSERT(cf::is_defined_code(s, c));
  int h = cf::to_code_half_width(s, x);
  RC_ASSERT(cf::is_defined_code(s, h));
  bool usable = x >= 0 && std::isfinite(x);
  RC_ASSERT((c == s.unavailable) == !usable);
  RC_ASSERT((h == s.unavailable) == !usable);
  auto b = cf::from_code(s, *rc::gen::arbitrary<int>());
  RC_ASSERT(b.sigma_upper >= 0);
}

// Conservative: the decoded half-width is >= 1.96 sigma; outOfRange only
// when 1.96 sigma exceeds the largest bound.
RC_GTEST_PROP(ConfidenceProperties, Conservative, ()) {
  const Scale& s = gen_scale();
  double sigma = gen_sigma(s);
  RC_PRE(sigma >= 0 && std::isfinite(sigma));
  int c = cf::to_code(s, sigma);
  auto b = cf::from_code(s, c);
  if (b.kind == Kind::value) {
    RC_ASSERT(b.half_width95 >= cf::k1_95 * sigma);
    RC_ASSERT(b.sigma_upper >= sigma);
  } else {
    RC_ASSERT(b.kind == Kind::out_of_range);
    RC_ASSERT(cf::k1_95 * sigma > cf::half_width(s, s.max_code));
  }
}

// Tight: at most one unit (one bin) more than needed: the next smaller code
// would be too small, except at the smallest code.
RC_GTEST_PROP(ConfidenceProperties, AtMostOneUnitLarger, ()) {
  const Scale& s = gen_scale();
  double sigma = gen_sigma(s);
  RC_PRE(sigma >= 0 && std::isfinite(sigma));
  int c = cf::to_code(s, sigma);
  RC_PRE(c != s.out_of_range);
  double need = cf::k1_95 * sigma;
  if (c > s.min_code) RC_ASSERT(cf::half_width(s, c - 1) < need);
  if (s.unit > 0) RC_ASSERT(cf::half_width(s, c) - need <= s.unit * (1 + 1e-9));
}

RC_GTEST_PROP(ConfidenceProperties, MonotonicInSigma, ()) {
  const Scale& s = gen_scale();
  double a = gen_sigma(s), b = gen_sigma(s);
  RC_PRE(a >= 0 && b >= 0 && std::isfinite(a) && std::isfinite(b));
  if (a > b) std::swap(a, b);
  RC_ASSERT(rank(s, cf::to_code(s, a)) <= rank(s, cf::to_code(s, b)));
}

// sigma -> code -> sigma' -> code gives the same code.
RC_GTEST_PROP(ConfidenceProperties, Idempotent, ()) {
  const Scale& s = gen_scale();
  double sigma = gen_sigma(s);
  int c = cf::to_code(s, sigma);
  auto b = cf::from_code(s, c);
  if (b.kind == Kind::value) {
    RC_ASSERT(cf::to_code(s, b.sigma_upper) == c);
    RC_ASSERT(cf::to_code_half_width(s, b.half_width95) == c);
  } else if (b.kind == Kind::out_of_range) {
    // any sigma above the largest bound stays out of range
    RC_ASSERT(cf::to_code_half_width(s, std::nextafter(b.half_width95_above, kInf)) == c);
  } else {
    RC_ASSERT(c == s.unavailable);
    RC_ASSERT(cf::to_code(s, b.sigma_upper) == c);  // +inf: unavailable again
  }
}

// ------------------------------------------------------------- ellipse --

namespace {

Eigen::Matrix2d matrix(const cf::CovarianceEN& c) {
  Eigen::Matrix2d m;
  m << c.ee, c.en, c.en, c.nn;
  return m;
}

/// Covariance with eigenvalues l1 >= l2 and the major axis at `deg` from North clockwise.
cf::CovarianceEN covariance(double l1, double l2, double deg) {
  double t = deg * kRad, s = std::sin(t), c = std::cos(t);
  return {l1 * s * s + l2 * c * c, (l1 - l2) * s * c, l1 * c * c + l2 * s * s};
}

/// Undirected angle between two axes, radians in [0, pi/2].
double axis_gap(double deg_a, double deg_b) {
  double d = std::fmod(std::abs(deg_a - deg_b), 180.0);
  return std::min(d, 180.0 - d) * kRad;
}

struct RandomEllipse {
  double l1, l2, deg;
};

RandomEllipse gen_ellipse() {
  auto variance = [] {
    switch (pick(0, 5)) {
      case 0: return 0.0;
      case 1: return std::pow(10.0, pick(-1200, 400) / 100.0);  // 1e-12 .. 1e4 m^2
      case 2: {                                                 // near a SemiAxisLength boundary
        double a = pick(1, 4100) * 0.01 / cf::k2_95;
        return a * a;
      }
      default: return std::pow(10.0, pick(-400, 300) / 100.0);
    }
  };
  double a = variance(), b = variance();
  if (a < b) std::swap(a, b);
  if (pick(0, 8) == 0) b = a;                             // a circle
  double deg = pick(0, 3) == 0 ? pick(-3600, 7200) * 0.1  // on the 0.1 deg grid
                               : pick(-720000000, 720000000) * 1e-6;
  return {a, b, deg};
}

void check_contains(const cf::EllipseBound& bound, const cf::CovarianceEN& cov) {
  Eigen::Matrix2d d = matrix(bound.covariance_upper) - matrix(cov);
  double scale = std::max(matrix(bound.covariance_upper).norm(), matrix(cov).norm());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(d);
  RC_ASSERT(es.eigenvalues().minCoeff() >= -1e-9 * scale);
}

}  // namespace

TEST(ConfidenceEllipse, Examples) {
  const auto& s = cf::v2::kSemiAxisLength;
  // sigma_east = 2 m, sigma_north = 1 m, uncorrelated: major along East (90 deg).
  auto e = cf::to_ellipse(s, {4.0, 0.0, 1.0});
  EXPECT_EQ(e.orientation, 900);
  EXPECT_EQ(e.semi_major, 490);  // 2.4477 * 2 = 4.8955 -> 4.90 m
  EXPECT_EQ(e.semi_minor, 245);  // 2.4477 -> 2.45 m
  // The major axis along NE (45 deg) and its opposite direction (225 deg) are one axis.
  auto ne = cf::to_ellipse(s, covariance(4, 1, 45));
  EXPECT_EQ(ne.orientation, 450);
  EXPECT_EQ(cf::to_ellipse(s, covariance(4, 1, 225)), ne);
  EXPECT_EQ(cf::to_ellipse(s, covariance(4, 1, -135)), ne);
  EXPECT_EQ(cf::to_ellipse(s, covariance(4, 1, 135)).orientation, 1350);  // NW-SE
  // A circle: orientation 0.
  auto c = cf::to_ellipse(s, {1.0, 0.0, 1.0});
  EXPECT_EQ(c, (cf::EllipseCodes{245, 245, 0}));
  // Zero: the smallest code.
  EXPECT_EQ(cf::to_ellipse(s, {0, 0, 0}), (cf::EllipseCodes{1, 1, 0}));
  // Out of range major, regular minor.
  auto big = cf::to_ellipse(s, {400.0, 0.0, 1.0});
  EXPECT_EQ(big.semi_major, 4094);
  EXPECT_EQ(big.semi_minor, 245);
  EXPECT_EQ(big.orientation, 900);
  // Not a covariance, or NaN: unavailable.
  EXPECT_EQ(cf::to_ellipse(s, {1.0, 2.0, 1.0}), (cf::EllipseCodes{4095, 4095, 3601}));
  EXPECT_EQ(cf::to_ellipse(s, {-1.0, 0.0, 1.0}), (cf::EllipseCodes{4095, 4095, 3601}));
  EXPECT_EQ(cf::to_ellipse(s, {kNaN, 0.0, 1.0}), (cf::EllipseCodes{4095, 4095, 3601}));
  EXPECT_FALSE(cf::is_covariance(cf::CovarianceEN{1.0, 2.0, 1.0}));
  EXPECT_TRUE(cf::is_covariance(cf::CovarianceEN{1.0, 1.0, 1.0}));
  // From given semi-axes.
  EXPECT_EQ(cf::to_ellipse_axes(s, 4.9, 2.45, 90), (cf::EllipseCodes{490, 245, 900}));
  EXPECT_EQ(cf::to_ellipse_axes(s, 2.45, 4.9, 0), (cf::EllipseCodes{490, 245, 900}));   // swapped: major along 90
  EXPECT_EQ(cf::to_ellipse_axes(s, 4.9, 2.45, kNaN), (cf::EllipseCodes{490, 490, 0}));  // no orientation: circle
}

TEST(ConfidenceEllipse, FromCodes) {
  const auto& s = cf::v1::kSemiAxisLength;
  auto b = cf::from_ellipse(s, {490, 245, 900});
  EXPECT_EQ(b.kind, Kind::value);
  EXPECT_DOUBLE_EQ(b.semi_major_m, 4.9);
  EXPECT_DOUBLE_EQ(b.semi_minor_m, 2.45);
  ASSERT_TRUE(b.orientation_deg.has_value());
  EXPECT_DOUBLE_EQ(*b.orientation_deg, 90.0);
  EXPECT_NEAR(b.covariance_upper.ee, (4.9 / cf::k2_95) * (4.9 / cf::k2_95), 1e-12);
  EXPECT_NEAR(b.covariance_upper.nn, (2.45 / cf::k2_95) * (2.45 / cf::k2_95), 1e-12);
  EXPECT_NEAR(b.covariance_upper.en, 0.0, 1e-12);
  // orientation 2700 (West) is the same axis as 900
  EXPECT_DOUBLE_EQ(*cf::from_ellipse(s, {490, 245, 2700}).orientation_deg, 90.0);
  // unavailable orientation: the circle of the major axis
  auto circle = cf::from_ellipse(s, {490, 245, 3601});
  EXPECT_FALSE(circle.orientation_deg.has_value());
  EXPECT_DOUBLE_EQ(circle.semi_minor_m, 4.9);
  EXPECT_DOUBLE_EQ(circle.covariance_upper.ee, circle.covariance_upper.nn);
  // minor unavailable / larger than major: circle too
  EXPECT_DOUBLE_EQ(cf::from_ellipse(s, {490, 4095, 0}).semi_minor_m, 4.9);
  EXPECT_DOUBLE_EQ(cf::from_ellipse(s, {100, 200, 0}).semi_minor_m, 1.0);
  // no bound
  EXPECT_EQ(cf::from_ellipse(s, {4094, 100, 0}).kind, Kind::out_of_range);
  EXPECT_EQ(cf::from_ellipse(s, {4095, 4095, 3601}).kind, Kind::unavailable);
  EXPECT_EQ(cf::from_ellipse(s, {0, 0, 0}).kind, Kind::invalid);
  EXPECT_EQ(cf::from_ellipse(s, {4094, 100, 0}).covariance_upper.ee, kInf);
}

// The 95 % ellipse of the codes contains the true one (matrix inequality),
// is at most one unit larger per axis plus what the 0.1 deg orientation grid
// costs, and its codes are valid.
RC_GTEST_PROP(ConfidenceProperties, EllipseContainsTheTrueOne, ()) {
  const Scale& s = **rc::gen::element(&cf::v1::kSemiAxisLength, &cf::v2::kSemiAxisLength);
  auto [l1, l2, deg] = gen_ellipse();
  auto cov = covariance(l1, l2, deg);
  auto codes = cf::to_ellipse(s, cov);
  RC_ASSERT(codes.orientation >= 0 && codes.orientation < 1800);
  RC_ASSERT(cf::is_defined_code(s, codes.semi_major) && codes.semi_major != s.unavailable);
  RC_ASSERT(cf::is_defined_code(s, codes.semi_minor) && codes.semi_minor != s.unavailable);
  double top = cf::half_width(s, s.max_code);
  double a_true = cf::k2_95 * std::sqrt(l1), b_true = cf::k2_95 * std::sqrt(l2);
  if (a_true > top * (1 + 1e-12)) RC_ASSERT(codes.semi_major == s.out_of_range);
  if (b_true > top * (1 + 1e-12)) RC_ASSERT(codes.semi_minor == s.out_of_range);
  RC_PRE(codes.semi_major != s.out_of_range);
  RC_ASSERT(codes.semi_minor <= codes.semi_major);

  auto bound = cf::from_ellipse(s, codes);
  RC_ASSERT(bound.kind == Kind::value);
  check_contains(bound, cov);

  // What the orientation grid costs (see confidence.cpp, t = 1): with delta
  // the angle between the true and the sent axis, the off-diagonal in the
  // sent frame is q = (l1 - l2) sin(2 delta) / 2.
  double delta = l1 > l2 ? axis_gap(deg, codes.orientation * 0.1) : 0.0;
  double q = (l1 - l2) * std::abs(std::sin(2 * delta)) / 2;
  double grid = cf::k2_95 * (std::sqrt(q) + std::sqrt(l1 - l2) * std::sin(delta));
  double tol = 1e-9 * (1 + a_true);
  RC_ASSERT(l1 - l2 <= 1e-12 * l1 || delta <= 0.05 * kRad + 1e-9 + 1e-14 * l1 / (l1 - l2));
  RC_ASSERT(bound.semi_major_m - a_true <= 0.01 + grid + tol);
  RC_ASSERT(bound.semi_minor_m - b_true <= 0.01 + grid + tol);
  RC_ASSERT(bound.semi_major_m >= a_true - tol);
  RC_ASSERT(bound.semi_minor_m >= b_true - tol || codes.semi_minor == s.min_code);
}

// On the orientation grid (or axis-aligned, or a circle) the strict bound:
// at most one 0.01 m unit larger per axis.
RC_GTEST_PROP(ConfidenceProperties, EllipseOnTheGridIsOneUnitTight, ()) {
  const Scale& s = cf::v2::kSemiAxisLength;
  auto [l1, l2, deg] = gen_ellipse();
  deg = pick(0, 1800) * 0.1;
  auto codes = cf::to_ellipse(s, covariance(l1, l2, deg));
  RC_PRE(codes.semi_major != s.out_of_range);
  auto bound = cf::from_ellipse(s, codes);
  double a_true = cf::k2_95 * std::sqrt(l1), b_true = cf::k2_95 * std::sqrt(l2);
  RC_ASSERT(bound.semi_major_m - a_true <= 0.01 + 1e-6);
  RC_ASSERT(bound.semi_minor_m - b_true <= 0.01 + 1e-6);
  if (l1 > l2 * (1 + 1e-6)) RC_ASSERT(codes.orientation == static_cast<int>(std::lround(deg * 10)) % 1800);
}

// codes -> covariance bound -> codes gives the same codes.
RC_GTEST_PROP(ConfidenceProperties, EllipseIdempotent, ()) {
  const Scale& s = cf::v2::kSemiAxisLength;
  auto [l1, l2, deg] = gen_ellipse();
  auto codes = cf::to_ellipse(s, covariance(l1, l2, deg));
  RC_PRE(codes.semi_major != s.out_of_range);
  auto again = cf::to_ellipse(s, cf::from_ellipse(s, codes).covariance_upper);
  RC_ASSERT(again.semi_major == codes.semi_major);
  RC_ASSERT(again.semi_minor == codes.semi_minor);
  if (codes.semi_major != codes.semi_minor) RC_ASSERT(again.orientation == codes.orientation);
}

// Total: any three doubles give valid codes; a non-covariance gives unavailable.
RC_GTEST_PROP(ConfidenceProperties, EllipseTotal, ()) {
  const Scale& s = cf::v1::kSemiAxisLength;
  cf::CovarianceEN c{*any_double(), *any_double(), *any_double()};
  if (pick(0, 2) == 0) c.en = 0.0;
  auto codes = cf::to_ellipse(s, c);
  RC_ASSERT(cf::is_defined_code(s, codes.semi_major));
  RC_ASSERT(cf::is_defined_code(s, codes.semi_minor));
  RC_ASSERT((codes.orientation >= 0 && codes.orientation < 1800) || codes.orientation == 3601);
  bool cov_ok = cf::is_covariance(c);
  RC_ASSERT((codes.orientation == 3601) == !cov_ok);
  if (cov_ok && codes.semi_major != s.out_of_range) check_contains(cf::from_ellipse(s, codes), c);
  auto axes = cf::to_ellipse_axes(s, *any_double(), *any_double(), *any_double());
  RC_ASSERT(cf::is_defined_code(s, axes.semi_major));
  RC_ASSERT(cf::is_defined_code(s, axes.semi_minor));
  RC_ASSERT((axes.orientation >= 0 && axes.orientation < 1800) || axes.orientation == 3601);
}

// ---------------------------------------------------------- correlation --

TEST(ConfidenceCorrelation, CellCodes) {
  EXPECT_EQ(cf::correlation_code(0.0), 0);
  EXPECT_EQ(cf::correlation_code(0.5), 50);
  EXPECT_EQ(cf::correlation_code(-0.255),
            -26);  // nearest (-25.5 rounds away from zero; -0.255*100 = -25.500000000000004)
  EXPECT_EQ(cf::correlation_code(0.004), 0);
  EXPECT_EQ(cf::correlation_code(1.0), 100);
  EXPECT_EQ(cf::correlation_code(-1.0), -100);
  EXPECT_EQ(cf::correlation_code(1.0 + 1e-12), 100);  // rounding noise of a perfect correlation
  EXPECT_EQ(cf::correlation_code(1.1), 101);          // not a correlation
  EXPECT_EQ(cf::correlation_code(kNaN), 101);
  EXPECT_EQ(cf::correlation_code(-kInf), 101);
  for (int c = -100; c <= 100; ++c) EXPECT_EQ(cf::correlation_code(cf::correlation_value(c)), c);
  EXPECT_TRUE(std::isnan(cf::correlation_value(101)));
  EXPECT_TRUE(std::isnan(cf::correlation_value(-101)));
}

TEST(ConfidenceCorrelation, ColumnLayout) {
  // sigmas 1, 2, 4; rho(1,0) = 0.5, rho(2,0) = -0.25, rho(2,1) = 0.1
  const double cov[] = {1, 1, -1, 1, 4, 0.8, -1, 0.8, 16};
  auto cols = cf::correlation_columns(cov, 3);
  ASSERT_EQ(cols.size(), 2u);
  EXPECT_EQ(cols[0], (std::vector<int>{50, -25}));
  EXPECT_EQ(cols[1], (std::vector<int>{10}));
  auto r = cf::correlation_from_columns(cols, 3);
  EXPECT_DOUBLE_EQ(r[1 * 3 + 0], 0.5);
  EXPECT_DOUBLE_EQ(r[0 * 3 + 2], -0.25);
  EXPECT_DOUBLE_EQ(r[2 * 3 + 1], 0.1);
  EXPECT_DOUBLE_EQ(r[4], 1.0);
  const double sig[] = {1, 2, 4};
  auto back = cf::covariance_from_correlation(r, sig);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(back[i], cov[i], 1e-12) << i;
  // A component with zero variance: no-correlation cells; NaN: unavailable cells.
  const double zero[] = {1, 0, 0, 0, 0, 0, 0, 0, 4};
  EXPECT_EQ(cf::correlation_columns(zero, 3)[0], (std::vector<int>{0, 0}));
  const double nan[] = {1, kNaN, 0.5, kNaN, 4, 0, 0.5, 0, 1};
  auto nc = cf::correlation_columns(nan, 3);
  EXPECT_EQ(nc[0], (std::vector<int>{101, 50}));
  EXPECT_EQ(nc[1], (std::vector<int>{0}));
  // Wrong sizes.
  EXPECT_TRUE(cf::correlation_columns(cov, 2).empty());
  EXPECT_TRUE(cf::correlation_columns(std::span<const double>(cov, 1), 1).empty());
  // Missing cells decode as NaN.
  auto partial = cf::correlation_from_columns({{50}}, 3);
  EXPECT_DOUBLE_EQ(partial[3], 0.5);
  EXPECT_TRUE(std::isnan(partial[6]));
}

TEST(ConfidenceCorrelation, RoundingThatBreaksPsdIsRepaired) {
  // rho01 = rho02 = a, rho12 = 2a^2 - 1: singular (PSD iff rho12 >= 2 rho01 rho02 - 1 here).
  // Nearest cells 71, 71, -1 are not PSD (2 x 0.71^2 - 1 = 0.0082 > -0.01); shrinking by 1 %
  // gives 70, 70, -1, which is.
  double a = 0.7051, b = 2 * a * a - 1;
  const double cov[] = {1, a, a, a, 1, b, a, b, 1};
  auto cols = cf::correlation_columns(cov, 3);
  EXPECT_EQ(cols[0], (std::vector<int>{70, 70}));
  EXPECT_EQ(cols[1], (std::vector<int>{-1}));
  auto r = cf::correlation_from_columns(cols, 3);
  Eigen::Map<const Eigen::Matrix3d> m(r.data());
  EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m).eigenvalues().minCoeff(), -1e-12);
}

RC_GTEST_PROP(ConfidenceProperties, CorrelationCellsAreNearestAndPsd, ()) {
  int n = pick(2, 8);
  int rank = pick(1, n + 2);
  Eigen::MatrixXd a(n, rank);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < rank; ++j) a(i, j) = pick(-1000, 1001) / 100.0;
  for (int i = 0; i < n; ++i) a.row(i) *= std::pow(10.0, pick(-60, 60) / 10.0);  // mixed units
  Eigen::MatrixXd c = a * a.transpose();
  std::vector<double> flat(n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) flat[i * n + j] = c(i, j);
  auto cols = cf::correlation_columns(flat, n);
  RC_ASSERT(cols.size() == static_cast<std::size_t>(n - 1));
  // nearest cells, computed here independently
  std::vector<std::vector<int>> nearest(n - 1);
  Eigen::MatrixXd rn = Eigen::MatrixXd::Identity(n, n);
  for (int j = 0; j + 1 < n; ++j)
    for (int i = j + 1; i < n; ++i) {
      double si = std::sqrt(c(i, i)), sj = std::sqrt(c(j, j));
      double rho = (si == 0 || sj == 0) ? 0.0 : c(i, j) / si / sj;
      RC_ASSERT(cols[j].size() == static_cast<std::size_t>(n - 1 - j));
      int cell = cols[j][i - j - 1];
      RC_ASSERT(cell >= -100 && cell <= 100);
      nearest[j].push_back(static_cast<int>(std::lround(std::clamp(rho, -1.0, 1.0) * 100)));
      rn(i, j) = rn(j, i) = nearest[j].back() / 100.0;
      RC_ASSERT(std::abs(cell) <= std::abs(nearest[j].back()));  // only ever shrunk towards 0
    }
  auto r = cf::correlation_from_columns(cols, n);
  Eigen::Map<const Eigen::MatrixXd> rm(r.data(), n, n);
  RC_ASSERT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(rm).eigenvalues().minCoeff() >= -1e-12);
  bool nearest_psd = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(rn).eigenvalues().minCoeff() >= -1e-12;
  RC_CLASSIFY(!nearest_psd, "repaired");
  if (nearest_psd) RC_ASSERT(cols == nearest);
}

RC_GTEST_PROP(ConfidenceProperties, CorrelationTotal, ()) {
  int n = pick(0, 15);
  std::vector<double> m(n * n);
  for (auto& x : m) x = *any_double();
  auto cols = cf::correlation_columns(m, n);
  if (n < 2 || n > 13) {
    RC_ASSERT(cols.empty());
    return;
  }
  RC_ASSERT(cols.size() == static_cast<std::size_t>(n - 1));
  for (std::size_t j = 0; j < cols.size(); ++j) {
    RC_ASSERT(cols[j].size() == static_cast<std::size_t>(n - 1) - j);
    for (int cell : cols[j]) RC_ASSERT(cell >= -100 && cell <= 101);
  }
}
