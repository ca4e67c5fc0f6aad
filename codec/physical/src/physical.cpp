// The typed SI model (cpm/physical.hpp) -> CPM of either version. Every DE
// scaling below is the one of the version's own module (v1: TR 103 562 +
// ITS-Container V1.3.1; v2: ETSI-ITS-CDD V2.1.1); docs/physical-input.md
// documents the conventions and the JSON form of the same model.
//
// Value DEs: the v2 CDD defines most of them as bins ("n if the value is equal
// to or less than n x unit and greater than (n-1) x unit"), so v2 values are
// rounded up to the unit (Round::ceil) and a value beyond the range takes the
// DE's out-of-range code where it has one. The v1 modules give only the unit
// (no bins), so v1 values are rounded to the nearest unit and a value outside
// the DE's range is an error. Confidences always go through
// cpm/confidence.hpp (rounded up, outOfRange / unavailable codes).
//
// Error paths are those of the JSON form (cpm-craft's front end checks the
// JSON's shape and types, this file everything about the values), so a member
// the model and the JSON share is named alike in both.
#include "cpm/physical.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string_view>
#include <vector>

#include "cpm/confidence.hpp"
#include "cpm/de.hpp"
#include "offset_point.hpp"

namespace cpm::physical {

std::string Error::to_string() const {
  return "physical input: " + (path.empty() ? std::string("(document)") : path) + ": " + message;
}

namespace {

namespace cf = cpm::confidence;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Fail {
  Error error;
};

[[noreturn]] void fail(const std::string& path, std::string message) { throw Fail{{path, std::move(message)}}; }

// The field paths of cpm::Diagnostic (cpm/diagnostic.hpp).
constexpr auto* member = &path_member;
constexpr auto* element = &path_element;

std::string num(double x) {
  std::ostringstream s;
  s << std::setprecision(12) << x;
  return s.str();
}

// ------------------------------------------------------ checked values --

double finite(double x, const std::string& path) {
  if (!std::isfinite(x)) fail(path, "expected a finite number");
  return x;
}

std::int64_t integer(std::int64_t v, const std::string& path, std::int64_t lo, std::int64_t hi, const char* what) {
  if (v < lo || v > hi)
    fail(path, std::to_string(v) + " is outside " + what + " (" + std::to_string(lo) + ".." + std::to_string(hi) + ")");
  return v;
}

void count(std::size_t n, const std::string& path, std::size_t lo, std::size_t hi) {
  if (n < lo || n > hi)
    fail(path, "expected " + (lo == hi ? std::to_string(lo) : std::to_string(lo) + ".." + std::to_string(hi)) +
                   " elements, got " + std::to_string(n));
}

/// A probability 0..1.
double fraction(double x, const std::string& path) {
  finite(x, path);
  if (x < 0 || x > 1) fail(path, num(x) + " is not a confidence in 0..1");
  return x;
}

/// A standard deviation >= 0; unknown (nullopt, NaN): NaN, the DE's unavailable code.
double sigma(const Sigma& s, const std::string& path) {
  if (!s || std::isnan(*s)) return kNaN;
  if (*s < 0) fail(path, "a standard deviation must be >= 0, got " + num(*s));
  return *s;
}

int conf(const cf::Scale& s, const Sigma& x, const std::string& path) { return cf::to_code(s, sigma(x, path)); }

// ----------------------------------------------------------- value DEs --

// The value DEs (cpm/de.hpp): regular codes [min, max]; `below`/`above` the codes for values
// beyond them (v2 "out of range" codes), or none (an error).
using ValueDe = de::Value;
using de::Round;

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

namespace v1de = de::v1;
namespace v2de = de::v2;

/// Percent DEs (v1 ClassConfidence / ObjectConfidence / FreeSpaceConfidence,
/// v2 ConfidenceLevel): 1..100 from a probability (0 -> 1, the smallest);
/// unknown -> 101 unavailable.
std::int64_t percent(std::optional<double> p, const std::string& path) {
  if (!p || std::isnan(*p)) return 101;
  return std::max<std::int64_t>(1, std::llround(fraction(*p, path) * 100));
}

// ------------------------------------------------------------- vectors --

/// A position / velocity / acceleration: 2 or 3 components with sigmas and
/// optionally their covariance.
struct Vec {
  int n = 0;
  std::array<double, 3> v{};
  std::array<double, 3> sigma{kNaN, kNaN, kNaN};
  std::vector<double> cov;           // n x n when given
  std::array<std::string, 3> paths;  // of x, y, z
};

struct VecNames {
  const char* x;
  const char* y;
  const char* z;
  const char* sigma;
  const char* cov;
};

Vec vec(double x, double y, const std::optional<double>& z, const std::vector<Sigma>& s, const std::vector<double>& c,
        const std::string& path, const VecNames& nm) {
  Vec out;
  out.paths = {member(path, nm.x), member(path, nm.y), member(path, nm.z)};
  out.v[0] = finite(x, out.paths[0]);
  out.v[1] = finite(y, out.paths[1]);
  out.n = 2;
  if (z) {
    out.v[2] = finite(*z, out.paths[2]);
    out.n = 3;
  }
  if (!s.empty() && !c.empty())
    fail(path, std::string("give either \"") + nm.sigma + "\" or \"" + nm.cov + "\", not both");
  auto n = static_cast<std::size_t>(out.n);
  if (!s.empty()) {
    std::string sp = member(path, nm.sigma);
    count(s.size(), sp, n, n);
    for (std::size_t i = 0; i < n; ++i) out.sigma[i] = sigma(s[i], element(sp, i));
  } else if (!c.empty()) {
    std::string cp = member(path, nm.cov);
    if (c.size() != n * n)
      fail(cp, "expected " + std::to_string(n * n) + " elements (" + std::to_string(n) + "x" + std::to_string(n) +
                   ", row-major), got " + std::to_string(c.size()));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < n; ++k) finite(c[i * n + k], element(element(cp, i), k));
    out.cov = c;
    if (!cf::is_covariance(out.cov, n))
      fail(cp, "not a covariance matrix (" + std::to_string(n) + "x" + std::to_string(n) +
                   ", symmetric, positive semi-definite; rows in the order x, y" + (n == 3 ? ", z)" : ")"));
    for (std::size_t i = 0; i < n; ++i) out.sigma[i] = std::sqrt(out.cov[i * n + i]);
  }
  return out;
}

const VecNames kPositionNames{"x_m", "y_m", "z_m", "sigma_m", "covariance_m2"};
const VecNames kVelocityNames{"x_mps", "y_mps", "z_mps", "sigma_mps", "covariance_m2ps2"};
const VecNames kAccelerationNames{"x_mps2", "y_mps2", "z_mps2", "sigma_mps2", "covariance_m2ps4"};

Vec vec(const Position& p, const std::string& path) {
  return vec(p.x_m, p.y_m, p.z_m, p.sigma_m, p.covariance_m2, path, kPositionNames);
}
Vec vec(const Velocity& p, const std::string& path) {
  return vec(p.x_mps, p.y_mps, p.z_mps, p.sigma_mps, p.covariance_m2ps2, path, kVelocityNames);
}
Vec vec(const Acceleration& p, const std::string& path) {
  return vec(p.x_mps2, p.y_mps2, p.z_mps2, p.sigma_mps2, p.covariance_m2ps4, path, kAccelerationNames);
}

// ------------------------------------------------------- shared pieces --

std::string lower(std::string_view v) {
  std::string s(v);
  for (auto& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

const std::vector<Named> kStationTypes = {
    {"unknown", 0},          {"pedestrian", 1}, {"cyclist", 2},      {"moped", 3},      {"motorcycle", 4},
    {"passengerCar", 5},     {"bus", 6},        {"lightTruck", 7},   {"heavyTruck", 8}, {"trailer", 9},
    {"specialVehicles", 10}, {"tram", 11},      {"roadSideUnit", 15}};  // ITS-Container V1.3.1 StationType

const std::vector<Named> kSensorTypesV1 = {
    {"undefined", 0},        {"radar", 1},           {"lidar", 2}, {"monovideo", 3}, {"stereovision", 4},
    {"nightvision", 5},      {"ultrasonic", 6},      {"pmd", 7},   {"fusion", 8},    {"inductionloop", 9},
    {"sphericalCamera", 10}, {"itssaggregation", 11}};  // TR 103 562 SensorType
const std::vector<Named> kSensorTypesV2 = {
    {"undefined", 0},         {"radar", 1},           {"lidar", 2},      {"monovideo", 3},
    {"stereovision", 4},      {"nightvision", 5},     {"ultrasonic", 6}, {"pmd", 7},
    {"inductionLoop", 8},     {"sphericalCamera", 9}, {"uwb", 10},       {"acoustic", 11},
    {"localAggregation", 12}, {"itsAggregation", 13}};  // CDD SensorType

std::optional<std::int64_t> lookup(const std::vector<Named>& names, std::string_view name) {
  auto s = lower(name);
  for (auto& n : names)
    if (lower(n.name) == s) return n.code;
  return std::nullopt;
}

constexpr std::int64_t kTimestampMax = de::v2::kTimestampIts.max;

/// ReferencePosition (same type in both versions: ITS-Container V1.3.1 / CDD 2.1.1).
template <class RP>
RP reference_position(const ReferencePosition& in, int version) {
  const std::string path = "referencePosition";
  auto at = [&](std::string_view n) { return member(path, n); };
  const ValueDe& lat = version == 1 ? v1de::kLatitude : v2de::kLatitude;
  const ValueDe& lon = version == 1 ? v1de::kLongitude : v2de::kLongitude;
  RP rp;
  double la = finite(in.latitude_deg, at("latitude_deg"));
  if (la < -90 || la > 90) fail(at("latitude_deg"), num(la) + " deg is not a latitude (-90 .. 90)");
  rp.latitude = quantise(lat, la, at("latitude_deg"));
  double lo = finite(in.longitude_deg, at("longitude_deg"));
  if (lo < -180 || lo > 180) fail(at("longitude_deg"), num(lo) + " deg is not a longitude (-180 .. 180)");
  rp.longitude = quantise(lon, lo, at("longitude_deg"));
  if (version == 2 && rp.longitude == -1800000000) rp.longitude = 1800000000;  // valueNotUsed: the same meridian
  const cf::Scale& axis = version == 1 ? cf::v1::kSemiAxisLength : cf::v2::kSemiAxisLength;
  cf::EllipseCodes e{axis.unavailable, axis.unavailable, 3601};
  if (in.covariance_m2 && in.ellipse95) fail(path, "give either \"covariance_m2\" or \"ellipse95\", not both");
  if (in.covariance_m2) {
    std::string p = at("covariance_m2");
    const auto& m = *in.covariance_m2;
    for (std::size_t i = 0; i < 2; ++i)
      for (std::size_t k = 0; k < 2; ++k) finite(m[i * 2 + k], element(element(p, i), k));
    if (!cf::is_covariance(m, 2))
      fail(p, "not a covariance matrix (2x2 East/North, symmetric, positive semi-definite)");
    e = cf::to_ellipse(axis, {m[0], m[1], m[3]});
  } else if (in.ellipse95) {
    std::string ep = at("ellipse95");
    double a = finite(in.ellipse95->semi_major_m, member(ep, "semiMajor_m"));
    double b = finite(in.ellipse95->semi_minor_m, member(ep, "semiMinor_m"));
    if (a < 0) fail(member(ep, "semiMajor_m"), "a semi-axis must be >= 0, got " + num(a));
    if (b < 0) fail(member(ep, "semiMinor_m"), "a semi-axis must be >= 0, got " + num(b));
    if (b > a)
      fail(member(ep, "semiMinor_m"),
           "the semi-minor axis " + num(b) + " m is longer than the semi-major " + num(a) + " m");
    double orient = kNaN;  // absent: the orientation is unknown -> a circle of the semi-major axis
    if (in.ellipse95->semi_major_orientation_deg)
      orient = finite(*in.ellipse95->semi_major_orientation_deg, member(ep, "orientation_deg"));
    e = cf::to_ellipse_axes(axis, a, b, orient);
  }
  rp.positionConfidenceEllipse = {e.semi_major, e.semi_minor, e.orientation};
  const ValueDe& alt = version == 1 ? v1de::kAltitude : v2de::kAltitude;
  rp.altitude.altitudeValue = 800001;  // unavailable
  if (in.altitude_m)
    rp.altitude.altitudeValue = quantise(alt, finite(*in.altitude_m, at("altitude_m")), at("altitude_m"));
  const cf::Scale& ac = version == 1 ? cf::v1::kAltitudeConfidence : cf::v2::kAltitudeConfidence;
  rp.altitude.altitudeConfidence =
      static_cast<decltype(rp.altitude.altitudeConfidence)>(conf(ac, in.altitude_sigma_m, at("altitude_sigma_m")));
  return rp;
}

struct Heading {
  std::int64_t value = 3601, confidence = 127;  // unavailable
};

/// Originating vehicle's heading (v1 HeadingValue nearest, v2 Wgs84AngleValue nearest: neither has bins).
template <class OV>
Heading heading(const OV& o, const cf::Scale& scale) {
  const std::string path = "originatingVehicle";
  Heading h;
  if (o.heading_deg) h.value = angle_code(finite(*o.heading_deg, member(path, "heading_deg")), Round::nearest);
  h.confidence = conf(scale, o.heading_sigma_deg, member(path, "heading_sigma_deg"));
  return h;
}

/// A sensor's members checked together (shape, mounting, confidence).
struct SensorIn {
  std::int64_t id = 0, type = 0;
  std::optional<double> range_m;
  std::optional<std::pair<double, double>> horizontal, vertical;
  double mx = 0, my = 0, mz = 0;
  bool has_mounting = false, has_mz = false;
  std::optional<std::int64_t> region_confidence;
  std::string path;
};

SensorIn sensor(const SensorBase& in, const std::string& path, int version) {
  auto at = [&](std::string_view n) { return member(path, n); };
  SensorIn s;
  s.path = path;
  s.id = integer(in.id, at("id"), 0, 255, "Identifier");
  s.type = version == 1 ? integer(in.type, at("type"), 0, 15, "SensorType")
                        : integer(in.type, at("type"), 0, 31, "SensorType");
  if (in.range_m) {
    s.range_m = finite(*in.range_m, at("range_m"));
    if (*s.range_m < 0) fail(at("range_m"), "a range must be >= 0, got " + num(*s.range_m));
  }
  auto opening = [&](const std::array<double, 2>& a, const std::string& p) {
    return std::pair{finite(a[0], element(p, 0)), finite(a[1], element(p, 1))};
  };
  if (in.horizontal_opening_angle_deg)
    s.horizontal = opening(*in.horizontal_opening_angle_deg, at("horizontalOpeningAngle_deg"));
  if (in.vertical_opening_angle_deg)
    s.vertical = opening(*in.vertical_opening_angle_deg, at("verticalOpeningAngle_deg"));
  if (in.mounting_m) {
    std::string mp = at("mounting_m");
    s.has_mounting = true;
    s.mx = finite(in.mounting_m->x, member(mp, "x"));
    s.my = finite(in.mounting_m->y, member(mp, "y"));
    if (in.mounting_m->z) {
      s.mz = finite(*in.mounting_m->z, member(mp, "z"));
      s.has_mz = true;
    }
  }
  if (in.region_confidence) s.region_confidence = percent(*in.region_confidence, at("regionConfidence"));
  if (s.range_m.has_value() != s.horizontal.has_value())
    fail(path, "give both \"range_m\" and \"horizontalOpeningAngle_deg\" (the sensor's radial shape), or neither");
  if (s.vertical && !s.range_m)
    fail(at("verticalOpeningAngle_deg"), "needs \"range_m\" and \"horizontalOpeningAngle_deg\"");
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
        {{"unknown", 0},
         {"moped", 1},
         {"motorcycle", 2},
         {"passengerCar", 3},
         {"bus", 4},
         {"lightTruck", 5},
         {"heavyTruck", 6},
         {"trailer", 7},
         {"specialVehicles", 8},
         {"tram", 9},
         {"emergencyVehicle", 10},
         {"agricultural", 11}});
    add("person", 1,
        {{"unknown", 0},
         {"pedestrian", 1},
         {"personInWheelchair", 2},
         {"cyclist", 3},
         {"personWithStroller", 4},
         {"personOnSkates", 5},
         {"personGroup", 6}});
    add("animal", 2, {{"unknown", 0}});
    add("other", 3, {{"unknown", 0}, {"roadSideUnit", 1}});
  } else {  // CDD 2.1.1 ObjectClass: vehicleSubClass (unknown|passengerCar..tram|agricultural), vruSubClass, group, other
    add("vehicle", 0,
        {{"unknown", 0},
         {"passengerCar", 5},
         {"bus", 6},
         {"lightTruck", 7},
         {"heavyTruck", 8},
         {"trailer", 9},
         {"specialVehicle", 10},
         {"tram", 11},
         {"agricultural", 14}});
    auto vru = [&](const char* profile, int p, std::initializer_list<std::pair<const char*, int>> subs) {
      out.push_back({std::string("vru/") + profile, 1, p * 16});  // subprofile unavailable(0)
      for (auto& [n, c] : subs) out.push_back({std::string("vru/") + profile + "/" + n, 1, p * 16 + c});
    };
    vru("pedestrian", 0, {{"ordinary-pedestrian", 1}, {"road-worker", 2}, {"first-responder", 3}});
    vru("bicyclistAndLightVruVehicle", 1,
        {{"bicyclist", 1},
         {"wheelchair-user", 2},
         {"horse-and-rider", 3},
         {"rollerskater", 4},
         {"e-scooter", 5},
         {"personal-transporter", 6},
         {"pedelec", 7},
         {"speed-pedelec", 8}});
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

std::vector<ClassIn> classification(const std::vector<Class>& in, const std::string& path, int version) {
  count(in.size(), path, 1, 8);  // ObjectClassDescription SIZE(1..8) in both versions
  std::vector<ClassIn> out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    std::string p = element(path, i);
    ClassIn ci;
    ci.cls = resolve_class(in[i].name, member(p, "class"), version);
    ci.confidence = percent(in[i].confidence, member(p, "confidence"));
    if (in[i].group_size) {
      if (version == 1) fail(member(p, "groupSize"), "\"groupSize\" is not carried by a v1 CPM (TR 103 562)");
      if (ci.cls.name != "group") fail(member(p, "groupSize"), "only for the class \"group\"");
      ci.group_size = integer(*in[i].group_size, member(p, "groupSize"), 0, 255, "CardinalNumber1B");
    } else if (ci.cls.name == "group") {
      fail(p, "missing required member \"groupSize\" (clusterCardinalitySize of the group)");
    }
    out.push_back(ci);
  }
  return out;
}

std::vector<std::int64_t> sensor_ids(const std::vector<std::int64_t>& in, const std::string& path) {
  count(in.size(), path, 1, 128);  // SensorIdList / SequenceOfIdentifier1B SIZE(1..128, ...)
  std::vector<std::int64_t> out;
  for (std::size_t i = 0; i < in.size(); ++i) out.push_back(integer(in[i], element(path, i), 0, 255, "Identifier"));
  return out;
}

struct Dimensions {
  std::array<std::optional<double>, 3> v;
  std::array<double, 3> sigma{kNaN, kNaN, kNaN};
  std::array<std::string, 3> paths;
};

Dimensions dimensions(const ObjectBase& o, const std::string& path) {
  Dimensions d;
  const std::optional<double>* v[3] = {&o.size_x_m, &o.size_y_m, &o.size_z_m};
  const Sigma* s[3] = {&o.size_x_sigma_m, &o.size_y_sigma_m, &o.size_z_sigma_m};
  const char* names[3][2] = {{"x_m", "x_sigma_m"}, {"y_m", "y_sigma_m"}, {"z_m", "z_sigma_m"}};
  for (int i = 0; i < 3; ++i) {
    d.paths[i] = member(path, names[i][0]);
    if (*v[i]) d.v[i] = finite(**v[i], d.paths[i]);
    if (s[i]->has_value() && !d.v[i]) fail(member(path, names[i][1]), std::string("needs \"") + names[i][0] + "\"");
    d.sigma[i] = sigma(*s[i], member(path, names[i][1]));
  }
  return d;
}

/// An angle or angular speed with its sigma (v1 yaw, v2 yaw and yaw rate).
struct Scalar {
  std::optional<double> value;
  double sigma = kNaN;
};

Scalar scalar(const std::optional<double>& value, const Sigma& s, const std::string& path, const char* value_name,
              const char* sigma_name) {
  Scalar out;
  if (!value) {
    if (s) fail(member(path, sigma_name), std::string("needs \"") + value_name + "\"");
    return out;
  }
  out.value = finite(*value, member(path, value_name));
  out.sigma = sigma(s, member(path, sigma_name));
  return out;
}

/// measurementTimeOffset_s / age_s in ms.
double millis(double s, const std::string& path) { return finite(s, path) * 1000.0; }

/// Repeated sensor / object ids break the standards' uniqueness rule (the
/// codec warns); they pass only with allow_repeated_ids.
void unique_id(std::vector<std::int64_t>& seen, std::int64_t id, bool allowed, const std::string& path,
               const char* what) {
  auto it = std::find(seen.begin(), seen.end(), id);
  if (it != seen.end() && !allowed)
    fail(path, std::string(what) + " " + std::to_string(id) + " repeats that of element " +
                   std::to_string(it - seen.begin()) +
                   " (ids must be unique in a CPM; \"allowRepeatedIds\": true sends it anyway)");
  seen.push_back(id);
}

/// The header's station id and the v1/v2 station data rule.
std::int64_t station_id(const CpmBase& c) { return static_cast<std::int64_t>(c.station_id); }

void timestamp(const CpmBase& c) { integer(c.timestamp_ms, "timestamp_ms", 0, kTimestampMax, "TimestampIts"); }

// ------------------------------------------------------------------ v1 --

cpm::v1::CPM build_v1(const physical::v1::Cpm& c) {
  using namespace cpm::v1;
  constexpr int ver = 1;
  CPM m;
  m.header = {1, 14, station_id(c)};
  timestamp(c);
  std::int64_t gdt = c.timestamp_ms % 65536;  // GenerationDeltaTime: TimestampIts mod 65536
  if (c.generation_delta_time_ms)
    gdt = integer(*c.generation_delta_time_ms, "generationDeltaTime_ms", 0, 65535, "GenerationDeltaTime");
  m.cpm.generationDeltaTime = gdt;
  auto& p = m.cpm.cpmParameters;
  p.managementContainer.stationType = integer(c.station_type, "stationType", 0, 255, "StationType");
  p.managementContainer.referencePosition = reference_position<cpm::v1::ReferencePosition>(c.reference_position, ver);

  const auto& veh = c.originating_vehicle;
  const auto& rsu = c.originating_rsu;
  if (veh && rsu) fail("", "give at most one of \"originatingVehicle\" and \"originatingRsu\"");
  if (veh) {
    const std::string op = "originatingVehicle";
    OriginatingVehicleContainer ov;
    auto h = heading(*veh, cf::v1::kHeadingConfidence);
    ov.heading = {h.value, h.confidence};
    ov.speed.speedValue = 16383;  // unavailable
    if (veh->speed_mps) {
      double v = finite(*veh->speed_mps, member(op, "speed_mps"));
      if (v < 0) fail(member(op, "speed_mps"), "SpeedValue is a magnitude (>= 0), got " + num(v));
      ov.speed.speedValue = quantise(v1de::kSpeed, v, member(op, "speed_mps"));
    }
    ov.speed.speedConfidence = conf(cf::v1::kSpeedConfidence, veh->speed_sigma_mps, member(op, "speed_sigma_mps"));
    p.stationDataContainer = ov;
  } else if (rsu) {
    const std::string op = "originatingRsu";
    if (rsu->intersection_id.has_value() == rsu->road_segment_id.has_value())
      fail(op, "a v1 OriginatingRSUContainer needs exactly one of \"intersectionId\" and \"roadSegmentId\"");
    std::optional<std::int64_t> region;
    if (rsu->region) region = integer(*rsu->region, member(op, "region"), 0, 65535, "RoadRegulatorID");
    if (rsu->intersection_id)
      p.stationDataContainer = OriginatingRSUContainer{IntersectionReferenceID{
          region, integer(*rsu->intersection_id, member(op, "intersectionId"), 0, 65535, "IntersectionID")}};
    else
      p.stationDataContainer = OriginatingRSUContainer{RoadSegmentReferenceID{
          region, integer(*rsu->road_segment_id, member(op, "roadSegmentId"), 0, 65535, "RoadSegmentID")}};
  }

  if (!c.sensors.empty()) {
    count(c.sensors.size(), "sensors", 0, 128);
    SensorInformationContainer list;
    std::vector<std::int64_t> seen_sensors;
    for (std::size_t i = 0; i < c.sensors.size(); ++i) {
      auto s = sensor(c.sensors[i], element("sensors", i), ver);
      unique_id(seen_sensors, s.id, c.allow_repeated_ids, member(s.path, "id"), "sensor id");
      SensorInformation si;
      si.sensorID = s.id;
      si.type = s.type;
      if (!s.range_m)
        fail(s.path, "a v1 sensor needs its detection area: \"range_m\" and \"horizontalOpeningAngle_deg\"");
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
          // x, y East/North of the reference position as sensorPositionOffset, z as sensorHeight.
          if (s.mx != 0 || s.my != 0) {
            const std::int64_t x = quantise(v1de::kNodeOffset, s.mx, member(s.path, "mounting_m.x"));
            const std::int64_t y = quantise(v1de::kNodeOffset, s.my, member(s.path, "mounting_m.y"));
            ar.sensorPositionOffset = OffsetPoint{detail::node_xy(x, y), std::nullopt};
          }
          if (s.has_mz) ar.sensorHeight = quantise(v1de::kSensorHeight, s.mz, member(s.path, "mounting_m.z"));
        }
        si.detectionArea = ar;
      }
      if (s.region_confidence) si.freeSpaceConfidence = *s.region_confidence;
      list.push_back(si);
    }
    p.sensorInformationContainer = list;
  }

