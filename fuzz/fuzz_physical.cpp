// fuzz_physical: cpm::physical's typed SI model, filled structure-aware from
// the input (FuzzedDataProvider): a v1 or v2 model whose values are mostly
// near the DEs' ranges, sometimes beyond them, and sometimes NaN, infinite,
// negative or inconsistent (sizes, sigma counts, covariances, class names).
// to_message must never throw; whatever it accepts must encode (possibly with
// semantic warnings) and decode back to the same message.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "check.hpp"
#include "cpm/physical.hpp"

namespace {

namespace ph = cpm::physical;

class Filler {
 public:
  explicit Filler(FuzzedDataProvider& p) : p_(p) {}

  /// One time in n. (Rare choices are the high codes: an exhausted provider gives 0, so short
  /// inputs take the common ones.)
  bool rare(int n) { return p_.ConsumeIntegralInRange(0, n - 1) == n - 1; }

  /// Usually in [lo, hi]; sometimes beyond it, any double, NaN or an infinity. Rare enough that a
  /// model of some 50 numbers is often valid, so the encode/decode checks run too.
  double number(double lo, double hi) {
    switch (p_.ConsumeIntegralInRange(0, 1023)) {
      case 1023: return std::numeric_limits<double>::quiet_NaN();
      case 1022:
        return p_.ConsumeBool() ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
      case 1021: return p_.ConsumeFloatingPoint<double>();
      case 1020:
      case 1019:
      case 1018: return p_.ConsumeFloatingPointInRange(2 * lo - hi, 2 * hi - lo);  // beyond the range either side
      default: return p_.ConsumeFloatingPointInRange(lo, hi);
    }
  }
  std::optional<double> maybe(double lo, double hi) {
    if (!p_.ConsumeBool()) return std::nullopt;
    return number(lo, hi);
  }
  /// Usually in [lo, hi] or just outside it; sometimes any 64-bit integer.
  std::int64_t integer(std::int64_t lo, std::int64_t hi) {
    if (rare(512)) return p_.ConsumeIntegral<std::int64_t>();
    if (rare(256)) return p_.ConsumeBool() ? hi + 1 : lo - 1;
    return p_.ConsumeIntegralInRange<std::int64_t>(lo, hi);
  }
  std::optional<std::int64_t> maybe_integer(std::int64_t lo, std::int64_t hi) {
    if (!p_.ConsumeBool()) return std::nullopt;
    return integer(lo, hi);
  }
  ph::Sigma sigma(double top) {
    if (!p_.ConsumeBool()) return std::nullopt;
    return rare(256) ? -p_.ConsumeFloatingPointInRange(0.0, top) : number(0, top);
  }

  /// A count within [0, hi], sometimes one more.
  std::size_t count(std::size_t hi) { return rare(64) ? hi + 1 : p_.ConsumeIntegralInRange<std::size_t>(0, hi); }

  /// x, y, z?, and sigmas (sometimes of the wrong count) or a covariance (PSD or not, sometimes of the wrong size).
  template <class V>
  V vec(double range, double sigma_top) {
    V v{};
    std::optional<double> z;
    double x = number(-range, range), y = number(-range, range);
    if (p_.ConsumeBool()) z = number(-range, range);
    std::size_t n = z ? 3 : 2;
    std::vector<ph::Sigma> s;
    std::vector<double> c;
    switch (p_.ConsumeIntegralInRange(0, 3)) {
      case 0: break;
      case 1:
        for (std::size_t i = 0, k = rare(16) ? count(3) : n; i < k; ++i) s.push_back(sigma(sigma_top));
        break;
      case 2: {  // A A^T: positive semi-definite (up to rounding)
        std::vector<double> a(n * n);
        for (auto& e : a) e = p_.ConsumeFloatingPointInRange(-sigma_top, sigma_top);
        c.assign(n * n, 0);
        for (std::size_t i = 0; i < n; ++i)
          for (std::size_t k = 0; k < n; ++k)
            for (std::size_t l = 0; l < n; ++l) c[i * n + k] += a[i * n + l] * a[k * n + l];
        break;
      }
      default:  // anything: mostly not a covariance
        if (!rare(8)) break;
        for (std::size_t i = 0, k = p_.ConsumeBool() ? n * n : count(9); i < k; ++i)
          c.push_back(number(-sigma_top, sigma_top));
    }
    if (rare(64)) {  // both: an error
      s.push_back(sigma(sigma_top));
      c.push_back(0);
    }
    assign(v, x, y, z, std::move(s), std::move(c));
    return v;
  }

