// For every test purpose: a capture that passes it and one that does not, both made from the
// reference generation service's output (which passes everything) with one defect added.
#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>

#include "capture_builder.hpp"
#include "cpm/codec.hpp"
#include "cpm/reference/generation.hpp"
#include "scene.hpp"

namespace ct = cpm::conform::test;
using cpm::Message;
using cpm::conform::Options;
using cpm::conform::Report;
using cpm::conform::Verdict;

namespace {

constexpr std::uint32_t kStation = 77;

std::vector<ct::Tx> generated(int version, double seconds, std::size_t max_size = 1100, int extra = 0) {
  cpm::reference::StationConfig c;
  c.version = version;
  c.station_id = kStation;
  c.latitude_deg = 48.137, c.longitude_deg = 11.575;
  c.max_size = max_size;
  cpm::reference::GenerationService g(c);
  const std::int64_t t0 = ct::its_ms(1767225600.0);
  std::vector<ct::Tx> out;
  for (int k = 0; k * 0.1 < seconds - 1e-9; ++k) {
    std::int64_t now = t0 + 100 * k;
    for (auto& b : g.generate(now, cpm::reference::test::scene(0.1 * k, version, extra)))
      out.push_back({ct::unix_s(now) + 0.002, b, ct::rsu_frame(), false});
  }
  return out;
}

Message msg(const ct::Tx& tx) {
  auto d = cpm::decode(tx.payload);
  EXPECT_TRUE(d) << (d.error ? d.error->to_string() : "");
  return *d.message;
}
void put(ct::Tx& tx, const Message& m) {
  auto e = cpm::encode(m);
  ASSERT_TRUE(e) << e.error->to_string();
  tx.payload = *e.bytes;
}
template <class F>
void mutate(ct::Tx& tx, F&& f) {
  auto m = msg(tx);
  f(m);
  put(tx, m);
}
cpm::v1::CpmParameters& p1(Message& m) { return std::get<cpm::v1::CPM>(m).cpm.cpmParameters; }
cpm::v2::CollectivePerceptionMessage& m2(Message& m) { return std::get<cpm::v2::CollectivePerceptionMessage>(m); }
template <class T>
T* container(Message& m) {
  for (auto& c : m2(m).payload.cpmContainers)
    if (auto* p = std::get_if<T>(&c.containerData)) return p;
  return nullptr;
}
std::size_t n_objects(Message& m) {
  if (m.index() == 0) return p1(m).perceivedObjectContainer ? p1(m).perceivedObjectContainer->size() : 0;
  auto* poc = container<cpm::v2::PerceivedObjectContainer>(m);
  return poc ? poc->perceivedObjects.size() : 0;
}
bool has_sensors(Message& m) {
  return m.index() == 0 ? p1(m).sensorInformationContainer.has_value()
                        : container<cpm::v2::SensorInformationContainer>(m) != nullptr;
}
void drop_sensors(Message& m) {
  if (m.index() == 0) return p1(m).sensorInformationContainer.reset();
  auto& cs = m2(m).payload.cpmContainers;
  std::erase_if(cs, [](auto& c) { return c.containerId == 3; });
}
// Object ids of a message, and removing / copying objects.
std::vector<std::int64_t> ids(Message& m) {
  std::vector<std::int64_t> out;
  if (m.index() == 0) {
    if (p1(m).perceivedObjectContainer)
      for (auto& o : *p1(m).perceivedObjectContainer) out.push_back(o.objectID);
  } else if (auto* poc = container<cpm::v2::PerceivedObjectContainer>(m)) {
    for (auto& o : poc->perceivedObjects) out.push_back(*o.objectId);
  }
  return out;
}
void drop_object(Message& m, std::int64_t id) {
  if (m.index() == 0) {
    auto& l = *p1(m).perceivedObjectContainer;
    std::erase_if(l, [&](auto& o) { return o.objectID == id; });
    if (l.empty()) p1(m).perceivedObjectContainer.reset();
  } else {
    auto& l = container<cpm::v2::PerceivedObjectContainer>(m)->perceivedObjects;
    std::erase_if(l, [&](auto& o) { return o.objectId == id; });
  }
}

Verdict verdict(const Report& r, int version, const std::string& tp) {
  auto* l = ct::line(r, "CPM" + std::to_string(version) + "-" + tp, kStation);
  EXPECT_NE(l, nullptr) << tp;
  return l ? l->verdict : Verdict::Inconc;
}
std::string evidence(const Report& r, int version, const std::string& tp) {
  auto* l = ct::line(r, "CPM" + std::to_string(version) + "-" + tp, kStation);
  return l ? l->evidence : "";
}
bool ok(Verdict v) { return v == Verdict::Pass; }

// Index of the first transmission at or after `t` seconds into the capture.
std::size_t at(const std::vector<ct::Tx>& txs, double t) {
  for (std::size_t i = 0; i < txs.size(); ++i)
    if (txs[i].time_s >= txs[0].time_s + t - 1e-6) return i;
  return txs.size();
}

// The station silent from `from` to `to` seconds into the capture.
std::vector<ct::Tx> silent(std::vector<ct::Tx> txs, double from, double to) {
  txs.erase(txs.begin() + static_cast<long>(at(txs, from)), txs.begin() + static_cast<long>(at(txs, to)));
  return txs;
}

}  // namespace