  std::size_t n = 0;
  if (!c.objects.empty()) {
    const std::string op = "perceivedObjects";
    count(c.objects.size(), op, 0, 255);
    PerceivedObjectContainer list;
    std::vector<std::int64_t> seen_objects;
    for (std::size_t i = 0; i < c.objects.size(); ++i) {
      const auto& o = c.objects[i];
      std::string path = element(op, i);
      auto at = [&](std::string_view name) { return member(path, name); };
      PerceivedObject po;
      po.objectID = integer(o.id, at("id"), 0, 255, "Identifier");
      unique_id(seen_objects, po.objectID, c.allow_repeated_ids, at("id"), "object id");
      // TimeOfMeasurement counts positive before the generation time.
      if (o.measurement_time_offset_s)
        po.timeOfMeasurement =
            quantise(v1de::kTimeOfMeasurement, -millis(*o.measurement_time_offset_s, at("measurementTimeOffset_s")),
                     at("measurementTimeOffset_s"));
      if (o.age_s) po.objectAge = quantise(v1de::kObjectAge, millis(*o.age_s, at("age_s")), at("age_s"));
      if (o.quality) po.objectConfidence = percent(*o.quality, at("quality"));  // NaN: unavailable(101)
      Vec pos = vec(o.position, at("position"));
      auto dist = [&](int k) {
        return ObjectDistanceWithConfidence{quantise(v1de::kDistance, pos.v[k], pos.paths[k]),
                                            cf::to_code(cf::v1::kDistanceConfidence, pos.sigma[k])};
      };
      po.xDistance = dist(0);
      po.yDistance = dist(1);
      if (pos.n == 3) po.zDistance = dist(2);
      po.xSpeed = po.ySpeed = {16383, 127};  // mandatory in v1: unavailable when not given
      if (o.velocity) {
        Vec vel = vec(*o.velocity, at("velocity"));
        auto speed = [&](int k) {
          return SpeedExtended{quantise(v1de::kSpeedExtended, vel.v[k], vel.paths[k]),
                               cf::to_code(cf::v1::kSpeedConfidence, vel.sigma[k])};
        };
        po.xSpeed = speed(0);
        po.ySpeed = speed(1);
        if (vel.n == 3) po.zSpeed = speed(2);
      }
      if (o.acceleration) {
        Vec acc = vec(*o.acceleration, at("acceleration"));
        auto code = [&](int k) { return quantise(v1de::kAccel, acc.v[k], acc.paths[k]); };
        auto cc = [&](int k) {
          return static_cast<std::int64_t>(cf::to_code(cf::v1::kAccelerationConfidence, acc.sigma[k]));
        };
        po.xAcceleration = LongitudinalAcceleration{code(0), cc(0)};
        po.yAcceleration = LateralAcceleration{code(1), cc(1)};
        if (acc.n == 3) po.zAcceleration = VerticalAcceleration{code(2), cc(2)};
      }
      Scalar yaw = scalar(o.yaw_deg, o.yaw_sigma_deg, at("yaw"), "angle_deg", "sigma_deg");
      if (yaw.value)
        po.yawAngle =
            CartesianAngle{angle_code(*yaw.value, Round::nearest), cf::to_code(cf::v1::kAngleConfidence, yaw.sigma)};
      Dimensions dim = dimensions(o, at("dimensions"));
      auto od = [&](int k) -> std::optional<ObjectDimension> {
        if (!dim.v[k]) return std::nullopt;
        if (*dim.v[k] < 0) fail(dim.paths[k], "a length must be >= 0, got " + num(*dim.v[k]));
        return ObjectDimension{quantise(v1de::kDimension, *dim.v[k], dim.paths[k]),
                               cf::to_code(cf::v1::kObjectDimensionConfidence, dim.sigma[k])};
      };
      po.planarObjectDimension1 = od(0);
      po.planarObjectDimension2 = od(1);
      po.verticalObjectDimension = od(2);
      if (!o.classes.empty()) {
        ObjectClassDescription desc;
        for (auto& ci : classification(o.classes, at("classification"), ver)) {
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
      if (!o.sensor_ids.empty()) po.sensorIDList = sensor_ids(o.sensor_ids, at("sensorIds"));
      list.push_back(po);
    }
    n = list.size();
    p.perceivedObjectContainer = list;
  }
  p.numberOfPerceivedObjects = static_cast<std::int64_t>(n);
  if (c.number_of_perceived_objects)
    p.numberOfPerceivedObjects =
        integer(*c.number_of_perceived_objects, "numberOfPerceivedObjects", 0, 255, "NumberOfPerceivedObjects");
  return m;
}

/// MatrixIncludedComponents bit of a group's first component.
constexpr int kPositionBit = 0, kVelocityBit = 3, kAccelerationBit = 6;

void add_correlation(const Vec& v, int first_bit,
                     std::optional<cpm::v2::LowerTriangularPositiveSemidefiniteMatrices>& out) {
  if (v.cov.empty()) return;
  auto n = static_cast<std::size_t>(v.n);
  bool correlated = false;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < n; ++k) correlated |= i != k && v.cov[i * n + k] != 0;
  if (!correlated) return;  // the diagonal alone is all the confidences say
  cpm::v2::LowerTriangularPositiveSemidefiniteMatrix m;
  m.componentsIncludedIntheMatrix.bytes.assign(2, 0);  // MatrixIncludedComponents SIZE(13, ...)
  m.componentsIncludedIntheMatrix.size = 13;
  for (std::size_t i = 0; i < n; ++i)
    m.componentsIncludedIntheMatrix.set(static_cast<std::size_t>(first_bit) + i, true);
  for (auto& col : cf::correlation_columns(v.cov, n)) {
    cpm::v2::CorrelationColumn c;
    for (int cell : col) c.push_back(cell);
    m.matrix.push_back(c);
  }
  if (!out) out.emplace();
  out->push_back(m);
}

cpm::v2::CollectivePerceptionMessage build_v2(const physical::v2::Cpm& c) {
  using namespace cpm::v2;
  constexpr int ver = 2;
  CollectivePerceptionMessage m;
  m.header = {2, 14, station_id(c)};
  auto& mc = m.payload.managementContainer;
  timestamp(c);
  mc.referenceTime = c.timestamp_ms;
  mc.referencePosition = reference_position<cpm::v2::ReferencePosition>(c.reference_position, ver);
  auto& cs = m.payload.cpmContainers;

  const auto& veh = c.originating_vehicle;
  const auto& rsu = c.originating_rsu;
  if (veh && rsu) fail("", "give at most one of \"originatingVehicle\" and \"originatingRsu\"");
  if (veh) {
    OriginatingVehicleContainer ov;
    auto h = heading(*veh, cf::v2::kWgs84AngleConfidence);
    ov.orientationAngle = {h.value, h.confidence};
    cs.push_back({1, ov});
  } else if (rsu) {
    const std::string op = "originatingRsu";
    const auto& in = rsu->intersection_id;
    const auto& rs = rsu->road_segment_id;
    if (in && rs) fail(op, "give at most one of \"intersectionId\" and \"roadSegmentId\"");
    std::optional<std::int64_t> region;
    if (rsu->region) {
      if (!in && !rs) fail(member(op, "region"), "needs \"intersectionId\" or \"roadSegmentId\"");
      region = integer(*rsu->region, member(op, "region"), 0, 65535, "Identifier2B");
    }
    OriginatingRsuContainer oc;
    if (in)
      oc.mapReference =
          IntersectionReferenceId{region, integer(*in, member(op, "intersectionId"), 0, 65535, "Identifier2B")};
    if (rs)
      oc.mapReference =
          RoadSegmentReferenceId{region, integer(*rs, member(op, "roadSegmentId"), 0, 65535, "Identifier2B")};
    cs.push_back({2, oc});
  }

  if (!c.sensors.empty()) {
    count(c.sensors.size(), "sensors", 0, 128);
    SensorInformationContainer list;
    std::vector<std::int64_t> seen_sensors;
    for (std::size_t i = 0; i < c.sensors.size(); ++i) {
      auto s = sensor(c.sensors[i], element("sensors", i), ver);
      unique_id(seen_sensors, s.id, c.allow_repeated_ids, member(s.path, "id"), "sensor id");
      SensorInformation si;
      si.sensorId = s.id;
      si.sensorType = s.type;
      si.shadowingApplies = c.sensors[i].shadowing_applies;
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
            CartesianPosition3d p;
            p.xCoordinate = quantise(v2de::kCoordinate, s.mx, member(s.path, "mounting_m.x"));
            p.yCoordinate = quantise(v2de::kCoordinate, s.my, member(s.path, "mounting_m.y"));
            if (s.has_mz) p.zCoordinate = quantise(v2de::kCoordinate, s.mz, member(s.path, "mounting_m.z"));
            r.shapeReferencePoint = p;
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
        fail(member(s.path, "mounting_m"),
             "needs \"range_m\" and \"horizontalOpeningAngle_deg\" (the shape it places)");
      }
      list.push_back(si);
    }
    cs.push_back({3, list});
  }

