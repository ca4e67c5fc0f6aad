// JSON -> cpm::physical's typed model. The messages are those the physical
// input has always given; what a value means (ranges, rounding, consistency)
// is checked once, by to_message on the model.
#include "physical_json.hpp"

#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <string_view>

namespace cpm::craft {
namespace {

using json = nlohmann::json;
using physical::Error;
using physical::Sigma;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::int64_t kTimestampMax = 4398046511103;  // TimestampIts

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
        fail(member(path_, it.key()), "\"" + it.key() + "\" is not carried by a v" + std::to_string(version) +
                                          " CPM (" + (version == 1 ? "TR 103 562" : "TS 103 324") + ")");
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

/// The reader's state: the version, and the integers too large for the model.
struct Reader {
  int version = 0;
  /// A JSON integer beyond int64 is outside every range the model checks: it
  /// is passed on as INT64_MAX, and its own digits are put back into the error.
  std::map<std::string, std::string> clamped;

  double number(const json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, std::string("expected a number, got ") + type_name(j));
    double x = j.get<double>();
    if (!std::isfinite(x)) fail(path, "expected a finite number");
    return x;
  }
  std::optional<double> number(const json* j, const std::string& path) const {
    if (!j) return std::nullopt;
    return number(*j, path);
  }
  std::int64_t integer(const json& j, const std::string& path) {
    if (!j.is_number_integer()) fail(path, std::string("expected an integer, got ") + type_name(j));
    if (j.is_number_unsigned() && j.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX)) {
      clamped[path] = std::to_string(j.get<std::uint64_t>());
      return INT64_MAX;
    }
    return j.get<std::int64_t>();
  }
  std::optional<std::int64_t> integer(const json* j, const std::string& path) {
    if (!j) return std::nullopt;
    return integer(*j, path);
  }
  bool boolean(const json& j, const std::string& path) const {
    if (!j.is_boolean()) fail(path, std::string("expected true or false, got ") + type_name(j));
    return j.get<bool>();
  }
  const json& array(const json& j, const std::string& path, std::size_t lo, std::size_t hi) const {
    if (!j.is_array()) fail(path, std::string("expected an array, got ") + type_name(j));
    if (j.size() < lo || j.size() > hi)
      fail(path, "expected " + (lo == hi ? std::to_string(lo) : std::to_string(lo) + ".." + std::to_string(hi)) +
                     " elements, got " + std::to_string(j.size()));
    return j;
  }
  /// A standard deviation: a number, or null (unknown, NaN in the model); absent: nullopt.
  Sigma sigma(const json* j, const std::string& path) const {
    if (!j) return std::nullopt;
    if (j->is_null()) return kNaN;
    return number(*j, path);
  }
  /// A name of `names` (case-insensitive) or its number.
  std::int64_t named(const json& j, const std::string& path, const std::vector<physical::Named>& names,
                     std::optional<std::int64_t> (*lookup)(std::string_view, int), const char* de) {
    if (j.is_number_integer()) return integer(j, path);
    if (!j.is_string()) fail(path, std::string("expected a name or a number, got ") + type_name(j));
    if (auto code = lookup(j.get<std::string>(), version)) return *code;
    std::string all;
    for (auto& n : names) all += (all.empty() ? "" : ", ") + std::string(n.name);
    fail(path, "unknown " + std::string(de) + " \"" + j.get<std::string>() + "\" (one of: " + all + ", or a number)");
  }

  // ----------------------------------------------------------- parts --

  template <class V>
  V vec(const json& j, const std::string& path, const std::array<const char*, 5>& nm) {
    Obj o(j, path, version, {{nm[0]}, {nm[1]}, {nm[2]}, {nm[3]}, {nm[4]}});
    double x = number(o.req(nm[0]), o.at(nm[0]));
    double y = number(o.req(nm[1]), o.at(nm[1]));
    std::optional<double> z = number(o.opt(nm[2]), o.at(nm[2]));
    const json* s = o.opt(nm[3]);
    const json* c = o.opt(nm[4]);
    if (s && c) fail(path, std::string("give either \"") + nm[3] + "\" or \"" + nm[4] + "\", not both");
    std::size_t n = z ? 3 : 2;
    std::vector<Sigma> sig;
    std::vector<double> cov;
    if (s) {
      std::string sp = o.at(nm[3]);
      array(*s, sp, n, n);
      for (std::size_t i = 0; i < n; ++i)
        sig.push_back((*s)[i].is_null() ? Sigma{kNaN} : number((*s)[i], element(sp, i)));
    } else if (c) {
      std::string cp = o.at(nm[4]);
      array(*c, cp, n, n);
      for (std::size_t i = 0; i < n; ++i) {
        array((*c)[i], element(cp, i), n, n);
        for (std::size_t k = 0; k < n; ++k) cov.push_back(number((*c)[i][k], element(element(cp, i), k)));
      }
    }
    return V{x, y, z, std::move(sig), std::move(cov)};
  }