class Judge : public ::testing::TestWithParam<int> {
 protected:
  int v() const { return GetParam(); }
  std::vector<ct::Tx> base(double seconds = 5) { return generated(v(), seconds); }
  // The test purpose passes on the clean capture and gives `expected` on the damaged one.
  void expect(const std::string& tp, const std::vector<ct::Tx>& damaged, Verdict expected, Options o = {},
              std::vector<ct::Tx> clean = {}) {
    if (clean.empty()) clean = base();
    auto good = ct::judge(clean, o);
    EXPECT_EQ(verdict(good, v(), tp), Verdict::Pass) << tp << " on the clean capture: " << evidence(good, v(), tp);
    auto bad = ct::judge(damaged, o);
    EXPECT_EQ(verdict(bad, v(), tp), expected) << tp << ": " << evidence(bad, v(), tp);
    // cpm-conform's exit status: 0 on the clean capture, 1 wherever a FAIL is expected.
    EXPECT_FALSE(good.any_fail()) << tp << " on the clean capture: " << ct::dump(good);
    if (expected == Verdict::Fail) EXPECT_TRUE(bad.any_fail()) << tp;
  }
};

TEST_P(Judge, Fmt001HeaderMessageId) {
  auto txs = base();
  mutate(txs[3], [&](Message& m) {
    if (m.index() == 0)
      std::get<0>(m).header.messageID = 255;
    else
      m2(m).header.messageId = 13;
  });
  expect("FMT-001", txs, v() == 1 ? Verdict::Warn : Verdict::Fail);
}

TEST_P(Judge, Fmt001ProtocolVersionOfTheOtherVersion) {
  auto txs = base();
  txs[2].payload[0] = static_cast<std::uint8_t>(3 - v());  // says the other version; decodes only as its own
  auto r = ct::judge(txs);
  EXPECT_EQ(verdict(r, v(), "FMT-001"), Verdict::Fail) << evidence(r, v(), "FMT-001");
  EXPECT_NE(evidence(r, v(), "FMT-001").find("protocolVersion"), std::string::npos);
  EXPECT_EQ(r.stations.size(), 1u);  // still judged as the same station
}

TEST_P(Judge, Fmt002UndecodableMessage) {
  auto txs = base();
  txs[4].payload.resize(txs[4].payload.size() / 2);
  expect("FMT-002", txs, Verdict::Fail);
  auto r = ct::judge(txs);
  EXPECT_EQ(r.stations[0].undecodable, 1u);
}

TEST_P(Judge, Fmt003NonCanonicalPadding) {
  auto txs = base();
  bool made = false;
  for (auto& tx : txs) {
    auto b = tx.payload;
    b.back() |= 1;  // a padding bit after the PDU, where the message has some
    auto d = cpm::decode(b);
    if (d &&
        std::any_of(d.warnings.begin(), d.warnings.end(), [](auto& w) { return w.code == cpm::Code::NonCanonical; })) {
      tx.payload = b;
      made = true;
      break;
    }
  }
  ASSERT_TRUE(made);
  expect("FMT-003", txs, Verdict::Warn);
}

TEST_P(Judge, Fmt004OriginatingStation) {
  auto txs = base();
  mutate(txs[1], [&](Message& m) {
    if (m.index() == 0) {
      p1(m).managementContainer.stationType = 5;  // a passenger car with an RSU container
    } else {
      cpm::v2::WrappedCpmContainer c;
      c.containerId = 1;
      cpm::v2::OriginatingVehicleContainer veh;
      veh.orientationAngle.value = 900;
      veh.orientationAngle.confidence = 10;
      c.containerData = veh;
      m2(m).payload.cpmContainers.insert(m2(m).payload.cpmContainers.begin(), c);
    }
  });
  expect("FMT-004", txs, Verdict::Fail);
}

TEST_P(Judge, Fmt005ContainerTwice) {
  if (v() == 1) GTEST_SKIP() << "v1 has no container list";
  auto txs = base();
  mutate(txs[1], [&](Message& m) {
    auto& cs = m2(m).payload.cpmContainers;
    auto poc = *std::find_if(cs.begin(), cs.end(), [](auto& c) { return c.containerId == 5; });
    cs.push_back(poc);
  });
  expect("FMT-005", txs, Verdict::Warn);
}

TEST_P(Judge, Fmt006NumberOfPerceivedObjects) {
  auto txs = base();
  mutate(txs[0], [&](Message& m) {
    ASSERT_GE(n_objects(m), 2u);
    if (m.index() == 0)
      p1(m).numberOfPerceivedObjects = 1;
    else
      container<cpm::v2::PerceivedObjectContainer>(m)->numberOfPerceivedObjects = 1;
  });
  expect("FMT-006", txs, Verdict::Fail);
}

TEST_P(Judge, Fmt007RepeatedObjectId) {
  auto txs = base();
  mutate(txs[0], [&](Message& m) {
    if (m.index() == 0)
      (*p1(m).perceivedObjectContainer)[1].objectID = (*p1(m).perceivedObjectContainer)[0].objectID;
    else {
      auto& l = container<cpm::v2::PerceivedObjectContainer>(m)->perceivedObjects;
      l[1].objectId = l[0].objectId;
    }
  });
  expect("FMT-007", txs, Verdict::Fail);
}

TEST_P(Judge, Fmt008RepeatedSensorId) {
  auto txs = base();
  mutate(txs[0], [&](Message& m) {
    if (m.index() == 0) {
      auto& l = *p1(m).sensorInformationContainer;
      l.push_back(l[0]);
    } else {
      auto& l = *container<cpm::v2::SensorInformationContainer>(m);
      l.push_back(l[0]);
    }
  });
  expect("FMT-008", txs, Verdict::Fail);
}

TEST_P(Judge, Fmt009UnknownSensorReference) {
  auto txs = base();
  mutate(txs[5], [&](Message& m) {
    if (m.index() == 0)
      (*p1(m).perceivedObjectContainer)[0].sensorIDList = std::vector<std::int64_t>{9};
    else
      container<cpm::v2::PerceivedObjectContainer>(m)->perceivedObjects[0].sensorIdList = std::vector<std::int64_t>{9};
  });
  expect("FMT-009", txs, Verdict::Warn);
}