  if (!c.objects.empty() || c.perceived_object_container) {
    const std::string op = "perceivedObjects";
    count(c.objects.size(), op, 0, 255);
    PerceivedObjectContainer poc;
    std::vector<std::int64_t> seen_objects;
    for (std::size_t i = 0; i < c.objects.size(); ++i) {
      const auto& o = c.objects[i];
      std::string path = element(op, i);
      auto at = [&](std::string_view name) { return member(path, name); };
      PerceivedObject po;
      po.objectId = integer(o.id, at("id"), 0, 65535, "Identifier2B");
      unique_id(seen_objects, *po.objectId, c.allow_repeated_ids, at("id"), "object id");
      if (o.measurement_time_offset_s)
        po.measurementDeltaTime =
            quantise(v2de::kDeltaTime, millis(*o.measurement_time_offset_s, at("measurementTimeOffset_s")),
                     at("measurementTimeOffset_s"));
      if (o.age_s) po.objectAge = quantise(v2de::kObjectAge, millis(*o.age_s, at("age_s")), at("age_s"));
      if (o.quality) po.objectPerceptionQuality = std::llround(fraction(*o.quality, at("quality")) * 15);
      Vec pos = vec(o.position, at("position"));
      auto coord = [&](int k) {
        return CartesianCoordinateWithConfidence{quantise(v2de::kCoordinateLarge, pos.v[k], pos.paths[k]),
                                                 cf::to_code(cf::v2::kCoordinateConfidence, pos.sigma[k])};
      };
      po.position.xCoordinate = coord(0);
      po.position.yCoordinate = coord(1);
      if (pos.n == 3) po.position.zCoordinate = coord(2);
      add_correlation(pos, kPositionBit, po.lowerTriangularCorrelationMatrices);
      if (o.velocity) {
        Vec vel = vec(*o.velocity, at("velocity"));
        auto comp = [&](int k) {
          return VelocityComponent{quantise(v2de::kVelocity, vel.v[k], vel.paths[k]),
                                   cf::to_code(cf::v2::kSpeedConfidence, vel.sigma[k])};
        };
        VelocityCartesian vc{comp(0), comp(1), std::nullopt};
        if (vel.n == 3) vc.zVelocity = comp(2);
        po.velocity = vc;
        add_correlation(vel, kVelocityBit, po.lowerTriangularCorrelationMatrices);
      }
      if (o.acceleration) {
        Vec acc = vec(*o.acceleration, at("acceleration"));
        auto comp = [&](int k) {
          return AccelerationComponent{quantise(v2de::kAccel, acc.v[k], acc.paths[k]),
                                       cf::to_code(cf::v2::kAccelerationConfidence, acc.sigma[k])};
        };
        AccelerationCartesian ac{comp(0), comp(1), std::nullopt};
        if (acc.n == 3) ac.zAcceleration = comp(2);
        po.acceleration = ac;
        add_correlation(acc, kAccelerationBit, po.lowerTriangularCorrelationMatrices);
      }
      Scalar yaw = scalar(o.yaw_deg, o.yaw_sigma_deg, at("yaw"), "angle_deg", "sigma_deg");
      if (yaw.value)
        po.angles = EulerAnglesWithConfidence{
            {angle_code(*yaw.value, Round::ceil), cf::to_code(cf::v2::kAngleConfidence, yaw.sigma)},
            std::nullopt,
            std::nullopt};
      Scalar rate =
          scalar(o.yaw_rate_deg_per_s, o.yaw_rate_sigma_deg_per_s, at("yawRate"), "value_degps", "sigma_degps");
      if (rate.value)
        po.zAngularVelocity = CartesianAngularVelocityComponent{
            quantise(v2de::kAngularVelocity, *rate.value, member(at("yawRate"), "value_degps")),
            static_cast<AngularSpeedConfidence>(cf::to_code(cf::v2::kAngularSpeedConfidence, rate.sigma))};
      Dimensions dim = dimensions(o, at("dimensions"));
      auto od = [&](int k) -> std::optional<ObjectDimension> {
        if (!dim.v[k]) return std::nullopt;
        return ObjectDimension{quantise_length(v2de::kDimension, *dim.v[k], dim.paths[k]),
                               cf::to_code(cf::v2::kObjectDimensionConfidence, dim.sigma[k])};
      };
      po.objectDimensionX = od(0);
      po.objectDimensionY = od(1);
      po.objectDimensionZ = od(2);
      if (!o.classes.empty()) {
        ObjectClassDescription desc;
        for (auto& ci : classification(o.classes, at("classification"), ver)) {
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
      if (!o.sensor_ids.empty()) po.sensorIdList = sensor_ids(o.sensor_ids, at("sensorIds"));
      poc.perceivedObjects.push_back(po);
    }
    poc.numberOfPerceivedObjects = static_cast<std::int64_t>(poc.perceivedObjects.size());
    if (c.number_of_perceived_objects)
      poc.numberOfPerceivedObjects =
          integer(*c.number_of_perceived_objects, "numberOfPerceivedObjects", 0, 255, "CardinalNumber1B");
    cs.push_back({5, poc});
  } else if (c.number_of_perceived_objects) {
    fail("numberOfPerceivedObjects",
         "needs \"perceivedObjects\" (v2 carries the count in the perceived object container)");
  }
  if (cs.empty())
    fail("",
         "a v2 CPM needs at least one container: give \"originatingVehicle\", \"originatingRsu\", "
         "\"sensors\" or \"perceivedObjects\" (WrappedCpmContainers SIZE(1..8))");
  return m;
}

template <class In, class Build>
Result convert(const In& in, Build build) {
  Result r;
  try {
    Message m{build(in)};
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

}  // namespace

Result to_message(const v1::Cpm& c) { return convert(c, build_v1); }
Result to_message(const v2::Cpm& c) { return convert(c, build_v2); }

const std::vector<Named>& station_types() { return kStationTypes; }
const std::vector<Named>& sensor_types(int version) { return version == 1 ? kSensorTypesV1 : kSensorTypesV2; }
std::optional<std::int64_t> station_type(std::string_view name) { return lookup(kStationTypes, name); }
std::optional<std::int64_t> sensor_type(std::string_view name, int version) {
  return lookup(sensor_types(version), name);
}

}  // namespace cpm::physical
