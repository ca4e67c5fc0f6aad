// v1 <-> v2 translation through the SI model (cpm/translate.hpp).
//
// Each version has a reader that turns a message into the version-neutral
// Neutral below (SI values with their 95 % half-widths, object vectors in
// East/North) and, from the same reading, a list of Facts: one per value, with
// its source path and the resolution of its DE. The writer fills the target's
// cpm::physical model from the Neutral. The target message is then read back
// the same way; a source Fact the target's Facts do not hold within the two
// resolutions is a Loss. A member of the source that no reader looked at is a
// Loss too (the walk over the message below), so nothing is dropped unseen.
#include "cpm/translate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>
#include <set>
#include <string_view>

#include "cpm/confidence.hpp"
#include "cpm/de.hpp"
#include "cpm/physical.hpp"
#include "cpm/v1/schema.hpp"
#include "cpm/v2/schema.hpp"
#include "cpm/view.hpp"
#include "offset_point.hpp"
#include "walk.hpp"

namespace cpm::translate {

std::string Loss::to_string() const { return path + (kind == Kind::dropped ? ": dropped: " : ": changed: ") + message; }

namespace {

namespace cf = cpm::confidence;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = std::numbers::pi / 180.0;

// ------------------------------------------------------------- facts --

struct Fact {
  std::string path;
  double value = kNaN;  ///< NaN: `text` is the value
  std::string text;
  double unit = 0;  ///< the DE's resolution in this version
  bool angle = false;
  bool zero_if_absent = false;  ///< correlation coefficients: not sent means 0
};

std::string show(double v) {
  if (std::isinf(v)) return v > 0 ? "outOfRange" : "-outOfRange";
  if (v == std::round(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

/// What one reading of a message gives.
struct Reading {
  std::map<std::string, Fact> facts;
  std::set<std::string> read;  ///< leaf paths the reader used

  void use(const std::string& p) { read.insert(p); }
  void num(const std::string& key, const std::string& path, double v, double unit, bool angle = false) {
    facts[key] = Fact{path, v, {}, unit, angle, false};
    use(path);
  }
  void text(const std::string& key, const std::string& path, std::string t) {
    facts[key] = Fact{path, kNaN, std::move(t), 0, false, false};
    if (!path.empty()) use(path);
  }
};

// ---------------------------------------------------------- neutral --

struct Value {
  double v = 0;
  std::optional<double> conf;  ///< 95 % half-width; +inf outOfRange; nullopt unavailable
};

struct Vec {
  std::optional<Value> x, y, z;
  double rho_xy = 0;  ///< correlation of x and y (East/North)
};

struct Class {
  std::string canonical;  ///< the v2 view name, or "v1:" + the v1 view name when v2 has none
  std::optional<double> confidence;
  std::optional<std::int64_t> group_size;
};

/// v1 MatchedPosition / v2 MapPosition: lane id, longitudinal lane position (0.1 m code) and its 95 %
/// half-width (m; +inf outOfRange; nullopt unavailable).
struct MapPos {
  std::optional<std::int64_t> lane;
  std::optional<std::int64_t> longitudinal;
  std::optional<double> conf;
};

struct Object {
  std::string path;
  std::optional<std::int64_t> id;
  double time_offset_s = 0;
  std::optional<double> age_s;
  Vec pos, vel, acc;
  std::optional<Value> yaw, yaw_rate;
  std::optional<Value> size[3];
  std::vector<Class> classes;
  std::optional<double> quality;
  std::vector<std::int64_t> sensor_ids;
  std::optional<MapPos> map_position;
};

/// Offsets in cm East/North of the reference position: v1 OffsetPoint, v2 CartesianPosition3d.
struct Point {
  std::int64_t x = 0, y = 0;
  std::optional<std::int64_t> z;
};

/// A sensor area other than radial, in the codes both versions share: v1 AreaCircular / AreaEllipse /
/// AreaRectangle / AreaPolygon, v2 CircularShape / EllipticalShape / RectangularShape / PolygonalShape.
/// Lengths in 0.1 m (v1 Radius, SemiRangeLength; v2 StandardLength12b). The height in v2's terms: the
/// solid rises `height` from the reference point; v1's semiHeight is half of it about the centre.
struct Area {
  std::string kind;  ///< "circular", "elliptical", "rectangular", "polygonal"
  std::optional<Point> centre;
  std::int64_t major = 0, minor = 0;        ///< radius / semi-major / semi-length; semi-minor / semi-breadth
  std::optional<std::int64_t> orientation;  ///< WGS84AngleValue; nullopt: v1 3601 (unavailable), v2 absent
  std::optional<std::int64_t> height;       ///< 0.1 m
  std::vector<Point> points;                ///< polygon corners, the reference point added
};

/// A vehicle sensor's further radial shape (v1 VehicleSensorProperties, v2 RadialShapeDetails), as codes.
struct Radial {
  std::string path;
  std::int64_t range = 0, start = 0, end = 0;
  std::optional<std::int64_t> vertical_start, vertical_end;
};

/// v1 TrailerData / v2 TrailerData (whose overhangs and width the TS's TrailerDataSet leaves ABSENT), as codes.
struct Trailer {
  std::string path;
  std::int64_t ref_point = 0, hitch = 0;
  std::optional<std::int64_t> front, rear, width;
  std::optional<std::array<std::int64_t, 2>> angle;  ///< CartesianAngle {value, confidence}
};

struct Sensor {
  std::string path;
  std::int64_t id = 0;
  std::string type;  ///< canonical (v2) name, or "v1:<name>"
  std::string area;  ///< "vehicle" (v1 vehicleSensor / v2 radialShapes), "stationary" (radial), else other
  std::optional<double> range_m;
  std::optional<std::array<double, 2>> horizontal, vertical;
  std::optional<double> mx, my, mz;
  std::optional<double> region_confidence;  ///< NaN: unavailable(101)
  bool shadowing_applies = true;
  std::int64_t ref_point = 0;  ///< a vehicle sensor's reference point: v1 refPointId (DEFAULT 0), v2 refPointId
  std::optional<Area> shape;   ///< area kinds other than radial
  std::vector<Radial> more;    ///< a vehicle sensor's radial shapes after the first
};

struct Neutral {
  std::uint32_t station_id = 0;
  std::int64_t time_mod = 0;             ///< TimestampIts mod 65536
  std::optional<std::int64_t> time_abs;  ///< TimestampIts
  std::optional<std::int64_t> station_type;
  physical::ReferencePosition reference_position;
  bool vehicle = false, rsu = false;
  bool rsu_first = false;  ///< v2 sent both (a violation): the first one is kept
  std::optional<Value> heading;
  std::optional<Value> speed;  ///< v1 only
  /// Originating vehicle pitch and roll: CartesianAngle {value, confidence}, the same DE in both versions.
  std::optional<std::array<std::int64_t, 2>> pitch, roll;
  std::vector<Trailer> trailers;
  physical::OriginatingRsu rsu_ids;
  std::vector<Sensor> sensors;
  std::vector<Object> objects;
  bool object_container = false;
  std::optional<std::int64_t> number_of_perceived_objects;  ///< v1 cpmParameters / v2 perceived object container
  /// Object vectors are East/North; false when a v1 vehicle gave no heading to rotate them.
  bool objects_readable = true;
  /// Source paths the reader already knows the target cannot hold, and why.
  std::map<std::string, std::string> left_out;
  /// Source paths whose translation has to fill in a mandatory value the source does not give, and what.
  std::map<std::string, std::string> filled_in;
};

std::string key_of(const char* what, std::optional<std::int64_t> id, std::map<std::string, int>& seen) {
  std::string k = std::string(what) + "[" + (id ? std::to_string(*id) : std::string("-")) + "]";
  int n = seen[k]++;
  return n == 0 ? k : k + "#" + std::to_string(n);
}

/// A measured value's facts: value, 95 % half-width, the out-of-range mark.
void measured(Reading& r, const std::string& key, const std::string& vpath, const std::string& cpath, const Measured& m,
              double unit, double conf_unit, bool angle = false) {
  r.num(key, vpath, m.value, unit, angle);
  r.use(cpath);
  if (m.conf95) r.num(key + ".conf95", cpath, *m.conf95, conf_unit);
  if (m.value_out_of_range) r.text(key + ".outOfRange", vpath, "yes");
}

Value value_of(const Measured& m) { return Value{m.value, m.conf95}; }

// The ENU facts of a vector (position, velocity, acceleration); `paths`: of x, y, z and of the correlation.
void vector_facts(Reading& r, const std::string& key, const std::array<std::string, 4>& paths, const Vec& v,
                  double unit, double conf_unit) {
  const char* n[3] = {"x", "y", "z"};
  const std::optional<Value>* c[3] = {&v.x, &v.y, &v.z};
  for (int i = 0; i < 3; ++i) {
    if (!*c[i]) continue;
    std::string k = key + "." + n[i];
    r.facts[k] = Fact{paths[i], (*c[i])->v, {}, unit, false, false};
    if ((*c[i])->conf) r.facts[k + ".conf95"] = Fact{paths[i], *(*c[i])->conf, {}, conf_unit, false, false};
  }
  if (v.x && v.y && v.x->conf && v.y->conf && std::isfinite(*v.x->conf) && std::isfinite(*v.y->conf) &&
      *v.x->conf > 0 && *v.y->conf > 0 && std::abs(v.rho_xy) >= 0.005)
    // The coefficient is rebuilt from half-widths rounded to their DE's unit: it is known only to
    // the cell's 0.01 plus what that rounding can move it by.
    r.facts[key + ".rho_xy"] =
        Fact{paths[3], v.rho_xy, {}, 0.01 + conf_unit / *v.x->conf + conf_unit / *v.y->conf, false, true};
}

/// Member names of an object's values, by version.
struct ObjectFields {
  const char* vec[3][3];  ///< position, velocity, acceleration: x, y, z
  const char* correlation;
  const char* yaw;
  const char* size[3];
};
constexpr ObjectFields kV1Fields{{{"xDistance", "yDistance", "zDistance"},
                                  {"xSpeed", "ySpeed", "zSpeed"},
                                  {"xAcceleration", "yAcceleration", "zAcceleration"}},
                                 nullptr,
                                 "yawAngle",
                                 {"planarObjectDimension1", "planarObjectDimension2", "verticalObjectDimension"}};
constexpr ObjectFields kV2Fields{{{"position.xCoordinate", "position.yCoordinate", "position.zCoordinate"},
                                  {"velocity", "velocity", "velocity"},
                                  {"acceleration", "acceleration", "acceleration"}},
                                 "lowerTriangularCorrelationMatrices",
                                 "angles.zAngle",
                                 {"objectDimensionX", "objectDimensionY", "objectDimensionZ"}};

/// Rotates a vector given in a frame whose x axis is `theta` (rad, counter-clockwise from East) into
/// East/North; the half-widths as a covariance (they scale like sigmas). A component whose
/// half-width is unknown makes both rotated ones unknown (reported as the frame's own facts).
Vec rotate(const Vec& in, double theta) {
  Vec out = in;
  if (!in.x || !in.y) return out;
  double c = std::cos(theta), s = std::sin(theta);
  out.x = Value{c * in.x->v - s * in.y->v, std::nullopt};
  out.y = Value{s * in.x->v + c * in.y->v, std::nullopt};
  if (in.x->conf && in.y->conf) {
    double a = *in.x->conf, b = *in.y->conf;
    if (std::isinf(a) || std::isinf(b)) {
      out.x->conf = out.y->conf = kInf;
    } else {
      // Covariance of the frame (correlation rho) rotated: R S R^T.
      double sxy = in.rho_xy * a * b;
      double xx = c * c * a * a - 2 * c * s * sxy + s * s * b * b;
      double yy = s * s * a * a + 2 * c * s * sxy + c * c * b * b;
      double xy = c * s * (a * a - b * b) + (c * c - s * s) * sxy;
      out.x->conf = std::sqrt(std::max(xx, 0.0));
      out.y->conf = std::sqrt(std::max(yy, 0.0));
      out.rho_xy = (xx > 0 && yy > 0) ? xy / std::sqrt(xx * yy) : 0.0;
    }
  }
  return out;
}

/// TimestampIts within 32.768 s of `near` whose remainder mod 65536 is `mod`.
std::int64_t resolve_time(std::int64_t mod, std::int64_t near) {
  std::int64_t base = near - ((near % 65536) + 65536) % 65536;
  std::int64_t best = base + mod;
  for (std::int64_t t : {base + mod - 65536, base + mod + 65536})
    if (std::abs(t - near) < std::abs(best - near)) best = t;
  return best;
}

// ------------------------------------------------------ name tables --

// v1 view class name -> v2 view class name (TR 103 562 ObjectClass -> CDD 2.1.1 ObjectClass).
struct ClassPair {
  const char* v1;
  const char* v2;
};
constexpr ClassPair kClasses[] = {
    {"vehicle/unknown", "vehicle/unknown"},
    {"vehicle/moped", "vru/motorcyclist/moped"},  // v2 counts their riders as VRUs
    {"vehicle/motorcycle", "vru/motorcyclist/motorcycle"},
    {"vehicle/passengerCar", "vehicle/passengerCar"},
    {"vehicle/bus", "vehicle/bus"},
    {"vehicle/lightTruck", "vehicle/lightTruck"},
    {"vehicle/heavyTruck", "vehicle/heavyTruck"},
    {"vehicle/trailer", "vehicle/trailer"},
    {"vehicle/specialVehicles", "vehicle/specialVehicle"},
    {"vehicle/tram", "vehicle/tram"},
    {"vehicle/agricultural", "vehicle/agricultural"},
    {"person/pedestrian", "vru/pedestrian"},
    {"person/cyclist", "vru/bicyclistAndLightVruVehicle/bicyclist"},
    {"person/personInWheelchair", "vru/bicyclistAndLightVruVehicle/wheelchair-user"},
    {"person/personOnSkates", "vru/bicyclistAndLightVruVehicle/rollerskater"},
    {"animal/unknown", "vru/animal"},
    {"other/unknown", "other/unknown"},
};
// v2 classes v1 has only a broader class for: sent as it (the v2 name itself is then reported).
constexpr ClassPair kBroader[] = {
    {"person/pedestrian", "vehicle/pedestrian"},
    {"person/pedestrian", "vru/pedestrian/"},
    {"person/cyclist", "vehicle/cyclist"},
    {"person/cyclist", "vru/bicyclistAndLightVruVehicle"},
    {"animal/unknown", "vehicle/animal"},
    {"animal/unknown", "vru/animal/"},
    {"person/personGroup", "group"},
    {"vehicle/moped", "vehicle/moped"},
    {"vehicle/motorcycle", "vehicle/motorcycle"},
    {"vehicle/motorcycle", "vru/motorcyclist"},
};

std::string canonical_class_v1(const std::string& v1) {
  for (auto& p : kClasses)
    if (v1 == p.v1) return p.v2;
  return "v1:" + v1;
}

/// The v1 name to send for a canonical class, or nullopt.
std::optional<std::string> v1_class(const std::string& canonical) {
  if (canonical.rfind("v1:", 0) == 0) return canonical.substr(3);
  for (auto& p : kClasses)
    if (canonical == p.v2) return std::string(p.v1);
  for (auto& p : kBroader) {
    std::string v2 = p.v2;
    if (canonical == v2 || (v2.back() == '/' && canonical.rfind(v2, 0) == 0)) return std::string(p.v1);
  }
  return std::nullopt;
}

// SensorType: v1 names -> v2 names (the numbering differs from 8 on).
constexpr ClassPair kSensorTypes[] = {
    {"undefined", "undefined"},
    {"radar", "radar"},
    {"lidar", "lidar"},
    {"monovideo", "monovideo"},
    {"stereovision", "stereovision"},
    {"nightvision", "nightvision"},
    {"ultrasonic", "ultrasonic"},
    {"pmd", "pmd"},
    {"fusion", "localAggregation"},  // v1 "fusion": a fusion of the station's own sensors
    {"inductionloop", "inductionLoop"},
    {"sphericalCamera", "sphericalCamera"},
    {"itssaggregation", "itsAggregation"},
};

std::string canonical_sensor_v1(const std::string& v1) {
  for (auto& p : kSensorTypes)
    if (v1 == p.v1) return p.v2;
  return "v1:" + v1;
}

/// The sigma whose 95 % half-width is `conf`: nullopt stays unknown, +inf a sigma far beyond every DE.
physical::Sigma sigma_of(const std::optional<double>& conf) {
  if (!conf) return std::nullopt;
  if (std::isinf(*conf)) return 1e9;
  // Just below conf / k1, so that rounding up in the target gives conf's bin back where the DEs agree.
  return *conf / cf::k1_95 * (1 - 1e-12);
}

// -------------------------------------------------------- v1 reader --

std::string m1(const std::string& a, const char* b) { return path_member(a, b); }
std::string e1(const std::string& a, std::size_t i) { return path_element(a, i); }

/// Vertical opening angles (0.1 deg): each is a value of its own; the model takes both or neither.
void vertical_angles(Reading& r, const std::string& key, const std::string& path, const std::optional<std::int64_t>& a,
                     const std::optional<std::int64_t>& b, Sensor& out) {
  if (a) r.num(key + ".vertical.start", m1(path, "verticalOpeningAngleStart"), *a * 0.1, 0.1, true);
  if (b) r.num(key + ".vertical.end", m1(path, "verticalOpeningAngleEnd"), *b * 0.1, 0.1, true);
  if (a && b) out.vertical = {{*a * 0.1, *b * 0.1}};
}

/// A radial area (0.1 m range, 0.1 deg angles): v1 VehicleSensorProperties and v2 RadialShapeDetails
/// (horizontalOpeningAngle*), v1 AreaRadial and v2 RadialShape (stationaryHorizontalOpeningAngle*).
template <class A>
void radial_area(Reading& r, const std::string& key, const std::string& path, const A& a, Sensor& out) {
  out.range_m = a.range * 0.1;
  r.num(key + ".range", m1(path, "range"), *out.range_m, 0.1);
  std::int64_t start, end;
  const char *start_name, *end_name;
  if constexpr (requires { a.stationaryHorizontalOpeningAngleStart; }) {
    start = a.stationaryHorizontalOpeningAngleStart, end = a.stationaryHorizontalOpeningAngleEnd;
    start_name = "stationaryHorizontalOpeningAngleStart", end_name = "stationaryHorizontalOpeningAngleEnd";
  } else {
    start = a.horizontalOpeningAngleStart, end = a.horizontalOpeningAngleEnd;
    start_name = "horizontalOpeningAngleStart", end_name = "horizontalOpeningAngleEnd";
  }
  out.horizontal = {{start * 0.1, end * 0.1}};
  r.num(key + ".horizontal.start", m1(path, start_name), (*out.horizontal)[0], 0.1, true);
  r.num(key + ".horizontal.end", m1(path, end_name), (*out.horizontal)[1], 0.1, true);
  vertical_angles(r, key, path, a.verticalOpeningAngleStart, a.verticalOpeningAngleEnd, out);
}

/// Originating vehicle pitch / roll (CartesianAngle: 0.1 deg, 3601 unavailable; AngleConfidence 0.1 deg).
template <class A>
void vehicle_angle(Reading& r, const std::string& key, const std::string& path, const std::optional<A>& a,
                   std::optional<std::array<std::int64_t, 2>>& out) {
  if (!a) return;
  out = std::array<std::int64_t, 2>{a->value, a->confidence};
  r.use(m1(path, "value"));
  r.use(m1(path, "confidence"));
  if (a->value < 3600) r.num(key, m1(path, "value"), a->value * 0.1, 0.1, true);
  if (a->confidence >= 1 && a->confidence <= 126)
    r.num(key + ".conf95", m1(path, "confidence"), a->confidence == 126 ? kInf : a->confidence * 0.1, 0.1);
}

void reference_position(Reading& r, const std::string& path, const PerceptionView::ReferencePosition& rp, Neutral& n) {
  std::string lat = m1(path, "latitude"), lon = m1(path, "longitude");
  r.use(lat);
  r.use(lon);
  if (rp.latitude_deg) r.num("latitude", lat, *rp.latitude_deg, 1e-7);
  if (rp.longitude_deg) r.num("longitude", lon, *rp.longitude_deg, 1e-7);
  n.reference_position.latitude_deg = rp.latitude_deg.value_or(0);
  n.reference_position.longitude_deg = rp.longitude_deg.value_or(0);
  std::string alt = m1(path, "altitude");
  r.use(m1(alt, "altitudeValue"));
  r.use(m1(alt, "altitudeConfidence"));
  if (rp.altitude_m) {
    measured(r, "altitude", m1(alt, "altitudeValue"), m1(alt, "altitudeConfidence"), *rp.altitude_m, 0.01, 0);
    n.reference_position.altitude_m = rp.altitude_m->value;
    if (rp.altitude_m->conf95) n.reference_position.altitude_sigma_m = sigma_of(rp.altitude_m->conf95);
  }
  std::string el = m1(path, "positionConfidenceEllipse");
  r.use(m1(el, "semiMajorConfidence"));
  r.use(m1(el, "semiMinorConfidence"));
  r.use(m1(el, "semiMajorOrientation"));
  if (rp.semi_major_m && rp.semi_minor_m) {
    r.num("ellipse.semiMajor", m1(el, "semiMajorConfidence"), *rp.semi_major_m, 0.01);
    r.num("ellipse.semiMinor", m1(el, "semiMinorConfidence"), *rp.semi_minor_m, 0.01);
    if (rp.semi_major_orientation_deg)
      r.num("ellipse.orientation", m1(el, "semiMajorOrientation"), std::fmod(*rp.semi_major_orientation_deg, 180.0),
            0.1, true);
    if (std::isfinite(*rp.semi_major_m) && std::isfinite(*rp.semi_minor_m))
      // A semi-minor axis longer than the semi-major breaks the DE's rule: the circle of the longer one is sent.
      n.reference_position.ellipse95 =
          *rp.semi_minor_m <= *rp.semi_major_m
              ? physical::Ellipse95{*rp.semi_major_m, *rp.semi_minor_m, rp.semi_major_orientation_deg}
              : physical::Ellipse95{*rp.semi_minor_m, *rp.semi_minor_m, std::nullopt};
  }
}

/// Object facts and the Neutral object, from the view (frame: East/North after `theta`).
void object_common(Reading& r, const std::string& key, const PerceptionView::Object& vo, Object& o,
                   std::optional<double> theta, double quality_unit) {
  o.path = vo.path;
  if (vo.id) o.id = *vo.id;
  o.time_offset_s = vo.measurement_time_offset_s;
  r.facts[key + ".timeOffset"] = Fact{vo.path, vo.measurement_time_offset_s, {}, 0.001, false, false};
  if (vo.age_s) {
    o.age_s = *vo.age_s;
    r.facts[key + ".age"] = Fact{vo.path, *vo.age_s, {}, 0.001, false, false};
  }
  auto vec = [&](const std::optional<Measured>& x, const std::optional<Measured>& y, const std::optional<Measured>& z) {
    Vec v;
    if (x) v.x = value_of(*x);
    if (y) v.y = value_of(*y);
    if (z) v.z = value_of(*z);
    return v;
  };
  o.pos = vec(vo.x_m, vo.y_m, vo.z_m);
  o.vel = vec(vo.vx_mps, vo.vy_mps, vo.vz_mps);
  o.acc = vec(vo.ax_mps2, vo.ay_mps2, vo.az_mps2);
  if (vo.yaw_deg) o.yaw = value_of(*vo.yaw_deg);
  if (vo.yaw_rate_deg_per_s) o.yaw_rate = value_of(*vo.yaw_rate_deg_per_s);
  if (theta) {
    o.pos = rotate(o.pos, *theta);
    o.vel = rotate(o.vel, *theta);
    o.acc = rotate(o.acc, *theta);
    if (o.yaw) o.yaw->v = std::fmod(o.yaw->v + *theta / kDeg + 720.0, 360.0);
  }
  const std::optional<Measured>* sz[3] = {&vo.size_x_m, &vo.size_y_m, &vo.size_z_m};
  for (int i = 0; i < 3; ++i)
    if (*sz[i]) o.size[i] = value_of(**sz[i]);
  if (vo.quality) {
    o.quality = *vo.quality;
    r.facts[key + ".quality"] = Fact{vo.path, *vo.quality, {}, quality_unit, false, false};
  }
  for (int id : vo.sensor_ids) o.sensor_ids.push_back(id);
  if (!vo.sensor_ids.empty()) {
    std::string t;
    for (int id : vo.sensor_ids) t += (t.empty() ? "" : ",") + std::to_string(id);
    r.facts[key + ".sensorIds"] = Fact{vo.path, kNaN, t, 0, false, false};
  }
}

/// `rotated`: a v1 vehicle's vectors, whose East/North components come from both of its own.
void object_vector_facts(Reading& r, const std::string& key, const Object& o, const PerceptionView::Object& vo,
                         double size_conf_unit, const ObjectFields& f, bool rotated) {
  auto at = [&](const char* member) {
    std::string p = vo.path;
    for (std::string_view rest = member; !rest.empty();) {
      auto dot = rest.find('.');
      p = path_member(p, std::string(rest.substr(0, dot)));
      rest = dot == std::string_view::npos ? std::string_view{} : rest.substr(dot + 1);
    }
    return p;
  };
  const char* vn[3] = {".position", ".velocity", ".acceleration"};
  const Vec* vecs[3] = {&o.pos, &o.vel, &o.acc};
  const double units[3] = {0.01, 0.01, 0.1};
  for (int k = 0; k < 3; ++k) {
    std::array<std::string, 4> paths;
    for (int i = 0; i < 3; ++i) paths[i] = rotated && i < 2 ? vo.path : at(f.vec[k][i]);
    paths[3] = f.correlation ? at(f.correlation) : vo.path;
    vector_facts(r, key + vn[k], paths, *vecs[k], units[k], units[k]);
  }
  if (o.yaw) {
    r.facts[key + ".yaw"] = Fact{at(f.yaw), o.yaw->v, {}, 0.1, true, false};
    if (o.yaw->conf) r.facts[key + ".yaw.conf95"] = Fact{at(f.yaw), *o.yaw->conf, {}, 0.1, false, false};
  }
  const char* sn[3] = {".size_x", ".size_y", ".size_z"};
  const std::optional<Measured>* sz[3] = {&vo.size_x_m, &vo.size_y_m, &vo.size_z_m};
  for (int i = 0; i < 3; ++i) {
    if (!*sz[i]) continue;
    const std::string p = at(f.size[i]);
    r.facts[key + sn[i]] = Fact{p, (*sz[i])->value, {}, 0.1, false, false};
    if ((*sz[i])->conf95)
      r.facts[key + sn[i] + ".conf95"] = Fact{p, *(*sz[i])->conf95, {}, size_conf_unit, false, false};
    if ((*sz[i])->value_out_of_range) r.facts[key + sn[i] + ".outOfRange"] = Fact{p, kNaN, "yes", 0, false, false};
  }
  const std::optional<Measured>* all[3][3] = {
      {&vo.x_m, &vo.y_m, &vo.z_m}, {&vo.vx_mps, &vo.vy_mps, &vo.vz_mps}, {&vo.ax_mps2, &vo.ay_mps2, &vo.az_mps2}};
  const char* comp[3] = {".x", ".y", ".z"};
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i)
      if (*all[k][i] && (*all[k][i])->value_out_of_range)
        r.facts[key + vn[k] + comp[i] + ".outOfRange"] = Fact{at(f.vec[k][i]), kNaN, "yes", 0, false, false};
}

// ------------------------------------- areas, further radial shapes, trailers, map positions --

namespace dt = cpm::physical::detail;

// The DEs of areas and trailers have the same unit in both versions: offsets in cm, lengths in 0.1 m.
constexpr double kOffsetUnit = de::v1::kNodeOffset.unit;
constexpr double kLengthUnit = de::v1::kSemiRangeLength.unit;
static_assert(de::v2::kCoordinate.unit == kOffsetUnit && de::v1::kRadius.unit == kLengthUnit &&
              de::v2::kStandardLength12b.unit == kLengthUnit && de::v1::kHitchPointOffset.unit == kLengthUnit &&
              de::v2::kStandardLength1B.unit == kLengthUnit &&
              de::v1::kLanePosition.unit == de::v2::kLanePosition.unit);

/// v1 OffsetPoint at `path`, its leaves used; nullopt for node-LatLon / regional (excluded by its constraint).
std::optional<Point> offset_v1(Reading& r, const std::string& path, const cpm::v1::OffsetPoint& p) {
  auto xy = dt::node_xy_cm(p.nodeOffsetPointxy);
  if (!xy) return std::nullopt;
  const std::string xp = m1(m1(path, "nodeOffsetPointxy"), dt::node_xy_name(p.nodeOffsetPointxy));
  r.use(m1(xp, "x"));
  r.use(m1(xp, "y"));
  Point out{(*xy)[0], (*xy)[1], std::nullopt};
  if (p.nodeOffsetPointZ) {
    out.z = dt::node_z_cm(*p.nodeOffsetPointZ);
    r.use(m1(m1(path, "nodeOffsetPointZ"), dt::node_z_name(*p.nodeOffsetPointZ)));
  }
  return out;
}

cpm::v1::OffsetPoint offset_point(const Point& p) {
  cpm::v1::OffsetPoint o;
  o.nodeOffsetPointxy = dt::node_xy(p.x, p.y);
  if (p.z) o.nodeOffsetPointZ = dt::node_z(*p.z);
  return o;
}

Point position_v2(Reading& r, const std::string& path, const cpm::v2::CartesianPosition3d& p) {
  r.use(m1(path, "xCoordinate"));
  r.use(m1(path, "yCoordinate"));
  if (p.zCoordinate) r.use(m1(path, "zCoordinate"));
  return Point{p.xCoordinate, p.yCoordinate, p.zCoordinate};
}

cpm::v2::CartesianPosition3d position(const Point& p) { return {p.x, p.y, p.z}; }

/// v1 carries a height for ellipses and rectangles only (semiHeight).
bool v1_has_height(const Area& a) { return a.kind == "elliptical" || a.kind == "rectangular"; }

/// An area's facts, all at the area's path. A v1 centre's z under a semiHeight moves by its rounding.
void area_facts(Reading& r, const std::string& key, const std::string& path, const Area& a, int version) {
  const std::string k = key + ".area";
  r.text(k, path, a.kind);
  auto point = [&](const std::string& pk, const Point& p, double z_unit) {
    r.num(pk + ".x", path, p.x * kOffsetUnit, kOffsetUnit);
    r.num(pk + ".y", path, p.y * kOffsetUnit, kOffsetUnit);
    if (p.z) r.num(pk + ".z", path, *p.z * kOffsetUnit, z_unit);
  };
  // v1 halves the height: its centre z moves by up to half a length unit.
  const bool halved = version == 1 && a.height;
  if (a.centre) point(k + ".centre", *a.centre, halved ? kOffsetUnit + kLengthUnit / 2 : kOffsetUnit);
  if (a.kind != "polygonal") r.num(k + ".major", path, a.major * kLengthUnit, kLengthUnit);
  if (a.kind == "elliptical" || a.kind == "rectangular") r.num(k + ".minor", path, a.minor * kLengthUnit, kLengthUnit);
  if (a.orientation) r.num(k + ".orientation", path, *a.orientation * de::v2::kAngle.unit, de::v2::kAngle.unit, true);
  if (a.height) r.num(k + ".height", path, *a.height * kLengthUnit, halved ? 2 * kLengthUnit : kLengthUnit);
  for (std::size_t i = 0; i < a.points.size(); ++i)
    point(k + ".point[" + std::to_string(i) + "]", a.points[i], kOffsetUnit);
}

/// Why the target version cannot hold the area, if it cannot.
std::optional<std::string> area_misfit(const Area& a, int to_version) {
  // v2's CartesianCoordinate keeps -32768 / 32767 for "out of range": not values, either way.
  const auto& c2 = de::v2::kCoordinate;
  auto regular = [&](const Point& p) { return c2.regular(p.x) && c2.regular(p.y) && (!p.z || c2.regular(*p.z)); };
  const std::string why = to_version == 2 ? " is beyond CPM v2's CartesianCoordinate (-327.67 .. 327.66 m)"
                                          : " is out of v2's CartesianCoordinate range (its outOfRange code)";
  if (a.centre) {
    if (!regular(*a.centre)) return "the area's centre" + why;
    if (to_version == 1 && a.height && v1_has_height(a) &&
        !de::v1::kNodeOffset.regular(a.centre->z.value_or(0) + *a.height * 5))
      return std::string("the area's centre, raised by half its height, is beyond CPM v1's Offset-B16 (+-327.68 m)");
  }
  for (const auto& p : a.points)
    if (!regular(p)) return "a polygon corner" + why;
  if (to_version == 2)  // v1's lengths reach 1000 m
    for (auto [v, what] : {std::pair{a.major, "its radius or semi-major length"},
                           std::pair{a.minor, "its semi-minor length"}, std::pair{a.height.value_or(0), "its height"}})
      if (v > de::v2::kStandardLength12b.max)
        return std::string(what) + " " + show(v * kLengthUnit) + " m is beyond v2's StandardLength12b (409.5 m)";
  return std::nullopt;
}

cpm::v1::DetectionArea area_v1(const Area& a) {
  std::optional<Point> c = a.centre;
  std::optional<std::int64_t> semi;
  if (a.height && v1_has_height(a)) {  // v1: half the height about the centre
    semi = (*a.height + 1) / 2;
    Point q = c.value_or(Point{});
    q.z = q.z.value_or(0) + *a.height * 5;
    c = q;
  }
  std::optional<cpm::v1::OffsetPoint> oc;
  if (c) oc = offset_point(*c);
  const std::int64_t orientation = a.orientation.value_or(3601);
  if (a.kind == "circular") return cpm::v1::AreaCircular{oc, a.major};
  if (a.kind == "elliptical") return cpm::v1::AreaEllipse{oc, a.minor, a.major, orientation, semi};
  if (a.kind == "rectangular") return cpm::v1::AreaRectangle{oc, a.major, a.minor, orientation, semi};
  cpm::v1::AreaPolygon p;
  for (const auto& q : a.points) p.polyPointList.push_back(offset_point(q));
  return p;
}

cpm::v2::Shape area_v2(const Area& a) {
  std::optional<cpm::v2::CartesianPosition3d> c;
  if (a.centre) c = position(*a.centre);
  if (a.kind == "circular") return cpm::v2::CircularShape{c, a.major, a.height};
  if (a.kind == "elliptical") return cpm::v2::EllipticalShape{c, a.major, a.minor, a.orientation, a.height};
  if (a.kind == "rectangular") return cpm::v2::RectangularShape{c, a.major, a.minor, a.orientation, a.height};
  cpm::v2::PolygonalShape p;
  for (const auto& q : a.points) p.polygon.push_back(position(q));
  p.height = a.height;
  return p;
}

/// A further radial shape's facts (as the first one's, under "shape[k]") and codes.
template <class D>
Radial further_radial(Reading& r, const std::string& key, const std::string& path, const D& d) {
  Sensor scratch;
  radial_area(r, key, path, d, scratch);
  return Radial{path,
                d.range,
                d.horizontalOpeningAngleStart,
                d.horizontalOpeningAngleEnd,
                d.verticalOpeningAngleStart,
                d.verticalOpeningAngleEnd};
}

/// The trailers of an originating vehicle: v1 trailerDataContainer, v2 trailerDataSet.
template <class T>
void read_trailers(Reading& r, const std::string& path, const std::vector<T>& list, int to_version, Neutral& n) {
  const int from = std::is_same_v<T, cpm::v1::TrailerData> ? 1 : 2;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const auto& t = list[k];
    const std::string tp = e1(path, k);
    const std::string key = "trailer[" + std::to_string(k) + "]";
    Trailer out;
    out.path = tp;
    out.ref_point = t.refPointId;
    out.hitch = t.hitchPointOffset;
    r.num(key + ".refPointId", m1(tp, "refPointId"), static_cast<double>(t.refPointId), 0);
    r.num(key + ".hitchPointOffset", m1(tp, "hitchPointOffset"), t.hitchPointOffset * kLengthUnit, kLengthUnit);
    auto opt = [&](const char* name, std::optional<std::int64_t> v, std::optional<std::int64_t>& to) {
      if (!v) return;
      to = *v;
      r.num(key + "." + name, m1(tp, name), *v * kLengthUnit, kLengthUnit);
    };
    opt("frontOverhang", t.frontOverhang, out.front);
    opt("rearOverhang", t.rearOverhang, out.rear);
    opt("trailerWidth", t.trailerWidth, out.width);
    // v1's hitchAngle is OPTIONAL, v2's mandatory: std::optional{} gives the optional either way.
    vehicle_angle(r, key + ".hitchAngle", m1(tp, "hitchAngle"), std::optional{t.hitchAngle}, out.angle);
    if (to_version != from) {
      if (to_version == 1 && k >= 2)
        n.left_out[tp] = "v1's trailerDataContainer holds at most 2 trailers";
      else if (to_version == 1 && out.hitch > de::v1::kHitchPointOffset.max)
        n.left_out[tp] =
            "hitchPointOffset " + show(out.hitch * kLengthUnit) + " m is beyond v1's HitchPointOffset (10 m)";
      else if (to_version == 1 && ((out.front && *out.front > de::v1::kFrontOverhang.max) ||
                                   (out.rear && *out.rear > de::v1::kRearOverhang.max)))
        n.left_out[tp] = "an overhang is beyond v1's FrontOverhang (5 m) / RearOverhang (15 m)";
      else if (to_version == 1 && !(out.front && out.rear))
        n.filled_in[tp] = "v1's frontOverhang and rearOverhang are mandatory and the trailer has none: written as 0";
    }
    if (!n.left_out.count(tp)) n.trailers.push_back(out);
  }
}

/// v1 MatchedPosition / v2 MapPosition. LongitudinalLanePositionConfidence: v1 0.01 m (101 outOfRange,
/// 102 unavailable), v2 0.1 m (1022, 1023).
template <class M>
void read_map_position(Reading& r, const std::string& key, const std::string& path, const M& m, Object& ob,
                       int to_version, Neutral& n) {
  constexpr bool v1 = std::is_same_v<M, cpm::v1::MatchedPosition>;
  MapPos out;
  r.text(key + ".mapPosition", path, "yes");
  const auto& lane = [&]() -> const auto& {
    if constexpr (v1)
      return m.laneID;
    else
      return m.laneId;
  }
  ();
  if (lane) {
    out.lane = *lane;
    r.num(key + ".mapPosition.laneId", m1(path, v1 ? "laneID" : "laneId"), static_cast<double>(*lane), 0);
  }
  if constexpr (!v1) {
    if (m.connectionId)
      r.num(key + ".mapPosition.connectionId", m1(path, "connectionId"), static_cast<double>(*m.connectionId), 0);
  }
  // v2 names 32766 outOfRange (> 3276.5 m) and 32767 unavailable; in v1 they are 3276.6 and 3276.7 m.
  if (m.longitudinalLanePosition && !v1 &&
      m.longitudinalLanePosition->longitudinalLanePositionValue == de::v2::kLanePosition.unavailable) {
    const std::string lp = m1(path, "longitudinalLanePosition");
    r.text(key + ".mapPosition.longitudinal", m1(lp, "longitudinalLanePositionValue"), "unavailable");
    r.use(m1(lp, "longitudinalLanePositionConfidence"));
  } else if (m.longitudinalLanePosition) {
    const std::string lp = m1(path, "longitudinalLanePosition");
    const auto& l = *m.longitudinalLanePosition;
    const std::string vp = m1(lp, "longitudinalLanePositionValue");
    const std::int64_t v = l.longitudinalLanePositionValue;
    out.longitudinal = v;
    if (!v1 && v == de::v2::kLanePosition.above)
      r.text(key + ".mapPosition.longitudinal", vp, "outOfRange");
    else
      r.num(key + ".mapPosition.longitudinal", vp, v * de::v1::kLanePosition.unit, de::v1::kLanePosition.unit);
    const std::int64_t c = l.longitudinalLanePositionConfidence;
    const double unit = v1 ? 0.01 : 0.1;
    const std::int64_t out_of_range = v1 ? 101 : 1022;
    const std::string cp = m1(lp, "longitudinalLanePositionConfidence");
    r.use(cp);
    if (c < out_of_range)
      out.conf = c * unit;
    else if (c == out_of_range)
      out.conf = kInf;
    if (out.conf) r.num(key + ".mapPosition.longitudinal.conf95", cp, *out.conf, unit);
  }
  if (v1 && to_version == 2 && !out.lane) {  // MapPosition: exactly one of laneId and connectionId
    n.left_out[path] = "v2's MapPosition needs a laneId (or connectionId), and this matchedPosition has no laneID";
    return;
  }
  ob.map_position = out;
}

std::int64_t lane_confidence(const std::optional<double>& conf, int version) {
  const double unit = version == 1 ? 0.01 : 0.1;
  const std::int64_t out_of_range = version == 1 ? 101 : 1022;
  if (!conf) return out_of_range + 1;
  if (std::isinf(*conf)) return out_of_range;
  const auto c = static_cast<std::int64_t>(std::ceil(*conf / unit - 1e-7));
  return std::min(c, out_of_range);
}

Reading read_v1(const cpm::v1::CPM& m, const Options& o, Neutral& n) {
  Reading r;
  auto view = cpm::view(m);
  r.use("header.protocolVersion");
  r.use("header.messageID");
  r.num("stationId", "header.stationID", m.header.stationID, 0);
  n.station_id = static_cast<std::uint32_t>(m.header.stationID);
  n.time_mod = m.cpm.generationDeltaTime;
  r.num("time.mod65536", "cpm.generationDeltaTime", static_cast<double>(n.time_mod), 0);
  if (o.timestamp_ms) {
    n.time_abs = resolve_time(n.time_mod, *o.timestamp_ms);
    r.num("time.absolute", "cpm.generationDeltaTime", static_cast<double>(*n.time_abs), 0);
  }
  const std::string P = "cpm.cpmParameters";
  const auto& p = m.cpm.cpmParameters;
  const std::string mc = m1(P, "managementContainer");
  r.use(m1(mc, "stationType"));
  if (p.managementContainer.stationType != 0) {
    n.station_type = p.managementContainer.stationType;
    r.num("stationType", m1(mc, "stationType"), static_cast<double>(*n.station_type), 0);
  }
  reference_position(r, m1(mc, "referencePosition"), view.reference_position, n);
  n.number_of_perceived_objects = p.numberOfPerceivedObjects;
  r.use(m1(P, "numberOfPerceivedObjects"));
  if (p.numberOfPerceivedObjects > 0)  // 0: none, what a message without the count says too
    r.num("numberOfPerceivedObjects", m1(P, "numberOfPerceivedObjects"),
          static_cast<double>(p.numberOfPerceivedObjects), 0);
  std::optional<double> theta;  // the vehicle frame's x axis from East, counter-clockwise
  const std::string sd = m1(P, "stationDataContainer");
  if (p.stationDataContainer) {
    if (const auto* v = std::get_if<cpm::v1::OriginatingVehicleContainer>(&*p.stationDataContainer)) {
      const std::string ov = m1(sd, "originatingVehicleContainer");
      n.vehicle = true;
      r.text("originatingVehicle", ov, "yes");
      r.use(m1(m1(ov, "heading"), "headingValue"));
      r.use(m1(m1(ov, "heading"), "headingConfidence"));
      if (view.heading_deg) {
        n.heading = value_of(*view.heading_deg);
        measured(r, "originatingVehicle.heading", m1(m1(ov, "heading"), "headingValue"),
                 m1(m1(ov, "heading"), "headingConfidence"), *view.heading_deg, 0.1, 0.1, true);
        theta = (90.0 - view.heading_deg->value) * kDeg;
      }
      const std::string sp = m1(ov, "speed");
      r.use(m1(sp, "speedValue"));
      r.use(m1(sp, "speedConfidence"));
      if (v->speed.speedValue != 16383) {
        Measured s{static_cast<double>(v->speed.speedValue) * 0.01,
                   v->speed.speedConfidence == 127   ? std::optional<double>{}
                   : v->speed.speedConfidence == 126 ? std::optional<double>{kInf}
                                                     : std::optional<double>{v->speed.speedConfidence * 0.01},
                   false};
        n.speed = value_of(s);
        measured(r, "originatingVehicle.speed", m1(sp, "speedValue"), m1(sp, "speedConfidence"), s, 0.01, 0.01);
      }
      if (v->driveDirection && *v->driveDirection == cpm::v1::DriveDirection{0}) r.use(m1(ov, "driveDirection"));
      vehicle_angle(r, "originatingVehicle.pitch", m1(ov, "pitchAngle"), v->pitchAngle, n.pitch);
      vehicle_angle(r, "originatingVehicle.roll", m1(ov, "rollAngle"), v->rollAngle, n.roll);
      if (v->trailerDataContainer)
        read_trailers(r, m1(ov, "trailerDataContainer"), *v->trailerDataContainer, o.to_version, n);
    } else if (const auto* rsu = std::get_if<cpm::v1::OriginatingRSUContainer>(&*p.stationDataContainer)) {
      const std::string rc = m1(sd, "originatingRSUContainer");
      n.rsu = true;
      r.text("originatingRsu", rc, "yes");
      if (const auto* i = std::get_if<cpm::v1::IntersectionReferenceID>(rsu)) {
        const std::string ip = m1(rc, "intersectionReferenceId");
        n.rsu_ids.intersection_id = i->id;
        r.num("originatingRsu.intersectionId", m1(ip, "id"), static_cast<double>(i->id), 0);
        if (i->region) {
          n.rsu_ids.region = *i->region;
          r.num("originatingRsu.region", m1(ip, "region"), static_cast<double>(*i->region), 0);
        }
      } else if (const auto* s = std::get_if<cpm::v1::RoadSegmentReferenceID>(rsu)) {
        const std::string sp = m1(rc, "roadSegmentReferenceId");
        n.rsu_ids.road_segment_id = s->id;
        r.num("originatingRsu.roadSegmentId", m1(sp, "id"), static_cast<double>(s->id), 0);
        if (s->region) {
          n.rsu_ids.region = *s->region;
          r.num("originatingRsu.region", m1(sp, "region"), static_cast<double>(*s->region), 0);
        }
      }
    }
  }
  std::map<std::string, int> seen;
  if (p.sensorInformationContainer) {
    const std::string sc = m1(P, "sensorInformationContainer");
    for (std::size_t i = 0; i < p.sensorInformationContainer->size(); ++i) {
      const auto& s = (*p.sensorInformationContainer)[i];
      const auto& vs = view.sensors[i];
      const std::string sp = e1(sc, i);
      std::string key = key_of("sensor", s.sensorID, seen);
      Sensor out;
      out.path = sp;
      out.id = s.sensorID;
      r.num(key + ".id", m1(sp, "sensorID"), static_cast<double>(s.sensorID), 0);
      out.type = canonical_sensor_v1(vs.type_name);
      r.text(key + ".type", m1(sp, "type"), out.type);
      const std::string da = m1(sp, "detectionArea");
      if (const auto* v = std::get_if<cpm::v1::VehicleSensor>(&s.detectionArea)) {
        const std::string vp = m1(da, "vehicleSensor");
        out.area = "vehicle";
        out.ref_point = v->refPointId.value_or(0);
        if (out.ref_point != 0) r.num(key + ".refPointId", m1(vp, "refPointId"), static_cast<double>(out.ref_point), 0);
        r.use(m1(vp, "refPointId"));
        out.mx = v->xSensorOffset * 0.01;
        out.my = v->ySensorOffset * 0.01;
        r.num(key + ".mounting.x", m1(vp, "xSensorOffset"), *out.mx, 0.01);
        r.num(key + ".mounting.y", m1(vp, "ySensorOffset"), *out.my, 0.01);
        if (v->zSensorOffset) {
          out.mz = *v->zSensorOffset * 0.01;
          r.num(key + ".mounting.z", m1(vp, "zSensorOffset"), *out.mz, 0.01);
        }
        const auto& list = v->vehicleSensorPropertyList;
        const std::string lp = m1(vp, "vehicleSensorPropertyList");
        if (!list.empty()) radial_area(r, key, e1(lp, 0), list[0], out);
        for (std::size_t k = 1; k < list.size(); ++k) {
          out.more.push_back(further_radial(r, key + ".shape[" + std::to_string(k) + "]", e1(lp, k), list[k]));
          if (o.to_version == 2 && list[k].range > de::v2::kStandardLength12b.max)
            n.left_out[e1(lp, k)] =
                "range " + show(list[k].range * 0.1) + " m is beyond v2's StandardLength12b (409.5 m)";
        }
      } else if (const auto* a = std::get_if<cpm::v1::AreaRadial>(&s.detectionArea)) {
        const std::string ap = m1(da, "stationarySensorRadial");
        out.area = "stationary";
        radial_area(r, key, ap, *a, out);
        if (a->sensorPositionOffset) {  // East/North of the reference position, as v2's shapeReferencePoint
          if (auto q = offset_v1(r, m1(ap, "sensorPositionOffset"), *a->sensorPositionOffset)) {
            out.mx = q->x * 0.01;
            out.my = q->y * 0.01;
            if (q->x != 0) r.num(key + ".mounting.x", m1(ap, "sensorPositionOffset"), *out.mx, 0.01);
            if (q->y != 0) r.num(key + ".mounting.y", m1(ap, "sensorPositionOffset"), *out.my, 0.01);
            if (q->z && !a->sensorHeight) {
              out.mz = *q->z * 0.01;
              r.num(key + ".mounting.z", m1(ap, "sensorPositionOffset"), *out.mz, 0.01);
            } else if (q->z && *q->z != *a->sensorHeight) {
              r.text(key + ".sensorPositionOffset.z", m1(ap, "sensorPositionOffset"),
                     show(*q->z * 0.01) + " m beside sensorHeight");
            }
          }
        }
        if (a->sensorHeight) {
          out.mz = *a->sensorHeight * 0.01;
          r.num(key + ".mounting.z", m1(ap, "sensorHeight"), *out.mz, 0.01);
        }
      } else if (s.detectionArea.index() >= 2 && s.detectionArea.index() <= 5) {
        // Polygon, circle, ellipse, rectangle: offsets East/North of the reference position.
        Area a;
        std::string ap;
        bool readable = true;
        auto centre = [&](const std::optional<cpm::v1::OffsetPoint>& c) {
          if (!c) return;
          a.centre = offset_v1(r, m1(ap, "nodeCenterPoint"), *c);
          readable = readable && a.centre.has_value();
        };
        auto semi_height = [&](const auto& area) {
          a.orientation = area.semiMajorRangeOrientation == 3601
                              ? std::nullopt
                              : std::optional<std::int64_t>{area.semiMajorRangeOrientation};
          r.use(m1(ap, "semiMajorRangeOrientation"));
          r.use(m1(ap, "semiMajorRangeLength"));
          r.use(m1(ap, "semiMinorRangeLength"));
          a.major = area.semiMajorRangeLength;
          a.minor = area.semiMinorRangeLength;
          if (area.semiHeight) {  // in v2's terms: from the base, twice as high
            r.use(m1(ap, "semiHeight"));
            a.height = *area.semiHeight * 2;
            Point c = a.centre.value_or(Point{});
            c.z = c.z.value_or(0) - *area.semiHeight * 10;
            a.centre = c;
          }
        };
        if (const auto* c = std::get_if<cpm::v1::AreaCircular>(&s.detectionArea)) {
          ap = m1(da, "stationarySensorCircular");
          a.kind = "circular";
          centre(c->nodeCenterPoint);
          a.major = c->radius;
          r.use(m1(ap, "radius"));
        } else if (const auto* e = std::get_if<cpm::v1::AreaEllipse>(&s.detectionArea)) {
          ap = m1(da, "stationarySensorEllipse");
          a.kind = "elliptical";
          centre(e->nodeCenterPoint);
          semi_height(*e);
        } else if (const auto* q = std::get_if<cpm::v1::AreaRectangle>(&s.detectionArea)) {
          ap = m1(da, "stationarySensorRectangle");
          a.kind = "rectangular";
          centre(q->nodeCenterPoint);
          semi_height(*q);
        } else if (const auto* g = std::get_if<cpm::v1::AreaPolygon>(&s.detectionArea)) {
          ap = m1(da, "stationarySensorPolygon");
          a.kind = "polygonal";
          for (std::size_t k = 0; k < g->polyPointList.size(); ++k) {
            auto q = offset_v1(r, e1(m1(ap, "polyPointList"), k), g->polyPointList[k]);
            if (q) a.points.push_back(*q);
            readable = readable && q.has_value();
          }
        }
        out.area = a.kind;
        if (readable) {
          out.shape = a;
          area_facts(r, key, ap, a, 1);
          if (o.to_version == 2)
            if (auto why = area_misfit(a, 2)) n.left_out[sp] = *why;
        }
      }
      if (s.freeSpaceConfidence) {
        r.use(m1(sp, "freeSpaceConfidence"));
        out.region_confidence = vs.region_confidence ? *vs.region_confidence : kNaN;
        if (vs.region_confidence)
          r.num(key + ".regionConfidence", m1(sp, "freeSpaceConfidence"), *vs.region_confidence, 0.01);
        else if (*s.freeSpaceConfidence == 101)
          r.text(key + ".regionConfidence", m1(sp, "freeSpaceConfidence"), "unavailable");
      }
      n.sensors.push_back(out);
    }
  }
  if (p.perceivedObjectContainer) {
    n.object_container = true;
    n.objects_readable = !n.vehicle || theta.has_value();
    for (std::size_t i = 0; i < p.perceivedObjectContainer->size(); ++i) {
      const auto& po = (*p.perceivedObjectContainer)[i];
      const auto& vo = view.objects[i];
      const std::string op = vo.path;
      std::string key = key_of("object", po.objectID, seen);
      Object ob;
      r.num(key + ".id", m1(op, "objectID"), static_cast<double>(po.objectID), 0);
      r.use(m1(op, "timeOfMeasurement"));
      if (po.objectAge) r.use(m1(op, "objectAge"));
      if (po.objectConfidence) r.use(m1(op, "objectConfidence"));
      if (po.sensorIDList)
        for (std::size_t k = 0; k < po.sensorIDList->size(); ++k) r.use(e1(m1(op, "sensorIDList"), k));
      object_common(r, key, vo, ob, theta, 0.01);
      if (!n.objects_readable) {
        // A v1 vehicle without a heading: the objects' frame cannot be rotated; they are not translated.
        n.left_out[op] = "the object is in the frame of a vehicle whose heading is unavailable";
        n.objects.push_back(ob);
        continue;
      }
      auto leaf = [&](const char* field, const char* a, const char* b) {
        r.use(m1(m1(op, field), a));
        r.use(m1(m1(op, field), b));
      };
      leaf("xDistance", "value", "confidence");
      leaf("yDistance", "value", "confidence");
      if (po.zDistance) leaf("zDistance", "value", "confidence");
      leaf("xSpeed", "value", "confidence");
      leaf("ySpeed", "value", "confidence");
      if (po.zSpeed) leaf("zSpeed", "value", "confidence");
      if (po.xAcceleration)
        leaf("xAcceleration", "longitudinalAccelerationValue", "longitudinalAccelerationConfidence");
      if (po.yAcceleration) leaf("yAcceleration", "lateralAccelerationValue", "lateralAccelerationConfidence");
      if (po.zAcceleration) leaf("zAcceleration", "verticalAccelerationValue", "verticalAccelerationConfidence");
      if (po.yawAngle) leaf("yawAngle", "value", "confidence");
      if (po.planarObjectDimension1) leaf("planarObjectDimension1", "value", "confidence");
      if (po.planarObjectDimension2) leaf("planarObjectDimension2", "value", "confidence");
      if (po.verticalObjectDimension) leaf("verticalObjectDimension", "value", "confidence");
      if (po.objectRefPoint && *po.objectRefPoint == 0) r.use(m1(op, "objectRefPoint"));
      // A rotated vector whose one half-width is unknown: the known one has no East/North counterpart.
      if (theta) {
        const std::optional<Measured>* pairs[3][2] = {
            {&vo.x_m, &vo.y_m}, {&vo.vx_mps, &vo.vy_mps}, {&vo.ax_mps2, &vo.ay_mps2}};
        const char* names[3] = {".position", ".velocity", ".acceleration"};
        for (int k = 0; k < 3; ++k) {
          const auto& a = *pairs[k][0];
          const auto& b = *pairs[k][1];
          if (a && b && (a->conf95.has_value() != b->conf95.has_value()))
            r.text(key + names[k] + ".conf95@vehicleFrame", op, "one half-width only");
          if (a.has_value() != b.has_value()) r.text(key + names[k] + "@vehicleFrame", op, "one component only");
        }
      }
      object_vector_facts(r, key, ob, vo, 0.01, kV1Fields, theta.has_value());
      if (po.classification) {
        const std::string cp = m1(op, "classification");
        for (std::size_t k = 0; k < po.classification->size(); ++k) {
          const auto& c = (*po.classification)[k];
          const std::string ck = e1(cp, k);
          r.use(m1(ck, "confidence"));
          std::visit(
              [&](const auto& sub) {
                using S = std::decay_t<decltype(sub)>;
                const char* alt = std::is_same_v<S, cpm::v1::VehicleSubclass>  ? "vehicle"
                                  : std::is_same_v<S, cpm::v1::PersonSubclass> ? "person"
                                  : std::is_same_v<S, cpm::v1::AnimalSubclass> ? "animal"
                                                                               : "other";
                const std::string sp = m1(m1(ck, "class"), alt);
                r.use(m1(sp, "type"));
                // The subclass's own confidence (v1 only) says nothing more when 0 or the class's.
                if (!sub.confidence || *sub.confidence == 0 || *sub.confidence == c.confidence)
                  r.use(m1(sp, "confidence"));
              },
              c.class_);
          const auto& vc = vo.classes[k];
          Class cl{canonical_class_v1(vc.name), vc.confidence, std::nullopt};
          ob.classes.push_back(cl);
          r.facts[key + ".class." + cl.canonical] = Fact{ck, vc.confidence.value_or(-1), {}, 0.01, false, false};
        }
      }
      if (po.matchedPosition)
        read_map_position(r, key, m1(op, "matchedPosition"), *po.matchedPosition, ob, o.to_version, n);
      n.objects.push_back(ob);
    }
  }
  return r;
}

// -------------------------------------------------------- v2 reader --

/// MatrixIncludedComponents names (CDD 2.1.1), by bit.
constexpr const char* kComponents[] = {"xCoordinate", "yCoordinate",   "zCoordinate",     "xVelocity",     "yVelocity",
                                       "zVelocity",   "xAcceleration", "yAcceleration",   "zAcceleration", "zAngle",
                                       "yAngle",      "xAngle",        "zAngularVelocity"};

Reading read_v2(const cpm::v2::CollectivePerceptionMessage& m, const Options& o, Neutral& n) {
  Reading r;
  auto view = cpm::view(m);
  r.use("header.protocolVersion");
  r.use("header.messageId");
  r.num("stationId", "header.stationId", m.header.stationId, 0);
  n.station_id = static_cast<std::uint32_t>(m.header.stationId);
  const std::string mc = "payload.managementContainer";
  const auto& mgmt = m.payload.managementContainer;
  n.time_abs = mgmt.referenceTime;
  n.time_mod = mgmt.referenceTime % 65536;
  r.num("time.mod65536", m1(mc, "referenceTime"), static_cast<double>(n.time_mod), 0);
  r.num("time.absolute", m1(mc, "referenceTime"), static_cast<double>(*n.time_abs), 0);
  reference_position(r, m1(mc, "referencePosition"), view.reference_position, n);
  if (view.reference_position.altitude_m && view.reference_position.altitude_m->value_out_of_range)
    r.text("altitude.outOfRange", m1(m1(m1(mc, "referencePosition"), "altitude"), "altitudeValue"), "yes");
  std::optional<double> rsu_type;
  std::map<std::string, int> seen;
  std::size_t sensor_index = 0;  // in the view's order: every sensor information container in turn
  for (std::size_t k = 0; k < m.payload.cpmContainers.size(); ++k) {
    const std::string cp = e1("payload.cpmContainers", k);
    r.use(m1(cp, "containerId"));
    const std::string dp = m1(cp, "containerData");
    const auto& d = m.payload.cpmContainers[k].containerData;
    if (const auto* ovc = std::get_if<cpm::v2::OriginatingVehicleContainer>(&d)) {
      n.vehicle = true;
      vehicle_angle(r, "originatingVehicle.pitch", m1(dp, "pitchAngle"), ovc->pitchAngle, n.pitch);
      vehicle_angle(r, "originatingVehicle.roll", m1(dp, "rollAngle"), ovc->rollAngle, n.roll);
      if (ovc->trailerDataSet) read_trailers(r, m1(dp, "trailerDataSet"), *ovc->trailerDataSet, o.to_version, n);
      r.text("originatingVehicle", dp, "yes");
      r.use(m1(m1(dp, "orientationAngle"), "value"));
      r.use(m1(m1(dp, "orientationAngle"), "confidence"));
      if (view.heading_deg) {
        n.heading = value_of(*view.heading_deg);
        measured(r, "originatingVehicle.heading", m1(m1(dp, "orientationAngle"), "value"),
                 m1(m1(dp, "orientationAngle"), "confidence"), *view.heading_deg, 0.1, 0.1, true);
      }
    } else if (const auto* rc = std::get_if<cpm::v2::OriginatingRsuContainer>(&d)) {
      // A repeated RSU container (a violation) is v2's own: its ids go under a key of their own.
      const std::string rk = n.rsu ? "originatingRsu#" + std::to_string(k) : "originatingRsu";
      physical::OriginatingRsu ids;
      if (!n.rsu) n.rsu_first = !n.vehicle;
      const bool first = !n.rsu;
      n.rsu = true;
      rsu_type = 15;
      r.text(rk, dp, "yes");
      if (rc->mapReference) {
        const std::string mp = m1(dp, "mapReference");
        std::visit(
            [&](const auto& ref) {
              using R = std::decay_t<decltype(ref)>;
              if constexpr (std::is_same_v<R, cpm::v2::IntersectionReferenceId>) {
                ids.intersection_id = ref.id;
                r.num(rk + ".intersectionId", m1(m1(mp, "intersection"), "id"), static_cast<double>(ref.id), 0);
                if (ref.region) {
                  ids.region = *ref.region;
                  r.num(rk + ".region", m1(m1(mp, "intersection"), "region"), static_cast<double>(*ref.region), 0);
                }
              } else if constexpr (std::is_same_v<R, cpm::v2::RoadSegmentReferenceId>) {
                ids.road_segment_id = ref.id;
                r.num(rk + ".roadSegmentId", m1(m1(mp, "roadsegment"), "id"), static_cast<double>(ref.id), 0);
                if (ref.region) {
                  ids.region = *ref.region;
                  r.num(rk + ".region", m1(m1(mp, "roadsegment"), "region"), static_cast<double>(*ref.region), 0);
                }
              }
            },
            *rc->mapReference);
      }
      if (first) n.rsu_ids = ids;
    } else if (const auto* si = std::get_if<cpm::v2::SensorInformationContainer>(&d)) {
      for (std::size_t i = 0; i < si->size(); ++i) {
        const auto& s = (*si)[i];
        const std::string sp = e1(dp, i);
        const PerceptionView::Sensor* vs = sensor_index < view.sensors.size() ? &view.sensors[sensor_index] : nullptr;
        ++sensor_index;
        std::string key = key_of("sensor", s.sensorId, seen);
        Sensor out;
        out.path = sp;
        out.id = s.sensorId;
        r.num(key + ".id", m1(sp, "sensorId"), static_cast<double>(s.sensorId), 0);
        out.type = vs ? vs->type_name : std::to_string(s.sensorType);
        r.text(key + ".type", m1(sp, "sensorType"), out.type);
        r.use(m1(sp, "shadowingApplies"));
        out.shadowing_applies = s.shadowingApplies;
        if (!s.shadowingApplies) r.text(key + ".shadowingApplies", m1(sp, "shadowingApplies"), "false");
        if (s.perceptionRegionShape) {
          const std::string shp = m1(sp, "perceptionRegionShape");
          if (const auto* rs = std::get_if<cpm::v2::RadialShapes>(&*s.perceptionRegionShape)) {
            const std::string rp = m1(shp, "radialShapes");
            out.area = "vehicle";
            out.ref_point = rs->refPointId;
            if (out.ref_point != 0)
              r.num(key + ".refPointId", m1(rp, "refPointId"), static_cast<double>(out.ref_point), 0);
            r.use(m1(rp, "refPointId"));
            out.mx = rs->xCoordinate * 0.01;
            out.my = rs->yCoordinate * 0.01;
            r.num(key + ".mounting.x", m1(rp, "xCoordinate"), *out.mx, 0.01);
            r.num(key + ".mounting.y", m1(rp, "yCoordinate"), *out.my, 0.01);
            if (rs->zCoordinate) {
              out.mz = *rs->zCoordinate * 0.01;
              r.num(key + ".mounting.z", m1(rp, "zCoordinate"), *out.mz, 0.01);
            }
            const auto& list = rs->radialShapesList;
            const std::string lp = m1(rp, "radialShapesList");
            if (!list.empty()) radial_area(r, key, e1(lp, 0), list[0], out);
            for (std::size_t k = 1; k < list.size(); ++k) {
              out.more.push_back(further_radial(r, key + ".shape[" + std::to_string(k) + "]", e1(lp, k), list[k]));
              if (o.to_version == 1 && k >= 10)
                n.left_out[e1(lp, k)] = "v1's vehicleSensorPropertyList holds at most 10";
            }
          } else if (const auto* rd = std::get_if<cpm::v2::RadialShape>(&*s.perceptionRegionShape)) {
            const std::string rp = m1(shp, "radial");
            out.area = "stationary";
            if (rd->shapeReferencePoint) {
              const std::string qp = m1(rp, "shapeReferencePoint");
              out.mx = rd->shapeReferencePoint->xCoordinate * 0.01;
              out.my = rd->shapeReferencePoint->yCoordinate * 0.01;
              // 0: the reference position itself, what a v1 stationary sensor (height only) says.
              r.use(m1(qp, "xCoordinate"));
              r.use(m1(qp, "yCoordinate"));
              if (*out.mx != 0) r.num(key + ".mounting.x", m1(qp, "xCoordinate"), *out.mx, 0.01);
              if (*out.my != 0) r.num(key + ".mounting.y", m1(qp, "yCoordinate"), *out.my, 0.01);
              if (rd->shapeReferencePoint->zCoordinate) {
                out.mz = *rd->shapeReferencePoint->zCoordinate * 0.01;
                r.num(key + ".mounting.z", m1(qp, "zCoordinate"), *out.mz, 0.01);
              }
            }
            radial_area(r, key, rp, *rd, out);
          } else if (s.perceptionRegionShape->index() <= 3) {
            // Rectangle, circle, polygon, ellipse: relative to the reference position.
            Area a;
            std::string ap;
            auto centre = [&](const std::optional<cpm::v2::CartesianPosition3d>& c, const char* name) {
              if (c) a.centre = position_v2(r, m1(ap, name), *c);
            };
            auto height = [&](const std::optional<std::int64_t>& h) {
              if (h) a.height = *h, r.use(m1(ap, "height"));
            };
            // Ellipse and rectangle: two lengths, an orientation, a height.
            auto lengths = [&](const char* major, std::int64_t x, const char* minor, std::int64_t y,
                               const std::optional<std::int64_t>& w, const std::optional<std::int64_t>& h) {
              a.major = x, a.minor = y;
              r.use(m1(ap, major));
              r.use(m1(ap, minor));
              if (w) r.use(m1(ap, "orientation"));
              if (w && *w != 3601) a.orientation = *w;
              height(h);
            };
            if (const auto* c = std::get_if<cpm::v2::CircularShape>(&*s.perceptionRegionShape)) {
              ap = m1(shp, "circular");
              a.kind = "circular";
              centre(c->shapeReferencePoint, "shapeReferencePoint");
              a.major = c->radius;
              r.use(m1(ap, "radius"));
              height(c->height);
            } else if (const auto* e = std::get_if<cpm::v2::EllipticalShape>(&*s.perceptionRegionShape)) {
              ap = m1(shp, "elliptical");
              a.kind = "elliptical";
              centre(e->shapeReferencePoint, "shapeReferencePoint");
              lengths("semiMajorAxisLength", e->semiMajorAxisLength, "semiMinorAxisLength", e->semiMinorAxisLength,
                      e->orientation, e->height);
            } else if (const auto* q = std::get_if<cpm::v2::RectangularShape>(&*s.perceptionRegionShape)) {
              ap = m1(shp, "rectangular");
              a.kind = "rectangular";
              centre(q->centerPoint, "centerPoint");
              lengths("semiLength", q->semiLength, "semiBreadth", q->semiBreadth, q->orientation, q->height);
            } else if (const auto* g = std::get_if<cpm::v2::PolygonalShape>(&*s.perceptionRegionShape)) {
              ap = m1(shp, "polygonal");
              a.kind = "polygonal";
              std::optional<Point> ref;
              if (g->shapeReferencePoint) ref = position_v2(r, m1(ap, "shapeReferencePoint"), *g->shapeReferencePoint);
              for (std::size_t k = 0; k < g->polygon.size(); ++k) {
                Point q = position_v2(r, e1(m1(ap, "polygon"), k), g->polygon[k]);
                if (ref) {  // the corners as offsets from the reference position
                  q.x += ref->x, q.y += ref->y;
                  if (q.z || ref->z) q.z = q.z.value_or(0) + ref->z.value_or(0);
                }
                a.points.push_back(q);
              }
              height(g->height);
            }
            out.area = a.kind;
            out.shape = a;
            area_facts(r, key, ap, a, 2);
            if (o.to_version == 1)
              if (auto why = area_misfit(a, 1)) n.left_out[sp] = *why;
          }
        }
        if (s.perceptionRegionConfidence) {
          r.use(m1(sp, "perceptionRegionConfidence"));
          auto c = *s.perceptionRegionConfidence;
          if (c >= 1 && c <= 100) {
            out.region_confidence = c / 100.0;
            r.num(key + ".regionConfidence", m1(sp, "perceptionRegionConfidence"), *out.region_confidence, 0.01);
          } else if (c == 101) {
            out.region_confidence = kNaN;
            r.text(key + ".regionConfidence", m1(sp, "perceptionRegionConfidence"), "unavailable");
          }
        }
        n.sensors.push_back(out);
      }
    } else if (const auto* poc = std::get_if<cpm::v2::PerceivedObjectContainer>(&d)) {
      n.object_container = true;
      n.number_of_perceived_objects = poc->numberOfPerceivedObjects;
      r.use(m1(dp, "numberOfPerceivedObjects"));
      if (poc->numberOfPerceivedObjects > 0)
        r.num("numberOfPerceivedObjects", m1(dp, "numberOfPerceivedObjects"),
              static_cast<double>(poc->numberOfPerceivedObjects), 0);
      for (std::size_t i = 0; i < poc->perceivedObjects.size(); ++i) {
        const auto& po = poc->perceivedObjects[i];
        const std::string op = path_element(m1(dp, "perceivedObjects"), i);
        auto vo_it = std::find_if(view.objects.begin(), view.objects.end(),
                                  [&](const PerceptionView::Object& x) { return x.path == op; });
        if (vo_it == view.objects.end()) continue;  // the view lists every object; never taken
        const auto& vo = *vo_it;
        std::string key = key_of("object", po.objectId, seen);
        Object ob;
        if (po.objectId) r.num(key + ".id", m1(op, "objectId"), static_cast<double>(*po.objectId), 0);
        r.use(m1(op, "measurementDeltaTime"));
        if (po.objectAge) r.use(m1(op, "objectAge"));
        if (po.objectPerceptionQuality) r.use(m1(op, "objectPerceptionQuality"));
        if (po.sensorIdList)
          for (std::size_t k = 0; k < po.sensorIdList->size(); ++k) r.use(e1(m1(op, "sensorIdList"), k));
        object_common(r, key, vo, ob, std::nullopt, 1.0 / 15.0);
        auto pair = [&](const std::string& base, const char* a, const char* b) {
          r.use(m1(base, a));
          r.use(m1(base, b));
        };
        const std::string pos = m1(op, "position");
        pair(m1(pos, "xCoordinate"), "value", "confidence");
        pair(m1(pos, "yCoordinate"), "value", "confidence");
        if (po.position.zCoordinate) pair(m1(pos, "zCoordinate"), "value", "confidence");
        bool polar = false;
        if (po.velocity) {
          const std::string vp = m1(op, "velocity");
          if (const auto* c = std::get_if<cpm::v2::VelocityCartesian>(&*po.velocity)) {
            const std::string cp2 = m1(vp, "cartesianVelocity");
            pair(m1(cp2, "xVelocity"), "value", "confidence");
            pair(m1(cp2, "yVelocity"), "value", "confidence");
            if (c->zVelocity) pair(m1(cp2, "zVelocity"), "value", "confidence");
          } else if (const auto* pv = std::get_if<cpm::v2::VelocityPolarWithZ>(&*po.velocity)) {
            polar = true;
            const std::string pp = m1(vp, "polarVelocity");
            pair(m1(pp, "velocityMagnitude"), "speedValue", "speedConfidence");
            pair(m1(pp, "velocityDirection"), "value", "confidence");
            if (pv->zVelocity) pair(m1(pp, "zVelocity"), "value", "confidence");
          }
        }
        bool polar_acc = false;
        if (po.acceleration) {
          const std::string ap = m1(op, "acceleration");
          if (const auto* c = std::get_if<cpm::v2::AccelerationCartesian>(&*po.acceleration)) {
            const std::string cp2 = m1(ap, "cartesianAcceleration");
            pair(m1(cp2, "xAcceleration"), "value", "confidence");
            pair(m1(cp2, "yAcceleration"), "value", "confidence");
            if (c->zAcceleration) pair(m1(cp2, "zAcceleration"), "value", "confidence");
          } else if (const auto* pa = std::get_if<cpm::v2::AccelerationPolarWithZ>(&*po.acceleration)) {
            polar_acc = true;
            const std::string pp = m1(ap, "polarAcceleration");
            pair(m1(pp, "accelerationMagnitude"), "accelerationMagnitudeValue", "accelerationConfidence");
            pair(m1(pp, "accelerationDirection"), "value", "confidence");
            if (pa->zAcceleration) pair(m1(pp, "zAcceleration"), "value", "confidence");
          }
        }
        if (po.angles) pair(m1(m1(op, "angles"), "zAngle"), "value", "confidence");
        if (po.zAngularVelocity) pair(m1(op, "zAngularVelocity"), "value", "confidence");
        if (po.objectDimensionX) pair(m1(op, "objectDimensionX"), "value", "confidence");
        if (po.objectDimensionY) pair(m1(op, "objectDimensionY"), "value", "confidence");
        if (po.objectDimensionZ) pair(m1(op, "objectDimensionZ"), "value", "confidence");
        // Correlations: x-y of a Cartesian vector is kept (v1's rotation needs it); every other cell is v2's own.
        if (po.lowerTriangularCorrelationMatrices) {
          const std::string lp = m1(op, "lowerTriangularCorrelationMatrices");
          for (std::size_t mi = 0; mi < po.lowerTriangularCorrelationMatrices->size(); ++mi) {
            const auto& mat = (*po.lowerTriangularCorrelationMatrices)[mi];
            const std::string mp = e1(lp, mi);
            r.use(m1(mp, "componentsIncludedIntheMatrix"));
            std::vector<int> comps;
            for (std::size_t b = 0; b < mat.componentsIncludedIntheMatrix.size && b < 13; ++b)
              if (mat.componentsIncludedIntheMatrix.bit(b)) comps.push_back(static_cast<int>(b));
            for (std::size_t j = 0; j < mat.matrix.size(); ++j)
              for (std::size_t q = 0; q < mat.matrix[j].size(); ++q) {
                const std::string cell = e1(e1(m1(mp, "matrix"), j), q);
                r.use(cell);
                if (j >= comps.size() || j + 1 + q >= comps.size()) continue;
                int a = comps[j], b = comps[j + 1 + q];
                double rho = cf::correlation_value(static_cast<int>(mat.matrix[j][q]));
                if (std::isnan(rho)) continue;
                bool xy = (a == 0 && b == 1) || (a == 3 && b == 4 && !polar) || (a == 6 && b == 7 && !polar_acc);
                if (xy) {
                  Vec& v = a == 0 ? ob.pos : a == 3 ? ob.vel : ob.acc;
                  v.rho_xy = rho;
                } else if (rho != 0) {
                  r.facts[key + ".correlation." + kComponents[a] + "." + kComponents[b]] =
                      Fact{cell, rho, {}, 0.01, false, false};
                }
              }
          }
        }
        object_vector_facts(r, key, ob, vo, 0.1, kV2Fields, false);
        if (ob.yaw_rate) {
          r.facts[key + ".yawRate"] = Fact{m1(op, "zAngularVelocity"), ob.yaw_rate->v, {}, 1, false, false};
          if (ob.yaw_rate->conf)
            r.facts[key + ".yawRate.conf95"] =
                Fact{m1(op, "zAngularVelocity"), *ob.yaw_rate->conf, {}, 0, false, false};
        }
        if (po.classification) {
          const std::string cp2 = m1(op, "classification");
          for (std::size_t k = 0; k < po.classification->size(); ++k) {
            const auto& c = (*po.classification)[k];
            const std::string ck = e1(cp2, k);
            r.use(m1(ck, "confidence"));
            const std::string oc = m1(ck, "objectClass");
            switch (c.objectClass.index()) {
              case 0: r.use(m1(oc, "vehicleSubClass")); break;
              case 1: {
                const char* alts[] = {"pedestrian", "bicyclistAndLightVruVehicle", "motorcyclist", "animal"};
                auto vi = std::get<1>(c.objectClass).index();
                if (vi < 4) r.use(m1(m1(oc, "vruSubClass"), alts[vi]));
                break;
              }
              case 2: r.use(m1(m1(oc, "groupSubClass"), "clusterCardinalitySize")); break;
              case 3: r.use(m1(oc, "otherSubClass")); break;
              default: break;
            }
            const auto& vc = vo.classes[k];
            Class cl{vc.name, vc.confidence, std::nullopt};
            if (const auto* g = std::get_if<cpm::v2::VruClusterInformation>(&c.objectClass)) {
              cl.group_size = g->clusterCardinalitySize;
              r.facts[key + ".class.group.size"] = Fact{m1(m1(oc, "groupSubClass"), "clusterCardinalitySize"),
                                                        static_cast<double>(g->clusterCardinalitySize),
                                                        {},
                                                        0,
                                                        false,
                                                        false};
            }
            ob.classes.push_back(cl);
            r.facts[key + ".class." + cl.canonical] = Fact{ck, vc.confidence.value_or(-1), {}, 0.01, false, false};
          }
        }
        if (po.mapPosition) read_map_position(r, key, m1(op, "mapPosition"), *po.mapPosition, ob, o.to_version, n);
        n.objects.push_back(ob);
      }
    }
  }
  if (rsu_type)
    n.station_type = 15;
  else if (o.gn_station_type)
    n.station_type = *o.gn_station_type;
  if (n.station_type && *n.station_type != 0)
    r.facts["stationType"] = Fact{"", static_cast<double>(*n.station_type), {}, 0, false, false};
  return r;
}

// --------------------------------------------------------- writer --

template <class P>
std::optional<P> vec_to(const Vec& v) {
  if (!v.x || !v.y) return std::nullopt;
  P p;
  double* comp[3];
  if constexpr (std::is_same_v<P, physical::Position>) {
    comp[0] = &p.x_m, comp[1] = &p.y_m;
  } else if constexpr (std::is_same_v<P, physical::Velocity>) {
    comp[0] = &p.x_mps, comp[1] = &p.y_mps;
  } else {
    comp[0] = &p.x_mps2, comp[1] = &p.y_mps2;
  }
  *comp[0] = v.x->v;
  *comp[1] = v.y->v;
  std::optional<double> z;
  if (v.z) z = v.z->v;
  std::vector<physical::Sigma> s{sigma_of(v.x->conf), sigma_of(v.y->conf)};
  if (v.z) s.push_back(sigma_of(v.z->conf));
  std::vector<double> cov;
  if (v.rho_xy != 0 && s[0] && s[1] && *s[0] < 1e9 && *s[1] < 1e9 && (!v.z || s[2])) {
    std::size_t nn = v.z ? 3 : 2;
    cov.assign(nn * nn, 0.0);
    for (std::size_t i = 0; i < nn; ++i) cov[i * nn + i] = *s[i] * *s[i];
    cov[1] = cov[nn] = v.rho_xy * *s[0] * *s[1];
    s.clear();
  }
  if constexpr (std::is_same_v<P, physical::Position>) {
    p.z_m = z, p.sigma_m = s, p.covariance_m2 = cov;
  } else if constexpr (std::is_same_v<P, physical::Velocity>) {
    p.z_mps = z, p.sigma_mps = s, p.covariance_m2ps2 = cov;
  } else {
    p.z_mps2 = z, p.sigma_mps2 = s, p.covariance_m2ps4 = cov;
  }
  return p;
}

/// Rotates East/North back into a v1 vehicle's frame.
Vec unrotate(const Vec& v, double theta) { return rotate(v, -theta); }

template <class O>
bool fill_object(const Object& in, O& out, int version, std::optional<double> theta) {
  if (!in.id) return false;  // v1 objectID is mandatory: the object has no counterpart
  out.id = *in.id;
  out.measurement_time_offset_s = in.time_offset_s;
  out.age_s = in.age_s;
  Vec pos = in.pos, vel = in.vel, acc = in.acc;
  std::optional<Value> yaw = in.yaw;
  if (theta) {
    pos = unrotate(pos, *theta);
    vel = unrotate(vel, *theta);
    acc = unrotate(acc, *theta);
    if (yaw) yaw->v = std::fmod(yaw->v - *theta / kDeg + 720.0, 360.0);
    // v1 has no correlation: what remains in the vehicle frame is dropped (and reported by the comparison).
    pos.rho_xy = vel.rho_xy = acc.rho_xy = 0;
  }
  auto p = vec_to<physical::Position>(pos);
  if (!p) return false;
  out.position = *p;
  out.velocity = vec_to<physical::Velocity>(vel);
  out.acceleration = vec_to<physical::Acceleration>(acc);
  if (yaw) {
    out.yaw_deg = yaw->v;
    out.yaw_sigma_deg = sigma_of(yaw->conf);
  }
  std::optional<double>* sz[3] = {&out.size_x_m, &out.size_y_m, &out.size_z_m};
  physical::Sigma* ss[3] = {&out.size_x_sigma_m, &out.size_y_sigma_m, &out.size_z_sigma_m};
  for (int i = 0; i < 3; ++i)
    if (in.size[i]) *sz[i] = in.size[i]->v, *ss[i] = sigma_of(in.size[i]->conf);
  for (const auto& c : in.classes) {
    physical::Class pc;
    if (version == 1) {
      auto n1 = v1_class(c.canonical);
      if (!n1) continue;
      pc.name = *n1;
    } else {
      if (c.canonical.rfind("v1:", 0) == 0) continue;
      pc.name = c.canonical;
      pc.group_size = c.group_size;
    }
    pc.confidence = c.confidence;
    if (out.classes.size() < 8) out.classes.push_back(pc);
  }
  out.quality = in.quality;
  out.sensor_ids = in.sensor_ids;
  return true;
}

template <class S>
void fill_sensor(const Sensor& in, S& out, int version, bool vehicle) {
  out.id = in.id;
  std::string name = in.type;
  if (version == 1) {
    name.clear();
    for (auto& p : kSensorTypes)
      if (in.type == p.v2) name = p.v1;
    if (in.type.rfind("v1:", 0) == 0) name = in.type.substr(3);
  } else if (in.type.rfind("v1:", 0) == 0) {
    name.clear();
  }
  auto code = name.empty() ? std::nullopt : physical::sensor_type(name, version);
  out.type = code.value_or(0);  // undefined; the type is then reported as changed
  bool area_fits = (in.area == "vehicle") == vehicle && !in.area.empty();
  if (area_fits && in.range_m && in.horizontal) {
    out.range_m = in.range_m;
    out.horizontal_opening_angle_deg = in.horizontal;
    out.vertical_opening_angle_deg = in.vertical;
    if (in.mx || in.my || in.mz) out.mounting_m = physical::Mounting{in.mx.value_or(0), in.my.value_or(0), in.mz};
  } else if (in.shape && version == 1) {
    // v1's detection area is mandatory: a placeholder radial area, replaced by the shape after the build.
    out.range_m = 0;
    out.horizontal_opening_angle_deg = {{0, 0}};
  }
  out.region_confidence = in.region_confidence;
}

struct Built {
  std::optional<Message> message;
  std::optional<physical::Error> error;
};

/// The target from the Neutral; `skip` lists source paths to leave out (values that did not fit).
template <class C>
Built build(const Neutral& n, int version, const std::set<std::string>& skip_objects,
            const std::set<std::string>& skip_sensors, std::vector<std::string>& object_paths,
            std::vector<std::string>& sensor_paths) {
  C c;
  c.station_id = n.station_id;
  c.timestamp_ms = n.time_abs.value_or(n.time_mod);
  c.reference_position = n.reference_position;
  const bool vehicle = n.vehicle && !(n.rsu && n.rsu_first);
  const bool rsu = n.rsu && !(n.vehicle && !n.rsu_first);
  // A v1 OriginatingRSUContainer is a CHOICE of the two ids: without one there is no v1 container.
  if (rsu && (version == 2 || n.rsu_ids.intersection_id || n.rsu_ids.road_segment_id)) c.originating_rsu = n.rsu_ids;
  std::optional<double> theta;
  if constexpr (std::is_same_v<C, physical::v1::Cpm>) {
    c.station_type = n.station_type.value_or(0);
    c.generation_delta_time_ms = n.time_mod;
    if (vehicle) {
      physical::v1::OriginatingVehicle ov;
      if (n.heading) ov.heading_deg = n.heading->v, ov.heading_sigma_deg = sigma_of(n.heading->conf);
      c.originating_vehicle = ov;
      if (n.heading) theta = (90.0 - n.heading->v) * kDeg;
    }
    // v1 objectID is 0..255 and its list SIZE(1..128): larger ids do not fit (reported by the comparison).
  } else {
    if (vehicle) {
      physical::v2::OriginatingVehicle ov;
      if (n.heading) ov.heading_deg = n.heading->v, ov.heading_sigma_deg = sigma_of(n.heading->conf);
      c.originating_vehicle = ov;
    }
    // v1's count is mandatory; v2 holds it in a perceived object container, which also keeps a
    // message that would have no container at all valid (WrappedCpmContainers SIZE(1..8)).
    c.perceived_object_container = n.object_container || n.number_of_perceived_objects.value_or(0) > 0;
  }
  for (const auto& s : n.sensors) {
    if (skip_sensors.count(s.path)) continue;
    auto& out = c.sensors.emplace_back();
    fill_sensor(s, out, version, vehicle);
    if constexpr (std::is_same_v<C, physical::v2::Cpm>) out.shadowing_applies = s.shadowing_applies;
    if (version == 1 && !out.range_m) {  // a v1 sensor needs its detection area
      c.sensors.pop_back();
      continue;
    }
    sensor_paths.push_back(s.path);
  }
  if (n.objects_readable && !(version == 1 && vehicle && !theta))
    for (const auto& o : n.objects) {
      if (skip_objects.count(o.path)) continue;
      auto& out = c.objects.emplace_back();
      if (!fill_object(o, out, version, theta)) {
        c.objects.pop_back();
        continue;
      }
      if constexpr (std::is_same_v<C, physical::v2::Cpm>) {
        if (o.yaw_rate)
          out.yaw_rate_deg_per_s = o.yaw_rate->v, out.yaw_rate_sigma_deg_per_s = sigma_of(o.yaw_rate->conf);
      }
      object_paths.push_back(o.path);
    }
  if constexpr (std::is_same_v<C, physical::v2::Cpm>) {
    if (!c.originating_vehicle && !c.originating_rsu && c.sensors.empty()) c.perceived_object_container = true;
  }
  if (n.number_of_perceived_objects && c.objects.size() != static_cast<std::size_t>(*n.number_of_perceived_objects))
    c.number_of_perceived_objects = n.number_of_perceived_objects;
  c.allow_repeated_ids = true;  // as the source sent them
  auto r = physical::to_message(c);
  return Built{r.message, r.error};
}

/// "perceivedObjects[3].position.x_m" -> 3 for `prefix` "perceivedObjects".
std::optional<std::size_t> index_in(const std::string& path, const std::string& prefix) {
  if (path.rfind(prefix + "[", 0) != 0) return std::nullopt;
  return static_cast<std::size_t>(std::strtoul(path.c_str() + prefix.size() + 1, nullptr, 10));
}

// ------------------------------------------------------------ coverage --

struct Leaves {
  std::vector<std::string> paths;
  template <class D>
  void node(const typename D::value_type& v, const uper::Path& path) {
    using schema::Kind;
    if constexpr (D::kind != Kind::Sequence && D::kind != Kind::SequenceOf && D::kind != Kind::Choice &&
                  D::kind != Kind::OpenType)
      paths.push_back(path.str());
    // Additions of a newer schema: kept by the codec, but no reader knows them.
    if constexpr (requires { v.unknown_extensions.empty(); })
      if (!v.unknown_extensions.empty()) paths.push_back(path_member(path.str(), "(unknown extension additions)"));
    if constexpr (D::kind == Kind::Choice || D::kind == Kind::OpenType)
      std::visit(
          [&](const auto& alt) {
            using A = std::decay_t<decltype(alt)>;
            if constexpr (std::is_same_v<A, UnknownAlternative> || std::is_same_v<A, OpaqueValue>)
              paths.push_back(path_member(path.str(), "(unknown alternative)"));
          },
          v);
  }
};

template <class D, class M>
std::vector<std::string> leaves(const M& m) {
  Leaves l;
  uper::Path root;
  walk::walk<D>(m, root, l);
  return std::move(l.paths);
}

bool same(const Fact& a, const Fact& b) {
  if (std::isnan(a.value) || std::isnan(b.value)) return a.text == b.text && std::isnan(a.value) == std::isnan(b.value);
  if (std::isinf(a.value) || std::isinf(b.value)) return a.value == b.value;
  double d = std::abs(a.value - b.value);
  if (a.angle) {
    d = std::fmod(d, 360.0);
    d = std::min(d, 360.0 - d);
  }
  return d <= a.unit + b.unit + 1e-9 * std::max(1.0, std::abs(a.value));
}

std::string describe(const std::string& key) {
  auto dot = key.find('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

template <class T>
Reading read_any(const T& m, const Options& o, Neutral& n) {
  if constexpr (std::is_same_v<T, cpm::v1::CPM>)
    return read_v1(m, o, n);
  else
    return read_v2(m, o, n);
}

template <class T>
std::vector<std::string> leaves_any(const T& m) {
  if constexpr (std::is_same_v<T, cpm::v1::CPM>)
    return leaves<cpm::v1::schema::CPM>(m);
  else
    return leaves<cpm::v2::schema::CollectivePerceptionMessage>(m);
}

/// v1 VehicleSensorProperties / v2 RadialShapeDetails: the same members and DEs.
template <class D>
D radial_details(const Radial& m) {
  D d;
  d.range = m.range, d.horizontalOpeningAngleStart = m.start, d.horizontalOpeningAngleEnd = m.end;
  d.verticalOpeningAngleStart = m.vertical_start, d.verticalOpeningAngleEnd = m.vertical_end;
  return d;
}

/// What the physical model does not hold, written into the built message: sensor areas other than
/// radial, a vehicle sensor's further radial shapes, trailers, objects' map positions. The built
/// message's sensors and objects are those of `sensor_paths` / `object_paths`, in order.
void complete(const Neutral& n, Message& target, const std::vector<std::string>& sensor_paths,
              const std::vector<std::string>& object_paths) {
  std::map<std::string, const Sensor*> sensors;
  for (const auto& s : n.sensors) sensors[s.path] = &s;
  std::map<std::string, const Object*> objects;
  for (const auto& o : n.objects) objects[o.path] = &o;
  auto kept = [&](const std::string& path) { return !n.left_out.count(path); };
  std::visit(
      [&](auto& t) {
        using T = std::decay_t<decltype(t)>;
        constexpr int version = std::is_same_v<T, cpm::v1::CPM> ? 1 : 2;
        std::vector<std::conditional_t<version == 1, cpm::v1::SensorInformation, cpm::v2::SensorInformation>*>
            built_sensors;
        std::vector<std::conditional_t<version == 1, cpm::v1::PerceivedObject, cpm::v2::PerceivedObject>*>
            built_objects;
        if constexpr (version == 1) {
          auto& p = t.cpm.cpmParameters;
          if (p.sensorInformationContainer)
            for (auto& s : *p.sensorInformationContainer) built_sensors.push_back(&s);
          if (p.perceivedObjectContainer)
            for (auto& o : *p.perceivedObjectContainer) built_objects.push_back(&o);
          if (p.stationDataContainer && !n.trailers.empty())
            if (auto* ov = std::get_if<cpm::v1::OriginatingVehicleContainer>(&*p.stationDataContainer)) {
              cpm::v1::TrailerDataContainer list;
              for (const auto& tr : n.trailers) {
                cpm::v1::TrailerData d;
                d.refPointId = tr.ref_point;
                d.hitchPointOffset = tr.hitch;
                d.frontOverhang = tr.front.value_or(0);  // mandatory in v1 (reported as filled in)
                d.rearOverhang = tr.rear.value_or(0);
                d.trailerWidth = tr.width;
                if (tr.angle) d.hitchAngle = cpm::v1::CartesianAngle{(*tr.angle)[0], (*tr.angle)[1]};
                list.push_back(d);
              }
              ov->trailerDataContainer = list;
            }
        } else {
          for (auto& c : t.payload.cpmContainers) {
            if (auto* si = std::get_if<cpm::v2::SensorInformationContainer>(&c.containerData))
              for (auto& s : *si) built_sensors.push_back(&s);
            if (auto* po = std::get_if<cpm::v2::PerceivedObjectContainer>(&c.containerData))
              for (auto& o : po->perceivedObjects) built_objects.push_back(&o);
            if (auto* ov = std::get_if<cpm::v2::OriginatingVehicleContainer>(&c.containerData);
                ov && !n.trailers.empty()) {
              cpm::v2::TrailerDataSet list;
              for (const auto& tr : n.trailers) {
                cpm::v2::TrailerData d;
                d.refPointId = tr.ref_point;
                d.hitchPointOffset = tr.hitch;
                // The overhangs and the width are ABSENT in the TS's TrailerDataSet (reported as dropped).
                d.hitchAngle = tr.angle ? cpm::v2::CartesianAngle{(*tr.angle)[0], (*tr.angle)[1]}
                                        : cpm::v2::CartesianAngle{3601, 127};  // unavailable
                list.push_back(d);
              }
              ov->trailerDataSet = list;
            }
          }
        }
        for (std::size_t i = 0; i < built_sensors.size() && i < sensor_paths.size(); ++i) {
          const Sensor& s = *sensors.at(sensor_paths[i]);
          auto& out = *built_sensors[i];
          if constexpr (version == 1) {
            if (s.shape) out.detectionArea = area_v1(*s.shape);
            if (auto* vs = std::get_if<cpm::v1::VehicleSensor>(&out.detectionArea); vs && s.ref_point != 0)
              vs->refPointId = s.ref_point;
            if (auto* vs = std::get_if<cpm::v1::VehicleSensor>(&out.detectionArea))
              for (const auto& m : s.more)
                if (kept(m.path))
                  vs->vehicleSensorPropertyList.push_back(radial_details<cpm::v1::VehicleSensorProperties>(m));
          } else {
            if (s.shape) out.perceptionRegionShape = area_v2(*s.shape);
            if (out.perceptionRegionShape)
              if (auto* rs = std::get_if<cpm::v2::RadialShapes>(&*out.perceptionRegionShape)) {
                rs->refPointId = s.ref_point;
                for (const auto& m : s.more)
                  if (kept(m.path)) rs->radialShapesList.push_back(radial_details<cpm::v2::RadialShapeDetails>(m));
              }
          }
        }
        for (std::size_t i = 0; i < built_objects.size() && i < object_paths.size(); ++i) {
          const Object& o = *objects.at(object_paths[i]);
          if (!o.map_position) continue;
          const MapPos& mp = *o.map_position;
          auto& out = *built_objects[i];
          if constexpr (version == 1) {
            cpm::v1::MatchedPosition m;
            m.laneID = mp.lane;
            if (mp.longitudinal)
              m.longitudinalLanePosition =
                  cpm::v1::LongitudinalLanePosition{*mp.longitudinal, lane_confidence(mp.conf, 1)};
            out.matchedPosition = m;
          } else {
            cpm::v2::MapPosition m;
            m.laneId = mp.lane;
            if (mp.longitudinal)
              m.longitudinalLanePosition = cpm::v2::LongitudinalLanePosition{
                  std::min(*mp.longitudinal, *de::v2::kLanePosition.above),  // v1's 3276.6 m and more: outOfRange
                  lane_confidence(mp.conf, 2)};
            out.mapPosition = m;
          }
        }
      },
      target);
}

Result run(const Message& m, const Options& o) {
  Result res;
  int from = std::holds_alternative<cpm::v1::CPM>(m) ? 1 : 2;
  if (o.to_version != 1 && o.to_version != 2) {
    res.error = Diagnostic(Severity::Error, Code::ConstraintViolation, "", "the target version must be 1 or 2");
    return res;
  }
  if (from == o.to_version) {
    res.message = m;
    return res;
  }
  Neutral n;
  Reading src = std::visit([&](const auto& x) { return read_any(x, o, n); }, m);
  if (o.to_version == 2 && !n.time_abs) {
    res.error = Diagnostic(Severity::Error, Code::ConstraintViolation, "cpm.generationDeltaTime",
                           "v1 carries TimestampIts mod 65536 only; v2's referenceTime needs the absolute time "
                           "(a capture's frame time, or --timestamp-ms)");
    return res;
  }
  // Values out of the target's range are errors of physical: leave their object / sensor out and try again.
  std::set<std::string> skip_objects, skip_sensors;
  std::map<std::string, std::string> why = n.left_out;  // source path -> physical's message
  // What v1 cannot hold of an object is known before converting: no id, an id beyond 255, more than 128 objects.
  if (o.to_version == 1 && n.objects_readable) {
    std::size_t kept = 0;
    for (const auto& ob : n.objects) {
      if (!ob.id) {
        why[ob.path] = "v1's objectID is mandatory";
      } else if (*ob.id > 255) {
        why[ob.path] = "objectId " + std::to_string(*ob.id) + " is outside v1's Identifier (0..255)";
      } else if (++kept > 128) {
        why[ob.path] = "v1's PerceivedObjectContainer holds at most 128 objects";
      }
      if (why.count(ob.path)) skip_objects.insert(ob.path);
    }
  }
  // v2 holds up to 128 sensors per container, v1 128 in all.
  if (o.to_version == 1 && n.sensors.size() > 128)
    for (std::size_t k = 128; k < n.sensors.size(); ++k) {
      why[n.sensors[k].path] = "v1's SensorInformationContainer holds at most 128 sensors";
      skip_sensors.insert(n.sensors[k].path);
    }
  for (const auto& [p, w] : n.left_out) skip_sensors.insert(p);  // a sensor's area the target cannot hold
  Built b;
  std::vector<std::string> object_paths, sensor_paths;
  const std::size_t attempts = n.objects.size() + n.sensors.size() + 2;
  for (std::size_t attempt = 0; attempt < attempts; ++attempt) {
    object_paths.clear();
    sensor_paths.clear();
    b = o.to_version == 1 ? build<physical::v1::Cpm>(n, 1, skip_objects, skip_sensors, object_paths, sensor_paths)
                          : build<physical::v2::Cpm>(n, 2, skip_objects, skip_sensors, object_paths, sensor_paths);
    if (b.message) break;
    auto e = *b.error;
    if (auto cut = e.message.find(" (one of:"); cut != std::string::npos) e.message.resize(cut);
    if (auto i = index_in(e.path, "perceivedObjects"); i && *i < object_paths.size()) {
      skip_objects.insert(object_paths[*i]);
      why[object_paths[*i]] = e.path.substr(e.path.find(']') + 1) + ": " + e.message;
    } else if (auto k = index_in(e.path, "sensors"); k && *k < sensor_paths.size()) {
      skip_sensors.insert(sensor_paths[*k]);
      why[sensor_paths[*k]] = e.path.substr(e.path.find(']') + 1) + ": " + e.message;
    } else {
      res.error = Diagnostic(Severity::Error, Code::ConstraintViolation, "",
                             "cannot be written as CPM v" + std::to_string(o.to_version) + ": " + e.to_string());
      return res;
    }
  }
  if (!b.message) {
    res.error = Diagnostic(Severity::Error, Code::ConstraintViolation, "", "translation did not converge");
    return res;
  }
  // Pitch and roll: the physical model has no member for them; the DE is the same in both versions.
  std::visit(
      [&](auto& t) {
        using T = std::decay_t<decltype(t)>;
        auto set = [&](auto& ov) {
          using A = typename std::decay_t<decltype(ov.pitchAngle)>::value_type;
          if (n.pitch) ov.pitchAngle = A{(*n.pitch)[0], (*n.pitch)[1]};
          if (n.roll) ov.rollAngle = A{(*n.roll)[0], (*n.roll)[1]};
        };
        if constexpr (std::is_same_v<T, cpm::v1::CPM>) {
          auto& sd = t.cpm.cpmParameters.stationDataContainer;
          if (sd)
            if (auto* ov = std::get_if<cpm::v1::OriginatingVehicleContainer>(&*sd)) set(*ov);
        } else {
          for (auto& c : t.payload.cpmContainers)
            if (auto* ov = std::get_if<cpm::v2::OriginatingVehicleContainer>(&c.containerData)) set(*ov);
        }
      },
      *b.message);
  complete(n, *b.message, sensor_paths, object_paths);
  Neutral back;
  Options ob = o;
  Reading tgt = std::visit([&](const auto& x) { return read_any(x, ob, back); }, *b.message);
  const std::string target = "CPM v" + std::to_string(o.to_version);
  std::set<std::string> left_out;
  for (const auto& [p, w] : why) {
    left_out.insert(p);
    res.losses.push_back({Loss::Kind::dropped, p, "left out of " + target + ": " + w});
  }
  for (const auto& [p, w] : n.filled_in) res.losses.push_back({Loss::Kind::changed, p, w});
  auto under_left_out = [&](const std::string& path) {
    for (const auto& p : left_out)
      if (path.rfind(p, 0) == 0) return true;
    return false;
  };
  for (const auto& [key, f] : src.facts) {
    if (under_left_out(f.path)) continue;
    auto it = tgt.facts.find(key);
    if (it == tgt.facts.end()) {
      if (f.zero_if_absent && std::abs(f.value) <= 2 * f.unit) continue;
      if (f.zero_if_absent) {
        res.losses.push_back(
            {Loss::Kind::changed, f.path, describe(key) + " " + show(f.value) + " becomes 0 in " + target});
        continue;
      }
      std::string what = describe(key);
      if (!f.text.empty() && f.text != "yes")
        what += " " + f.text;
      else if (!std::isnan(f.value) && key.find(".class.") == std::string::npos)
        what += " " + show(f.value);
      res.losses.push_back({Loss::Kind::dropped, f.path, what + ": " + target + " has no counterpart"});
    } else if (!same(f, it->second)) {
      std::string a = std::isnan(f.value) ? f.text : show(f.value);
      std::string bb = std::isnan(it->second.value) ? it->second.text : show(it->second.value);
      res.losses.push_back(
          {Loss::Kind::changed, f.path, describe(key) + " " + a + " does not fit " + target + ", which holds " + bb});
    }
  }
  // Members no reader looked at.
  std::vector<std::string> all = std::visit([](const auto& x) { return leaves_any(x); }, m);
  for (const auto& p : all)
    if (!src.read.count(p) && !under_left_out(p))
      res.losses.push_back({Loss::Kind::dropped, p, "not translated into " + target});
  std::stable_sort(res.losses.begin(), res.losses.end(), [](const Loss& a, const Loss& b) { return a.path < b.path; });
  res.losses.erase(std::unique(res.losses.begin(), res.losses.end(),
                               [](const Loss& a, const Loss& b) { return a.path == b.path && a.message == b.message; }),
                   res.losses.end());
  res.message = std::move(b.message);
  return res;
}

}  // namespace

Result translate(const Message& m, const Options& options) {
  try {
    return run(m, options);
  } catch (const std::exception& e) {
    Result r;
    r.error = Diagnostic(Severity::Error, Code::ConstraintViolation, "", std::string("internal error: ") + e.what());
    return r;
  }
}

}  // namespace cpm::translate
