// cpm::rules on every class name cpm::view can produce. The names come from viewing a message
// with each value the schema allows in the ObjectClass CHOICE (v1 and v2; the v2 VRU
// sub-profiles with the codes of both CDD dialects, which the one v2 model holds); what each
// name should be comes from the ASN.1 identifiers of its alternative, not from the name.
#include "cpm/rules.hpp"

#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "cpm/v1/schema.hpp"
#include "cpm/v2/schema.hpp"
#include "cpm/view.hpp"

namespace {

namespace rules = cpm::rules;
using cpm::schema::Kind;
using rules::RoadUserKind;

template <class L>
struct AsTuple;
template <class... A>
struct AsTuple<cpm::schema::List<A...>> {
  using type = std::tuple<A...>;
};

// f.template operator()<I, A>() for each alternative A (index I) of the CHOICE D.
template <class D, class F>
void each_alternative(F&& f) {
  using T = typename AsTuple<typename D::alternatives>::type;
  [&]<std::size_t... I>(std::index_sequence<I...>) { (f.template operator()<I, std::tuple_element_t<I, T>>(), ...); }
  (std::make_index_sequence<std::tuple_size_v<T>>{});
}

// Every value of an INTEGER or ENUMERATED: its range, or its enumerators and the INTEGER range
// CDD 4.x gives it.
template <class D>
std::vector<long long> codes() {
  std::set<long long> s;
  if constexpr (D::kind == Kind::Integer) {
    static_assert(D::value.constrained);
    for (long long v = D::value.lower; v <= D::value.upper; ++v) s.insert(v);
  } else {
    static_assert(D::kind == Kind::Enumerated);
    for (auto& e : D::root) s.insert(e.value);
    for (auto& e : D::additions) s.insert(e.value);
    if constexpr (requires { D::cdd4::value; })
      for (long long v = D::cdd4::value.lower; v <= D::cdd4::value.upper; ++v) s.insert(v);
  }
  return {s.begin(), s.end()};
}

struct Sample {
  std::string from;  // the ASN.1 alternative and code, for the failure message
  std::string name;  // what cpm::view calls it
  bool type_a = false;
  std::optional<RoadUserKind> kind;  // when the alternative decides it
};

std::string v2_name(const cpm::v2::ObjectClass& c) {
  cpm::v2::PerceivedObject o;
  o.objectId = 1;
  o.classification = cpm::v2::ObjectClassDescription{{c, 50}};
  cpm::v2::PerceivedObjectContainer poc;
  poc.numberOfPerceivedObjects = 1;
  poc.perceivedObjects = {o};
  cpm::v2::CollectivePerceptionMessage m;
  m.payload.cpmContainers.push_back({5, poc});
  return cpm::view(m).objects.at(0).classes.at(0).name;
}

// TS 103 324 clause 6.1.2.3 in the words of the ASN.1: Type-A are the VRU profiles pedestrian,
// bicyclistAndLightVruVehicle and animal, groupSubClass and otherSubClass. A VRU profile newer
// than the schema ("vru/unknown") is not a motorcyclist as far as the receiver knows: Type-A.
std::vector<Sample> v2_samples() {
  namespace s = cpm::v2::schema;
  using cpm::v2::ObjectClass;
  std::vector<Sample> out;
  each_alternative<s::ObjectClass>([&]<std::size_t I, class A>() {
    using D = typename A::type;
    const std::string alt = A::name;
    if constexpr (D::kind == Kind::Choice) {  // vruSubClass: a profile and its sub-profile
      static const std::map<std::string, RoadUserKind> kKind = {{"pedestrian", RoadUserKind::pedestrian},
                                                                {"bicyclistAndLightVruVehicle", RoadUserKind::cyclist},
                                                                {"motorcyclist", RoadUserKind::vehicle},
                                                                {"animal", RoadUserKind::animal}};
      each_alternative<D>([&]<std::size_t J, class P>() {
        using E = typename P::type;
        const std::string profile = P::name;
        for (long long c : codes<E>()) {
          typename D::value_type vru{std::in_place_index<J>, static_cast<typename E::value_type>(c)};
          out.push_back({alt + "." + profile + " " + std::to_string(c),
                         v2_name(ObjectClass{std::in_place_index<I>, vru}), profile != "motorcyclist",
                         kKind.at(profile)});
        }
      });
      typename D::value_type newer{cpm::UnknownAlternative{0, {}}};
      out.push_back(
          {alt + ".(extension)", v2_name(ObjectClass{std::in_place_index<I>, newer}), true, RoadUserKind::other});
    } else if constexpr (D::kind == Kind::Sequence) {  // groupSubClass
      out.push_back({alt, v2_name(ObjectClass{std::in_place_index<I>, typename D::value_type{}}),
                     alt == "groupSubClass", RoadUserKind::other});
    } else {  // vehicleSubClass (TrafficParticipantType: its name says the kind), otherSubClass
      for (long long c : codes<D>())
        out.push_back({alt + " " + std::to_string(c),
                       v2_name(ObjectClass{std::in_place_index<I>, static_cast<typename D::value_type>(c)}),
                       alt == "otherSubClass",
                       alt == "otherSubClass" ? std::optional(RoadUserKind::other) : std::nullopt});
    }
  });
  out.push_back({"(extension)", v2_name(ObjectClass{cpm::UnknownAlternative{0, {}}}), false, std::nullopt});
  return out;
}

std::string v1_name(const cpm::v1::ObjectClass_class_& c) {
  cpm::v1::PerceivedObject o;
  o.classification = cpm::v1::ObjectClassDescription{{50, c}};
  cpm::v1::CPM m;
  m.cpm.cpmParameters.perceivedObjectContainer = cpm::v1::PerceivedObjectContainer{o};
  return cpm::view(m).objects.at(0).classes.at(0).name;
}

// TR 103 562: persons and animals are Type-A. v1's "other/..." names are those of v2's other
// class, so the one rule on names makes them Type-A too, as the judge has always counted them
// (the catalogue's text names persons and animals only: an open point, not decided here).
std::vector<Sample> v1_samples() {
  namespace s = cpm::v1::schema;
  std::vector<Sample> out;
  each_alternative<s::ObjectClass_class_>([&]<std::size_t I, class A>() {
    using D = typename A::type;  // VehicleSubclass, PersonSubclass, ...: { type, confidence }
    using M = std::tuple_element_t<0, typename AsTuple<typename D::members>::type>;
    static_assert(std::string_view(M::name) == "type");
    const std::string alt = A::name;
    std::optional<RoadUserKind> kind;  // a person's kind depends on its subclass
    if (alt == "vehicle") kind = RoadUserKind::vehicle;
    if (alt == "animal") kind = RoadUserKind::animal;
    if (alt == "other") kind = RoadUserKind::other;
    for (long long c : codes<typename M::type>()) {
      typename D::value_type sub{};
      M::get(sub) = c;
      out.push_back({alt + " " + std::to_string(c), v1_name(cpm::v1::ObjectClass_class_{std::in_place_index<I>, sub}),
                     alt == "person" || alt == "animal" || alt == "other", kind});
    }
  });
  return out;
}

void check(const std::vector<Sample>& samples) {
  for (const auto& s : samples) {
    EXPECT_EQ(rules::type_a(s.name), s.type_a) << s.from << ": \"" << s.name << "\"";
    auto k = rules::road_user_kind(s.name);
    if (s.name == "unknown")
      EXPECT_EQ(k, std::nullopt) << s.from;
    else if (s.kind)
      EXPECT_EQ(k, s.kind) << s.from << ": \"" << s.name << "\" is " << (k ? rules::to_string(*k) : "nullopt");
    else
      EXPECT_TRUE(k.has_value()) << s.from << ": \"" << s.name << "\"";
  }
}

std::set<std::string> names(const std::vector<Sample>& samples) {
  std::set<std::string> out;
  for (const auto& s : samples) out.insert(s.name);
  return out;
}

}  // namespace

