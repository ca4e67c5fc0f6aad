// The semantic rules: what PER cannot see. Errors: the modules' WITH COMPONENTS and
// other non-PER-visible constraints (asn1c does not check them, ASN1C-NOTES point 7).
// Warnings: the standards' textual rules that the bytes can still carry; a conformance
// tool must report them rather than refuse the message.
// Each rule is written once against a value of the type it checks (node<D>), and runs in
// two ways: validate() walks a message (semantics.cpp, walk.hpp), decoding checks each
// value as soon as it is read (DecodeRules, at the end of this file), without a second
// pass over the message.
#pragma once
#include <algorithm>
#include <array>
#include <type_traits>
#include <vector>

#include "cpm/v1/schema.hpp"
#include "cpm/v2/schema.hpp"
#include "uper.hpp"

namespace cpm::detail::rules {

inline constexpr std::int64_t kMessageIdCpm = 14;

struct Sink {
  Diagnostics& out;
  // While decoding (DecodeRules), a value's rules run once it is read, so after those of
  // the values inside it: each finding is keyed by its value's place in the walk's
  // (pre-)order, and sort() puts them back in that order.
  std::vector<std::uint32_t>* keys = nullptr;
  std::uint32_t key = 0;       // the key of the value being checked
  std::uint32_t next_key = 1;  // (0: the message's own rules, checked first)
  void error(const uper::Path& p, const std::string& field, std::string msg, Code code = Code::ConstraintViolation) {
    add({Severity::Error, code, join(p, field), std::move(msg), Diagnostic::npos});
  }
  void warn(const uper::Path& p, const std::string& field, std::string msg) {
    add({Severity::Warning, Code::SemanticRule, join(p, field), std::move(msg), Diagnostic::npos});
  }
  void add(Diagnostic d) {
    out.push_back(std::move(d));
    if (keys) keys->push_back(key);
  }
  // The findings in the walk's order (stable: a value's own findings keep theirs).
  void sort() {
    if (!keys || std::is_sorted(keys->begin(), keys->end())) return;
    std::vector<std::size_t> order(out.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return (*keys)[a] < (*keys)[b]; });
    Diagnostics sorted;
    sorted.reserve(out.size());
    for (auto i : order) sorted.push_back(std::move(out[i]));
    out = std::move(sorted);
    std::sort(keys->begin(), keys->end());
  }
  static std::string join(const uper::Path& p, const std::string& field) { return path_join(p.str(), field); }
};

// unique_ids compares up to 16 ids pairwise (those whose low bits repeat). Of more, ids
// below 65536 (every id these rules check: object ids are 16-bit, sensor and container
// ids 8-bit) are marked in a bitset, cleared afterwards bit by bit; a repeat (rare) then
// looks for the first element with its id. Other ids are compared pairwise.
class IdSet {
 public:
  static constexpr std::int64_t kIds = 65536;
  bool insert(std::int64_t id) {  // false: already there
    auto& word = bits_[static_cast<std::size_t>(id) >> 6];
    const std::uint64_t bit = std::uint64_t{1} << (id & 63);
    const bool fresh = (word & bit) == 0;
    word |= bit;
    return fresh;
  }
  void erase(std::int64_t id) { bits_[static_cast<std::size_t>(id) >> 6] &= ~(std::uint64_t{1} << (id & 63)); }

 private:
  std::array<std::uint64_t, kIds / 64> bits_{};
};

