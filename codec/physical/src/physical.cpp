// physical JSON (SI units) -> CPM of either version. The format is
// docs/physical-input.md; every DE scaling below is the one of the version's
// own module (v1: TR 103 562 + ITS-Container V1.3.1; v2: ETSI-ITS-CDD V2.1.1).
//
// Value DEs: the v2 CDD defines most of them as bins ("n if the value is equal
// to or less than n x unit and greater than (n-1) x unit"), so v2 values are
// rounded up to the unit (Round::ceil) and a value beyond the range takes the
// DE's out-of-range code where it has one. The v1 modules give only the unit
// (no bins), so v1 values are rounded to the nearest unit and a value outside
// the DE's range is an error. Confidences always go through
// cpm/confidence.hpp (rounded up, outOfRange / unavailable codes).
#include <algorithm>
#include "cpm/physical.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>
#include <string_view>
#include <vector>

#include "cpm/confidence.hpp"

namespace cpm::physical {

std::string Error::to_string() const {
  return "physical input: " + (path.empty() ? std::string("(document)") : path) + ": " + message;
}

namespace {

using json = nlohmann::json;
namespace cf = cpm::confidence;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Fail {
  Error error;
};

[[noreturn]] void fail(const std::string& path, std::string message) { throw Fail{{path, std::move(message)}}; }

std::string member(const std::string& path, std::string_view name) {
  return path.empty() ? std::string(name) : path + "." + std::string(name);
}
std::string element(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::string num(double x) {
  std::ostringstream s;
  s << std::setprecision(12) << x;
  return s.str();
}

const char* type_name(const json& j) {
  switch (j.type()) {
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::null: return "null";
    case json::value_t::number_float: return "a number";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return "an integer";
    default: return "an unsupported value";
  }
}

// -------------------------------------------------------------- reading --

constexpr int kV1 = 1, kV2 = 2, kBoth = 3;

/// A member an object may have, and the versions that carry it.
struct Allowed {
  const char* name;
  int versions = kBoth;
};

/// A JSON object whose member names have been checked.
class Obj {
 public:
  Obj(const json& j, std::string path, int version, std::initializer_list<Allowed> allowed)
      : j_(j), path_(std::move(path)) {
    if (!j.is_object()) fail(path_, std::string("expected an object, got ") + type_name(j));
    for (auto it = j.begin(); it != j.end(); ++it) {
      const Allowed* found = nullptr;
      for (const auto& a : allowed)
        if (it.key() == a.name) found = &a;
      if (!found) {
        std::string names;
        for (const auto& a : allowed)
          if (a.versions & version) names += (names.empty() ? "" : ", ") + std::string(a.name);
        fail(member(path_, it.key()), "unknown member \"" + it.key() + "\" (allowed here: " + names + ")");
      }
      if (!(found->versions & version))
        fail(member(path_, it.key()),
             "\"" + it.key() + "\" is not carried by a v" + std::to_string(version) + " CPM (" +
                 (version == 1 ? "TR 103 562" : "TS 103 324") + ")");
    }
  }
  const std::string& path() const { return path_; }
  std::string at(std::string_view name) const { return member(path_, name); }
  bool has(const char* name) const { return j_.contains(name); }
  /// nullptr when absent.
  const json* opt(const char* name) const {
    auto it = j_.find(name);
    return it == j_.end() ? nullptr : &*it;
  }
  const json& req(const char* name) const {
    auto it = j_.find(name);
    if (it == j_.end()) fail(path_, std::string("missing required member \"") + name + "\"");
    return *it;
  }

 private:
  const json& j_;
  std::string path_;
};

double number(const json& j, const std::string& path) {
  if (!j.is_number()) fail(path, std::string("expected a number, got ") + type_name(j));
  double x = j.get<double>();
  if (!std::isfinite(x)) fail(path, "expected a finite number");
  return x;
}

std::int64_t integer(const json& j, const std::string& path, std::int64_t lo, std::int64_t hi, const char* what) {
  if (!j.is_number_integer()) fail(path, std::string("expected an integer, got ") + type_name(j));
  if (j.is_number_unsigned() && j.get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
    fail(path, std::to_string(j.get<std::uint64_t>()) + " is outside " + what + " (" + std::to_string(lo) + ".." +
                   std::to_string(hi) + ")");
  auto v = j.get<std::int64_t>();
  if (v < lo || v > hi)
    fail(path, std::to_string(v) + " is outside " + what + " (" + std::to_string(lo) + ".." + std::to_string(hi) + ")");
  return v;
}

bool boolean(const json& j, const std::string& path) {
  if (!j.is_boolean()) fail(path, std::string("expected true or false, got ") + type_name(j));
  return j.get<bool>();
}

const json& array(const json& j, const std::string& path, std::size_t lo, std::size_t hi) {
  if (!j.is_array()) fail(path, std::string("expected an array, got ") + type_name(j));
  if (j.size() < lo || j.size() > hi)
    fail(path, "expected " + (lo == hi ? std::to_string(lo) : std::to_string(lo) + ".." + std::to_string(hi)) +
                   " elements, got " + std::to_string(j.size()));
  return j;
}

/// A probability 0..1.
double fraction(const json& j, const std::string& path) {
  double x = number(j, path);
  if (x < 0 || x > 1) fail(path, num(x) + " is not a confidence in 0..1");
  return x;
}

/// A standard deviation: a number >= 0, or null (unknown: the DE's unavailable code).
double sigma(const json* j, const std::string& path) {
  if (!j || j->is_null()) return kNaN;
  double s = number(*j, path);
  if (s < 0) fail(path, "a standard deviation must be >= 0, got " + num(s));
  return s;
}

int conf(const cf::Scale& s, const json* j, const std::string& path) { return cf::to_code(s, sigma(j, path)); }

// ----------------------------------------------------------- value DEs --

enum class Round { nearest, ceil };

/// A value DE: regular codes [min, max]; `below`/`above` the codes for values
/// beyond them (v2 "out of range" codes), or none (an error).
struct ValueDe {
  const char* de;
  const char* si;
  double unit;
  Round round;
  std::int64_t min, max;
  std::optional<std::int64_t> below, above;
};

std::int64_t quantise(const ValueDe& d, double x, const std::string& path) {
  double q = x / d.unit;
  // 1e-7 of a unit: the division's rounding must not push an exact bound up.
  double r = d.round == Round::ceil ? std::ceil(q - 1e-7) : std::round(q);
  auto range = [&] {
    return std::string(d.de) + " (" + num(static_cast<double>(d.min) * d.unit) + " .. " +
           num(static_cast<double>(d.max) * d.unit) + " " + d.si + ")";
  };
  if (r < static_cast<double>(d.min)) {
    if (d.below) return *d.below;
    fail(path, num(x) + " " + d.si + " is outside the range of " + range());
  }
  if (r > static_cast<double>(d.max)) {
    if (d.above) return *d.above;
    fail(path, num(x) + " " + d.si + " is outside the range of " + range());
  }
  return static_cast<std::int64_t>(r);
}

/// A length that cannot be negative, whose smallest code means "<= unit" (v2 ObjectDimensionValue).
std::int64_t quantise_length(const ValueDe& d, double x, const std::string& path) {
  if (x < 0) fail(path, "a length must be >= 0, got " + num(x));
  if (x <= static_cast<double>(d.min) * d.unit) return d.min;
  return quantise(d, x, path);
}

/// Angle DEs of 0.1 deg (0..3599; 3600 is "doNotUse"/"valueNotUsed" in v2):
/// any angle, wrapped into [0, 360).
std::int64_t angle_code(double deg, Round round) {
  double a = std::fmod(deg, 360.0);
  if (a < 0) a += 360.0;
  double q = a * 10.0;
  auto c = static_cast<std::int64_t>(round == Round::ceil ? std::ceil(q - 1e-7) : std::round(q));
  return c >= 3600 ? 0 : c;
}

namespace v1de {
// TR 103 562 V2.1.1 / ITS-Container V1.3.1: named numbers only, rounded to nearest.
const ValueDe kLatitude{"Latitude", "deg", 1e-7, Round::nearest, -900000000, 900000000, {}, {}};
const ValueDe kLongitude{"Longitude", "deg", 1e-7, Round::nearest, -1800000000, 1800000000, {}, {}};
const ValueDe kAltitude{"AltitudeValue", "m", 0.01, Round::nearest, -100000, 800000, {}, {}};
const ValueDe kDistance{"DistanceValue", "m", 0.01, Round::nearest, -132768, 132767, {}, {}};
const ValueDe kSpeedExtended{"SpeedValueExtended", "m/s", 0.01, Round::nearest, -16383, 16382, {}, {}};  // 16383 unavailable
const ValueDe kSpeed{"SpeedValue", "m/s", 0.01, Round::nearest, 0, 16382, {}, {}};                    // 16383 unavailable
const ValueDe kAccel{"Longitudinal/Lateral/VerticalAccelerationValue", "m/s^2", 0.1, Round::nearest, -160, 160, {}, {}};
const ValueDe kDimension{"ObjectDimensionValue", "m", 0.1, Round::nearest, 0, 1023, {}, {}};
const ValueDe kTimeOfMeasurement{"TimeOfMeasurement", "ms", 1, Round::nearest, -1500, 1500, {}, {}};
const ValueDe kObjectAge{"ObjectAge", "ms", 1, Round::nearest, 0, 1500, {}, {}};
const ValueDe kRange{"Range", "m", 0.1, Round::nearest, 0, 10000, {}, {}};
const ValueDe kXSensorOffset{"XSensorOffset", "m", 0.01, Round::nearest, -5000, 0, {}, {}};
const ValueDe kYSensorOffset{"YSensorOffset", "m", 0.01, Round::nearest, -1000, 1000, {}, {}};
const ValueDe kZSensorOffset{"ZSensorOffset", "m", 0.01, Round::nearest, 0, 1000, {}, {}};
const ValueDe kSensorHeight{"SensorHeight", "m", 0.01, Round::nearest, -5000, 5000, {}, {}};
}  // namespace v1de

namespace v2de {
// ETSI-ITS-CDD V2.1.1: bins "<= n x unit and > (n-1) x unit" (ceil) with out-of-range codes.
const ValueDe kLatitude{"Latitude", "deg", 1e-7, Round::nearest, -900000000, 900000000, {}, {}};
const ValueDe kLongitude{"Longitude", "deg", 1e-7, Round::nearest, -1800000000, 1800000000, {}, {}};
const ValueDe kAltitude{"AltitudeValue", "m", 0.01, Round::ceil, -99999, 799999, -100000, 800000};
const ValueDe kCoordinateLarge{"CartesianCoordinateLarge", "m", 0.01, Round::ceil, -131071, 131070, -131072, 131071};
const ValueDe kCoordinate{"CartesianCoordinate", "m", 0.01, Round::ceil, -32767, 32766, -32768, 32767};
const ValueDe kCoordinateSmall{"CartesianCoordinateSmall", "m", 0.01, Round::ceil, -3093, 1000, -3094, 1001};
const ValueDe kVelocity{"VelocityComponentValue", "m/s", 0.01, Round::ceil, -16382, 16381, -16383, 16382};
const ValueDe kAccel{"AccelerationValue", "m/s^2", 0.1, Round::ceil, -159, 159, -160, 160};
const ValueDe kDimension{"ObjectDimensionValue", "m", 0.1, Round::ceil, 1, 254, {}, 255};
const ValueDe kAngularVelocity{"CartesianAngularVelocityComponentValue", "deg/s", 1, Round::ceil, -254, 254, -255, 255};
const ValueDe kDeltaTime{"DeltaTimeMilliSecondSigned", "ms", 1, Round::ceil, -2047, 2046, -2048, 2047};
// PerceivedObject.objectAge is DeltaTimeMilliSecondSigned (0..2047): a negative age is an error.
const ValueDe kObjectAge{"objectAge (DeltaTimeMilliSecondSigned (0..2047))", "ms", 1, Round::ceil, 0, 2046, {}, 2047};
const ValueDe kStandardLength12b{"StandardLength12b", "m", 0.1, Round::nearest, 0, 4095, {}, {}};
}  // namespace v2de

/// Percent DEs (v1 ClassConfidence / ObjectConfidence / FreeSpaceConfidence,
/// v2 ConfidenceLevel): 1..100 from a probability (0 -> 1, the smallest);
/// null -> 101 unavailable.
std::int64_t percent(const json* j, const std::string& path) {
  if (!j || j->is_null()) return 101;
  return std::max<std::int64_t>(1, std::llround(fraction(*j, path) * 100));
}

// ------------------------------------------------------------- vectors --

/// A position / velocity / acceleration: 2 or 3 components with sigmas and
/// optionally their covariance.
struct Vec {
  int n = 0;
  std::array<double, 3> v{};
  std::array<double, 3> sigma{kNaN, kNaN, kNaN};
  std::vector<double> cov;  // n x n when given
  std::string path;
  std::array<std::string, 3> paths;  // of x, y, z
  std::string sigma_path;
};

struct VecNames {
  const char* x;
  const char* y;
  const char* z;
  const char* sigma;
  const char* cov;
};

Vec vec(const json& j, const std::string& path, int version, const VecNames& nm) {
  Obj o(j, path, version, {{nm.x}, {nm.y}, {nm.z}, {nm.sigma}, {nm.cov}});
  Vec out;
  out.path = path;
  out.paths = {o.at(nm.x), o.at(nm.y), o.at(nm.z)};
  out.v[0] = number(o.req(nm.x), o.at(nm.x));
  out.v[1] = number(o.req(nm.y), o.at(nm.y));
  out.n = 2;
  if (const json* z = o.opt(nm.z)) {
    out.v[2] = number(*z, o.at(nm.z));
    out.n = 3;
  }
  const json* s = o.opt(nm.sigma);
  const json* c = o.opt(nm.cov);
  if (s && c) fail(path, std::string("give either \"") + nm.sigma + "\" or \"" + nm.cov + "\", not both");
  auto n = static_cast<std::size_t>(out.n);
  if (s) {
    out.sigma_path = o.at(nm.sigma);
    array(*s, out.sigma_path, n, n);
    for (std::size_t i = 0; i < n; ++i) out.sigma[i] = sigma(&(*s)[i], element(out.sigma_path, i));
  } else if (c) {
    out.sigma_path = o.at(nm.cov);
    array(*c, out.sigma_path, n, n);
    out.cov.resize(n * n);
    for (std::size_t i = 0; i < n; ++i) {
      array((*c)[i], element(out.sigma_path, i), n, n);
      for (std::size_t k = 0; k < n; ++k)
        out.cov[i * n + k] = number((*c)[i][k], element(element(out.sigma_path, i), k));
    }
    if (!cf::is_covariance(out.cov, n))
      fail(out.sigma_path, "not a covariance matrix (" + std::to_string(n) + "x" + std::to_string(n) +
                               ", symmetric, positive semi-definite; rows in the order x, y" + (n == 3 ? ", z)" : ")"));
    for (std::size_t i = 0; i < n; ++i) out.sigma[i] = std::sqrt(out.cov[i * n + i]);
  }
  return out;
}

const VecNames kPositionNames{"x_m", "y_m", "z_m", "sigma_m", "covariance_m2"};
const VecNames kVelocityNames{"x_mps", "y_mps", "z_mps", "sigma_mps", "covariance_m2ps2"};
const VecNames kAccelerationNames{"x_mps2", "y_mps2", "z_mps2", "sigma_mps2", "covariance_m2ps4"};

// ------------------------------------------------------- shared pieces --

std::string lower(std::string s) {
  for (auto& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

/// A name of `names` (case-insensitive) or its number.
std::int64_t named(const json& j, const std::string& path, const std::vector<std::pair<const char*, int>>& names,
                   std::int64_t lo, std::int64_t hi, const char* de) {
  if (j.is_number_integer()) return integer(j, path, lo, hi, de);
  if (!j.is_string()) fail(path, std::string("expected a name or a number, got ") + type_name(j));
  auto s = lower(j.get<std::string>());
  std::string all;
  for (auto& [n, v] : names) {
    if (lower(n) == s) return v;
    all += (all.empty() ? "" : ", ") + std::string(n);
  }
  fail(path, "unknown " + std::string(de) + " \"" + j.get<std::string>() + "\" (one of: " + all + ", or a number)");
}

const std::vector<std::pair<const char*, int>> kStationTypes = {
    {"unknown", 0},    {"pedestrian", 1},  {"cyclist", 2},        {"moped", 3},      {"motorcycle", 4},
    {"passengerCar", 5}, {"bus", 6},       {"lightTruck", 7},     {"heavyTruck", 8}, {"trailer", 9},
    {"specialVehicles", 10}, {"tram", 11}, {"roadSideUnit", 15}};  // ITS-Container V1.3.1 StationType

const std::vector<std::pair<const char*, int>> kSensorTypesV1 = {
    {"undefined", 0}, {"radar", 1},        {"lidar", 2},         {"monovideo", 3},
    {"stereovision", 4}, {"nightvision", 5}, {"ultrasonic", 6},  {"pmd", 7},
    {"fusion", 8},    {"inductionloop", 9}, {"sphericalCamera", 10}, {"itssaggregation", 11}};  // TR 103 562 SensorType
const std::vector<std::pair<const char*, int>> kSensorTypesV2 = {
    {"undefined", 0},     {"radar", 1},           {"lidar", 2},           {"monovideo", 3},
    {"stereovision", 4},  {"nightvision", 5},     {"ultrasonic", 6},      {"pmd", 7},
    {"inductionLoop", 8}, {"sphericalCamera", 9}, {"uwb", 10},            {"acoustic", 11},
    {"localAggregation", 12}, {"itsAggregation", 13}};  // CDD SensorType

struct Time {
  std::int64_t timestamp_ms = 0;     // TimestampIts
  std::optional<std::int64_t> gdt;  // explicit v1 generationDeltaTime
};

Time time_of(const Obj& root) {
  const json* ms = root.opt("timestamp_ms");
  const json* s = root.opt("timestamp_s");
  const json* gdt = root.opt("generationDeltaTime_ms");
  int given = (ms != nullptr) + (s != nullptr) + (gdt != nullptr);
  if (given != 1)
    fail(root.path(), given == 0 ? "missing the time: one of \"timestamp_ms\", \"timestamp_s\" (v1 also \"generationDeltaTime_ms\")"
                                 : "give only one of \"timestamp_ms\", \"timestamp_s\", \"generationDeltaTime_ms\"");
  constexpr std::int64_t kMax = 4398046511103;  // TimestampIts (0..4398046511103)
  Time t;
  if (ms) t.timestamp_ms = integer(*ms, root.at("timestamp_ms"), 0, kMax, "TimestampIts");
  if (s) {
    double x = number(*s, root.at("timestamp_s"));
    if (x < 0 || x * 1000 > static_cast<double>(kMax))
      fail(root.at("timestamp_s"), num(x) + " s is outside TimestampIts (0 .. 4398046511.103 s)");
    t.timestamp_ms = std::llround(x * 1000);
  }
  if (gdt) t.gdt = integer(*gdt, root.at("generationDeltaTime_ms"), 0, 65535, "GenerationDeltaTime");
  return t;
}

/// ReferencePosition (same type in both versions: ITS-Container V1.3.1 / CDD 2.1.1).
template <class RP>
RP reference_position(const json& j, const std::string& path, int version) {
  Obj o(j, path, version,
        {{"latitude_deg"}, {"longitude_deg"}, {"altitude_m"}, {"altitude_sigma_m"}, {"covariance_m2"}, {"ellipse95"}});
  const ValueDe& lat = version == 1 ? v1de::kLatitude : v2de::kLatitude;
  const ValueDe& lon = version == 1 ? v1de::kLongitude : v2de::kLongitude;
  RP rp;
  double la = number(o.req("latitude_deg"), o.at("latitude_deg"));
  if (la < -90 || la > 90) fail(o.at("latitude_deg"), num(la) + " deg is not a latitude (-90 .. 90)");
  rp.latitude = quantise(lat, la, o.at("latitude_deg"));
  double lo = number(o.req("longitude_deg"), o.at("longitude_deg"));
  if (lo < -180 || lo > 180) fail(o.at("longitude_deg"), num(lo) + " deg is not a longitude (-180 .. 180)");
  rp.longitude = quantise(lon, lo, o.at("longitude_deg"));
  if (version == 2 && rp.longitude == -1800000000) rp.longitude = 1800000000;  // valueNotUsed: the same meridian
  const cf::Scale& axis = version == 1 ? cf::v1::kSemiAxisLength : cf::v2::kSemiAxisLength;
  cf::EllipseCodes e{axis.unavailable, axis.unavailable, 3601};
  const json* cov = o.opt("covariance_m2");
  const json* ell = o.opt("ellipse95");
  if (cov && ell) fail(path, "give either \"covariance_m2\" or \"ellipse95\", not both");
  if (cov) {
    std::string p = o.at("covariance_m2");
    array(*cov, p, 2, 2);
    double m[4];
    for (std::size_t i = 0; i < 2; ++i) {
      array((*cov)[i], element(p, i), 2, 2);
      for (std::size_t k = 0; k < 2; ++k) m[i * 2 + k] = number((*cov)[i][k], element(element(p, i), k));
    }
    if (!cf::is_covariance(m, 2))
      fail(p, "not a covariance matrix (2x2 East/North, symmetric, positive semi-definite)");
    e = cf::to_ellipse(axis, {m[0], m[1], m[3]});
  } else if (ell) {
    Obj eo(*ell, o.at("ellipse95"), version, {{"semiMajor_m"}, {"semiMinor_m"}, {"orientation_deg"}});
    double a = number(eo.req("semiMajor_m"), eo.at("semiMajor_m"));
    double b = number(eo.req("semiMinor_m"), eo.at("semiMinor_m"));
    if (a < 0) fail(eo.at("semiMajor_m"), "a semi-axis must be >= 0, got " + num(a));
    if (b < 0) fail(eo.at("semiMinor_m"), "a semi-axis must be >= 0, got " + num(b));
    if (b > a) fail(eo.at("semiMinor_m"), "the semi-minor axis " + num(b) + " m is longer than the semi-major " + num(a) + " m");
    double orient = kNaN;  // absent: the orientation is unknown -> a circle of the semi-major axis
    if (const json* t = eo.opt("orientation_deg")) orient = number(*t, eo.at("orientation_deg"));
    e = cf::to_ellipse_axes(axis, a, b, orient);
  }
  rp.positionConfidenceEllipse = {e.semi_major, e.semi_minor, e.orientation};
  const ValueDe& alt = version == 1 ? v1de::kAltitude : v2de::kAltitude;
  rp.altitude.altitudeValue = 800001;  // unavailable
  if (const json* a = o.opt("altitude_m")) rp.altitude.altitudeValue = quantise(alt, number(*a, o.at("altitude_m")), o.at("altitude_m"));
  const cf::Scale& ac = version == 1 ? cf::v1::kAltitudeConfidence : cf::v2::kAltitudeConfidence;
  rp.altitude.altitudeConfidence =
      static_cast<decltype(rp.altitude.altitudeConfidence)>(conf(ac, o.opt("altitude_sigma_m"), o.at("altitude_sigma_m")));
  return rp;
}

struct Heading {
  std::int64_t value = 3601, confidence = 127;  // unavailable
};

/// Originating vehicle's heading (v1 HeadingValue nearest, v2 Wgs84AngleValue nearest: neither has bins).
Heading heading(const Obj& o, const cf::Scale& scale) {
  Heading h;
  if (const json* v = o.opt("heading_deg")) h.value = angle_code(number(*v, o.at("heading_deg")), Round::nearest);
  h.confidence = conf(scale, o.opt("heading_sigma_deg"), o.at("heading_sigma_deg"));
  return h;
}

/// Opening angles [start, end] in deg.
std::pair<double, double> opening(const json& j, const std::string& path) {
  array(j, path, 2, 2);
  return {number(j[0], element(path, 0)), number(j[1], element(path, 1))};
}

struct SensorIn {
  std::int64_t id = 0, type = 0;
  std::optional<double> range_m;
  std::optional<std::pair<double, double>> horizontal, vertical;
  double mx = 0, my = 0, mz = 0;
  bool has_mounting = false, has_mz = false;
  std::optional<std::int64_t> region_confidence;
  bool shadowing = true;
  std::string path;
};

SensorIn sensor(const json& j, const std::string& path, int version) {
  Obj o(j, path, version,
        {{"id"}, {"type"}, {"range_m"}, {"horizontalOpeningAngle_deg"}, {"verticalOpeningAngle_deg"}, {"mounting_m"},
         {"regionConfidence"}, {"shadowingApplies", kV2}});
  SensorIn s;
  s.path = path;
  s.id = integer(o.req("id"), o.at("id"), 0, 255, "Identifier");
  s.type = version == 1 ? named(o.req("type"), o.at("type"), kSensorTypesV1, 0, 15, "SensorType")
                        : named(o.req("type"), o.at("type"), kSensorTypesV2, 0, 31, "SensorType");
  if (const json* r = o.opt("range_m")) {
    s.range_m = number(*r, o.at("range_m"));
    if (*s.range_m < 0) fail(o.at("range_m"), "a range must be >= 0, got " + num(*s.range_m));
  }
  if (const json* h = o.opt("horizontalOpeningAngle_deg")) s.horizontal = opening(*h, o.at("horizontalOpeningAngle_deg"));
  if (const json* v = o.opt("verticalOpeningAngle_deg")) s.vertical = opening(*v, o.at("verticalOpeningAngle_deg"));
  if (const json* m = o.opt("mounting_m")) {
    Obj mo(*m, o.at("mounting_m"), version, {{"x"}, {"y"}, {"z"}});
    s.has_mounting = true;
    s.mx = number(mo.req("x"), mo.at("x"));
    s.my = number(mo.req("y"), mo.at("y"));
    if (const json* z = mo.opt("z")) {
      s.mz = number(*z, mo.at("z"));
      s.has_mz = true;
    }
  }
  if (o.has("regionConfidence")) {
    const json* c = o.opt("regionConfidence");
    s.region_confidence = percent(c, o.at("regionConfidence"));
  }
  if (const json* sh = o.opt("shadowingApplies")) s.shadowing = boolean(*sh, o.at("shadowingApplies"));
  if (s.range_m.has_value() != s.horizontal.has_value())
    fail(path, "give both \"range_m\" and \"horizontalOpeningAngle_deg\" (the sensor's radial shape), or neither");
  if (s.vertical && !s.range_m) fail(o.at("verticalOpeningAngle_deg"), "needs \"range_m\" and \"horizontalOpeningAngle_deg\"");
  return s;
}

// ----------------------------------------------------- classification --

struct ClassName {
  std::string name;  // canonical, as the view prints it
  int choice;        // CHOICE alternative
  int code;          // subclass code (v2 vru: profile index * 16 + subprofile)
};

std::vector<ClassName> class_names(int version) {
  std::vector<ClassName> out;
  auto add = [&](const std::string& stem, int choice, std::initializer_list<std::pair<const char*, int>> subs) {
    for (auto& [n, c] : subs) out.push_back({stem + "/" + n, choice, c});
  };
  if (version == 1) {  // TR 103 562: VehicleSubclassType, PersonSubclassType, AnimalSubclassType, OtherSublassType
    add("vehicle", 0,
        {{"unknown", 0}, {"moped", 1}, {"motorcycle", 2}, {"passengerCar", 3}, {"bus", 4}, {"lightTruck", 5},
         {"heavyTruck", 6}, {"trailer", 7}, {"specialVehicles", 8}, {"tram", 9}, {"emergencyVehicle", 10},
         {"agricultural", 11}});
    add("person", 1,
        {{"unknown", 0}, {"pedestrian", 1}, {"personInWheelchair", 2}, {"cyclist", 3}, {"personWithStroller", 4},
         {"personOnSkates", 5}, {"personGroup", 6}});
    add("animal", 2, {{"unknown", 0}});
    add("other", 3, {{"unknown", 0}, {"roadSideUnit", 1}});
  } else {  // CDD 2.1.1 ObjectClass: vehicleSubClass (unknown|passengerCar..tram|agricultural), vruSubClass, group, other
    add("vehicle", 0,
        {{"unknown", 0}, {"passengerCar", 5}, {"bus", 6}, {"lightTruck", 7}, {"heavyTruck", 8}, {"trailer", 9},
         {"specialVehicle", 10}, {"tram", 11}, {"agricultural", 14}});
    auto vru = [&](const char* profile, int p, std::initializer_list<std::pair<const char*, int>> subs) {
      out.push_back({std::string("vru/") + profile, 1, p * 16});  // subprofile unavailable(0)
      for (auto& [n, c] : subs) out.push_back({std::string("vru/") + profile + "/" + n, 1, p * 16 + c});
    };
    vru("pedestrian", 0, {{"ordinary-pedestrian", 1}, {"road-worker", 2}, {"first-responder", 3}});
    vru("bicyclistAndLightVruVehicle", 1,
        {{"bicyclist", 1}, {"wheelchair-user", 2}, {"horse-and-rider", 3}, {"rollerskater", 4}, {"e-scooter", 5},
         {"personal-transporter", 6}, {"pedelec", 7}, {"speed-pedelec", 8}});
    vru("motorcyclist", 2,
        {{"moped", 1}, {"motorcycle", 2}, {"motorcycle-and-sidecar-right", 3}, {"motorcycle-and-sidecar-left", 4}});
    vru("animal", 3, {{"wild-animal", 1}, {"farm-animal", 2}, {"service-animal", 3}});
    out.push_back({"group", 2, 0});
    add("other", 3, {{"unknown", 0}, {"singleObject", 1}, {"multipleObjects", 2}, {"bulkMaterial", 3}});
  }
  return out;
}

/// A canonical name ("vehicle/passengerCar"), "<class>/<number>" (v1 all
/// classes, v2 other), or a bare name that is the last part of exactly one
/// canonical name ("pedestrian", "road-worker").
ClassName resolve_class(const std::string& s, const std::string& path, int version) {
  auto names = class_names(version);
  for (auto& n : names)
    if (n.name == s) return n;
  auto slash = s.find('/');
  if (slash != std::string::npos && s.find('/', slash + 1) == std::string::npos) {
    std::string stem = s.substr(0, slash), rest = s.substr(slash + 1);
    bool digits = !rest.empty() && rest.size() <= 3 && rest.find_first_not_of("0123456789") == std::string::npos;
    if (digits) {
      int code = std::stoi(rest);
      if (code > 255) fail(path, "subclass code " + rest + " is outside 0..255");
      for (auto& n : names) {
        if (n.name.rfind(stem + "/", 0) != 0) continue;
        if (version == 1 || stem == "other") return {s, n.choice, code};
        if (stem == "vehicle") {
          for (auto& m : names)
            if (m.choice == 0 && m.code == code) return m;
          fail(path, "TrafficParticipantType " + rest +
                         " is not a vehicle (v2 vehicleSubClass: unknown|passengerCar..tram|agricultural)");
        }
      }
    }
  }
  std::vector<const ClassName*> hits;
  for (auto& n : names)
    if (n.name.size() > s.size() && n.name.compare(n.name.size() - s.size(), s.size(), s) == 0 &&
        n.name[n.name.size() - s.size() - 1] == '/')
      hits.push_back(&n);
  if (hits.size() == 1) return *hits[0];
  std::string list;
  if (hits.empty()) {
    for (auto& n : names) list += (list.empty() ? "" : ", ") + n.name;
    fail(path, "unknown v" + std::to_string(version) + " object class \"" + s + "\" (one of: " + list + ")");
  }
  for (auto* h : hits) list += (list.empty() ? "" : " or ") + std::string("\"") + h->name + "\"";
  fail(path, "ambiguous object class \"" + s + "\": " + list);
}

struct ClassIn {
  ClassName cls;
  std::int64_t confidence = 101;
  std::int64_t group_size = 0;
};

std::vector<ClassIn> classification(const json& j, const std::string& path, int version) {
  array(j, path, 1, 8);  // ObjectClassDescription SIZE(1..8) in both versions
  std::vector<ClassIn> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    std::string p = element(path, i);
    Obj o(j[i], p, version, {{"class"}, {"confidence"}, {"groupSize", kV2}});
    const json& c = o.req("class");
    if (!c.is_string()) fail(o.at("class"), std::string("expected a class name, got ") + type_name(c));
    ClassIn ci;
    ci.cls = resolve_class(c.get<std::string>(), o.at("class"), version);
    ci.confidence = percent(o.opt("confidence"), o.at("confidence"));
    if (const json* g = o.opt("groupSize")) {
      if (ci.cls.name != "group") fail(o.at("groupSize"), "only for the class \"group\"");
      ci.group_size = integer(*g, o.at("groupSize"), 0, 255, "CardinalNumber1B");
    } else if (ci.cls.name == "group") {
      fail(p, "missing required member \"groupSize\" (clusterCardinalitySize of the group)");
    }
    out.push_back(ci);
  }
  return out;
}

std::vector<std::int64_t> sensor_ids(const json& j, const std::string& path) {
  array(j, path, 1, 128);  // SensorIdList / SequenceOfIdentifier1B SIZE(1..128, ...)
  std::vector<std::int64_t> out;
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(integer(j[i], element(path, i), 0, 255, "Identifier"));
  return out;
}

/// Members of a perceived object.
std::initializer_list<Allowed> object_members() {
  static const std::initializer_list<Allowed> k = {
      {"id"},           {"measurementTimeOffset_s"}, {"age_s"}, {"position"}, {"velocity"}, {"acceleration"},
      {"yaw"},          {"yawRate", kV2},            {"dimensions"}, {"classification"}, {"quality"}, {"sensorIds"}};
  return k;
}

struct Scalar {
  std::optional<double> value;
  double sigma = kNaN;
};

Scalar scalar(const Obj& parent, const char* name, int version, const char* value_name, const char* sigma_name) {
  Scalar out;
  const json* j = parent.opt(name);
  if (!j) return out;
  Obj o(*j, parent.at(name), version, {{value_name}, {sigma_name}});
  out.value = number(o.req(value_name), o.at(value_name));
  out.sigma = sigma(o.opt(sigma_name), o.at(sigma_name));
  return out;
}

struct Dimensions {
  std::array<std::optional<double>, 3> v;
  std::array<double, 3> sigma{kNaN, kNaN, kNaN};
  std::array<std::string, 3> paths;
};

Dimensions dimensions(const json& j, const std::string& path, int version) {
  Obj o(j, path, version, {{"x_m"}, {"y_m"}, {"z_m"}, {"x_sigma_m"}, {"y_sigma_m"}, {"z_sigma_m"}});
  Dimensions d;
  const char* names[3][2] = {{"x_m", "x_sigma_m"}, {"y_m", "y_sigma_m"}, {"z_m", "z_sigma_m"}};
  for (int i = 0; i < 3; ++i) {
    d.paths[i] = o.at(names[i][0]);
    if (const json* v = o.opt(names[i][0])) d.v[i] = number(*v, d.paths[i]);
    if (o.has(names[i][1]) && !d.v[i]) fail(o.at(names[i][1]), std::string("needs \"") + names[i][0] + "\"");
    d.sigma[i] = sigma(o.opt(names[i][1]), o.at(names[i][1]));
  }
  return d;
}

/// measurementTimeOffset_s / age_s in ms.
double millis(const json& j, const std::string& path) { return number(j, path) * 1000.0; }

/// Repeated sensor / object ids break the standards' uniqueness rule (the
/// codec warns); they pass only with "allowRepeatedIds": true.
void unique_id(std::vector<std::int64_t>& seen, std::int64_t id, const Obj& root, const std::string& path,
               const char* what) {
  auto it = std::find(seen.begin(), seen.end(), id);
  if (it != seen.end()) {
    const json* a = root.opt("allowRepeatedIds");
    if (!(a && boolean(*a, root.at("allowRepeatedIds"))))
      fail(path, std::string(what) + " " + std::to_string(id) + " repeats that of element " +
                     std::to_string(it - seen.begin()) +
                     " (ids must be unique in a CPM; \"allowRepeatedIds\": true sends it anyway)");
  }
  seen.push_back(id);
}

// ------------------------------------------------------------------ v1 --

v1::CPM build_v1(const Obj& root) {
  using namespace cpm::v1;
  constexpr int ver = 1;
  CPM m;
  m.header = {1, 14, integer(root.req("stationId"), root.at("stationId"), 0, 4294967295LL, "StationID")};
  Time t = time_of(root);
  m.cpm.generationDeltaTime = t.gdt ? *t.gdt : t.timestamp_ms % 65536;  // GenerationDeltaTime: TimestampIts mod 65536
  auto& p = m.cpm.cpmParameters;
  p.managementContainer.stationType = named(root.req("stationType"), root.at("stationType"), kStationTypes, 0, 255, "StationType");
  p.managementContainer.referencePosition =
      reference_position<ReferencePosition>(root.req("referencePosition"), root.at("referencePosition"), ver);

  const json* veh = root.opt("originatingVehicle");
  const json* rsu = root.opt("originatingRsu");
  if (veh && rsu) fail(root.path(), "give at most one of \"originatingVehicle\" and \"originatingRsu\"");
  if (veh) {
    Obj o(*veh, root.at("originatingVehicle"), ver,
          {{"heading_deg"}, {"heading_sigma_deg"}, {"speed_mps", kV1}, {"speed_sigma_mps", kV1}});
    OriginatingVehicleContainer ov;
    auto h = heading(o, cf::v1::kHeadingConfidence);
    ov.heading = {h.value, h.confidence};
    ov.speed.speedValue = 16383;  // unavailable
    if (const json* s = o.opt("speed_mps")) {
      double v = number(*s, o.at("speed_mps"));
      if (v < 0) fail(o.at("speed_mps"), "SpeedValue is a magnitude (>= 0), got " + num(v));
      ov.speed.speedValue = quantise(v1de::kSpeed, v, o.at("speed_mps"));
    }
    ov.speed.speedConfidence = conf(cf::v1::kSpeedConfidence, o.opt("speed_sigma_mps"), o.at("speed_sigma_mps"));
    p.stationDataContainer = ov;
  } else if (rsu) {
    Obj o(*rsu, root.at("originatingRsu"), ver, {{"intersectionId"}, {"roadSegmentId"}, {"region"}});
    const json* in = o.opt("intersectionId");
    const json* rs = o.opt("roadSegmentId");
    if ((in != nullptr) == (rs != nullptr))
      fail(o.path(), "a v1 OriginatingRSUContainer needs exactly one of \"intersectionId\" and \"roadSegmentId\"");
    std::optional<std::int64_t> region;
    if (const json* r = o.opt("region")) region = integer(*r, o.at("region"), 0, 65535, "RoadRegulatorID");
    if (in)
      p.stationDataContainer = OriginatingRSUContainer{IntersectionReferenceID{region, integer(*in, o.at("intersectionId"), 0, 65535, "IntersectionID")}};
    else
      p.stationDataContainer = OriginatingRSUContainer{RoadSegmentReferenceID{region, integer(*rs, o.at("roadSegmentId"), 0, 65535, "RoadSegmentID")}};
  }

  if (const json* ss = root.opt("sensors")) {
    array(*ss, root.at("sensors"), 0, 128);
    SensorInformationContainer list;
    std::vector<std::int64_t> seen_sensors;
    for (std::size_t i = 0; i < ss->size(); ++i) {
      auto s = sensor((*ss)[i], element(root.at("sensors"), i), ver);
      unique_id(seen_sensors, s.id, root, member(s.path, "id"), "sensor id");
      SensorInformation si;
      si.sensorID = s.id;
      si.type = s.type;
      if (!s.range_m) fail(s.path, "a v1 sensor needs its detection area: \"range_m\" and \"horizontalOpeningAngle_deg\"");
      std::int64_t range = quantise(v1de::kRange, *s.range_m, member(s.path, "range_m"));
      if (veh) {  // VehicleSensor: offsets from the vehicle reference point, angles in the vehicle frame
        VehicleSensor vs;
        vs.xSensorOffset = quantise(v1de::kXSensorOffset, s.mx, member(s.path, "mounting_m.x"));
        vs.ySensorOffset = quantise(v1de::kYSensorOffset, s.my, member(s.path, "mounting_m.y"));
        if (s.has_mz) vs.zSensorOffset = quantise(v1de::kZSensorOffset, s.mz, member(s.path, "mounting_m.z"));
        VehicleSensorProperties prop;
        prop.range = range;
        prop.horizontalOpeningAngleStart = angle_code(s.horizontal->first, Round::nearest);
        prop.horizontalOpeningAngleEnd = angle_code(s.horizontal->second, Round::nearest);
        if (s.vertical) {
          prop.verticalOpeningAngleStart = angle_code(s.vertical->first, Round::nearest);
          prop.verticalOpeningAngleEnd = angle_code(s.vertical->second, Round::nearest);
        }
        vs.vehicleSensorPropertyList = {prop};
        si.detectionArea = vs;
      } else {  // stationarySensorRadial: WGS84 angles
        AreaRadial ar;
        ar.range = range;
        ar.stationaryHorizontalOpeningAngleStart = angle_code(s.horizontal->first, Round::nearest);
        ar.stationaryHorizontalOpeningAngleEnd = angle_code(s.horizontal->second, Round::nearest);
        if (s.vertical) {
          ar.verticalOpeningAngleStart = angle_code(s.vertical->first, Round::nearest);
          ar.verticalOpeningAngleEnd = angle_code(s.vertical->second, Round::nearest);
        }
        if (s.has_mounting) {
          if (s.mx != 0 || s.my != 0)
            fail(member(s.path, "mounting_m"),
                 "a v1 stationary sensor carries only its height (mounting_m.z -> sensorHeight); x and y must be 0");
          if (s.has_mz) ar.sensorHeight = quantise(v1de::kSensorHeight, s.mz, member(s.path, "mounting_m.z"));
        }
        si.detectionArea = ar;
      }
      if (s.region_confidence) si.freeSpaceConfidence = *s.region_confidence;
      list.push_back(si);
    }
    if (!list.empty()) p.sensorInformationContainer = list;
  }

  std::size_t count = 0;
  if (const json* os = root.opt("perceivedObjects")) {
    std::string op = root.at("perceivedObjects");
    array(*os, op, 0, 255);
    PerceivedObjectContainer list;
    std::vector<std::int64_t> seen_objects;
    for (std::size_t i = 0; i < os->size(); ++i) {
      std::string path = element(op, i);
      Obj o((*os)[i], path, ver, object_members());
      PerceivedObject po;
      po.objectID = integer(o.req("id"), o.at("id"), 0, 255, "Identifier");
      unique_id(seen_objects, po.objectID, root, o.at("id"), "object id");
      // TimeOfMeasurement counts positive before the generation time.
      if (const json* tm = o.opt("measurementTimeOffset_s"))
        po.timeOfMeasurement = quantise(v1de::kTimeOfMeasurement, -millis(*tm, o.at("measurementTimeOffset_s")),
                                        o.at("measurementTimeOffset_s"));
      if (const json* a = o.opt("age_s")) po.objectAge = quantise(v1de::kObjectAge, millis(*a, o.at("age_s")), o.at("age_s"));
      if (const json* q = o.opt("quality")) po.objectConfidence = percent(q, o.at("quality"));
      Vec pos = vec(o.req("position"), o.at("position"), ver, kPositionNames);
      auto dist = [&](int k) {
        return ObjectDistanceWithConfidence{quantise(v1de::kDistance, pos.v[k], pos.paths[k]),
                                            cf::to_code(cf::v1::kDistanceConfidence, pos.sigma[k])};
      };
      po.xDistance = dist(0);
      po.yDistance = dist(1);
      if (pos.n == 3) po.zDistance = dist(2);
      po.xSpeed = po.ySpeed = {16383, 127};  // mandatory in v1: unavailable when not given
      if (const json* v = o.opt("velocity")) {
        Vec vel = vec(*v, o.at("velocity"), ver, kVelocityNames);
        auto speed = [&](int k) {
          return SpeedExtended{quantise(v1de::kSpeedExtended, vel.v[k], vel.paths[k]),
                               cf::to_code(cf::v1::kSpeedConfidence, vel.sigma[k])};
        };
        po.xSpeed = speed(0);
        po.ySpeed = speed(1);
        if (vel.n == 3) po.zSpeed = speed(2);
      }
      if (const json* a = o.opt("acceleration")) {
        Vec acc = vec(*a, o.at("acceleration"), ver, kAccelerationNames);
        auto code = [&](int k) { return quantise(v1de::kAccel, acc.v[k], acc.paths[k]); };
        auto c = [&](int k) { return static_cast<std::int64_t>(cf::to_code(cf::v1::kAccelerationConfidence, acc.sigma[k])); };
        po.xAcceleration = LongitudinalAcceleration{code(0), c(0)};
        po.yAcceleration = LateralAcceleration{code(1), c(1)};
        if (acc.n == 3) po.zAcceleration = VerticalAcceleration{code(2), c(2)};
      }
      Scalar yaw = scalar(o, "yaw", ver, "angle_deg", "sigma_deg");
      if (yaw.value)
        po.yawAngle = CartesianAngle{angle_code(*yaw.value, Round::nearest), cf::to_code(cf::v1::kAngleConfidence, yaw.sigma)};
      if (const json* d = o.opt("dimensions")) {
        Dimensions dim = dimensions(*d, o.at("dimensions"), ver);
        auto od = [&](int k) -> std::optional<ObjectDimension> {
          if (!dim.v[k]) return std::nullopt;
          if (*dim.v[k] < 0) fail(dim.paths[k], "a length must be >= 0, got " + num(*dim.v[k]));
          return ObjectDimension{quantise(v1de::kDimension, *dim.v[k], dim.paths[k]),
                                 cf::to_code(cf::v1::kObjectDimensionConfidence, dim.sigma[k])};
        };
        po.planarObjectDimension1 = od(0);
        po.planarObjectDimension2 = od(1);
        po.verticalObjectDimension = od(2);
      }
      if (const json* c = o.opt("classification")) {
        ObjectClassDescription desc;
        for (auto& ci : classification(*c, o.at("classification"), ver)) {
          ObjectClass oc;
          oc.confidence = ci.confidence;
          auto type = ci.cls.code == 0 ? std::optional<std::int64_t>{} : std::optional<std::int64_t>{ci.cls.code};
          switch (ci.cls.choice) {
            case 0: oc.class_ = VehicleSubclass{type, std::nullopt}; break;
            case 1: oc.class_ = PersonSubclass{type, std::nullopt}; break;
            case 2: oc.class_ = AnimalSubclass{type, std::nullopt}; break;
            default: oc.class_ = OtherSubclass{type, std::nullopt}; break;
          }
          desc.push_back(oc);
        }
        po.classification = desc;
      }
      if (const json* s = o.opt("sensorIds")) po.sensorIDList = sensor_ids(*s, o.at("sensorIds"));
      list.push_back(po);
    }
    count = list.size();
    if (!list.empty()) p.perceivedObjectContainer = list;
  }
  p.numberOfPerceivedObjects = static_cast<std::int64_t>(count);
  if (const json* n = root.opt("numberOfPerceivedObjects"))
    p.numberOfPerceivedObjects = integer(*n, root.at("numberOfPerceivedObjects"), 0, 255, "NumberOfPerceivedObjects");
  return m;
}

// ------------------------------------------------------------------ v2 --

/// MatrixIncludedComponents bit of a group's first component.
constexpr int kPositionBit = 0, kVelocityBit = 3, kAccelerationBit = 6;

void add_correlation(const Vec& v, int first_bit, std::optional<v2::LowerTriangularPositiveSemidefiniteMatrices>& out) {
  if (v.cov.empty()) return;
  auto n = static_cast<std::size_t>(v.n);
  bool correlated = false;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < n; ++k) correlated |= i != k && v.cov[i * n + k] != 0;
  if (!correlated) return;  // the diagonal alone is all the confidences say
  v2::LowerTriangularPositiveSemidefiniteMatrix m;
  m.componentsIncludedIntheMatrix.bytes.assign(2, 0);  // MatrixIncludedComponents SIZE(13, ...)
  m.componentsIncludedIntheMatrix.size = 13;
  for (std::size_t i = 0; i < n; ++i) m.componentsIncludedIntheMatrix.set(static_cast<std::size_t>(first_bit) + i, true);
  for (auto& col : cf::correlation_columns(v.cov, n)) {
    v2::CorrelationColumn c;
    for (int cell : col) c.push_back(cell);
    m.matrix.push_back(c);
  }
  if (!out) out.emplace();
  out->push_back(m);
}

v2::CollectivePerceptionMessage build_v2(const Obj& root) {
  using namespace cpm::v2;
  constexpr int ver = 2;
  CollectivePerceptionMessage m;
  m.header = {2, 14, integer(root.req("stationId"), root.at("stationId"), 0, 4294967295LL, "StationId")};
  auto& mc = m.payload.managementContainer;
  mc.referenceTime = time_of(root).timestamp_ms;
  mc.referencePosition = reference_position<ReferencePosition>(root.req("referencePosition"), root.at("referencePosition"), ver);
  auto& cs = m.payload.cpmContainers;

  const json* veh = root.opt("originatingVehicle");
  const json* rsu = root.opt("originatingRsu");
  if (veh && rsu) fail(root.path(), "give at most one of \"originatingVehicle\" and \"originatingRsu\"");
  if (veh) {
    Obj o(*veh, root.at("originatingVehicle"), ver,
          {{"heading_deg"}, {"heading_sigma_deg"}, {"speed_mps", kV1}, {"speed_sigma_mps", kV1}});
    OriginatingVehicleContainer ov;
    auto h = heading(o, cf::v2::kWgs84AngleConfidence);
    ov.orientationAngle = {h.value, h.confidence};
    cs.push_back({1, ov});
  } else if (rsu) {
    Obj o(*rsu, root.at("originatingRsu"), ver, {{"intersectionId"}, {"roadSegmentId"}, {"region"}});
    const json* in = o.opt("intersectionId");
    const json* rs = o.opt("roadSegmentId");
    if (in && rs) fail(o.path(), "give at most one of \"intersectionId\" and \"roadSegmentId\"");
    std::optional<std::int64_t> region;
    if (const json* r = o.opt("region")) {
      if (!in && !rs) fail(o.at("region"), "needs \"intersectionId\" or \"roadSegmentId\"");
      region = integer(*r, o.at("region"), 0, 65535, "Identifier2B");
    }
    OriginatingRsuContainer oc;
    if (in) oc.mapReference = IntersectionReferenceId{region, integer(*in, o.at("intersectionId"), 0, 65535, "Identifier2B")};
    if (rs) oc.mapReference = RoadSegmentReferenceId{region, integer(*rs, o.at("roadSegmentId"), 0, 65535, "Identifier2B")};
    cs.push_back({2, oc});
  }

  if (const json* ss = root.opt("sensors")) {
    array(*ss, root.at("sensors"), 0, 128);
    SensorInformationContainer list;
    std::vector<std::int64_t> seen_sensors;
    for (std::size_t i = 0; i < ss->size(); ++i) {
      auto s = sensor((*ss)[i], element(root.at("sensors"), i), ver);
      unique_id(seen_sensors, s.id, root, member(s.path, "id"), "sensor id");
      SensorInformation si;
      si.sensorId = s.id;
      si.sensorType = s.type;
      si.shadowingApplies = s.shadowing;
      if (s.region_confidence) si.perceptionRegionConfidence = *s.region_confidence;
      if (s.range_m) {
        std::int64_t range = quantise(v2de::kStandardLength12b, *s.range_m, member(s.path, "range_m"));
        if (veh) {  // RadialShapes: offset from the vehicle reference point, angles in the vehicle frame
          RadialShapes rs;
          rs.refPointId = 0;
          rs.xCoordinate = quantise(v2de::kCoordinateSmall, s.mx, member(s.path, "mounting_m.x"));
          rs.yCoordinate = quantise(v2de::kCoordinateSmall, s.my, member(s.path, "mounting_m.y"));
          if (s.has_mz) rs.zCoordinate = quantise(v2de::kCoordinateSmall, s.mz, member(s.path, "mounting_m.z"));
          RadialShapeDetails d;
          d.range = range;
          d.horizontalOpeningAngleStart = angle_code(s.horizontal->first, Round::ceil);
          d.horizontalOpeningAngleEnd = angle_code(s.horizontal->second, Round::ceil);
          if (s.vertical) {
            d.verticalOpeningAngleStart = angle_code(s.vertical->first, Round::ceil);
            d.verticalOpeningAngleEnd = angle_code(s.vertical->second, Round::ceil);
          }
          rs.radialShapesList = {d};
          si.perceptionRegionShape = rs;
        } else {  // RadialShape: WGS84 horizontal angles, reference point relative to the reference position
          RadialShape r;
          if (s.has_mounting) {
            CartesianPosition3d c;
            c.xCoordinate = quantise(v2de::kCoordinate, s.mx, member(s.path, "mounting_m.x"));
            c.yCoordinate = quantise(v2de::kCoordinate, s.my, member(s.path, "mounting_m.y"));
            if (s.has_mz) c.zCoordinate = quantise(v2de::kCoordinate, s.mz, member(s.path, "mounting_m.z"));
            r.shapeReferencePoint = c;
          }
          r.range = range;
          r.stationaryHorizontalOpeningAngleStart = angle_code(s.horizontal->first, Round::nearest);  // Wgs84AngleValue
          r.stationaryHorizontalOpeningAngleEnd = angle_code(s.horizontal->second, Round::nearest);
          if (s.vertical) {
            r.verticalOpeningAngleStart = angle_code(s.vertical->first, Round::ceil);  // CartesianAngleValue
            r.verticalOpeningAngleEnd = angle_code(s.vertical->second, Round::ceil);
          }
          si.perceptionRegionShape = r;
        }
      } else if (s.has_mounting) {
        fail(member(s.path, "mounting_m"), "needs \"range_m\" and \"horizontalOpeningAngle_deg\" (the shape it places)");
      }
      list.push_back(si);
    }
    if (!list.empty()) cs.push_back({3, list});
  }

  if (const json* os = root.opt("perceivedObjects")) {
    std::string op = root.at("perceivedObjects");
    array(*os, op, 0, 255);
    PerceivedObjectContainer poc;
    std::vector<std::int64_t> seen_objects;
    for (std::size_t i = 0; i < os->size(); ++i) {
      std::string path = element(op, i);
      Obj o((*os)[i], path, ver, object_members());
      PerceivedObject po;
      po.objectId = integer(o.req("id"), o.at("id"), 0, 65535, "Identifier2B");
      unique_id(seen_objects, *po.objectId, root, o.at("id"), "object id");
      if (const json* tm = o.opt("measurementTimeOffset_s"))
        po.measurementDeltaTime =
            quantise(v2de::kDeltaTime, millis(*tm, o.at("measurementTimeOffset_s")), o.at("measurementTimeOffset_s"));
      if (const json* a = o.opt("age_s")) po.objectAge = quantise(v2de::kObjectAge, millis(*a, o.at("age_s")), o.at("age_s"));
      if (const json* q = o.opt("quality")) po.objectPerceptionQuality = std::llround(fraction(*q, o.at("quality")) * 15);
      Vec pos = vec(o.req("position"), o.at("position"), ver, kPositionNames);
      auto coord = [&](int k) {
        return CartesianCoordinateWithConfidence{quantise(v2de::kCoordinateLarge, pos.v[k], pos.paths[k]),
                                                 cf::to_code(cf::v2::kCoordinateConfidence, pos.sigma[k])};
      };
      po.position.xCoordinate = coord(0);
      po.position.yCoordinate = coord(1);
      if (pos.n == 3) po.position.zCoordinate = coord(2);
      add_correlation(pos, kPositionBit, po.lowerTriangularCorrelationMatrices);
      if (const json* v = o.opt("velocity")) {
        Vec vel = vec(*v, o.at("velocity"), ver, kVelocityNames);
        auto comp = [&](int k) {
          return VelocityComponent{quantise(v2de::kVelocity, vel.v[k], vel.paths[k]),
                                   cf::to_code(cf::v2::kSpeedConfidence, vel.sigma[k])};
        };
        VelocityCartesian vc{comp(0), comp(1), std::nullopt};
        if (vel.n == 3) vc.zVelocity = comp(2);
        po.velocity = vc;
        add_correlation(vel, kVelocityBit, po.lowerTriangularCorrelationMatrices);
      }
      if (const json* a = o.opt("acceleration")) {
        Vec acc = vec(*a, o.at("acceleration"), ver, kAccelerationNames);
        auto comp = [&](int k) {
          return AccelerationComponent{quantise(v2de::kAccel, acc.v[k], acc.paths[k]),
                                       cf::to_code(cf::v2::kAccelerationConfidence, acc.sigma[k])};
        };
        AccelerationCartesian ac{comp(0), comp(1), std::nullopt};
        if (acc.n == 3) ac.zAcceleration = comp(2);
        po.acceleration = ac;
        add_correlation(acc, kAccelerationBit, po.lowerTriangularCorrelationMatrices);
      }
      Scalar yaw = scalar(o, "yaw", ver, "angle_deg", "sigma_deg");
      if (yaw.value)
        po.angles = EulerAnglesWithConfidence{
            {angle_code(*yaw.value, Round::ceil), cf::to_code(cf::v2::kAngleConfidence, yaw.sigma)}, std::nullopt, std::nullopt};
      Scalar rate = scalar(o, "yawRate", ver, "value_degps", "sigma_degps");
      if (rate.value)
        po.zAngularVelocity = CartesianAngularVelocityComponent{
            quantise(v2de::kAngularVelocity, *rate.value, member(o.at("yawRate"), "value_degps")),
            static_cast<AngularSpeedConfidence>(cf::to_code(cf::v2::kAngularSpeedConfidence, rate.sigma))};
      if (const json* d = o.opt("dimensions")) {
        Dimensions dim = dimensions(*d, o.at("dimensions"), ver);
        auto od = [&](int k) -> std::optional<ObjectDimension> {
          if (!dim.v[k]) return std::nullopt;
          return ObjectDimension{quantise_length(v2de::kDimension, *dim.v[k], dim.paths[k]),
                                 cf::to_code(cf::v2::kObjectDimensionConfidence, dim.sigma[k])};
        };
        po.objectDimensionX = od(0);
        po.objectDimensionY = od(1);
        po.objectDimensionZ = od(2);
      }
      if (const json* c = o.opt("classification")) {
        ObjectClassDescription desc;
        for (auto& ci : classification(*c, o.at("classification"), ver)) {
          ObjectClassWithConfidence oc;
          oc.confidence = ci.confidence;
          switch (ci.cls.choice) {
            case 0: oc.objectClass = ObjectClass(std::in_place_index<0>, ci.cls.code); break;
            case 1: {
              int sub = ci.cls.code % 16;
              switch (ci.cls.code / 16) {
                case 0: oc.objectClass = VruProfileAndSubprofile{static_cast<VruSubProfilePedestrian>(sub)}; break;
                case 1: oc.objectClass = VruProfileAndSubprofile{static_cast<VruSubProfileBicyclist>(sub)}; break;
                case 2: oc.objectClass = VruProfileAndSubprofile{static_cast<VruSubProfileMotorcyclist>(sub)}; break;
                default: oc.objectClass = VruProfileAndSubprofile{static_cast<VruSubProfileAnimal>(sub)}; break;
              }
              break;
            }
            case 2: {
              VruClusterInformation g;
              g.clusterCardinalitySize = ci.group_size;
              oc.objectClass = g;
              break;
            }
            default: oc.objectClass = ObjectClass(std::in_place_index<3>, ci.cls.code); break;
          }
          desc.push_back(oc);
        }
        po.classification = desc;
      }
      if (const json* s = o.opt("sensorIds")) po.sensorIdList = sensor_ids(*s, o.at("sensorIds"));
      poc.perceivedObjects.push_back(po);
    }
    poc.numberOfPerceivedObjects = static_cast<std::int64_t>(poc.perceivedObjects.size());
    if (const json* n = root.opt("numberOfPerceivedObjects"))
      poc.numberOfPerceivedObjects = integer(*n, root.at("numberOfPerceivedObjects"), 0, 255, "CardinalNumber1B");
    cs.push_back({5, poc});
  } else if (root.has("numberOfPerceivedObjects")) {
    fail(root.at("numberOfPerceivedObjects"), "needs \"perceivedObjects\" (v2 carries the count in the perceived object container)");
  }
  if (cs.empty())
    fail(root.path(), "a v2 CPM needs at least one container: give \"originatingVehicle\", \"originatingRsu\", "
                      "\"sensors\" or \"perceivedObjects\" (WrappedCpmContainers SIZE(1..8))");
  return m;
}

}  // namespace

Result to_message(const nlohmann::json& j) {
  Result r;
  try {
    if (!j.is_object()) fail("", std::string("expected an object, got ") + type_name(j));
    const json* v = j.contains("version") ? &j["version"] : nullptr;
    if (!v) fail("", "missing required member \"version\" (1: TR 103 562, 2: TS 103 324)");
    int version = static_cast<int>(integer(*v, "version", 1, 2, "the CPM versions (1: TR 103 562, 2: TS 103 324)"));
    Obj root(j, "", version,
             {{"version"}, {"stationId"}, {"stationType", kV1}, {"timestamp_ms"}, {"timestamp_s"},
              {"generationDeltaTime_ms", kV1}, {"referencePosition"}, {"originatingVehicle"}, {"originatingRsu"},
              {"sensors"}, {"perceivedObjects"}, {"numberOfPerceivedObjects"}, {"allowRepeatedIds"}});
    if (const json* a = j.contains("allowRepeatedIds") ? &j["allowRepeatedIds"] : nullptr) boolean(*a, "allowRepeatedIds");
    Message m = version == 1 ? Message{build_v1(root)} : Message{build_v2(root)};
    // Safety net: the builders produce only valid values; an error here is a bug.
    for (const auto& d : validate(m))
      if (d.severity == Severity::Error) fail("", "internal error, the message built is invalid: " + d.to_string());
    r.message = std::move(m);
  } catch (const Fail& f) {
    r.error = f.error;
  } catch (const std::exception& e) {
    r.error = Error{"", std::string("internal error: ") + e.what()};
  }
  return r;
}

}  // namespace cpm::physical