  ph::ReferencePosition reference_position() {
    ph::ReferencePosition r;
    r.latitude_deg = number(-90, 90);
    r.longitude_deg = number(-180, 180);
    r.altitude_m = maybe(-1000, 8000);
    r.altitude_sigma_m = sigma(250);
    switch (p_.ConsumeIntegralInRange(0, 3)) {
      case 1: {  // L L^T, sometimes disturbed
        double l00 = number(0, 5), l10 = number(-5, 5), l11 = number(0, 5);
        double en = l00 * l10;
        r.covariance_m2 = {{l00 * l00, en, rare(16) ? number(-5, 5) : en, l10 * l10 + l11 * l11}};
        break;
      }
      case 2: r.ellipse95 = ph::Ellipse95{number(0, 50), number(0, 50), maybe(-360, 720)}; break;
      case 3:
        if (rare(16)) {  // both: an error
          r.covariance_m2 = {{1, 0, 0, 1}};
          r.ellipse95 = ph::Ellipse95{1, 1, std::nullopt};
        }
        break;
      default: break;
    }
    return r;
  }

  /// Mostly one of the two ids (v1's CHOICE), sometimes any combination.
  ph::OriginatingRsu rsu() {
    if (rare(8)) return ph::OriginatingRsu{maybe_integer(0, 65535), maybe_integer(0, 65535), maybe_integer(0, 65535)};
    ph::OriginatingRsu r;
    (p_.ConsumeBool() ? r.road_segment_id : r.intersection_id) = integer(0, 65535);
    r.region = maybe_integer(0, 65535);
    return r;
  }

  /// A sensor; its mounting mostly the kind the station has (vehicle: offsets, else a height).
  template <class S>
  S sensor(int version, bool vehicle) {
    S s;
    s.id = integer(0, 255);
    s.type = integer(0, version == 1 ? 15 : 31);
    if (!rare(32)) {
      s.range_m = number(0, version == 1 ? 1000 : 409);
      s.horizontal_opening_angle_deg = {{number(-360, 360), number(-360, 360)}};
      if (p_.ConsumeBool()) s.vertical_opening_angle_deg = {{number(-90, 90), number(-90, 90)}};
    } else if (p_.ConsumeBool()) {
      s.range_m = number(0, 1100);  // without its angles: an error
    }
    if (p_.ConsumeBool()) {  // vehicle offsets (v1: x -50..0), RSU heights (v1: x = y = 0)
      if (vehicle != rare(32))
        s.mounting_m = ph::Mounting{number(-50, 0), number(-10, 10), maybe(0, 10)};
      else
        s.mounting_m = ph::Mounting{0, 0, maybe(-50, 50)};
    }
    if (p_.ConsumeBool()) s.region_confidence = number(0, 1);
    if constexpr (requires { s.shadowing_applies; }) s.shadowing_applies = p_.ConsumeBool();
    return s;
  }

  /// Mostly a valid name of the version (canonical or a unique last part), sometimes not.
  std::string class_name(int version) {
    static const char* const v1[] = {
        "vehicle/passengerCar", "person/pedestrian", "animal/unknown", "other/roadSideUnit",
        "vehicle/200",          "pedestrian",        "cyclist",        "tram"};
    static const char* const v2[] = {"vehicle/passengerCar",
                                     "vru/pedestrian/road-worker",
                                     "vru/animal",
                                     "group",
                                     "other/3",
                                     "vehicle/14",
                                     "bicyclist",
                                     "vru/motorcyclist/moped",
                                     "e-scooter"};
    static const char* const bad[] = {"unknown", "vehicle/4", "other/300", "vru/pedestrian", "person/pedestrian"};
    if (rare(64)) return p_.ConsumeRandomLengthString(24);
    if (rare(32)) return bad[p_.ConsumeIntegralInRange<std::size_t>(0, std::size(bad) - 1)];
    return version == 1 ? v1[p_.ConsumeIntegralInRange<std::size_t>(0, std::size(v1) - 1)]
                        : v2[p_.ConsumeIntegralInRange<std::size_t>(0, std::size(v2) - 1)];
  }