TEST_P(Judge, Fmt010PerceptionRegions) {
  if (v() == 1) GTEST_SKIP() << "v1 has no perception regions";
  auto add_region = [](ct::Tx& tx, std::int64_t object) {
    mutate(tx, [&](Message& m) {
      cpm::v2::PerceptionRegion r;
      r.perceptionRegionConfidence = 90;
      r.perceptionRegionShape =
          cpm::v2::CircularShape{.shapeReferencePoint = std::nullopt, .radius = 500, .height = std::nullopt};
      r.perceivedObjectIds = std::vector<std::int64_t>{object};
      cpm::v2::WrappedCpmContainer c;
      c.containerId = 4;
      c.containerData = cpm::v2::PerceptionRegionContainer{r};
      m2(m).payload.cpmContainers.push_back(c);
    });
  };
  auto clean = base(), txs = base();
  add_region(clean[0], ids(*std::make_unique<Message>(msg(clean[0])))[0]);
  add_region(txs[0], 999);
  expect("FMT-010", txs, Verdict::Fail, {}, clean);
}

TEST_P(Judge, Fmt011FreeSpaceWithoutSensorInformation) {
  if (v() == 2) GTEST_SKIP() << "v2 has no free space addendum";
  auto add_fsa = [](ct::Tx& tx) {
    mutate(tx, [&](Message& m) {
      cpm::v1::FreeSpaceAddendum a;
      a.freeSpaceConfidence = 80;
      a.freeSpaceArea = cpm::v1::AreaCircular{.nodeCenterPoint = std::nullopt, .radius = 30};
      p1(m).freeSpaceAddendumContainer = std::vector<cpm::v1::FreeSpaceAddendum>{a};
    });
  };
  auto clean = base(), txs = base();
  add_fsa(clean[0]);  // with the first sensor information
  std::size_t late = at(txs, 1.5);
  ASSERT_FALSE(has_sensors(*std::make_unique<Message>(msg(txs[late]))));
  add_fsa(txs[late]);  // 500 ms after the last sensor information... still within 1 s
  auto r = ct::judge(txs);
  EXPECT_EQ(verdict(r, 1, "FMT-011"), Verdict::Pass);
  // without any sensor information in the second before it
  for (std::size_t i = 0; i < late; ++i) mutate(txs[i], [](Message& m) { drop_sensors(m); });
  expect("FMT-011", txs, Verdict::Warn, {}, clean);
}

TEST_P(Judge, Tim001TwoCpmsFortyMillisecondsApart) {
  auto txs = base();
  auto extra = txs[10];
  extra.time_s += 0.040;
  mutate(extra, [](Message& m) {
    if (m.index() == 0)
      std::get<0>(m).cpm.generationDeltaTime = (std::get<0>(m).cpm.generationDeltaTime + 40) % 65536;
    else
      m2(m).payload.managementContainer.referenceTime += 40;
  });
  txs.insert(txs.begin() + 11, extra);
  expect("TIM-001", txs, Verdict::Fail);
  EXPECT_EQ(verdict(ct::judge(txs, {.lossy = true}), v(), "TIM-001"), Verdict::Fail);  // no lost frame explains it
}

// Capture time alone proves nothing: DCC may hold a frame generated 100 ms before the next.
TEST_P(Judge, Tim001ShortCaptureIntervalWithConformingReferenceTimesWarns) {
  auto txs = base();
  txs[10].time_s += 0.060;  // captured 40 ms before the next, generated 100 ms before it
  expect("TIM-001", txs, Verdict::Warn);
  auto e = evidence(ct::judge(txs), v(), "TIM-001");
  EXPECT_NE(e.find("DCC"), std::string::npos) << e;
  // a reference time on another clock: only the capture time is left, which cannot prove it
  for (auto& tx : txs)
    mutate(tx, [](Message& m) {
      if (m.index() == 0)
        std::get<0>(m).cpm.generationDeltaTime = (std::get<0>(m).cpm.generationDeltaTime + 20000) % 65536;
      else
        m2(m).payload.managementContainer.referenceTime -= 3'600'000;
    });
  e = evidence(ct::judge(txs), v(), "TIM-001");
  EXPECT_EQ(verdict(ct::judge(txs), v(), "TIM-001"), Verdict::Warn) << e;
  EXPECT_NE(e.find("not on the TimestampIts clock"), std::string::npos) << e;
}

// An RSU generating 60 ms apart: WARN (the 50 ms the restatements allow it are not confirmed);
// a vehicle doing the same: FAIL.
TEST_P(Judge, Tim001RoadsideUnitsMayGoBelowTheVehiclesMinimum) {
  auto sixty = [&](bool as_vehicle) {
    auto txs = base();  // an event moved earlier, to 60 ms after the one before
    const auto shift = static_cast<std::int64_t>(std::llround((txs[11].time_s - txs[10].time_s) * 1000)) - 60;
    txs[11].time_s -= static_cast<double>(shift) / 1000;
    mutate(txs[11], [&](Message& m) {
      if (m.index() == 0)
        std::get<0>(m).cpm.generationDeltaTime = (std::get<0>(m).cpm.generationDeltaTime + 65536 - shift) % 65536;
      else
        m2(m).payload.managementContainer.referenceTime -= shift;
    });
    if (as_vehicle)
      for (auto& tx : txs) {
        tx.spec.source.station_type = 5;
        mutate(tx, [](Message& m) {
          if (m.index() == 0) {
            p1(m).managementContainer.stationType = 5;
            p1(m).stationDataContainer.reset();
          } else {
            std::erase_if(m2(m).payload.cpmContainers, [](auto& c) { return c.containerId == 2; });
          }
        });
      }
    return ct::judge(txs);
  };
  auto rsu = sixty(false), vehicle = sixty(true);
  EXPECT_EQ(verdict(rsu, v(), "TIM-001"), Verdict::Warn) << evidence(rsu, v(), "TIM-001");
  EXPECT_NE(evidence(rsu, v(), "TIM-001").find("roadside unit"), std::string::npos);
  EXPECT_EQ(verdict(vehicle, v(), "TIM-001"), Verdict::Fail) << evidence(vehicle, v(), "TIM-001");
}