  physical::ReferencePosition reference_position(const json& j, const std::string& path) {
    Obj o(
        j, path, version,
        {{"latitude_deg"}, {"longitude_deg"}, {"altitude_m"}, {"altitude_sigma_m"}, {"covariance_m2"}, {"ellipse95"}});
    physical::ReferencePosition rp;
    rp.latitude_deg = number(o.req("latitude_deg"), o.at("latitude_deg"));
    rp.longitude_deg = number(o.req("longitude_deg"), o.at("longitude_deg"));
    const json* cov = o.opt("covariance_m2");
    const json* ell = o.opt("ellipse95");
    if (cov && ell) fail(path, "give either \"covariance_m2\" or \"ellipse95\", not both");
    if (cov) {
      std::string p = o.at("covariance_m2");
      array(*cov, p, 2, 2);
      std::array<double, 4> m{};
      for (std::size_t i = 0; i < 2; ++i) {
        array((*cov)[i], element(p, i), 2, 2);
        for (std::size_t k = 0; k < 2; ++k) m[i * 2 + k] = number((*cov)[i][k], element(element(p, i), k));
      }
      rp.covariance_m2 = m;
    } else if (ell) {
      Obj eo(*ell, o.at("ellipse95"), version, {{"semiMajor_m"}, {"semiMinor_m"}, {"orientation_deg"}});
      physical::Ellipse95 e;
      e.semi_major_m = number(eo.req("semiMajor_m"), eo.at("semiMajor_m"));
      e.semi_minor_m = number(eo.req("semiMinor_m"), eo.at("semiMinor_m"));
      e.semi_major_orientation_deg = number(eo.opt("orientation_deg"), eo.at("orientation_deg"));
      rp.ellipse95 = e;
    }
    rp.altitude_m = number(o.opt("altitude_m"), o.at("altitude_m"));
    rp.altitude_sigma_m = sigma(o.opt("altitude_sigma_m"), o.at("altitude_sigma_m"));
    return rp;
  }

  template <class OV>
  OV originating_vehicle(const json& j, const std::string& path) {
    Obj o(j, path, version, {{"heading_deg"}, {"heading_sigma_deg"}, {"speed_mps", kV1}, {"speed_sigma_mps", kV1}});
    OV ov;
    ov.heading_deg = number(o.opt("heading_deg"), o.at("heading_deg"));
    ov.heading_sigma_deg = sigma(o.opt("heading_sigma_deg"), o.at("heading_sigma_deg"));
    if constexpr (requires { ov.speed_mps; }) {
      ov.speed_mps = number(o.opt("speed_mps"), o.at("speed_mps"));
      ov.speed_sigma_mps = sigma(o.opt("speed_sigma_mps"), o.at("speed_sigma_mps"));
    }
    return ov;
  }

  physical::OriginatingRsu originating_rsu(const json& j, const std::string& path) {
    Obj o(j, path, version, {{"intersectionId"}, {"roadSegmentId"}, {"region"}});
    physical::OriginatingRsu r;
    r.intersection_id = integer(o.opt("intersectionId"), o.at("intersectionId"));
    r.road_segment_id = integer(o.opt("roadSegmentId"), o.at("roadSegmentId"));
    r.region = integer(o.opt("region"), o.at("region"));
    return r;
  }

  std::array<double, 2> opening(const json& j, const std::string& path) {
    array(j, path, 2, 2);
    return {number(j[0], element(path, 0)), number(j[1], element(path, 1))};
  }