  template <class O>
  O object(int version) {
    O o;
    o.id = integer(0, version == 1 ? 255 : 65535);
    o.measurement_time_offset_s = maybe(version == 1 ? -1.5 : -2.2, version == 1 ? 1.5 : 2.2);
    o.age_s = maybe(0, version == 1 ? 1.5 : 2.2);
    o.position = vec<ph::Position>(version == 1 ? 1327 : 1310, version == 1 ? 1.2 : 45);
    if (p_.ConsumeBool()) o.velocity = vec<ph::Velocity>(163, 1.5);
    if (p_.ConsumeBool()) o.acceleration = vec<ph::Acceleration>(15.9, 11);
    o.yaw_deg = maybe(-360, 720);
    if (o.yaw_deg || rare(64)) o.yaw_sigma_deg = sigma(15);  // without the angle: an error
    if constexpr (requires { o.yaw_rate_deg_per_s; }) {
      o.yaw_rate_deg_per_s = maybe(-300, 300);
      if (o.yaw_rate_deg_per_s || rare(64)) o.yaw_rate_sigma_deg_per_s = sigma(60);
    }
    o.size_x_m = maybe(0, version == 1 ? 102 : 27);
    o.size_y_m = maybe(0, version == 1 ? 102 : 27);
    o.size_z_m = maybe(0, version == 1 ? 102 : 27);
    if (o.size_x_m || rare(64)) o.size_x_sigma_m = sigma(3.5);
    if (o.size_y_m || rare(64)) o.size_y_sigma_m = sigma(3.5);
    if (o.size_z_m || rare(64)) o.size_z_sigma_m = sigma(3.5);
    for (std::size_t i = 0, n = count(8); i < n; ++i) {
      std::string name = class_name(version);
      auto group = name == "group" ? std::optional<std::int64_t>(integer(0, 255)) : std::nullopt;
      if (rare(64)) group = group ? std::nullopt : maybe_integer(0, 255);  // missing, or where it is not allowed
      o.classes.push_back({name, maybe(0, 1), group});
    }
    if (p_.ConsumeBool()) o.quality = number(0, 1);
    for (std::size_t i = 0, n = count(4); i < n; ++i) o.sensor_ids.push_back(integer(0, 255));
    return o;
  }

  /// The parts both versions have; objects and sensors in their version's types.
  template <class C>
  void common(C& c, int version) {
    c.station_id = p_.ConsumeIntegral<std::uint32_t>();
    c.timestamp_ms = integer(0, 4398046511103);
    c.reference_position = reference_position();
    switch (p_.ConsumeIntegralInRange(0, 3)) {
      case 1: c.originating_rsu = rsu(); break;
      case 2: {
        auto& v = c.originating_vehicle.emplace();
        v.heading_deg = maybe(-360, 720);
        v.heading_sigma_deg = sigma(15);
        if constexpr (requires { v.speed_mps; }) {
          v.speed_mps = maybe(0, 170);
          v.speed_sigma_mps = sigma(1.5);
        }
        break;
      }
      case 3:
        if (rare(16)) {  // both: an error
          c.originating_rsu = rsu();
          c.originating_vehicle.emplace();
        }
        break;
      default: break;
    }
    for (std::size_t i = 0, n = count(4); i < n; ++i)
      c.sensors.push_back(sensor<typename decltype(c.sensors)::value_type>(version, c.originating_vehicle.has_value()));
    for (std::size_t i = 0, n = count(6); i < n; ++i)
      c.objects.push_back(object<typename decltype(c.objects)::value_type>(version));
    if (rare(8)) c.number_of_perceived_objects = integer(0, 255);
    c.allow_repeated_ids = rare(4);
  }

 private:
  static void assign(ph::Position& v, double x, double y, std::optional<double> z, std::vector<ph::Sigma> s,
                     std::vector<double> c) {
    v = {x, y, z, std::move(s), std::move(c)};
  }
  static void assign(ph::Velocity& v, double x, double y, std::optional<double> z, std::vector<ph::Sigma> s,
                     std::vector<double> c) {
    v = {x, y, z, std::move(s), std::move(c)};
  }
  static void assign(ph::Acceleration& v, double x, double y, std::optional<double> z, std::vector<ph::Sigma> s,
                     std::vector<double> c) {
    v = {x, y, z, std::move(s), std::move(c)};
  }

  FuzzedDataProvider& p_;
};

template <class C>
void run(const C& c) {
  auto r = ph::to_message(c);  // an exception escaping here is a finding too (libFuzzer: deadly signal)
  if (!r) {
    if (!r.error) cpm::fuzz::finding("no message and no error");
    return;
  }
  auto e = cpm::encode(*r.message);
  if (!e) cpm::fuzz::finding("an accepted physical model does not encode: " + e.error->to_string());
  cpm::DecodeOptions o;
  o.cpm_containers_length = cpm::CpmContainersLength::WithoutExtensionBit;
  o.cdd = cpm::Cdd::V2_1_1;  // encode()'s default dialect
  auto d = cpm::decode(*e.bytes, o);
  if (!d) cpm::fuzz::finding("its UPER does not decode: " + d.error->to_string());
  if (!(*d.message == *r.message)) cpm::fuzz::finding("its UPER decodes to another value");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider p(data, size);
  Filler f(p);
  if (p.ConsumeBool()) {
    ph::v1::Cpm c;
    c.station_type = f.integer(0, 255);
    if (p.ConsumeIntegralInRange(0, 3) == 3) c.generation_delta_time_ms = f.integer(0, 65535);
    f.common(c, 1);
    run(c);
  } else {
    ph::v2::Cpm c;
    c.perceived_object_container = !p.ConsumeBool();  // (0: a valid container of zero objects)
    f.common(c, 2);
    run(c);
  }
  return 0;
}