template <class List, class IdOf>
void unique_ids(Sink& sink, const uper::Path& p, const List& list, const char* field, IdOf id_of) {
  auto first_with = [&](std::int64_t id) {
    std::size_t k = 0;
    while (id_of(list[k]) != std::optional<std::int64_t>(id)) ++k;
    return k;
  };
  auto repeats = [&](std::size_t i, std::int64_t id, std::size_t first) {
    sink.warn(p, path_member(path_element("", i), field),
              std::string(field) + " " + std::to_string(id) + " repeats that of element " + std::to_string(first));
  };
  if (list.size() <= 16) {
    // A few: compared pairwise, cheaper than marking, and only when an earlier id has
    // the same low 6 bits (`low`: those seen), which distinct ids in a row never do.
    std::uint64_t low = 0;
    for (std::size_t i = 0; i < list.size(); ++i) {
      auto id = id_of(list[i]);
      if (!id) continue;
      const std::uint64_t bit = std::uint64_t{1} << (*id & 63);
      const bool maybe = (low & bit) != 0;
      low |= bit;
      if (!maybe) continue;
      for (std::size_t k = 0; k < i; ++k)
        if (id_of(list[k]) == id) {
          repeats(i, *id, k);
          break;
        }
    }
    return;
  }
  static thread_local IdSet seen;  // (all clear between calls, even when a warning throws)
  struct Clear {
    const List& list;
    IdOf& id_of;
    ~Clear() {
      for (std::size_t i = 0; i < list.size(); ++i)
        if (auto id = id_of(list[i]); id && *id >= 0 && *id < IdSet::kIds) seen.erase(*id);
    }
  } clear{list, id_of};
  for (std::size_t i = 0; i < list.size(); ++i) {
    auto id = id_of(list[i]);
    if (!id) continue;
    bool fresh;
    if (*id >= 0 && *id < IdSet::kIds) {
      fresh = seen.insert(*id);
    } else {
      std::size_t k = first_with(*id);
      fresh = k == i;
    }
    if (!fresh) repeats(i, *id, first_with(*id));
  }
}

struct V1Rules {
  Sink sink;
  // The types node() checks (walk.hpp enters only the values that hold one).
  template <class D>
  static constexpr bool visits() {
    namespace s = v1::schema;
    return std::is_same_v<D, s::OffsetPoint> || std::is_same_v<D, s::CpmParameters> ||
           std::is_same_v<D, s::PerceivedObjectContainerSegmentInfo>;
  }
  template <class D>
  void node(const typename D::value_type& v, const uper::Path& p) {
    namespace s = v1::schema;
    if constexpr (std::is_same_v<D, s::OffsetPoint>) {
      // OffsetPoint: nodeOffsetPointxy (WITH COMPONENTS {..., node-LatLon ABSENT, regional ABSENT})
      auto i = v.nodeOffsetPointxy.index();
      if (i == 6 || i == 7)
        sink.error(p, i == 6 ? "nodeOffsetPointxy.node-LatLon" : "nodeOffsetPointxy.regional",
                   "must be ABSENT (WITH COMPONENTS constraint of OffsetPoint)");
    } else if constexpr (std::is_same_v<D, s::CpmParameters>) {
      if (v.perceivedObjectContainer) {
        auto n = v.perceivedObjectContainer->size();
        if (static_cast<std::size_t>(v.numberOfPerceivedObjects) < n)
          sink.warn(p, "numberOfPerceivedObjects",
                    std::to_string(v.numberOfPerceivedObjects) + " is smaller than the " + std::to_string(n) +
                        " objects listed in perceivedObjectContainer");
        unique_ids(sink, uper_path(p, "perceivedObjectContainer"), *v.perceivedObjectContainer, "objectID",
                   [](auto& o) { return std::optional<std::int64_t>(o.objectID); });
      }
      if (v.sensorInformationContainer)
        unique_ids(sink, uper_path(p, "sensorInformationContainer"), *v.sensorInformationContainer, "sensorID",
                   [](auto& o) { return std::optional<std::int64_t>(o.sensorID); });
    } else if constexpr (std::is_same_v<D, s::PerceivedObjectContainerSegmentInfo>) {
      if (v.thisSegmentNum > v.totalMsgSegments)
        sink.warn(p, "thisSegmentNum",
                  std::to_string(v.thisSegmentNum) + " exceeds totalMsgSegments " + std::to_string(v.totalMsgSegments));
    }
  }
  static uper::Path uper_path(const uper::Path& p, const char* name) {
    uper::Path q = p;
    q.push(name);
    return q;
  }
};