TEST_P(Judge, Tim002SilenceOfTwoAndAHalfSeconds) {
  auto txs = base(8);
  txs = silent(txs, 2.0, 4.5);
  expect("TIM-002", txs, Verdict::Fail);
  EXPECT_EQ(verdict(ct::judge(txs, {.lossy = true}), v(), "TIM-002"), Verdict::Inconc);
}

// generationDeltaTime wraps every 65.536 s: 65.6 s of silence is no 64 ms interval.
TEST_P(Judge, Tim001AfterAWrapOfGenerationDeltaTime) {
  auto txs = base(70);
  txs = silent(txs, 2.0, 2.0 + 65.6);
  auto r = ct::judge(txs);
  EXPECT_EQ(verdict(r, v(), "TIM-001"), Verdict::Pass) << evidence(r, v(), "TIM-001");
  EXPECT_EQ(verdict(r, v(), "TIM-002"), Verdict::Fail) << evidence(r, v(), "TIM-002");
}

// 1.5 s: no configuration forbids it (an event every T_GenCpm = 1 s that produced no CPM).
TEST_P(Judge, Tim002SilenceOfOneAndAHalfSecondsWarns) {
  auto txs = base(8);
  txs = silent(txs, 2.0, 3.5);
  expect("TIM-002", txs, Verdict::Warn);
  EXPECT_EQ(verdict(ct::judge(txs, {.lossy = true}), v(), "TIM-002"), Verdict::Inconc);
}

TEST_P(Judge, Tim003ReferenceTimeBackwardsOrRepeated) {
  auto back = base(), same = base();
  mutate(back[6], [](Message& m) {
    if (m.index() == 0)
      std::get<0>(m).cpm.generationDeltaTime = (std::get<0>(m).cpm.generationDeltaTime + 65536 - 2000) % 65536;
    else
      m2(m).payload.managementContainer.referenceTime -= 2000;
  });
  expect("TIM-003", back, Verdict::Warn);  // no clause makes it monotonic
  auto prev = msg(same[5]);
  mutate(same[6], [&](Message& m) {
    if (m.index() == 0)
      std::get<0>(m).cpm.generationDeltaTime = std::get<0>(prev).cpm.generationDeltaTime;
    else
      m2(m).payload.managementContainer.referenceTime = m2(prev).payload.managementContainer.referenceTime;
  });
  expect("TIM-003", same, Verdict::Warn);
}

TEST_P(Judge, Tim004UtcWithoutLeapSeconds) {
  auto txs = base();
  for (auto& tx : txs) tx.time_s += 5.0;  // the sender's reference time is 5 s behind TAI
  expect("TIM-004", txs, Verdict::Warn);
  EXPECT_NE(evidence(ct::judge(txs), v(), "TIM-004").find("leap"), std::string::npos);
  // a sender counting from 1970 (Unix time) instead of 2004
  auto unix_clock = base();
  for (auto& tx : unix_clock)
    mutate(tx, [&](Message& m) {
      auto unix_ms = static_cast<std::int64_t>(std::llround(tx.time_s * 1000));
      if (m.index() == 0)
        std::get<0>(m).cpm.generationDeltaTime = unix_ms % 65536;
      else
        m2(m).payload.managementContainer.referenceTime = unix_ms;
    });
  auto r = ct::judge(unix_clock);
  EXPECT_EQ(verdict(r, v(), "TIM-004"), Verdict::Warn);
  EXPECT_NE(evidence(r, v(), "TIM-004").find("Unix time"), std::string::npos) << evidence(r, v(), "TIM-004");
}

TEST_P(Judge, Tim005SaturatedMeasurementTime) {
  auto txs = base();
  mutate(txs[2], [](Message& m) {
    if (m.index() == 0)
      (*p1(m).perceivedObjectContainer)[0].timeOfMeasurement = 1500;
    else
      container<cpm::v2::PerceivedObjectContainer>(m)->perceivedObjects[0].measurementDeltaTime = -2048;
  });
  expect("TIM-005", txs, Verdict::Warn);
}

TEST_P(Judge, Cad001FirstCpmWithoutSensorInformation) {
  auto txs = base();
  mutate(txs[0], [](Message& m) { drop_sensors(m); });
  // the station may have started before the capture did
  EXPECT_EQ(verdict(ct::judge(txs), v(), "CAD-001"), Verdict::Inconc) << evidence(ct::judge(txs), v(), "CAD-001");
  // a capture that ran 3 s before the station's first frame saw it start
  auto before = [&](std::vector<ct::Tx> t) {
    auto other = t[0];
    other.time_s -= 3.0;
    other.payload[5] ^= 0x40;  // another station id
    t.insert(t.begin(), other);
    return t;
  };
  expect("CAD-001", before(txs), Verdict::Fail, {}, before(base()));
  EXPECT_EQ(verdict(ct::judge(before(txs), {.lossy = true}), v(), "CAD-001"), Verdict::Inconc);
}

TEST_P(Judge, Cad002SensorInformationLateOrRedundant) {
  auto late = base();
  auto i = at(late, 1.0);
  ASSERT_TRUE(has_sensors(*std::make_unique<Message>(msg(late[i]))));
  mutate(late[i], [](Message& m) { drop_sensors(m); });
  expect("CAD-002", late, Verdict::Fail);
  // the same sensor information in every CPM
  auto redundant = base();
  auto first = msg(redundant[0]);
  for (auto& tx : redundant)
    mutate(tx, [&](Message& m) {
      if (has_sensors(m)) return;
      if (m.index() == 0)
        p1(m).sensorInformationContainer = p1(first).sensorInformationContainer;
      else
        m2(m).payload.cpmContainers.push_back(*std::find_if(m2(first).payload.cpmContainers.begin(),
                                                            m2(first).payload.cpmContainers.end(),
                                                            [](auto& c) { return c.containerId == 3; }));
    });
  expect("CAD-002", redundant, Verdict::Warn);
}

