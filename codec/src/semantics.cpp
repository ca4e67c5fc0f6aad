// Rules that PER cannot see. Errors: the modules' WITH COMPONENTS and other
// non-PER-visible constraints (asn1c does not check them, ASN1C-NOTES point 7).
// Warnings: the standards' textual rules that the bytes can still carry; a
// conformance tool must report them rather than refuse the message.
#include <array>
#include <type_traits>

#include "cpm/v1/schema.hpp"
#include "cpm/v2/schema.hpp"
#include "internal.hpp"
#include "walk.hpp"

namespace cpm::detail {
namespace {

constexpr std::int64_t kMessageIdCpm = 14;

struct Sink {
  Diagnostics& out;
  void error(const uper::Path& p, const std::string& field, std::string msg, Code code = Code::ConstraintViolation) {
    out.push_back({Severity::Error, code, join(p, field), std::move(msg), Diagnostic::npos});
  }
  void warn(const uper::Path& p, const std::string& field, std::string msg) {
    out.push_back({Severity::Warning, Code::SemanticRule, join(p, field), std::move(msg), Diagnostic::npos});
  }
  static std::string join(const uper::Path& p, const std::string& field) { return path_join(p.str(), field); }
};

// Ids below 65536 (every id these rules check: object ids are 16-bit, sensor and
// container ids 8-bit) are marked in a bitset, cleared afterwards bit by bit; a repeat
// (rare) then looks for the first element with its id. Other ids are compared pairwise.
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
  static thread_local IdSet seen;  // (all clear between calls, even when a warning throws)
  struct Clear {
    const List& list;
    IdOf& id_of;
    ~Clear() {
      for (std::size_t i = 0; i < list.size(); ++i)
        if (auto id = id_of(list[i]); id && *id >= 0 && *id < IdSet::kIds) seen.erase(*id);
    }
  } clear{list, id_of};
  auto first_with = [&](std::int64_t id) {
    std::size_t k = 0;
    while (id_of(list[k]) != std::optional<std::int64_t>(id)) ++k;
    return k;
  };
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
    if (!fresh)
      sink.warn(p, path_member(path_element("", i), field),
                std::string(field) + " " + std::to_string(*id) + " repeats that of element " +
                    std::to_string(first_with(*id)));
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

}  // namespace

void validate_v1(const v1::CPM& m, Diagnostics& out) {
  Sink sink{out};
  uper::Path root;
  if (m.header.protocolVersion != 1)
    sink.error(root, "header.protocolVersion", "must be 1 in a TR 103 562 CPM (decoders pick the version from it)",
               Code::ConstraintViolation);
  if (m.header.messageID != kMessageIdCpm)
    sink.warn(root, "header.messageID", "messageID " + std::to_string(m.header.messageID) + " is not cpm(14)");
  V1Rules rules{sink};
  walk::walk<v1::schema::CPM>(m, root, rules);
}

void validate_v2(const v2::CollectivePerceptionMessage& m, Diagnostics& out, bool cdd4, bool* breaks_cdd4_rules) {
  Sink sink{out};
  uper::Path root;
  root.cdd4 = cdd4;
  if (m.header.protocolVersion != 2)
    sink.error(root, "header.protocolVersion", "must be 2 (WITH COMPONENTS constraint of CollectivePerceptionMessage)");
  if (m.header.messageId != kMessageIdCpm)
    sink.warn(root, "header.messageId", "messageId " + std::to_string(m.header.messageId) + " is not cpm(14)");
  // The containerData type must be the one its containerId names.
  for (std::size_t i = 0; i < m.payload.cpmContainers.size(); ++i) {
    auto& c = m.payload.cpmContainers[i];
    std::size_t want = c.containerId >= 1 && c.containerId <= 5 ? static_cast<std::size_t>(c.containerId - 1) : 5;
    if (c.containerData.index() != want)
      sink.error(root, "payload.cpmContainers[" + std::to_string(i) + "].containerData",
                 "does not hold the container that containerId " + std::to_string(c.containerId) + " names",
                 Code::MismatchedOpenType);
  }
  V2Rules rules{sink, cdd4, breaks_cdd4_rules};
  walk::walk<v2::schema::CollectivePerceptionMessage>(m, root, rules);
}

}  // namespace cpm::detail