struct V2Rules {
  Sink sink;
  bool cdd4;
  bool* breaks_cdd4_rules;  // (CDD 3.1) the message breaks a rule only 4.x has
  // The types node() checks (walk.hpp enters only the values that hold one).
  template <class D>
  static constexpr bool visits() {
    namespace s = v2::schema;
    using T = typename D::value_type;
    return std::is_same_v<T, v2::RadialShape> || std::is_same_v<T, v2::RadialShapeDetails> ||
           std::is_same_v<D, s::CpmPayload> || std::is_same_v<D, s::PerceivedObjectContainer> ||
           std::is_same_v<D, s::SensorInformationContainer> || std::is_same_v<D, s::TrailerDataSet> ||
           std::is_same_v<T, v2::MapPosition> || std::is_same_v<T, v2::VruClusterInformation> ||
           std::is_same_v<D, s::ObjectClass> || std::is_same_v<T, v2::MessageSegmentationInfo>;
  }
  template <class D>
  void node(const typename D::value_type& v, const uper::Path& p) {
    namespace s = v2::schema;
    using T = typename D::value_type;
    if constexpr (std::is_same_v<T, v2::RadialShape> || std::is_same_v<T, v2::RadialShapeDetails>) {
      // CDD 4.x only: both vertical opening angles, or neither (WITH COMPONENTS of the type).
      bool broken = v.verticalOpeningAngleStart.has_value() != v.verticalOpeningAngleEnd.has_value();
      if (broken && !cdd4 && breaks_cdd4_rules) *breaks_cdd4_rules = true;
      if (broken && cdd4)
        sink.error(p, v.verticalOpeningAngleStart ? "verticalOpeningAngleEnd" : "verticalOpeningAngleStart",
                   "must be PRESENT with the other vertical opening angle (WITH COMPONENTS constraint of " +
                       std::string(D::name) + " in CDD 4.x)");
    }
    if constexpr (std::is_same_v<D, s::CpmPayload>) {
      bool vehicle = false, rsu = false;
      const auto& c = v.cpmContainers;
      for (std::size_t i = 0; i < c.size(); ++i) {
        auto id = c[i].containerId;
        vehicle |= id == 1;
        rsu |= id == 2;
        std::size_t first = 0;  // (a handful of containers: compared pairwise)
        while (c[first].containerId != id) ++first;
        if (first != i)
          sink.warn(p, path_member(path_element("cpmContainers", i), "containerId"),
                    "containerId " + std::to_string(id) + " repeats that of " + path_element("cpmContainers", first));
      }
      if (vehicle && rsu)
        sink.warn(
            p, "cpmContainers",
            "both an originating vehicle (1) and an originating RSU (2) container (ConstraintWrappedCpmContainers)");
    } else if constexpr (std::is_same_v<D, s::PerceivedObjectContainer>) {
      auto n = v.perceivedObjects.size();
      if (static_cast<std::size_t>(v.numberOfPerceivedObjects) < n)
        sink.warn(p, "numberOfPerceivedObjects",
                  std::to_string(v.numberOfPerceivedObjects) + " is smaller than the " + std::to_string(n) +
                      " objects listed in perceivedObjects");
      for (std::size_t i = 0; i < n; ++i)
        if (!v.perceivedObjects[i].objectId)
          sink.error(p, path_member(path_element("perceivedObjects", i), "objectId"),
                     "must be PRESENT (WITH COMPONENTS constraint of PerceivedObjects)");
      uper::Path q = p;
      q.push("perceivedObjects");
      unique_ids(sink, q, v.perceivedObjects, "objectId",
                 [](auto& o) { return o.objectId ? std::optional<std::int64_t>(*o.objectId) : std::nullopt; });
    } else if constexpr (std::is_same_v<D, s::SensorInformationContainer>) {
      unique_ids(sink, p, v, "sensorId", [](auto& o) { return std::optional<std::int64_t>(o.sensorId); });
    } else if constexpr (std::is_same_v<D, s::TrailerDataSet>) {
      for (std::size_t i = 0; i < v.size(); ++i) {
        std::string at = path_element("", i);
        for (auto [present, member] : {std::pair{v[i].frontOverhang.has_value(), "frontOverhang"},
                                       {v[i].rearOverhang.has_value(), "rearOverhang"},
                                       {v[i].trailerWidth.has_value(), "trailerWidth"}})
          if (present)
            sink.error(p, path_member(at, member), "must be ABSENT (WITH COMPONENTS constraint of TrailerDataSet)");
      }
    } else if constexpr (std::is_same_v<T, v2::MapPosition>) {
      if (v.laneId.has_value() == v.connectionId.has_value())
        sink.error(p, v.laneId ? "connectionId" : "laneId",
                   "exactly one of laneId and connectionId must be PRESENT (constraint of MapPosition)");
    } else if constexpr (std::is_same_v<T, v2::VruClusterInformation>) {
      if (v.clusterBoundingBoxShape) {
        auto i = v.clusterBoundingBoxShape
                     ->index();  // Shape: rectangular, circular, polygonal, elliptical, radial, radialShapes
        if (i == 3 || i == 4 || i == 5)
          sink.error(
              p, "clusterBoundingBoxShape",
              "only a rectangular, circular or polygonal shape is allowed (constraint of VruClusterInformation)");
      }
    } else if constexpr (std::is_same_v<D, s::ObjectClass>) {
      if (auto* cluster = std::get_if<2>(&v); cluster && cluster->clusterBoundingBoxShape)
        sink.error(p, "groupSubClass.clusterBoundingBoxShape", "must be ABSENT (constraint of ObjectClass)");
      if (v.index() == 0) {
        auto t = std::get<0>(v);  // (unknown|passengerCar..tram|agricultural)
        if (!(t == 0 || (t >= 5 && t <= 11) || t == 14))
          sink.error(p, "vehicleSubClass",
                     "TrafficParticipantType " + std::to_string(t) +
                         " is not a vehicle (unknown|passengerCar..tram|agricultural)");
      }
    } else if constexpr (std::is_same_v<T, v2::MessageSegmentationInfo>) {
      if (v.thisMsgNo > v.totalMsgNo)
        sink.warn(p, "thisMsgNo", std::to_string(v.thisMsgNo) + " exceeds totalMsgNo " + std::to_string(v.totalMsgNo));
    }
  }
};

// The message's own rules (its header; in v2, whether each containerData is the
// container its containerId names), checked before the values' (key 0).
void check_message(const v1::CPM& m, Sink& sink);
void check_message(const v2::CollectivePerceptionMessage& m, Sink& sink);

}  // namespace cpm::detail::rules

namespace cpm::uper {
// The values the rules check are checked as decode<D> reads them, when the state
// has the rules of its version (DecodeState::rules: a V1Rules or V2Rules).
template <class D>
requires(detail::rules::V1Rules::visits<D>() || detail::rules::V2Rules::visits<D>()) struct DecodeRules<D> {
  using Rules = std::conditional_t<detail::rules::V1Rules::visits<D>(), detail::rules::V1Rules, detail::rules::V2Rules>;
  static constexpr bool active = true;
  static std::uint32_t enter(void* rules) { return static_cast<Rules*>(rules)->sink.next_key++; }
  static void leave(void* rules, std::uint32_t key, const typename D::value_type& v, const Path& path) {
    auto& r = *static_cast<Rules*>(rules);
    r.sink.key = key;
    r.template node<D>(v, path);
  }
};
}  // namespace cpm::uper