TEST_P(Judge, Cad003SensorInformationInALaterSegment) {
  if (v() == 1) GTEST_SKIP() << "v1: TS 103 324 clause 6.1.3.1 only";
  auto clean = generated(2, 5, 300, 40), txs = clean;
  // the first event: move the sensor information from segment 1 into segment 2
  auto first = msg(txs[0]), second = msg(txs[1]);
  ASSERT_TRUE(m2(first).payload.managementContainer.segmentationInfo);
  auto& cs = m2(first).payload.cpmContainers;
  auto sic = *std::find_if(cs.begin(), cs.end(), [](auto& c) { return c.containerId == 3; });
  drop_sensors(first);
  m2(second).payload.cpmContainers.push_back(sic);
  put(txs[0], first);
  put(txs[1], second);
  expect("CAD-003", txs, Verdict::Warn, {}, clean);
}

TEST_P(Judge, Obj001StaticObjectRepeated) {
  auto txs = base();
  // the parked car (id 2), included every 1 s, is sent in every CPM instead
  auto car = msg(txs[0]);
  for (std::size_t i = 1; i < txs.size(); ++i) {
    auto m = msg(txs[i]);
    auto l = ids(m);
    if (std::find(l.begin(), l.end(), 2) != l.end()) continue;
    if (m.index() == 0) {
      auto& src = *p1(car).perceivedObjectContainer;
      auto o = *std::find_if(src.begin(), src.end(), [](auto& x) { return x.objectID == 2; });
      if (!p1(m).perceivedObjectContainer) p1(m).perceivedObjectContainer.emplace();
      p1(m).perceivedObjectContainer->push_back(o);
      p1(m).numberOfPerceivedObjects = static_cast<std::int64_t>(p1(m).perceivedObjectContainer->size());
    } else {
      auto& src = container<cpm::v2::PerceivedObjectContainer>(car)->perceivedObjects;
      auto o = *std::find_if(src.begin(), src.end(), [](auto& x) { return x.objectId == 2; });
      auto* poc = container<cpm::v2::PerceivedObjectContainer>(m);
      if (!poc) continue;
      poc->perceivedObjects.push_back(o);
      poc->numberOfPerceivedObjects = static_cast<std::int64_t>(poc->perceivedObjects.size());
    }
    put(txs[i], m);
  }
  expect("OBJ-001", txs, Verdict::Warn);
}

TEST_P(Judge, Obj002ObjectNotResentWithinOneSecond) {
  auto txs = base();
  auto i = at(txs, 1.0);
  mutate(txs[i], [](Message& m) { drop_object(m, 2); });  // the parked car skips its 1 s inclusion
  expect("OBJ-002", txs, Verdict::Warn);
  EXPECT_EQ(verdict(ct::judge(txs, {.lossy = true}), v(), "OBJ-002"), Verdict::Inconc);
}

TEST_P(Judge, Obj003PedestrianLateOrAlone) {
  auto late = base();
  auto i = at(late, 0.5);
  mutate(late[i], [](Message& m) { drop_object(m, 4); });  // skips its 500 ms inclusion
  expect("OBJ-003", late, Verdict::Warn);
  // an extra CPM 200 ms after the 1 s event with the pedestrian alone: nothing Type-A was due
  auto redundant = base();
  auto j = at(redundant, 1.0);
  auto extra = redundant[j];
  extra.time_s += 0.2;
  mutate(extra, [](Message& m) {
    drop_sensors(m);
    for (auto id : ids(m))
      if (id != 4) drop_object(m, id);
    if (m.index() == 0) {
      auto& g = std::get<0>(m).cpm.generationDeltaTime;
      g = (g + 200) % 65536;
      p1(m).numberOfPerceivedObjects = 1;
    } else {
      m2(m).payload.managementContainer.referenceTime += 200;
    }
  });
  ASSERT_EQ(ids(*std::make_unique<Message>(msg(extra))), std::vector<std::int64_t>{4});
  redundant.insert(redundant.begin() + static_cast<long>(j) + 1, extra);
  expect("OBJ-003", redundant, Verdict::Warn);
  EXPECT_NE(evidence(ct::judge(redundant), v(), "OBJ-003").find("no Type-A object was due"), std::string::npos);
}

TEST_P(Judge, Obj004NewObjectSentLate) {
  auto txs = base(8);
  // the cyclist (id 5) appears at 5 s; claim it had been detected 800 ms earlier, before the previous event
  auto i = at(txs, 5.0);
  mutate(txs[i], [&](Message& m) {
    if (m.index() == 0) {
      for (auto& o : *p1(m).perceivedObjectContainer)
        if (o.objectID == 5) o.objectAge = 800;
    } else {
      for (auto& o : container<cpm::v2::PerceivedObjectContainer>(m)->perceivedObjects)
        if (o.objectId == 5) o.objectAge = 800;
    }
  });
  expect("OBJ-004", txs, Verdict::Warn, {}, base(8));
}