  template <class S>
  S sensor(const json& j, const std::string& path) {
    Obj o(j, path, version,
          {{"id"},
           {"type"},
           {"range_m"},
           {"horizontalOpeningAngle_deg"},
           {"verticalOpeningAngle_deg"},
           {"mounting_m"},
           {"regionConfidence"},
           {"shadowingApplies", kV2}});
    S s;
    s.id = integer(o.req("id"), o.at("id"));
    s.type = named(o.req("type"), o.at("type"), physical::sensor_types(version), physical::sensor_type, "SensorType");
    s.range_m = number(o.opt("range_m"), o.at("range_m"));
    if (const json* h = o.opt("horizontalOpeningAngle_deg"))
      s.horizontal_opening_angle_deg = opening(*h, o.at("horizontalOpeningAngle_deg"));
    if (const json* v = o.opt("verticalOpeningAngle_deg"))
      s.vertical_opening_angle_deg = opening(*v, o.at("verticalOpeningAngle_deg"));
    if (const json* m = o.opt("mounting_m")) {
      Obj mo(*m, o.at("mounting_m"), version, {{"x"}, {"y"}, {"z"}});
      physical::Mounting mt;
      mt.x = number(mo.req("x"), mo.at("x"));
      mt.y = number(mo.req("y"), mo.at("y"));
      mt.z = number(mo.opt("z"), mo.at("z"));
      s.mounting_m = mt;
    }
    if (const json* c = o.opt("regionConfidence"))
      s.region_confidence = c->is_null() ? kNaN : number(*c, o.at("regionConfidence"));
    if constexpr (requires { s.shadowing_applies; })
      if (const json* sh = o.opt("shadowingApplies")) s.shadowing_applies = boolean(*sh, o.at("shadowingApplies"));
    return s;
  }

  std::vector<physical::Class> classification(const json& j, const std::string& path) {
    array(j, path, 1, 8);  // ObjectClassDescription SIZE(1..8) in both versions
    std::vector<physical::Class> out;
    for (std::size_t i = 0; i < j.size(); ++i) {
      Obj o(j[i], element(path, i), version, {{"class"}, {"confidence"}, {"groupSize", kV2}});
      const json& c = o.req("class");
      if (!c.is_string()) fail(o.at("class"), std::string("expected a class name, got ") + type_name(c));
      physical::Class cl;
      cl.name = c.get<std::string>();
      if (const json* k = o.opt("confidence"); k && !k->is_null()) cl.confidence = number(*k, o.at("confidence"));
      cl.group_size = integer(o.opt("groupSize"), o.at("groupSize"));
      out.push_back(std::move(cl));
    }
    return out;
  }