TEST(Rules, TypeAAndKindOfEveryV2ClassName) {
  auto samples = v2_samples();
  check(samples);
  // Both dialects' names were made: 3.1's `max`, 4.x's `roadbike` and unnamed 4.x codes.
  auto n = names(samples);
  for (const char* name :
       {"vehicle/passengerCar", "vehicle/pedestrian", "vru/pedestrian", "vru/pedestrian/road-worker",
        "vru/pedestrian/max", "vru/pedestrian/7", "vru/bicyclistAndLightVruVehicle/roadbike", "vru/motorcyclist/moped",
        "vru/animal/wild-animal", "vru/unknown", "group", "other/singleObject", "other/200", "unknown"})
    EXPECT_TRUE(n.count(name)) << name;
}

TEST(Rules, TypeAAndKindOfEveryV1ClassName) {
  auto samples = v1_samples();
  check(samples);
  auto n = names(samples);
  for (const char* name : {"vehicle/moped", "vehicle/200", "person/pedestrian", "person/cyclist", "person/personGroup",
                           "animal/unknown", "other/roadSideUnit"})
    EXPECT_TRUE(n.count(name)) << name;
  EXPECT_EQ(rules::road_user_kind("person/pedestrian"), RoadUserKind::pedestrian);
  EXPECT_EQ(rules::road_user_kind("person/cyclist"), RoadUserKind::cyclist);
  EXPECT_EQ(rules::road_user_kind("person/personInWheelchair"), RoadUserKind::other);
}