TEST_P(Judge, Seg001And002And004Segments) {
  auto clean = generated(v(), 3, 300, 40);
  auto segment_info = [](Message& m) -> std::pair<std::int64_t*, std::int64_t*> {
    if (m.index() == 0) {
      auto& si = *p1(m).managementContainer.perceivedObjectContainerSegmentInfo;
      return {&si.thisSegmentNum, &si.totalMsgSegments};
    }
    auto& si = *m2(m).payload.managementContainer.segmentationInfo;
    return {&si.thisMsgNo, &si.totalMsgNo};
  };
  {  // SEG-001: a segment number beyond the total
    auto txs = clean;
    mutate(txs[1], [&](Message& m) {
      auto [no, total] = segment_info(m);
      *no = *total + 1 > 8 ? *total : *total + 1;
      if (*no == *total) *total = *no - 1;
    });
    expect("SEG-001", txs, Verdict::Fail, {}, clean);
  }
  {  // SEG-002: a segment missing (it may have gone out on another channel)
    auto txs = clean;
    txs.erase(txs.begin() + 1);
    expect("SEG-002", txs, Verdict::Warn, {}, clean);
    EXPECT_EQ(verdict(ct::judge(txs, {.lossy = true}), v(), "SEG-002"), Verdict::Inconc);
  }
  {  // SEG-004: an object repeated in the next segment
    auto txs = clean;
    auto first = msg(txs[0]);
    auto id = ids(first).front();
    mutate(txs[1], [&](Message& m) {
      if (m.index() == 0) {
        auto& src = *p1(first).perceivedObjectContainer;
        p1(m).perceivedObjectContainer->push_back(
            *std::find_if(src.begin(), src.end(), [&](auto& o) { return o.objectID == id; }));
      } else {
        auto& src = container<cpm::v2::PerceivedObjectContainer>(first)->perceivedObjects;
        container<cpm::v2::PerceivedObjectContainer>(m)->perceivedObjects.push_back(
            *std::find_if(src.begin(), src.end(), [&](auto& o) { return o.objectId == id; }));
      }
    });
    expect("SEG-004", txs, Verdict::Warn, {}, clean);
  }
}

TEST_P(Judge, Seg003MessageSize) {
  auto txs = base();
  std::size_t largest = 0;
  for (auto& t : txs) largest = std::max(largest, t.payload.size());
  EXPECT_EQ(verdict(ct::judge(txs, {.max_size = largest - 1}), v(), "SEG-003"), Verdict::Fail);
  EXPECT_EQ(verdict(ct::judge(txs, {.max_size = largest}), v(), "SEG-003"), Verdict::Pass);
  // no default: MTU_CPM is the access layer's (the TR's 1100 octets are a simulation parameter)
  auto big = generated(v(), 1, 60000, 60);
  ASSERT_GT(big[0].payload.size(), 1100u);
  EXPECT_EQ(verdict(ct::judge(big), v(), "SEG-003"), Verdict::Inconc);
  EXPECT_NE(evidence(ct::judge(big), v(), "SEG-003").find("--max-size"), std::string::npos);
}

TEST_P(Judge, Trn001BtpPort) {
  auto txs = base();
  txs[3].spec.btp_port = 2010;  // still a CPM: its header says messageId 14
  expect("TRN-001", txs, Verdict::Fail);
  auto bare = base();
  for (auto& t : bare) t.bare = true;
  EXPECT_EQ(verdict(ct::judge(bare), v(), "TRN-001"), Verdict::Inconc);
}

TEST_P(Judge, Trn002GeoNetworkingPacketType) {
  // A frame whose common header says TSB (HT 5, HST 1): SHB's and TSB's extended headers have the same length.
  auto txs = base();
  auto r = ct::judge(txs);
  EXPECT_EQ(verdict(r, v(), "TRN-002"), Verdict::Pass);
  cpm::conform::Judge j;
  std::uint64_t n = 0;
  for (auto& tx : txs) {
    auto spec = tx.spec;
    spec.payload = tx.payload;
    auto frame = cpm::capture::its_frame(spec);
    if (n == 2) frame[14 + 4 + 1] = 0x51;
    cpm::capture::Frame f;
    f.number = ++n;
    f.time = ct::timestamp(tx.time_s);
    f.linktype = cpm::capture::linktype::ethernet;
    f.caplen = f.len = static_cast<std::uint32_t>(frame.size());
    f.bytes = frame;
    j.add(f);
  }
  auto bad = j.finish();
  EXPECT_EQ(verdict(bad, v(), "TRN-002"), Verdict::Fail) << evidence(bad, v(), "TRN-002");
  EXPECT_NE(evidence(bad, v(), "TRN-002").find("TSB"), std::string::npos);
}

TEST_P(Judge, Fmt013MessageRateRange) {
  if (v() == 1) GTEST_SKIP() << "v1 has no messageRateRange";
  auto with_range = [](std::vector<ct::Tx> txs, std::int64_t min_hz, std::int64_t max_hz) {
    for (auto& tx : txs)
      mutate(tx, [&](Message& m) {
        m2(m).payload.managementContainer.messageRateRange =
            cpm::v2::MessageRateRange{.messageRateMin = {.mantissa = min_hz, .exponent = 0},
                                      .messageRateMax = {.mantissa = max_hz, .exponent = 0}};
      });
    return txs;
  };
  EXPECT_EQ(verdict(ct::judge(base()), 2, "FMT-013"), Verdict::Inconc);  // nothing announced
  auto clean = with_range(base(), 1, 10);
  expect("FMT-013", with_range(base(), 20, 30), Verdict::Warn, {}, clean);  // the rate is below 20 Hz
  EXPECT_NE(evidence(ct::judge(with_range(base(), 20, 30)), 2, "FMT-013").find("outside"), std::string::npos);
  expect("FMT-013", with_range(base(), 10, 5), Verdict::Warn, {}, clean);  // no range
  EXPECT_EQ(verdict(ct::judge(with_range(base(), 20, 30), {.lossy = true}), 2, "FMT-013"), Verdict::Inconc);
}

TEST_P(Judge, Fmt014StationTypeOfTheGeoNetworkingAddress) {
  auto txs = base();
  txs[4].spec.source.station_type = 5;  // a passenger car's address on a roadside unit's CPM
  expect("FMT-014", txs, Verdict::Warn);
  auto bare = base();
  for (auto& t : bare) t.bare = true;
  EXPECT_EQ(verdict(ct::judge(bare), v(), "FMT-014"), Verdict::Inconc);
}