  template <class O>
  O object(const json& j, const std::string& path) {
    Obj o(j, path, version,
          {{"id"},
           {"measurementTimeOffset_s"},
           {"age_s"},
           {"position"},
           {"velocity"},
           {"acceleration"},
           {"yaw"},
           {"yawRate", kV2},
           {"dimensions"},
           {"classification"},
           {"quality"},
           {"sensorIds"}});
    O ob;
    ob.id = integer(o.req("id"), o.at("id"));
    ob.measurement_time_offset_s = number(o.opt("measurementTimeOffset_s"), o.at("measurementTimeOffset_s"));
    ob.age_s = number(o.opt("age_s"), o.at("age_s"));
    if (const json* q = o.opt("quality"))  // v1 sends a null quality as unavailable(101); v2 has no such code
      ob.quality = version == 1 && q->is_null() ? kNaN : number(*q, o.at("quality"));
    ob.position =
        vec<physical::Position>(o.req("position"), o.at("position"), {"x_m", "y_m", "z_m", "sigma_m", "covariance_m2"});
    if (const json* v = o.opt("velocity"))
      ob.velocity =
          vec<physical::Velocity>(*v, o.at("velocity"), {"x_mps", "y_mps", "z_mps", "sigma_mps", "covariance_m2ps2"});
    if (const json* a = o.opt("acceleration"))
      ob.acceleration = vec<physical::Acceleration>(*a, o.at("acceleration"),
                                                    {"x_mps2", "y_mps2", "z_mps2", "sigma_mps2", "covariance_m2ps4"});
    if (const json* y = o.opt("yaw")) {
      Obj yo(*y, o.at("yaw"), version, {{"angle_deg"}, {"sigma_deg"}});
      ob.yaw_deg = number(yo.req("angle_deg"), yo.at("angle_deg"));
      ob.yaw_sigma_deg = sigma(yo.opt("sigma_deg"), yo.at("sigma_deg"));
    }
    if constexpr (requires { ob.yaw_rate_deg_per_s; })
      if (const json* r = o.opt("yawRate")) {
        Obj ro(*r, o.at("yawRate"), version, {{"value_degps"}, {"sigma_degps"}});
        ob.yaw_rate_deg_per_s = number(ro.req("value_degps"), ro.at("value_degps"));
        ob.yaw_rate_sigma_deg_per_s = sigma(ro.opt("sigma_degps"), ro.at("sigma_degps"));
      }
    if (const json* d = o.opt("dimensions")) {
      Obj dob(*d, o.at("dimensions"), version,
              {{"x_m"}, {"y_m"}, {"z_m"}, {"x_sigma_m"}, {"y_sigma_m"}, {"z_sigma_m"}});
      ob.size_x_m = number(dob.opt("x_m"), dob.at("x_m"));
      ob.size_y_m = number(dob.opt("y_m"), dob.at("y_m"));
      ob.size_z_m = number(dob.opt("z_m"), dob.at("z_m"));
      ob.size_x_sigma_m = sigma(dob.opt("x_sigma_m"), dob.at("x_sigma_m"));
      ob.size_y_sigma_m = sigma(dob.opt("y_sigma_m"), dob.at("y_sigma_m"));
      ob.size_z_sigma_m = sigma(dob.opt("z_sigma_m"), dob.at("z_sigma_m"));
    }
    if (const json* c = o.opt("classification")) ob.classes = classification(*c, o.at("classification"));
    if (const json* s = o.opt("sensorIds")) {
      array(*s, o.at("sensorIds"), 1, 128);  // SensorIdList SIZE(1..128, ...)
      for (std::size_t i = 0; i < s->size(); ++i)
        ob.sensor_ids.push_back(integer((*s)[i], element(o.at("sensorIds"), i)));
    }
    return ob;
  }

  // ------------------------------------------------------------ root --

  template <class C>
  C document(const Obj& root) {
    C c;
    c.allow_repeated_ids = root.has("allowRepeatedIds") && boolean(*root.opt("allowRepeatedIds"), "allowRepeatedIds");
    // stationId 0..4294967295: the model's std::uint32_t.
    std::int64_t id = integer(root.req("stationId"), root.at("stationId"));
    if (id < 0 || id > 4294967295LL)
      fail(root.at("stationId"), (clamped.count("stationId") ? clamped["stationId"] : std::to_string(id)) +
                                     " is outside " + (version == 1 ? "StationID" : "StationId") + " (0..4294967295)");
    c.station_id = static_cast<std::uint32_t>(id);
    const json* ms = root.opt("timestamp_ms");
    const json* s = root.opt("timestamp_s");
    const json* gdt = root.opt("generationDeltaTime_ms");
    int given = (ms != nullptr) + (s != nullptr) + (gdt != nullptr);
    if (given != 1)
      fail(root.path(),
           given == 0
               ? "missing the time: one of \"timestamp_ms\", \"timestamp_s\" (v1 also \"generationDeltaTime_ms\")"
               : "give only one of \"timestamp_ms\", \"timestamp_s\", \"generationDeltaTime_ms\"");
    if (ms) c.timestamp_ms = integer(*ms, root.at("timestamp_ms"));
    if (s) {  // the seconds are JSON's convenience: rounded to the model's ms here
      double x = number(*s, root.at("timestamp_s"));
      if (x < 0 || x * 1000 > static_cast<double>(kTimestampMax))
        fail(root.at("timestamp_s"), num(x) + " s is outside TimestampIts (0 .. 4398046511.103 s)");
      c.timestamp_ms = std::llround(x * 1000);
    }
    if constexpr (std::is_same_v<C, physical::v1::Cpm>) {
      if (gdt) c.generation_delta_time_ms = integer(*gdt, root.at("generationDeltaTime_ms"));
      c.station_type = named(
          root.req("stationType"), root.at("stationType"), physical::station_types(),
          [](std::string_view n, int) { return physical::station_type(n); }, "StationType");
    }
    c.reference_position = reference_position(root.req("referencePosition"), root.at("referencePosition"));
    // Before reading either, as the model would (its own check stays for programs).
    if (root.has("originatingVehicle") && root.has("originatingRsu"))
      fail(root.path(), "give at most one of \"originatingVehicle\" and \"originatingRsu\"");
    if (const json* v = root.opt("originatingVehicle"))
      c.originating_vehicle =
          originating_vehicle<typename decltype(c.originating_vehicle)::value_type>(*v, root.at("originatingVehicle"));
    if (const json* r = root.opt("originatingRsu")) c.originating_rsu = originating_rsu(*r, root.at("originatingRsu"));
    if (const json* ss = root.opt("sensors")) {
      array(*ss, root.at("sensors"), 0, 128);
      for (std::size_t i = 0; i < ss->size(); ++i)
        c.sensors.push_back(sensor<typename decltype(c.sensors)::value_type>((*ss)[i], element(root.at("sensors"), i)));
    }
    if (const json* os = root.opt("perceivedObjects")) {
      array(*os, root.at("perceivedObjects"), 0, 255);
      for (std::size_t i = 0; i < os->size(); ++i)
        c.objects.push_back(
            object<typename decltype(c.objects)::value_type>((*os)[i], element(root.at("perceivedObjects"), i)));
      if constexpr (std::is_same_v<C, physical::v2::Cpm>) c.perceived_object_container = true;
    }
    c.number_of_perceived_objects = integer(root.opt("numberOfPerceivedObjects"), root.at("numberOfPerceivedObjects"));
    return c;
  }
};