// Two questions: the inclusion rule goes by the class container the sender chose (a
// TrafficParticipantType in the vehicle container is Type-B), the road-user kind by what the
// class says.
TEST(Rules, VehiclePedestrianIsTypeBYetAPedestrian) {
  EXPECT_FALSE(rules::type_a("vehicle/pedestrian"));
  EXPECT_EQ(rules::road_user_kind("vehicle/pedestrian"), RoadUserKind::pedestrian);
  EXPECT_TRUE(rules::type_a("vru/pedestrian"));
  EXPECT_EQ(rules::road_user_kind("vru/pedestrian"), RoadUserKind::pedestrian);
  EXPECT_FALSE(rules::type_a("vehicle/cyclist"));
  EXPECT_EQ(rules::road_user_kind("vehicle/cyclist"), RoadUserKind::cyclist);
  EXPECT_FALSE(rules::type_a("vehicle/animal"));
  EXPECT_EQ(rules::road_user_kind("vehicle/animal"), RoadUserKind::animal);
  // and a VRU motorcyclist: Type-B, a vehicle to a motion model
  EXPECT_FALSE(rules::type_a("vru/motorcyclist/moped"));
  EXPECT_EQ(rules::road_user_kind("vru/motorcyclist/moped"), RoadUserKind::vehicle);
}

TEST(Rules, WholePathSegmentsOnly) {
  EXPECT_TRUE(rules::is_under("vru/pedestrian/road-worker", rules::kVruPedestrian));
  EXPECT_TRUE(rules::is_under("vru/pedestrian", rules::kVruPedestrian));
  EXPECT_FALSE(rules::is_under("vru/pedestrianX", rules::kVruPedestrian));
  EXPECT_FALSE(rules::is_under("vru", rules::kVruPedestrian));
  EXPECT_FALSE(rules::type_a("groupie"));
  EXPECT_EQ(rules::road_user_kind("vehicle/pedestrianX"), RoadUserKind::vehicle);
  EXPECT_EQ(rules::road_user_kind(""), std::nullopt);
}

TEST(Rules, TheMostConfidentClassDecides) {
  cpm::PerceptionView::Object o;
  EXPECT_EQ(rules::most_confident_class(o), nullptr);
  EXPECT_FALSE(rules::type_a(o));  // unclassified: Type-B
  o.classes = {
      {"vehicle/passengerCar", 0.3}, {"vru/pedestrian", 0.6}, {"vru/motorcyclist", 0.6}, {"group", std::nullopt}};
  ASSERT_NE(rules::most_confident_class(o), nullptr);
  EXPECT_EQ(rules::most_confident_class(o)->name, "vru/pedestrian");  // the first of equals
  EXPECT_TRUE(rules::type_a(o));
  o.classes[1].confidence = std::nullopt;  // unavailable counts as 0
  EXPECT_EQ(rules::most_confident_class(o)->name, "vru/motorcyclist");
  EXPECT_FALSE(rules::type_a(o));
  o.classes = {{"group", std::nullopt}, {"vehicle/bus", std::nullopt}};
  EXPECT_EQ(rules::most_confident_class(o)->name, "group");
}

TEST(Rules, AnnexFValues) {
  EXPECT_EQ(rules::kGenCpmMin_ms, 100);
  EXPECT_EQ(rules::kGenCpmMax_ms, 1000);
  EXPECT_EQ(rules::kAddSensorInformation_ms, 1000);
  EXPECT_EQ(rules::kTypeAPeriod_ms, 500);
  EXPECT_EQ(rules::kPositionChange_m, 4.0);
  EXPECT_EQ(rules::kSpeedChange_mps, 0.5);
  EXPECT_EQ(rules::kDirectionChange_deg, 4.0);
  EXPECT_EQ(rules::kObjectAgeMax_ms, 1500);
}