TEST_P(Judge, Obj001V1SpeedsAreRelativeToTheSender) {
  // A vehicle sender speeding up from 10 to 16 m/s with a car alongside at the same velocity: the
  // car's relative speed stays 0, its ground speed changes, so each re-inclusion has a trigger.
  cpm::reference::StationConfig c;
  c.version = v();
  c.kind = cpm::reference::StationKind::vehicle;
  c.station_id = kStation;
  c.latitude_deg = 48.137, c.longitude_deg = 11.575;
  cpm::reference::GenerationService g(c);
  const std::int64_t t0 = ct::its_ms(1767225600.0);
  std::vector<ct::Tx> txs;
  double x = 0;
  for (int k = 0; k < 30; ++k) {
    const double t = 0.1 * k, speed = 10 + 0.2 * k;
    cpm::reference::EgoState ego{.east_m = x, .north_m = 0, .heading_deg = 90, .speed_mps = speed};
    cpm::reference::PerceivedObject car;
    car.id = 1, car.x_m = x + 3, car.y_m = 3.5, car.vx_mps = speed, car.age_s = t;
    std::vector<cpm::reference::PerceivedObject> objs{car};
    for (auto& b : g.generate(t0 + 100 * k, objs, &ego)) {
      ct::Tx tx{ct::unix_s(t0 + 100 * k) + 0.002, b, ct::rsu_frame(), false};
      tx.spec.source.station_type = 5;
      txs.push_back(tx);
    }
    x += speed * 0.1;
  }
  ASSERT_GT(txs.size(), 10u);  // re-included as its ground speed changes
  auto r = ct::judge(txs);
  EXPECT_EQ(verdict(r, v(), "OBJ-001"), Verdict::Pass) << evidence(r, v(), "OBJ-001");
  for (auto& l : r.verdicts) EXPECT_NE(l.verdict, Verdict::Fail) << l.id << ": " << l.evidence;
}

TEST_P(Judge, Obj004ExemptsObjectsBelowTheQualityThreshold) {
  if (v() == 1) GTEST_SKIP() << "v1 has no objectPerceptionQuality";
  auto txs = base(8);
  auto i = at(txs, 5.0);
  mutate(txs[i], [&](Message& m) {
    for (auto& o : container<cpm::v2::PerceivedObjectContainer>(m)->perceivedObjects)
      if (o.objectId == 5) o.objectAge = 800, o.objectPerceptionQuality = 2;
  });
  auto r = ct::judge(txs);
  EXPECT_NE(verdict(r, 2, "OBJ-004"), Verdict::Warn) << evidence(r, 2, "OBJ-004");
  EXPECT_EQ(verdict(r, 2, "OBJ-005"), Verdict::Warn) << evidence(r, 2, "OBJ-005");
}

TEST_P(Judge, Obj005ObjectPerceptionQuality) {
  if (v() == 1) GTEST_SKIP() << "v1 has no objectPerceptionQuality";
  auto quality = [](std::vector<ct::Tx> txs, std::int64_t q) {
    for (auto& tx : txs)
      mutate(tx, [&](Message& m) {
        if (auto* poc = container<cpm::v2::PerceivedObjectContainer>(m))
          for (auto& o : poc->perceivedObjects) o.objectPerceptionQuality = o.objectId == 2 ? q : 12;
      });
    return txs;
  };
  EXPECT_EQ(verdict(ct::judge(base()), 2, "OBJ-005"), Verdict::Inconc);  // no quality sent
  expect("OBJ-005", quality(base(), 3), Verdict::Warn, {}, quality(base(), 4));
}

TEST_P(Judge, Obj006IdentifierMovesToAnotherObject) {
  auto txs = base();
  // from 2 s on, the passing car (1) and the parked car (2) swap identifiers
  for (std::size_t i = at(txs, 2.0); i < txs.size(); ++i)
    mutate(txs[i], [](Message& m) {
      if (m.index() == 0) {
        if (p1(m).perceivedObjectContainer)
          for (auto& o : *p1(m).perceivedObjectContainer)
            if (o.objectID == 1 || o.objectID == 2) o.objectID = 3 - o.objectID;
      } else if (auto* poc = container<cpm::v2::PerceivedObjectContainer>(m)) {
        for (auto& o : poc->perceivedObjects)
          if (o.objectId == 1 || o.objectId == 2) o.objectId = 3 - *o.objectId;
      }
    });
  expect("OBJ-006", txs, Verdict::Warn);
  auto e = evidence(ct::judge(txs), v(), "OBJ-006");
  EXPECT_NE(e.find("where object"), std::string::npos) << e;
}

TEST_P(Judge, Seg005SegmentationInformation) {
  {  // totalMsgNo 1 on a whole CPM
    auto txs = base();
    mutate(txs[3], [](Message& m) {
      if (m.index() == 0)
        p1(m).managementContainer.perceivedObjectContainerSegmentInfo =
            cpm::v1::PerceivedObjectContainerSegmentInfo{1, 1};
      else
        m2(m).payload.managementContainer.segmentationInfo = cpm::v2::MessageSegmentationInfo{1, 1};
    });
    expect("SEG-005", txs, Verdict::Warn);
  }
  {  // a second, different CPM of the same event without segmentation information
    auto txs = base();
    auto second = txs[3];
    second.time_s += 0.005;
    mutate(second, [](Message& m) { drop_object(m, ids(m).front()); });
    txs.insert(txs.begin() + 4, second);
    expect("SEG-005", txs, Verdict::Warn);
    // the same CPM again is a repetition (CPMn-TIM-003), not an unmarked segment
    auto again = base();
    auto copy = again[3];
    copy.time_s += 0.005;
    again.insert(again.begin() + 4, copy);
    EXPECT_EQ(verdict(ct::judge(again), v(), "SEG-005"), Verdict::Pass);
    EXPECT_EQ(verdict(ct::judge(again), v(), "TIM-003"), Verdict::Warn);
  }
}

