// Confidence discretisation for both CPM versions: from standard deviations
// (or covariances) in SI units to the confidence DE codes the two standards
// carry, and back to the uncertainty each code guarantees.
//
// Every confidence DE of TR 103 562 (v1) and TS 103 324 (v2) is a 95 %
// half-width ("the estimated absolute accuracy ... with a default confidence
// level of 95 %") quantised into bins: code n means "equal to or less than
// n x unit and greater than (n-1) x unit" (linear DEs) or the named bin of an
// ENUMERATED DE (AltitudeConfidence, YawRateConfidence, AngularSpeedConfidence).
//
// Conventions:
//  * Input: sigma (one standard deviation) in SI units: m, m/s, m/s^2, and deg
//    / deg/s for angles (the one non-SI unit, as in view.hpp). Output: the DE
//    code as a plain int (assign it to the model field; for ENUMERATED DEs
//    static_cast it to the model's enum of either version).
//  * 1-D half-width at 95 %: k1 = 1.96 (the 97.5 % normal quantile is
//    1.959964; 1.96 is slightly larger, so conservative).
//  * 2-D ellipse at 95 %: semi-axes k2 * sqrt(lambda) with k2 = sqrt(-2 ln 0.05)
//    = 2.4477468... (the often-quoted 2.4477 is 3e-5 too small to be
//    conservative; the exact chi-square(2) 95 % radius is used).
//  * Rounded UP: the transmitted half-width is never smaller than the true one;
//    the code is the smallest regular code whose bin bound is >= k * sigma, so
//    it is at most one unit (one bin) larger than needed, except that a zero
//    or tiny sigma gives the smallest regular code (no DE has a "zero" code).
//  * sigma NaN, negative or infinite -> the DE's `unavailable` code;
//    k * sigma above the largest regular bound -> `outOfRange`. Every function
//    is total (never throws, always returns a code of the DE).
//  * The way back (`from_code`) gives the bound the code guarantees:
//    true half-width in (half_width95_above, half_width95], sigma <= sigma_upper.
//    `to_code(s, from_code(s, c).sigma_upper) == c` for every regular code
//    (idempotent).
//
// Not in this file: value DEs (positions, speeds, angles themselves); they are
// rounded to nearest by the caller (codec/physical/src/physical.cpp).
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace cpm::confidence {

/// 1-D 95 % half-width factor (half-width = k1_95 * sigma).
inline constexpr double k1_95 = 1.96;
/// 2-D 95 % ellipse factor: sqrt(chi2_2(0.95)) = sqrt(-2 ln 0.05).
inline constexpr double k2_95 = 2.4477468306808166;

/// What the module says about code 0 of a DE.
enum class ZeroCode {
  outside_range,      ///< the DE's range starts at 1 (e.g. SpeedConfidence (1..127))
  first_bin,          ///< ENUMERATED: 0 is the first (smallest) bin, a regular code
  unnamed,            ///< in the range, but the module gives it no meaning (v1 "(0..102)" DEs)
  shall_not_be_used,  ///< v2 AccelerationConfidence: "The value 0 shall not be used"
  do_not_use,         ///< v2 SemiAxisLength: doNotUse(0)
};

/// One confidence DE of one version. Linear DEs: code c in
/// [min_code, max_code] means half-width <= c * unit. Binned (ENUMERATED) DEs:
/// code min_code + i means half-width <= bins[i]. In every DE of both versions
/// the smallest regular code means "<= its bound" including zero.
struct Scale {
  const char* de;          ///< ASN.1 type name
  const char* module;      ///< where it is defined
  int version;             ///< 1 (TR 103 562 stack) or 2 (TS 103 324 / CDD 2.1.1)
  const char* si_unit;     ///< unit of sigma and of the half-widths: "m", "m/s", "m/s^2", "deg", "deg/s"
  double unit;             ///< linear DEs: SI size of one code step; 0 for binned DEs
  const double* bins;      ///< binned DEs: upper bound of each regular code, ascending; nullptr for linear
  int min_code, max_code;  ///< regular codes
  int out_of_range;        ///< code for "greater than the largest bound"
  int unavailable;
  int lowest, highest;  ///< the DE's ASN.1 value range
  ZeroCode zero;
};

// Upper bin bounds of the ENUMERATED confidences.
/// AltitudeConfidence (v1 ITS-Container, v2 CDD; same in both): alt-000-01 .. alt-200-00, metres.
inline constexpr double kAltitudeBins[] = {0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200};
/// YawRateConfidence (v1 ITS-Container): degSec-000-01 .. degSec-100-00, deg/s.
inline constexpr double kYawRateBins[] = {0.01, 0.05, 0.1, 1, 5, 10, 100};
/// AngularSpeedConfidence (v2 CDD): degSec-01 .. degSec-50, deg/s.
inline constexpr double kAngularSpeedBins[] = {1, 2, 5, 10, 20, 50};

namespace v1 {
// TR 103 562 V2.1.1 (CPM-PDU-Descriptions) and ITS-Container (TS 102 894-2 V1.3.1).
inline constexpr const char* kTr = "TR 103 562 V2.1.1";
inline constexpr const char* kIts = "ITS-Container V1.3.1";
/// DistanceConfidence ::= INTEGER {zeroPointZeroOneMeter(1), oneMeter(100), outOfRange(101), unavailable(102)} (0..102)
/// (ObjectDistanceWithConfidence: x/y/zDistance). Note the small range: > 1 m is outOfRange.
inline constexpr Scale kDistanceConfidence{"DistanceConfidence", kTr, 1, "m", 0.01, nullptr, 1, 100, 101, 102, 0, 102,
                                           ZeroCode::unnamed};
/// SpeedConfidence ::= INTEGER {equalOrWithinOneCentimeterPerSec(1), equalOrWithinOneMeterPerSec(100), outOfRange(126), unavailable(127)} (1..127)
/// (SpeedExtended x/y/zSpeed, originating vehicle speed).
inline constexpr Scale kSpeedConfidence{"SpeedConfidence",      kIts, 1, "m/s", 0.01, nullptr, 1, 125, 126, 127, 1, 127,
                                        ZeroCode::outside_range};
/// HeadingConfidence ::= INTEGER {equalOrWithinZeroPointOneDegree(1), equalOrWithinOneDegree(10), outOfRange(126), unavailable(127)} (1..127)
/// (originating vehicle heading).
inline constexpr Scale kHeadingConfidence{
    "HeadingConfidence", kIts, 1, "deg", 0.1, nullptr, 1, 125, 126, 127, 1, 127, ZeroCode::outside_range};
/// AngleConfidence ::= INTEGER {zeroPointOneDegree(1), oneDegree(10), outOfRange(126), unavailable(127)} (1..127)
/// (CartesianAngle yawAngle/pitch/roll/hitch, WGS84Angle vehicleOrientationAngle).
inline constexpr Scale kAngleConfidence{"AngleConfidence",      kTr, 1, "deg", 0.1, nullptr, 1, 125, 126, 127, 1, 127,
                                        ZeroCode::outside_range};
/// AccelerationConfidence ::= INTEGER {pointOneMeterPerSecSquared(1), outOfRange(101), unavailable(102)} (0..102)
/// (Longitudinal/Lateral/VerticalAcceleration).
inline constexpr Scale kAccelerationConfidence{
    "AccelerationConfidence", kIts, 1, "m/s^2", 0.1, nullptr, 1, 100, 101, 102, 0, 102, ZeroCode::unnamed};
/// ObjectDimensionConfidence ::= INTEGER {zeroPointZeroOneMeter(1), oneMeter(100), outOfRange(101), unavailable(102)} (0..102)
/// (planar/verticalObjectDimension). 0.01 m, unlike v2's 0.1 m.
inline constexpr Scale kObjectDimensionConfidence{
    "ObjectDimensionConfidence", kTr, 1, "m", 0.01, nullptr, 1, 100, 101, 102, 0, 102, ZeroCode::unnamed};
/// SemiAxisLength ::= INTEGER {oneCentimeter(1), outOfRange(4094), unavailable(4095)} (0..4095)
/// (PosConfidenceEllipse semiMajor/semiMinorConfidence).
inline constexpr Scale kSemiAxisLength{"SemiAxisLength", kIts, 1, "m", 0.01, nullptr, 1, 4093, 4094, 4095, 0, 4095,
                                       ZeroCode::unnamed};
/// AltitudeConfidence ::= ENUMERATED {alt-000-01(0) .. alt-200-00(13), outOfRange(14), unavailable(15)}.
inline constexpr Scale kAltitudeConfidence{"AltitudeConfidence", kIts, 1, "m", 0, kAltitudeBins, 0, 13, 14, 15, 0, 15,
                                           ZeroCode::first_bin};
/// YawRateConfidence ::= ENUMERATED {degSec-000-01(0) .. degSec-100-00(6), outOfRange(7), unavailable(8)}
/// (originating vehicle yawRate).
inline constexpr Scale kYawRateConfidence{"YawRateConfidence", kIts, 1, "deg/s", 0, kYawRateBins, 0, 6, 7, 8, 0, 8,
                                          ZeroCode::first_bin};
/// LongitudinalLanePositionConfidence ::= INTEGER {zeroPointZeroOneMeter(1), oneMeter(100), outOfRange(101), unavailable(102)} (0..102)
/// (MatchedPosition).
inline constexpr Scale kLongitudinalLanePositionConfidence{
    "LongitudinalLanePositionConfidence", kTr, 1, "m", 0.01, nullptr, 1, 100, 101, 102, 0, 102, ZeroCode::unnamed};
}  // namespace v1

namespace v2 {
// ETSI-ITS-CDD (TS 102 894-2 V2.1.1), as used by TS 103 324 V2.1.1.
inline constexpr const char* kCdd = "ETSI-ITS-CDD V2.1.1";
/// CoordinateConfidence ::= INTEGER {outOfRange(4095), unavailable(4096)} (1..4096): n <= n x 0,01 m; 4095 "> 40,94 m"
/// (CartesianCoordinateWithConfidence: object x/y/zCoordinate).
inline constexpr Scale kCoordinateConfidence{
    "CoordinateConfidence", kCdd, 2, "m", 0.01, nullptr, 1, 4094, 4095, 4096, 1, 4096, ZeroCode::outside_range};
/// SpeedConfidence ::= INTEGER {outOfRange(126), unavailable(127)} (1..127): n <= n x 0,01 m/s; 126 "> 1,25 m/s"
/// (VelocityComponent, Speed of VelocityPolarWithZ).
inline constexpr Scale kSpeedConfidence{"SpeedConfidence",      kCdd, 2, "m/s", 0.01, nullptr, 1, 125, 126, 127, 1, 127,
                                        ZeroCode::outside_range};
/// AngleConfidence ::= INTEGER {outOfRange(126), unavailable(127)} (1..127): n <= n x 0,1 deg; 126 "> 12,5 deg"
/// (CartesianAngle: zAngle/yAngle/xAngle, velocity/accelerationDirection, pitch/roll/hitch).
inline constexpr Scale kAngleConfidence{"AngleConfidence",      kCdd, 2, "deg", 0.1, nullptr, 1, 125, 126, 127, 1, 127,
                                        ZeroCode::outside_range};
/// Wgs84AngleConfidence ::= INTEGER {outOfRange(126), unavailable(127)} (1..127): as AngleConfidence
/// (Wgs84Angle: originating vehicle orientationAngle).
inline constexpr Scale kWgs84AngleConfidence{
    "Wgs84AngleConfidence", kCdd, 2, "deg", 0.1, nullptr, 1, 125, 126, 127, 1, 127, ZeroCode::outside_range};
/// AccelerationConfidence ::= INTEGER {outOfRange(101), unavailable(102)} (0..102): n <= n x 0,1 m/s^2; 101 "> 10 m/s^2";
/// "The value 0 shall not be used" (AccelerationComponent, AccelerationMagnitude).
inline constexpr Scale kAccelerationConfidence{
    "AccelerationConfidence", kCdd, 2, "m/s^2", 0.1, nullptr, 1, 100, 101, 102, 0, 102, ZeroCode::shall_not_be_used};
/// ObjectDimensionConfidence ::= INTEGER {outOfRange(31), unavailable(32)} (1..32): n <= n x 0,1 m; 31 "> 3,0 m"
/// (ObjectDimension: objectDimensionX/Y/Z). 0.1 m, unlike v1's 0.01 m.
inline constexpr Scale kObjectDimensionConfidence{
    "ObjectDimensionConfidence", kCdd, 2, "m", 0.1, nullptr, 1, 30, 31, 32, 1, 32, ZeroCode::outside_range};
/// SemiAxisLength ::= INTEGER {doNotUse(0), outOfRange(4094), unavailable(4095)} (0..4095): n <= n x 0,01 m
/// (PosConfidenceEllipse of the ReferencePosition TS 103 324 uses; also PositionConfidenceEllipse).
/// The module's text says 4094 is "greater than 4,093 m"; by its own unit the largest regular code 4093 is 40,93 m.
inline constexpr Scale kSemiAxisLength{"SemiAxisLength",    kCdd, 2, "m", 0.01, nullptr, 1, 4093, 4094, 4095, 0, 4095,
                                       ZeroCode::do_not_use};
/// AltitudeConfidence ::= ENUMERATED {alt-000-01(0) .. alt-200-00(13), outOfRange(14), unavailable(15)}: same bins as v1.
inline constexpr Scale kAltitudeConfidence{"AltitudeConfidence", kCdd, 2, "m", 0, kAltitudeBins, 0, 13, 14, 15, 0, 15,
                                           ZeroCode::first_bin};
/// AngularSpeedConfidence ::= ENUMERATED {degSec-01(0) .. degSec-50(5), outOfRange(6), unavailable(7)}
/// (CartesianAngularVelocityComponent: zAngularVelocity).
inline constexpr Scale kAngularSpeedConfidence{
    "AngularSpeedConfidence", kCdd, 2, "deg/s", 0, kAngularSpeedBins, 0, 5, 6, 7, 0, 7, ZeroCode::first_bin};
/// LongitudinalLanePositionConfidence ::= INTEGER {outOfRange(1022), unavailable(1023)} (0..1023): n <= n x 0,1 m; 1022 "> 102,1 m"
/// (MapPosition). Code 0 is in the range but not described (n > 0).
inline constexpr Scale kLongitudinalLanePositionConfidence{
    "LongitudinalLanePositionConfidence", kCdd, 2, "m", 0.1, nullptr, 1, 1021, 1022, 1023, 0, 1023, ZeroCode::unnamed};
}  // namespace v2

/// Every Scale above (for tests and documentation).
std::span<const Scale* const> all_scales();

// ------------------------------------------------------------- 1-D values --

/// The largest half-width code `code` stands for (regular codes only; NaN otherwise).
double half_width(const Scale& s, int code);

/// Smallest regular code whose bound is >= `half_width95` (95 % half-width in
/// the DE's SI unit); outOfRange above the largest bound; unavailable for NaN,
/// negative or infinite input.
int to_code_half_width(const Scale& s, double half_width95);

/// `to_code_half_width(s, k1_95 * sigma)`.
int to_code(const Scale& s, double sigma);

enum class Kind {
  value,         ///< a regular code: the half-width is bounded
  out_of_range,  ///< larger than the DE can express; the modules: the value "is not valid and cannot be trusted"
  unavailable,  ///< the sender gives no accuracy; the modules: the value "may be valid and used", its error is unbounded
  invalid,      ///< not a code with a meaning in this DE (outside its range, or a code 0 the module reserves)
};
const char* to_string(Kind k);

/// What a code guarantees about the true 95 % half-width h and sigma.
struct Bound {
  Kind kind = Kind::unavailable;
  /// value: h <= half_width95 (the bin's upper bound). Otherwise +infinity: no upper bound.
  double half_width95 = 0;
  /// value: h > half_width95_above (the previous bin's bound; 0 for the
  /// smallest code, which includes 0). out_of_range: the largest regular
  /// bound (h exceeds it). unavailable / invalid: 0 (nothing known).
  double half_width95_above = 0;
  /// The largest sigma with k1_95 * sigma <= half_width95 (half_width95 / k1_95
  /// to the ulp): every sigma that to_code maps to this code is <= it, and
  /// to_code(sigma_upper) gives the code back; +infinity when not a value.
  double sigma_upper = 0;
  /// sigma_upper^2: the variance the code guarantees not to be exceeded.
  double variance_upper() const { return sigma_upper * sigma_upper; }
};

/// Total: every int gives a Bound (codes outside the DE are `invalid`).
Bound from_code(const Scale& s, int code);

/// True for the codes of the DE's range that have a meaning (regular, outOfRange, unavailable).
bool is_defined_code(const Scale& s, int code);

// ---------------------------------------------- 2-D position ellipse (95 %) --

/// Horizontal covariance in m^2 of the reference position, in a local East/North frame:
/// ee = var(east), en = cov(east, north), nn = var(north).
struct CovarianceEN {
  double ee = 0, en = 0, nn = 0;
};

/// The three codes of PosConfidenceEllipse (v1 ITS-Container; v2 CDD, used by
/// the v2 ReferencePosition) / PositionConfidenceEllipse (v2 CDD), same codes:
/// two SemiAxisLength (0.01 m) and the semi-major axis orientation
/// (HeadingValue / Wgs84AngleValue: 0.1 deg, from WGS84 North clockwise,
/// 3601 unavailable; 3600 doNotUse in v2).
struct EllipseCodes {
  int semi_major = 0;
  int semi_minor = 0;
  int orientation = 0;
  bool operator==(const EllipseCodes&) const = default;
};

/// The 95 % ellipse of `cov`: semi-axes k2_95 * sqrt(eigenvalues), orientation
/// of the major axis from North clockwise. The axis is undirected, so the
/// orientation is sent in [0, 180) deg (codes 0..1799). Orientation is rounded
/// to the nearest 0.1 deg; the semi-axes are then grown so that the ellipse at
/// the rounded orientation contains the true one (the smallest growth of the
/// larger of the two axes' excesses), and rounded up to 0.01 m. A circle
/// (equal eigenvalues) gets orientation 0.
///
/// Guarantees: the ellipse of the codes contains the true 95 % ellipse (up to
/// floating-point noise: 2e-13 x the largest covariance entry); each semi-axis
/// is at most 0.01 m plus the cost of the 0.1 deg orientation grid larger
/// than needed (0.01 m when the true orientation is on the grid or the
/// ellipse is round; worst for a long thin ellipse 0.05 deg off the grid:
/// e.g. 5 m x 0 m -> +0.04 m on each axis, 20 m x 0 m -> +0.15 m); codes -> from_ellipse ->
/// to_ellipse gives the same codes.
///
/// Non-finite entries, or a matrix that is not positive semi-definite (beyond
/// rounding: smallest eigenvalue < -1e-9 x the largest), give all three
/// `unavailable` codes; use `is_covariance` to reject such input first.
/// A semi-axis above 40.93 m gives SemiAxisLength outOfRange for that axis.
EllipseCodes to_ellipse(const Scale& semi_axis, const CovarianceEN& cov);

/// The same from a given 95 % ellipse (semi-axes in m, orientation from North
/// clockwise in deg, any value): converted to its covariance, then to_ellipse.
EllipseCodes to_ellipse_axes(const Scale& semi_axis, double semi_major95_m, double semi_minor95_m,
                             double orientation_deg);

struct EllipseBound {
  /// From the semi-major code: value, or why there is no bound.
  Kind kind = Kind::unavailable;
  double semi_major_m = 0, semi_minor_m = 0;  ///< 95 % semi-axes used for the bound
  /// [0, 180); nullopt when the orientation code is unavailable / not an angle:
  /// the bound is then the circle of radius semi_major_m.
  std::optional<double> orientation_deg;
  /// A covariance (m^2, East/North) that contains the true one (matrix
  /// inequality) when kind == value; +infinity diagonal otherwise.
  CovarianceEN covariance_upper;
};

/// A semi-minor code that is not a regular value, or larger than the
/// semi-major, is replaced by the semi-major (a circle: still an upper bound).
EllipseBound from_ellipse(const Scale& semi_axis, const EllipseCodes& codes);

/// Symmetric, finite, positive semi-definite up to rounding (n x n, row-major).
bool is_covariance(std::span<const double> row_major, std::size_t n);
inline bool is_covariance(const CovarianceEN& c) {
  const double m[4] = {c.ee, c.en, c.en, c.nn};
  return is_covariance(m, 2);
}

// ------------------------------------- v2 correlation matrix (CDD 2.1.1) --
// CorrelationCellValue ::= INTEGER {full-negative-correlation(-100),
//   no-correlation(0), full-positive-correlation(100), unavailable(101)} (-100..101):
// the Bravais-Pearson coefficient scaled by 100.
// LowerTriangularPositiveSemidefiniteMatrixColumns: k = n-1 columns; column j
// (0-based) holds the cells of rows j+1 .. n-1 (the diagonal is not sent).

inline constexpr int kCorrelationUnavailable = 101;

/// round(100 * rho) to nearest (ties away from zero). A correlation cannot be
/// rounded "up" conservatively (no direction of a coefficient is safe), so
/// the nearest cell is sent. NaN, or |rho| > 1 + 1e-9 -> unavailable (101);
/// |rho| up to that is clamped to +-1.
int correlation_code(double rho);
/// code / 100 for -100..100; NaN for unavailable and codes outside the DE.
double correlation_value(int code);

/// The correlation columns of an n x n covariance (row-major), n in 2..13.
/// Cells are rounded to nearest; if the decoded cells do not form a positive
/// semi-definite correlation matrix (rounding can break a nearly singular
/// one), every coefficient is shrunk towards 0 by the smallest factor
/// (1 - m/100, m = 1..100) that makes the decoded matrix PSD: a receiver always
/// gets a valid correlation matrix. A component whose variance is 0 gets
/// no-correlation (0) cells; non-finite entries or a negative variance give
/// unavailable (101) cells in that row/column.
/// Returns an empty vector for n < 2, n > 13 or a span of the wrong size.
std::vector<std::vector<int>> correlation_columns(std::span<const double> covariance_row_major, std::size_t n);

/// The n x n correlation matrix (row-major, 1 on the diagonal, NaN for
/// unavailable or missing cells) of correlation columns as sent.
std::vector<double> correlation_from_columns(const std::vector<std::vector<int>>& columns, std::size_t n);

/// The covariance D R D of a correlation matrix R (row-major, NaN cells taken
/// as 0) and per-component sigmas (e.g. from_code(...).sigma_upper). With the
/// sigmas' upper bounds this is the receiver's best estimate, NOT a guaranteed
/// upper bound: scaling the sigmas up while keeping correlations fixed does
/// not dominate the true covariance in general. A guaranteed bound from the
/// sigmas alone is n * diag(sigma_upper^2) (every PSD matrix C satisfies
/// C <= n diag(C)).
std::vector<double> covariance_from_correlation(std::span<const double> correlation_row_major,
                                                std::span<const double> sigmas);

}  // namespace cpm::confidence