PhysicalDocument read(const nlohmann::json& j, std::map<std::string, std::string>& clamped) {
  PhysicalDocument out;
  try {
    Reader rd;
    if (!j.is_object()) fail("", std::string("expected an object, got ") + type_name(j));
    const json* v = j.contains("version") ? &j["version"] : nullptr;
    if (!v) fail("", "missing required member \"version\" (1: TR 103 562, 2: TS 103 324)");
    std::int64_t version = rd.integer(*v, "version");
    if (version < 1 || version > 2)
      fail("version", (rd.clamped.count("version") ? rd.clamped["version"] : std::to_string(version)) +
                          " is outside the CPM versions (1: TR 103 562, 2: TS 103 324) (1..2)");
    rd.version = static_cast<int>(version);
    Obj root(j, "", rd.version,
             {{"version"},
              {"stationId"},
              {"stationType", kV1},
              {"timestamp_ms"},
              {"timestamp_s"},
              {"generationDeltaTime_ms", kV1},
              {"referencePosition"},
              {"originatingVehicle"},
              {"originatingRsu"},
              {"sensors"},
              {"perceivedObjects"},
              {"numberOfPerceivedObjects"},
              {"allowRepeatedIds"}});
    if (rd.version == 1)
      out.model = rd.document<physical::v1::Cpm>(root);
    else
      out.model = rd.document<physical::v2::Cpm>(root);
    clamped = std::move(rd.clamped);
  } catch (const Fail& f) {
    out.error = f.error;
  } catch (const std::exception& e) {
    out.error = Error{"", std::string("internal error: ") + e.what()};
  }
  return out;
}

}  // namespace

PhysicalDocument read_physical(const nlohmann::json& j) {
  std::map<std::string, std::string> clamped;
  return read(j, clamped);
}

physical::Result physical_to_message(const nlohmann::json& j) {
  std::map<std::string, std::string> clamped;
  PhysicalDocument d = read(j, clamped);
  if (!d.model) return physical::Result{std::nullopt, d.error};
  physical::Result r = std::visit([](const auto& c) { return physical::to_message(c); }, *d.model);
  if (r.error) {
    // "<INT64_MAX> is outside ..." for an integer the reader clamped: with the digits of the input.
    auto it = clamped.find(r.error->path);
    const std::string max = std::to_string(INT64_MAX);
    if (it != clamped.end() && r.error->message.rfind(max, 0) == 0) r.error->message.replace(0, max.size(), it->second);
  }
  return r;
}

}  // namespace cpm::craft