TEST_P(Judge, Trn003LifetimeAndTrafficClass) {
  auto txs = base();
  txs[2].spec.lifetime_ms = 60'000;
  expect("TRN-003", txs, Verdict::Warn);
  EXPECT_NE(evidence(ct::judge(txs), v(), "TRN-003").find("lifetime"), std::string::npos);
  auto tc = base();
  tc[2].spec.traffic_class = 0;
  expect("TRN-003", tc, Verdict::Warn);
  EXPECT_NE(evidence(ct::judge(tc), v(), "TRN-003").find("traffic class"), std::string::npos);
}

// What ms-van3t's published capture shows, rebuilt: a referenceTime of TimestampIts mod 65 536
// (40172 and the like), two CPMs 83 ms apart in capture time, and a first CPM in the capture without
// sensor information. Its TimestampIts error is a finding; nothing the capture cannot prove FAILs.
TEST_P(Judge, AnMsVan3tLikeCaptureGetsNoUnprovenFail) {
  if (v() == 1) GTEST_SKIP() << "ms-van3t's capture is CPM v2";
  auto txs = base();
  txs.erase(txs.begin());  // the capture starts after the station did
  mutate(txs[0], [](Message& m) { drop_sensors(m); });
  txs[6].time_s = txs[7].time_s - 0.083;  // delayed to 83 ms before the next frame
  for (auto& tx : txs)
    mutate(tx, [](Message& m) {
      auto& rt = m2(m).payload.managementContainer.referenceTime;
      rt %= 65536;
    });
  auto r = ct::judge(txs);
  EXPECT_FALSE(r.any_fail()) << ct::dump(r);
  EXPECT_EQ(verdict(r, 2, "TIM-001"), Verdict::Warn) << evidence(r, 2, "TIM-001");
  EXPECT_EQ(verdict(r, 2, "CAD-001"), Verdict::Inconc) << evidence(r, 2, "CAD-001");
  EXPECT_EQ(verdict(r, 2, "TIM-004"), Verdict::Warn) << evidence(r, 2, "TIM-004");  // the real finding
}

TEST_P(Judge, Fmt015ObjectsAndTheAreasTheMessageDescribes) {
  auto txs = base(), clean = base();
  if (v() == 1) {
    // a free space addendum round the parked car (20, 10) says it is not there
    auto free_space = [](ct::Tx& tx, std::int64_t x_cm, std::int64_t y_cm, std::int64_t radius_dm) {
      mutate(tx, [&](Message& m) {
        cpm::v1::FreeSpaceAddendum a;
        a.freeSpaceConfidence = 90;
        a.freeSpaceArea = cpm::v1::AreaCircular{
            .nodeCenterPoint =
                cpm::v1::OffsetPoint{.nodeOffsetPointxy = cpm::v1::NodeOffsetPointXY_node_XY6{x_cm, y_cm}},
            .radius = radius_dm};
        p1(m).freeSpaceAddendumContainer = std::vector<cpm::v1::FreeSpaceAddendum>{a};
      });
    };
    free_space(clean[0], -6000, -3000, 100);  // 10 m round (-60, -30): nothing there
    free_space(txs[0], 2000, 1000, 50);       // 5 m round the parked car
  } else {
    auto region = [](ct::Tx& tx, std::int64_t x_cm, std::int64_t y_cm, std::int64_t radius_dm,
                     std::vector<std::int64_t> listed) {
      mutate(tx, [&](Message& m) {
        cpm::v2::PerceptionRegion r;
        r.perceptionRegionConfidence = 90;
        r.perceptionRegionShape = cpm::v2::CircularShape{
            .shapeReferencePoint = cpm::v2::CartesianPosition3d{.xCoordinate = x_cm, .yCoordinate = y_cm},
            .radius = radius_dm,
            .height = std::nullopt};
        r.perceivedObjectIds = listed;
        cpm::v2::WrappedCpmContainer c;
        c.containerId = 4;
        c.containerData = cpm::v2::PerceptionRegionContainer{r};
        m2(m).payload.cpmContainers.push_back(c);
      });
    };
    region(clean[0], 2000, 1000, 50, {2});  // 5 m round the parked car, listing it
    region(txs[0], 2000, 1000, 50, {1});    // listing the passing car, far from it
    auto unlisted = base();
    region(unlisted[0], 2000, 1000, 50, {});  // the parked car inside, not listed
    auto r = ct::judge(unlisted);
    EXPECT_EQ(verdict(r, 2, "FMT-015"), Verdict::Warn) << evidence(r, 2, "FMT-015");
    EXPECT_NE(evidence(r, 2, "FMT-015").find("does not list object 2"), std::string::npos);
  }
  expect("FMT-015", txs, Verdict::Warn, {}, clean);
}

TEST_P(Judge, OnlyAndReportFormats) {
  auto txs = base();
  auto r = ct::judge(txs, {.only = {"*-TIM-*"}});
  ASSERT_FALSE(r.verdicts.empty());
  for (auto& l : r.verdicts) EXPECT_NE(l.id.find("-TIM-"), std::string::npos) << l.id;
  auto j = nlohmann::json::parse(cpm::conform::to_json(r));
  EXPECT_EQ(j["stations"][0]["station"], kStation);
  EXPECT_EQ(j["verdicts"][0]["id"], "CPM" + std::to_string(v()) + "-TIM-001");
  for (const char* k : {"id", "clause", "station", "verdict", "count", "first_frame", "evidence"})
    EXPECT_TRUE(j["verdicts"][0].contains(k)) << k;
  EXPECT_NE(cpm::conform::to_text(r).find("station 77"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Versions, Judge, ::testing::Values(1, 2),
                         [](auto& i) { return "v" + std::to_string(i.param); });
