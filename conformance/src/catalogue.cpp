#include "cpm/conform/catalogue.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <type_traits>

#include "cpm/conform/judge.hpp"
#include "cpm/rules.hpp"
#include "limits.hpp"

namespace cpm::conform {

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::Pass: return "PASS";
    case Verdict::Inconc: return "INCONC";
    case Verdict::Warn: return "WARN";
    case Verdict::Fail: return "FAIL";
  }
  return "?";
}

namespace {

// The limits the texts name are the constants the judge applies (cpm::rules, limits.hpp), so the
// two cannot drift apart. cat() writes integers as such and other numbers in their shortest form.
template <class... A>
std::string cat(const A&... a) {
  std::string out;
  auto one = [&](const auto& x) {
    using T = std::decay_t<decltype(x)>;
    if constexpr (std::is_integral_v<T>) {
      out += std::to_string(x);
    } else if constexpr (std::is_floating_point_v<T>) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", static_cast<double>(x));
      out += buf;
    } else {
      out += x;
    }
  };
  (one(a), ...);
  return out;
}

// Clauses: v2 from TS 103 324 V2.1.1 (Annex A is its ASN.1); v1 from TR 103 562 V2.1.1 as open
// implementations cite it (docs/conformance.md says which were not checked against the TR's text).
constexpr std::string_view kV1Asn = "TR 103 562 Annex A (ASN.1)";
constexpr std::string_view kV2Asn = "TS 103 324 Annex A (ASN.1)";

// Shared wording of the rules both versions have.
constexpr std::string_view kFmt002Req =
    "The message is a valid UPER encoding of the CPM PDU: every size, range and WITH COMPONENTS constraint holds and "
    "no octets follow it.";
constexpr std::string_view kFmt002Obs =
    "Each BTP payload judged as a CPM is decoded with the project's codec (both cpmContainers length forms for v2).";
constexpr std::string_view kFmt002Ver =
    "FAIL: the decoder rejects the message (evidence: the field path and the violated constraint). PASS otherwise.";
constexpr std::string_view kFmt003Req =
    "The encoding is the canonical one of X.691 (e.g. no extension bits set without additions, minimal lengths).";
constexpr std::string_view kFmt003Obs = "The codec's non-canonical findings while decoding.";
constexpr std::string_view kFmt003Ver =
    "WARN: a non-canonical encoding (other decoders may still read it). PASS otherwise.";
constexpr std::string_view kFmt006Req =
    "numberOfPerceivedObjects (the objects perceived at generation time) is not smaller than the number of objects the "
    "message lists.";
constexpr std::string_view kFmt006Ver =
    "FAIL: numberOfPerceivedObjects < objects listed. PASS otherwise (a larger value is allowed: not every perceived "
    "object has to be sent).";
constexpr std::string_view kFmt007Req =
    "The object identifiers of one message are unique (they are what receivers track objects by and what perception "
    "regions refer to).";
constexpr std::string_view kFmt007Ver = "FAIL: an identifier appears twice in one message. PASS otherwise.";
constexpr std::string_view kFmt008Ver =
    "FAIL: two sensors of one sensor information container share an identifier. PASS otherwise; INCONC when no message "
    "carries the container.";
constexpr std::string_view kFmt009Obs =
    "Every sensor identifier that an object (or a region / free space addendum) lists is looked up in the same "
    "message's sensor information container, else in the station's latest one.";
constexpr std::string_view kFmt009Ver =
    "WARN: an identifier found in neither (identifiers may change between messages, so this is not proof). INCONC: no "
    "sensor information seen yet. PASS otherwise.";
const std::string kTim001Req =
    cat("Consecutive CPMs of a station (other than segments of one generation event) are generated at least "
        "T_GenCpmMin = ",
        rules::kGenCpmMin_ms, " ms apart; a roadside unit, by restatements of the TS's Annex F, at least ",
        rules::kGenCpmMinRsu_ms, " ms.");
const std::string kTim001Obs =
    cat("The interval between consecutive generation events on the sender's clock (the reference times' difference), "
        "when both reference times are on the TimestampIts clock (within ",
        limits::kTimeOffset,
        " ms of the capture time); the capture-time interval otherwise. A station is a roadside "
        "unit when a message (stationType 15, an originating RSU container) or its GeoNetworking address says so.");
const std::string kTim001Ver = cat(
    "FAIL: reference times less than T_GenCpmMin - ", limits::kClockResolution,
    " ms apart (a roadside unit: less than ", rules::kGenCpmMinRsu_ms - limits::kClockResolution,
    " ms). WARN: a roadside unit between the two; a capture-time interval < ", rules::kGenCpmMin_ms - limits::kJitter,
    " ms with reference times that conform (DCC or queueing held the earlier frame), or when the reference time is "
    "on another clock (capture time cannot prove it). PASS otherwise; INCONC for a station with a single event.");
const std::string kTim002Req =
    cat("A station that sends CPMs sends the next at most T_GenCpmMax = ", rules::kGenCpmMax_ms,
        " ms after the previous one. A generation event need not produce a CPM, and events come every T_GenCpm <= "
        "T_GenCpmMax, so a conforming station may stay silent up to T_AddSensorInformation + T_GenCpm = ",
        limits::kLongestSilence, " ms.");
const std::string kTim002Obs =
    cat("The interval between consecutive generation events (reference times when on the TimestampIts clock, as "
        "CPMn-TIM-001; capture times otherwise); tolerance ",
        limits::kJitter, " ms between reference times, ", limits::kQueueing, " ms between capture times.");
const std::string kTim002Ver =
    cat("FAIL: an interval > ", limits::kLongestSilence, " ms + tolerance (no configuration allows it). WARN: > ",
        rules::kGenCpmMax_ms + limits::kEventGranularity,
        " ms (a long T_GenCpm allows it). --lossy: both INCONC, a lost frame could explain them. PASS otherwise; "
        "INCONC for a station with a single event.");
constexpr std::string_view kTim003Ver =
    "WARN: the reference time goes back between generation events (no clause found makes it monotonic: Artery takes "
    "it from the ego position's time), or stays the same without segmentation information (a repeated message, not a "
    "new event). PASS otherwise.";
const std::string kTim004Ver =
    cat("WARN: an offset beyond ", limits::kTimeOffset,
        " ms (the GeoNetworking packet lifetime of a CPM), or an offset that drifts by more than ", limits::kTimeOffset,
        " ms over the capture; the evidence names a -5 s offset as UTC used without leap seconds, and a reference time "
        "on the Unix clock (since 1970). Not FAIL: the capturing clock may be wrong. PASS otherwise.");
constexpr std::string_view kCad001Req = "The first CPM a station generates includes the sensor information container.";
const std::string kCad001Obs =
    cat("The station's first generation event in the capture, and how long the capture ran before it. A station "
        "first seen in a capture may have started before the capture did, or changed its pseudonym; the capture shows "
        "the station's start only when it ran longer than any silence a running station may keep (",
        limits::kLongestSilence, " ms + ", limits::kQueueing, " ms) before the station's first frame.");
constexpr std::string_view kCad001Ver =
    "FAIL: no message of that event carries the container, and the capture shows the station's start (a station "
    "that comes into radio range looks the same: the evidence says how long the capture ran before it). INCONC: no "
    "container, but the capture may have started after the station did, or --lossy. PASS otherwise.";
const std::string kCad002Req =
    cat("A CPM generated when T_AddSensorInformation = ", rules::kAddSensorInformation_ms,
        " ms or more has passed since the sensor information container was last included includes it again.");
const std::string kCad002Obs =
    cat("At each generation event, the time since the station's last event with the container (event times as "
        "CPMn-TIM-002); tolerance ",
        limits::kJitter, " ms between reference times, ", limits::kQueueing,
        " ms with a capture time. An unchanged container repeated before ", rules::kAddSensorInformation_ms,
        " ms is redundancy.");
const std::string kCad002Ver =
    cat("FAIL: an event ", rules::kAddSensorInformation_ms,
        " ms + tolerance or more after the last inclusion without the container (--lossy: INCONC). WARN: an unchanged "
        "container repeated less than ",
        rules::kAddSensorInformation_ms, " ms - tolerance after the last. PASS otherwise.");
const std::string kObj001Obs =
    cat("Per object identifier: its absolute position (reference position plus the object's offset, rotated by the "
        "heading for a v1 vehicle), ground speed and velocity direction at its last inclusion (a v1 vehicle's xSpeed "
        "/ ySpeed are relative to it: its own speed along its heading is added), compared at each re-inclusion within ",
        rules::kGenCpmMax_ms, " ms", " (event times as CPMn-TIM-002, with its tolerances).");
const std::string kObj001Ver = cat("WARN: re-included within ", rules::kGenCpmMax_ms,
                                   " ms - tolerance with none of the triggers (redundant; the sender may predict or "
                                   "use its own rules, so never FAIL). PASS otherwise; INCONC when no object is "
                                   "re-included.");
const std::string kObj002Obs =
    cat("Per object identifier seen again: whether the station had a generation event ", rules::kGenCpmMax_ms,
        " ms + tolerance or more after its last inclusion without it (event times and tolerances as CPMn-TIM-002).");
constexpr std::string_view kObj002Ver =
    "WARN: such an event (the object was probably still perceived; an objectAge younger than the gap shows a new "
    "detection and exempts it); --lossy: INCONC. PASS otherwise; INCONC when no object is seen twice.";
const std::string kObj003Obs =
    cat("Type-A objects (v2: VRU pedestrian, bicyclist, animal, group, other; v1: person, animal) by their most "
        "confident class: late when the station had an event ",
        rules::kTypeAPeriod_ms,
        " ms + tolerance or more after the object's last inclusion without it; redundant when re-included before ",
        rules::kTypeAPeriod_ms, " ms - tolerance although no Type-A object of that event was due.");
constexpr std::string_view kObj003Ver =
    "WARN: late or redundant (a \"should\" rule). PASS otherwise; INCONC when no Type-A object is seen twice.";
const std::string kObj004Req =
    cat("An object first detected after the last generation event is included in the next CPM; with "
        "ObjectInclusionConfig 1 the rule is on objects whose objectPerceptionQuality is above the threshold of ",
        rules::kObjectPerceptionQualityThreshold, ".");
const std::string kObj004V1Obs =
    cat("For an identifier not seen before, its detection time (objectAge counts back from the reference time) "
        "against the station's previous event; tolerance ",
        limits::kDetectionLatency,
        " ms (a track the sender confirms after an event may have been first detected a perception cycle before it), ",
        limits::kQueueing, " ms more with a capture time.");
const std::string kObj004Obs =
    kObj004V1Obs + " Objects with an objectPerceptionQuality of at most the threshold are exempt.";
constexpr std::string_view kObj004Ver =
    "WARN: the object was already older than the previous event (it was detected before it but not sent). INCONC: no "
    "objectAge, the station's first event, or an age at its cap. PASS otherwise.";
constexpr std::string_view kSeg003Req =
    "A CPM does not exceed MTU_CPM, the size left for it by the access layer; larger content is segmented.";
constexpr std::string_view kSeg003Obs =
    "The UPER size of each message against --max-size, the MTU_CPM the user states: it is what the access layer "
    "leaves for the CPM, so it is not in the message. There is no default: the 1100 octets TR 103 562 segments at in "
    "its simulations are a simulation parameter, not MTU_CPM.";
constexpr std::string_view kSeg003Ver =
    "FAIL: larger than --max-size. INCONC without --max-size (the station summary gives the largest message). PASS "
    "otherwise.";
constexpr std::string_view kSeg004Req = "The segments of one generation event carry disjoint sets of objects.";
constexpr std::string_view kSeg004Ver =
    "WARN: an object identifier in two segments of one event (redundant). PASS otherwise; INCONC when no event is "
    "segmented.";
constexpr std::string_view kTrn001Req = "CPMs are sent over BTP-B to destination port 2009.";
constexpr std::string_view kTrn001Obs =
    "The BTP header of every frame whose payload is a CPM (port 2009, or an ITS PDU header with messageId 14 on any "
    "port).";
constexpr std::string_view kTrn001Ver =
    "FAIL: BTP-A, or another destination port. INCONC: bare ITS PDUs (LINKTYPE_USER0) show no transport. PASS "
    "otherwise.";
constexpr std::string_view kTrn002Req = "CPMs are sent as GeoNetworking single-hop broadcast (SHB).";
constexpr std::string_view kTrn002Obs = "The GeoNetworking common header type of every CPM frame.";
constexpr std::string_view kTrn002Ver =
    "FAIL: any other packet type (TSB, GBC, ...). INCONC: no GeoNetworking header in the capture. PASS otherwise.";

constexpr std::string_view kSeg002Ver =
    "WARN: a segment missing (the segments of one event may go out on other channels, and DCC may drop queued "
    "packets; --lossy: INCONC). PASS otherwise; INCONC when no message is segmented.";
constexpr std::string_view kFmt014Req =
    "The originating station the CPM describes is the station type of its GeoNetworking source address: an "
    "originating vehicle container from a vehicle (station types 1..10), an originating RSU container from a roadside "
    "unit (15).";
constexpr std::string_view kFmt014Ver =
    "WARN: a mismatch, or a vehicle without the vehicle container (no clause found requires the container by station "
    "type: the ASN.1 allows either one or none, and open stacks choose it by the station type). INCONC: bare ITS PDUs, "
    "or station type 0. PASS otherwise.";
const std::string kObj006Req =
    "An object keeps its identifier while it is perceived (TR 103 562 B.5.2: it \"remains constant as long as the "
    "object is perceived by the disseminating ITS-S\"), so an identifier does not move to another object.";
const std::string kObj006Obs =
    cat("Per identifier re-included (and not re-detected: an objectAge younger than the gap starts a new track), the "
        "distance its absolute position moved against what its speeds allow: the larger ground speed of the two "
        "inclusions times the time, plus ",
        limits::kMaxAcceleration_mps2, " m/s^2 of acceleration and ", limits::kIdJump_m, " m.");
constexpr std::string_view kObj006Ver =
    "WARN: a jump beyond that (the evidence names an identifier last seen where it landed; a capture cannot prove "
    "which object is which). PASS otherwise; INCONC when no object with a speed is re-included.";
constexpr std::string_view kSeg005Req =
    "Segmentation information is present exactly when the content of one generation event is sent in more than one "
    "CPM.";
constexpr std::string_view kSeg005Obs =
    "A message with the previous event's reference time, no segmentation information and content other than that "
    "event's (one event in two unmarked CPMs); segmentation information on an event of one CPM (a total of 1).";
constexpr std::string_view kSeg005Ver =
    "WARN: either (no \"shall\" was found in the text at hand; receivers take the second unmarked CPM for a new "
    "event). PASS otherwise.";
const std::string kTrn003Req = cat("A CPM is sent with a GeoNetworking packet lifetime of at most ",
                                   rules::kPacketLifetime_ms, " ms and traffic class DP", rules::kTrafficClassId, ".");
constexpr std::string_view kTrn003Obs =
    "The basic header's lifetime and the common header's traffic class ID of every CPM frame.";
constexpr std::string_view kTrn003Ver =
    "WARN: a longer lifetime (a receiver may get a stale CPM) or another traffic class (the values open stacks send, "
    "the clause's text was not at hand). INCONC: no GeoNetworking header. PASS otherwise.";
constexpr std::string_view kTrn003Clause =
    "TS 103 324 clause 5.3.3 as Artery and ms-van3t restate it; EN 302 636-4-1 (lifetime, traffic class)";

// Texts of single entries that name a limit.
const std::string kFmt011V1Ver =
    cat("WARN: a free space addendum without sensor information in the same message or the last ",
        rules::kAddSensorInformation_ms,
        " ms (the receiver has no detection area to amend). INCONC when no message carries one. PASS otherwise.");
const std::string kTim005V1Obs = cat("timeOfMeasurement of every object (objectAge at ", rules::kObjectAgeMax_ms,
                                     " only says the object is old, which is no finding).");
const std::string kTim005V2Req =
    cat("measurementDeltaTime of objects and regions and objectAge stay within what they can express: not at -2048 "
        "(2.048 s or more before) or 2047 (more than 2.046 s after), ",
        "objectAge at most ", rules::kObjectAgeMax_ms, " ms", ".");
const std::string kTim005V2Ver =
    cat("WARN: a saturated measurementDeltaTime or an objectAge above ", rules::kObjectAgeMax_ms, ". PASS otherwise.");
const std::string kObj001V1Req = cat(
    "An object not of class person or animal is re-included within T_GenCpmMax only when it moved more than ",
    rules::kPositionChange_m, " m", ", its speed changed by more than ", rules::kSpeedChange_mps, " m/s",
    " or its velocity direction by more than ", rules::kDirectionChange_deg, " degrees", " since its last inclusion.");
const std::string kObj002V1Req =
    cat("An object not of class person or animal is re-included once more than T_GenCpmMax = ", rules::kGenCpmMax_ms,
        " ms has passed since its last inclusion.");
const std::string kObj003V1Req =
    cat("When a person or animal object has not been included for ", rules::kTypeAPeriod_ms,
        " ms, all person and animal objects should be included; otherwise they are not re-included.");
const std::string kObj001V2Req = cat(
    "A Type-B object (vehicle, motorcyclist, or unclassified) is re-included within T_GenCpmMax only when it moved "
    "more than ",
    rules::kPositionChange_m, " m", ", its ground speed changed by more than ", rules::kSpeedChange_mps, " m/s",
    " or its velocity direction by more than ", rules::kDirectionChange_deg, " degrees", " since its last inclusion.");
const std::string kObj002V2Req = cat("A Type-B object is re-included once T_GenCpmMax = ", rules::kGenCpmMax_ms,
                                     " ms or more has passed since its last inclusion.");
const std::string kObj003V2Req =
    cat("When a Type-A object has not been included for T_GenCpmMax / 2 = ", rules::kTypeAPeriod_ms,
        " ms or more, all Type-A objects should be included; otherwise they are not re-included.");
const std::string kFmt015V1Obs =
    cat("Each addendum's area (circle, ellipse, rectangle, polygon; the orientation only in a roadside unit's "
        "East/North frame, else the circles inscribed in and around the area) against the objects' positions in the "
        "station's frame, ",
        limits::kAreaMargin_m, " m from its edge; addenda with a freeSpaceConfidence of at least ",
        limits::kFreeSpaceConfidence, " %.");
const std::string kFmt015V2Obs =
    cat("Each region's shape (circle, ellipse, rectangle, polygon) against the East/North positions of the message's "
        "objects, ",
        limits::kAreaMargin_m, " m from its edge (positions are of a reference point and carry errors).");
const std::string kFmt013V2Obs =
    cat("messageRateMin and messageRateMax (mantissa x 10^exponent Hz) of each message; at the end, the station's "
        "generation events per second over the capture against the widest range announced, within ",
        limits::kRateSlack * 100, " %.");
const std::string kObj005V2Req =
    cat("With ObjectInclusionConfig 1, only objects whose objectPerceptionQuality is above "
        "ObjectPerceptionQualityThreshold = ",
        rules::kObjectPerceptionQualityThreshold, " are included.");
const std::string kFmt012V2Obs =
    cat("Each decodable message in both dialects: 3.1 or 4.x when it decodes completely in only one, either when it "
        "has no value whose bits the dialects read differently, ambiguous when it decodes in both to different values. "
        "The station's dialect is that of its first message of one dialect, and its ambiguous messages are judged in "
        "it (the codec's ambiguity warning is then no finding). An ambiguous message that comes before anything "
        "decided the dialect is held, with the station's messages after it (order kept), until a message decides it, ",
        "for at most ", kMaxHeldPerStation, " messages",
        " or to the end of the capture; the station summary names the dialect: 3.1, 4.x, either, mixed or undetermined "
        "(only ambiguous and either messages). With --cdd every message is read in the given dialect.");
const std::string kFmt012V2Ver =
    cat("FAIL: messages that decode only in CDD 3.1 and messages that decode only in CDD 4.x from one station "
        "(evidence: the first of each; the station's ambiguous messages are read in the dialect it used first). "
        "INCONC: an ambiguous message whose dialect nothing decided ",
        "within ", kMaxHeldPerStation, " messages",
        " or by the end of the capture (it is judged in the CDD 3.1 reading, which TS 103 324 imports; evidence: the "
        "message and the first field the readings differ in), or --cdd given. PASS otherwise (every message 3.1, or "
        "every message 4.x, or either).");

// Where the rules' texts come from, for the entries that rest on restatements.
constexpr std::string_view kSources =
    "## Sources\n\n"
    "The TS's and the TR's clause text was not at hand. The entries rest on the ASN.1 modules' comments\n"
    "(normative text), and where those are silent on restatements in open implementations, cited here:\n\n"
    "- T_GenCpmMin 100 ms, T_GenCpmMax 1000 ms, T_AddSensorInformation 1000 ms: Artery\n"
    "  (`src/artery/application/cp/Core.ned`, `CpService.cc`) and ms-van3t (`cpBasicService.h`), quoting\n"
    "  TS 103 324 clause 6.1 and Annex F. \"The time elapsed between the triggering of consecutive CPM\n"
    "  generation events shall be equal to T_GenCpm\" (TS 103 324 as quoted in Artery forks' `CpService.cc`).\n"
    "- A roadside unit's shorter minimum (50 ms): only secondary notes say so; hence WARN, not FAIL.\n"
    "- A generation event need not produce a CPM: ms-van3t and Artery's v1 service send none when no\n"
    "  object and no sensor information is due.\n"
    "- referenceTime: no clause making it monotonic was found; Artery takes it from the ego position's\n"
    "  time (`countTaiMilliseconds(... mVdpSnapshot.updated)`), so it may repeat or step back.\n"
    "- ObjectPerceptionQualityThreshold 3 and ObjectInclusionConfig: Artery's `CpService.ned` and its\n"
    "  hard gate `objectPerceptionQuality <= threshold`; \"1: the inclusion rules defined in the present\n"
    "  document shall apply\", \"0: ... the sender decides based on its own rules\" (TS 103 324 as quoted).\n"
    "- objectAge: \"the difference in time between the moment it has been first detected and the\n"
    "  reference time of the message\" (CDD, PerceivedObject).\n"
    "- objectID kept while perceived, and v1 xSpeed / ySpeed relative to the sender (\"Relative speed of\n"
    "  detected object from the ITS-S's reference point\"): TR 103 562 Annex B.5.2 and B.5.10 as quoted in\n"
    "  open CPM v1 message definitions (ROS, Orange its-client).\n"
    "- GeoNetworking SHB, lifetime 1 s, traffic class DP2: Artery's CpService (`Lifetime::Base::One_Second`,\n"
    "  `tc_id(DP2)`); ms-van3t sends lifetime 1 s and traffic class 2.\n"
    "- The 1100 octets of the former --max-size default: a segmentation threshold of TR 103 562's\n"
    "  simulations (`MAXCPMSIZE = 1100` in Artery-based services); MTU_CPM is what the access layer leaves.\n";

// The rules a capture cannot show, and why (docs/conformance.md lists them).
constexpr std::string_view kNotJudged =
    "## Not judged\n\n"
    "| rule | why not |\n|---|---|\n"
    "| T_GenCpm itself and its DCC adaptation | the period of generation events that produced no CPM leaves no "
    "trace; only intervals between CPMs are seen |\n"
    "| ObjectInclusionConfig | a local setting; CPMn-OBJ-005 warns, since 0 allows any inclusion |\n"
    "| v1 objectConfidence threshold | the TR's value was not found; CPM1 has no CPMn-OBJ-005 |\n"
    "| objects perceived but never sent | the capture shows only what was sent (numberOfPerceivedObjects is "
    "CPMn-FMT-006) |\n"
    "| perception region triggers (TS 103 324 clause 6.1.2.4: changes of shape, confidence, shadowing) | the "
    "clause's thresholds were not at hand; CPM2-FMT-010 checks what regions say of the message's objects, "
    "CPM2-CAD-003 where they go in a segmented event |\n"
    "| whether a radial perception region contains the objects it lists | a radial shape is relative to a "
    "sensor, whose pose a capture does not give (CPM2-FMT-015 judges the other shapes) |\n"
    "| v1 free space addendum semantics beyond CPM1-FMT-015 (shadowingApplies, an addendum overriding the sensors' "
    "free space) | no normative text was at hand; its ASN.1 constraints are CPM1-FMT-002, its sensor references "
    "CPM1-FMT-009, its sensor information CPM1-FMT-011 |\n"
    "| MTU_CPM | the access layer's; given with --max-size (CPMn-SEG-003) |\n"
    "| the preferred CPM channel, multi-channel operation | one capture shows one channel; hence CPMn-SEG-002 "
    "warns only |\n"
    "| security (signing, pseudonym changes) | cpm-conform reads the unsecured payload; a pseudonym change makes "
    "a new station (hence CPMn-CAD-001's INCONC) |\n";

const std::array kCatalogue = {
    // ------------------------------------------------------------------ v1: TR 103 562
    TestPurpose{"CPM1-FMT-001", 1, "format", "TR 103 562 Annex A; ETSI TS 102 894-2 (ItsPduHeader)",
                "The ITS PDU header says protocolVersion 1 and messageID cpm (14).",
                "The header of every message; in --version auto the decoder picks the version from protocolVersion, "
                "and a message that only decodes as the other version is judged here.",
                "FAIL: protocolVersion is not 1 for a message that is a TR 103 562 CPM. WARN: messageID is not 14 (the "
                "TR's imported ITS-Container defines no cpm value; deployed encoders wrote e.g. 255). PASS otherwise.",
                "no decodable message"},
    TestPurpose{"CPM1-FMT-002", 1, "format", kV1Asn, kFmt002Req, kFmt002Obs, kFmt002Ver, "no message"},
    TestPurpose{"CPM1-FMT-003", 1, "format", "ITU-T X.691", kFmt003Req, kFmt003Obs, kFmt003Ver, "no decodable message"},
    TestPurpose{"CPM1-FMT-004", 1, "format", "TR 103 562 clause 4.3 (station data container)",
                "The station data container matches the station type: an originating vehicle container for a vehicle, "
                "an originating RSU container for a roadside unit (stationType 15).",
                "managementContainer.stationType against the alternative of stationDataContainer.",
                "FAIL: a vehicle container from stationType 15 or an RSU container from a vehicle station type "
                "(1..10). WARN: a vehicle station type without a station data container. PASS otherwise.",
                "no decodable message"},
    TestPurpose{"CPM1-FMT-006", 1, "format", "TR 103 562 Annex A (numberOfPerceivedObjects)", kFmt006Req,
                "cpmParameters.numberOfPerceivedObjects against the entries of perceivedObjectContainer.", kFmt006Ver,
                "no perceived object container"},
    TestPurpose{"CPM1-FMT-007", 1, "format", "TR 103 562 Annex A (objectID)", kFmt007Req,
                "objectID of the entries of perceivedObjectContainer.", kFmt007Ver,
                "no message with two or more objects"},
    TestPurpose{"CPM1-FMT-008", 1, "format", "TR 103 562 Annex A (sensorID)",
                "The sensor identifiers of a sensor information container are unique.",
                "sensorID of the entries of sensorInformationContainer.", kFmt008Ver,
                "no sensor information container"},
    TestPurpose{"CPM1-FMT-009", 1, "format", "TR 103 562 Annex A (sensorIDList)",
                "The sensors that objects and free space addenda name exist in the station's sensor information.",
                kFmt009Obs, kFmt009Ver, "no object, region or free space addendum names a sensor"},
    TestPurpose{"CPM1-FMT-011", 1, "format", "TR 103 562 clause 4.3.4 (free space addendum container)",
                "A free space addendum describes free space the receiver could not derive from the sensor information: "
                "it comes with sensor information sent within the last second.",
                "Messages with a freeSpaceAddendumContainer against the time since the station's last sensor "
                "information container.",
                kFmt011V1Ver, "no free space addendum container"},
    TestPurpose{"CPM1-FMT-014", 1, "format",
                "TR 103 562 clause 4.3 (station data container); EN 302 636-4-1 (GeoNetworking address)", kFmt014Req,
                "The station type of each CPM frame's GeoNetworking source address against the message's stationType "
                "and station data container.",
                "WARN: a mismatch, or stationType other than the address's (either is wrong; the message's own "
                "contradiction is CPM1-FMT-004). INCONC: bare ITS PDUs, or station type 0. PASS otherwise.",
                "no CPM frame"},
    TestPurpose{"CPM1-FMT-015", 1, "format", "TR 103 562 clause 4.3.4 (free space addendum container)",
                "A free space addendum's area is free: none of the objects the message carries lies in it.",
                kFmt015V1Obs,
                "WARN: an object inside a free space area (the area or the object is wrong; positions carry errors, "
                "so never FAIL). INCONC: an area in latitude / longitude, or a freeSpaceConfidence below the limit. "
                "PASS otherwise.",
                "no free space addendum container"},
    TestPurpose{"CPM1-TIM-001", 1, "timing", "TR 103 562 clause 4.3.4.1 (T_GenCpmMin)", kTim001Req, kTim001Obs,
                kTim001Ver, "a single generation event"},
    TestPurpose{"CPM1-TIM-002", 1, "timing", "TR 103 562 clause 4.3.4.1 (T_GenCpmMax)", kTim002Req, kTim002Obs,
                kTim002Ver, "a single generation event"},
    TestPurpose{"CPM1-TIM-003", 1, "timing", "TR 103 562 Annex A (generationDeltaTime)",
                "generationDeltaTime (TimestampIts mod 65 536) advances from one generation event to the next.",
                "generationDeltaTime of consecutive events of one station, the difference taken mod 65 536 and checked "
                "against the capture-time interval (so the wrap at 65 536 ms is not taken for a step back).",
                kTim003Ver, "a single generation event"},
    TestPurpose{"CPM1-TIM-004", 1, "timing", "TR 103 562 Annex A (generationDeltaTime); EN 302 636-4-1 (lifetime)",
                "generationDeltaTime is the generation time: TimestampIts (TAI milliseconds since 2004, leap seconds "
                "counted) mod 65 536, shortly before the message is on air.",
                "Offset of generationDeltaTime from the capture time converted to TimestampIts mod 65 536 (leap "
                "seconds inserted), taken into -32 768..32 767 ms.",
                kTim004Ver, "no decodable message"},
    TestPurpose{
        "CPM1-TIM-005", 1, "timing", "TR 103 562 Annex A (timeOfMeasurement)",
        "timeOfMeasurement stays within what it can express: a measurement less than 1.5 s from the generation time.",
        kTim005V1Obs,
        "WARN: a value at the limit of its range (the true value may lie beyond: stale data). PASS otherwise.",
        "no object or perception region"},
    TestPurpose{"CPM1-CAD-001", 1, "cadence", "TR 103 562 Annex D.3 (sensor information container inclusion)",
                kCad001Req, kCad001Obs, kCad001Ver, "no decodable message"},
    TestPurpose{"CPM1-CAD-002", 1, "cadence", "TR 103 562 Annex D.3 (T_AddSensorInformation)", kCad002Req, kCad002Obs,
                kCad002Ver, "a single generation event"},
    TestPurpose{"CPM1-OBJ-001", 1, "inclusion", "TR 103 562 clause 4.3.4.2 (perceived object inclusion)", kObj001V1Req,
                kObj001Obs, kObj001Ver, "no Type-B object re-included"},
    TestPurpose{"CPM1-OBJ-002", 1, "inclusion", "TR 103 562 clause 4.3.4.2 (T_GenCpmMax)", kObj002V1Req, kObj002Obs,
                kObj002Ver, "no Type-B object seen twice"},
    TestPurpose{"CPM1-OBJ-003", 1, "inclusion", "TR 103 562 clause 4.3.4.2 (person and animal objects)", kObj003V1Req,
                kObj003Obs, kObj003Ver, "no Type-A object seen twice"},
    TestPurpose{"CPM1-OBJ-004", 1, "inclusion", "TR 103 562 clause 4.3.4.2 (newly detected objects)",
                "An object first detected after the last generation event is included in the next CPM.", kObj004V1Obs,
                kObj004Ver, "no new object with an objectAge after the first event"},
    TestPurpose{"CPM1-OBJ-006", 1, "inclusion", "TR 103 562 Annex B.5.2 (objectID)", kObj006Req, kObj006Obs, kObj006Ver,
                "no object with a speed re-included"},
    TestPurpose{"CPM1-SEG-001", 1, "segmentation",
                "TR 103 562 clause 4.3.4 (segmentation); Annex A (perceivedObjectContainerSegmentInfo)",
                "The segments of one generation event agree: thisSegmentNum <= totalMsgSegments, the same "
                "totalMsgSegments, each number once.",
                "Messages of one station with the same generationDeltaTime and segment information form one event.",
                "FAIL: a number beyond the total, totals that differ, or a number twice. PASS otherwise; INCONC when "
                "no message is segmented.",
                "no segmented message"},
    TestPurpose{"CPM1-SEG-002", 1, "segmentation", "TR 103 562 clause 4.3.4 (segmentation)",
                "Every segment of a generation event is sent, all with the event's generationDeltaTime.",
                "At the end of each segmented event: which of 1..totalMsgSegments were seen.", kSeg002Ver,
                "no segmented event"},
    TestPurpose{"CPM1-SEG-003", 1, "segmentation", "TR 103 562 clause 4.3.4 (segmentation, MTU_CPM)", kSeg003Req,
                kSeg003Obs, kSeg003Ver, "no decodable message"},
    TestPurpose{"CPM1-SEG-004", 1, "segmentation", "TR 103 562 clause 4.3.4 (segmentation)", kSeg004Req,
                "Object identifiers of the segments of one event.", kSeg004Ver, "no segmented event"},
    TestPurpose{"CPM1-SEG-005", 1, "segmentation",
                "TR 103 562 clause 4.3.4 (segmentation); Annex A (perceivedObjectContainerSegmentInfo)", kSeg005Req,
                kSeg005Obs, kSeg005Ver, "no generation event"},
    TestPurpose{"CPM1-TRN-001", 1, "transport", "TR 103 562 clause 4.3; ETSI TS 103 248 (port 2009)", kTrn001Req,
                kTrn001Obs, kTrn001Ver, "no CPM frame"},
    TestPurpose{"CPM1-TRN-002", 1, "transport", "TR 103 562 clause 4.3 (as TS 103 324 clause 5.3.3)", kTrn002Req,
                kTrn002Obs, kTrn002Ver, "no CPM frame"},
    TestPurpose{"CPM1-TRN-003", 1, "transport", kTrn003Clause, kTrn003Req, kTrn003Obs, kTrn003Ver, "no CPM frame"},

    // ------------------------------------------------------------------ v2: TS 103 324
    TestPurpose{"CPM2-FMT-001", 2, "format", kV2Asn,
                "The ITS PDU header says protocolVersion 2 and messageId cpm (14): the WITH COMPONENTS constraint of "
                "CollectivePerceptionMessage.",
                "The header of every message; in --version auto the decoder picks the version from protocolVersion, "
                "and a message that only decodes as the other version is judged here.",
                "FAIL: messageId is not 14, or protocolVersion is not 2 for a message that is a TS 103 324 CPM. PASS "
                "otherwise.",
                "no decodable message"},
    TestPurpose{"CPM2-FMT-002", 2, "format", kV2Asn, kFmt002Req, kFmt002Obs, kFmt002Ver, "no message"},
    TestPurpose{"CPM2-FMT-003", 2, "format", "ITU-T X.691", kFmt003Req, kFmt003Obs, kFmt003Ver, "no decodable message"},
    TestPurpose{"CPM2-FMT-004", 2, "format", "TS 103 324 Annex A (ConstraintWrappedCpmContainers)",
                "A CPM includes at most one of the originating vehicle container and the originating RSU container.",
                "containerId 1 and 2 among cpmContainers.", "FAIL: both are present. PASS otherwise.",
                "no decodable message"},
    TestPurpose{
        "CPM2-FMT-005", 2, "format", "TS 103 324 Annex A (WrappedCpmContainers)",
        "Each container type appears once per CPM, and containerData holds the container its containerId names.",
        "containerId of every entry of cpmContainers (a mismatch with its content is a decoding error, CPM2-FMT-002).",
        "WARN: a containerId twice (receivers may take either). PASS otherwise.", "no decodable message"},
    TestPurpose{"CPM2-FMT-006", 2, "format", "TS 103 324 Annex A (PerceivedObjectContainer)", kFmt006Req,
                "numberOfPerceivedObjects of each perceived object container against its perceivedObjects.", kFmt006Ver,
                "no perceived object container"},
    TestPurpose{"CPM2-FMT-007", 2, "format", "TS 103 324 Annex A (PerceivedObject objectId)", kFmt007Req,
                "objectId of every perceived object of the message.", kFmt007Ver,
                "no message with two or more objects"},
    TestPurpose{"CPM2-FMT-008", 2, "format", "TS 103 324 Annex A (SensorInformation sensorId)",
                "sensorId \"shall uniquely identify the sensor inside the CPM\".",
                "sensorId of the entries of the sensor information container.", kFmt008Ver,
                "no sensor information container"},
    TestPurpose{"CPM2-FMT-009", 2, "format", "TS 103 324 Annex A (sensorIdList)",
                "The sensors that objects and perception regions name exist in the station's sensor information.",
                kFmt009Obs, kFmt009Ver, "no object, region or free space addendum names a sensor"},
    TestPurpose{
        "CPM2-FMT-010", 2, "format", "TS 103 324 Annex A (PerceptionRegion); clause 6.1.2.4",
        "A perception region lists only objects of its message, no more than its numberOfPerceivedObjects, and a CPM "
        "carries at most MaxPerceptionRegions = 8 regions.",
        "perceivedObjectIds and numberOfPerceivedObjects of each region of the perception region container, against "
        "the message's objects.",
        "FAIL: a region names an object the message does not carry (the message is unsegmented). WARN: the same in a "
        "segmented event (the object may be in another segment), ids beyond numberOfPerceivedObjects, or more than 8 "
        "regions. INCONC when no message carries regions. PASS otherwise.",
        "no perception region container"},
    TestPurpose{
        "CPM2-FMT-012", 2, "format",
        "TS 103 324 Annex A (IMPORTS of ETSI-ITS-CDD); ETSI TS 102 894-2 V2.1.1 and V2.2.1 to V2.4.1",
        "All CPMs of a station are encoded against one edition of the Common Data Dictionary: CDD 3.1 (TS 102 894-2 "
        "V2.1.1, which TS 103 324 V2.1.1 imports) or CDD 4.x (V2.2.1 to V2.4.1, which vanetza, Artery and Wireshark >= "
        "4.4 use), whose encodings of the VRU sub-profiles and of the correlation matrix columns differ.",
        kFmt012V2Obs, kFmt012V2Ver, "no decodable message"},
    TestPurpose{"CPM2-FMT-013", 2, "format",
                "TS 103 324 Annex A (ManagementContainer messageRateRange); ETSI TS 102 894-2 (MessageRateHz)",
                "messageRateRange, \"the planned or expected range of the CPM generation rate\", is a range (minimum "
                "<= maximum) that holds the station's rate.",
                kFmt013V2Obs,
                "WARN: a minimum above its maximum, or a rate outside the range (planned or expected: not a promise; "
                "--lossy: a rate below it is INCONC). INCONC: a capture too short to measure the rate. PASS otherwise.",
                "no message carries messageRateRange"},
    TestPurpose{"CPM2-FMT-014", 2, "format",
                "TS 103 324 Annex A (CpmPayload cpmContainers); EN 302 636-4-1 (GeoNetworking address)", kFmt014Req,
                "The station type of each CPM frame's GeoNetworking source address against containerId 1 "
                "(originating vehicle) and 2 (originating RSU).",
                kFmt014Ver, "no CPM frame"},
    TestPurpose{
        "CPM2-FMT-015", 2, "format",
        "TS 103 324 Annex A (PerceptionRegion perceivedObjectIds, "
        "numberOfPerceivedObjects)",
        "A perception region's perceivedObjectIds are \"the objects specified in the Perceived Object Container "
        "that are contained in the perception region\", and numberOfPerceivedObjects is the number of perceived "
        "objects in it.",
        kFmt015V2Obs,
        "WARN: a listed object outside the shape, an unlisted object inside it (when the region lists objects), "
        "or fewer perceived objects than the message carries inside it. INCONC: a radial shape (relative to a "
        "sensor), or a segmented event. PASS otherwise.",
        "no perception region container"},
    TestPurpose{"CPM2-TIM-001", 2, "timing", "TS 103 324 clause 6.1.2.1 (T_GenCpmMin)", kTim001Req, kTim001Obs,
                kTim001Ver, "a single generation event"},
    TestPurpose{"CPM2-TIM-002", 2, "timing", "TS 103 324 clause 6.1.2.1 (T_GenCpmMax)", kTim002Req, kTim002Obs,
                kTim002Ver, "a single generation event"},
    TestPurpose{"CPM2-TIM-003", 2, "timing", "TS 103 324 Annex A (referenceTime)",
                "referenceTime advances from one generation event to the next; the segments of one event share it.",
                "referenceTime of consecutive events of one station.", kTim003Ver, "a single generation event"},
    TestPurpose{"CPM2-TIM-004", 2, "timing",
                "TS 103 324 Annex A (referenceTime, TimestampIts); clause 5.3.3 (lifetime)",
                "referenceTime is TimestampIts: TAI milliseconds since 2004-01-01T00:00:00 UTC, leap seconds counted, "
                "shortly before the message is on air.",
                "Offset of referenceTime from the capture time converted to TimestampIts (leap seconds inserted).",
                kTim004Ver, "no decodable message"},
    TestPurpose{"CPM2-TIM-005", 2, "timing", "TS 103 324 Annex A (measurementDeltaTime, objectAge)", kTim005V2Req,
                "measurementDeltaTime of every object and perception region, objectAge of every object.", kTim005V2Ver,
                "no object or perception region"},
    TestPurpose{"CPM2-CAD-001", 2, "cadence", "TS 103 324 clause 6.1.2.2", kCad001Req, kCad001Obs, kCad001Ver,
                "no decodable message"},
    TestPurpose{"CPM2-CAD-002", 2, "cadence", "TS 103 324 clause 6.1.2.2 (T_AddSensorInformation)", kCad002Req,
                kCad002Obs, kCad002Ver, "a single generation event"},
    TestPurpose{
        "CPM2-CAD-003", 2, "cadence", "TS 103 324 clause 6.1.3.1",
        "Sensor information and perception regions to be sent in a segmented event go into its first CPM.",
        "Which segment (thisMsgNo) of an event carries the sensor information and perception region containers.",
        "WARN: carried only by a later segment (a receiver missing that segment loses them). PASS otherwise; INCONC "
        "when no segmented event carries them.",
        "no segmented event carries sensor information or perception regions"},
    TestPurpose{"CPM2-OBJ-001", 2, "inclusion", "TS 103 324 clause 6.1.2.3 (Type-B objects)", kObj001V2Req, kObj001Obs,
                kObj001Ver, "no Type-B object re-included"},
    TestPurpose{"CPM2-OBJ-002", 2, "inclusion", "TS 103 324 clause 6.1.2.3 (Type-B objects, T_GenCpmMax)", kObj002V2Req,
                kObj002Obs, kObj002Ver, "no Type-B object seen twice"},
    TestPurpose{"CPM2-OBJ-003", 2, "inclusion", "TS 103 324 clause 6.1.2.3 (Type-A objects)", kObj003V2Req, kObj003Obs,
                kObj003Ver, "no Type-A object seen twice"},
    TestPurpose{"CPM2-OBJ-004", 2, "inclusion", "TS 103 324 clause 6.1.2.3 (newly detected objects)", kObj004Req,
                kObj004Obs, kObj004Ver, "no new object with an objectAge after the first event"},
    TestPurpose{"CPM2-OBJ-005", 2, "inclusion",
                "TS 103 324 clause 6.1.2.3 and Annex F (ObjectInclusionConfig, ObjectPerceptionQualityThreshold), as "
                "Artery's CpService applies them",
                kObj005V2Req, "objectPerceptionQuality of every included object.",
                "WARN: an object at or below the threshold (ObjectInclusionConfig 0 leaves inclusion to the sender, "
                "and a capture does not show the setting). PASS otherwise.",
                "no object carries objectPerceptionQuality"},
    TestPurpose{"CPM2-OBJ-006", 2, "inclusion", "TS 103 324 Annex A (objectId), as TR 103 562 Annex B.5.2 words it",
                kObj006Req, kObj006Obs, kObj006Ver, "no object with a speed re-included"},
    TestPurpose{
        "CPM2-SEG-001", 2, "segmentation", "TS 103 324 clause 6.1.3.1; Annex A (MessageSegmentationInfo)",
        "The segments of one generation event agree: thisMsgNo <= totalMsgNo, the same totalMsgNo, each number once.",
        "Messages of one station with the same referenceTime and segmentationInfo form one event.",
        "FAIL: a number beyond the total, totals that differ, or a number twice. PASS otherwise; INCONC when no "
        "message is segmented.",
        "no segmented message"},
    TestPurpose{"CPM2-SEG-002", 2, "segmentation", "TS 103 324 clause 6.1.3.1",
                "Every segment of a generation event is sent, all with the event's referenceTime.",
                "At the end of each segmented event: which of 1..totalMsgNo were seen.", kSeg002Ver,
                "no segmented event"},
    TestPurpose{"CPM2-SEG-003", 2, "segmentation", "TS 103 324 clause 6.1.3.1 (MTU_CPM)", kSeg003Req, kSeg003Obs,
                kSeg003Ver, "no decodable message"},
    TestPurpose{"CPM2-SEG-004", 2, "segmentation", "TS 103 324 clause 6.1.3.1", kSeg004Req,
                "Object identifiers of the segments of one event.", kSeg004Ver, "no segmented event"},
    TestPurpose{"CPM2-SEG-005", 2, "segmentation", "TS 103 324 clause 6.1.3.1; Annex A (segmentationInfo)", kSeg005Req,
                kSeg005Obs, kSeg005Ver, "no generation event"},
    TestPurpose{"CPM2-TRN-001", 2, "transport", "TS 103 324 clause 5.3.3; ETSI TS 103 248 (port 2009)", kTrn001Req,
                kTrn001Obs, kTrn001Ver, "no CPM frame"},
    TestPurpose{"CPM2-TRN-002", 2, "transport", "TS 103 324 clause 5.3.3", kTrn002Req, kTrn002Obs, kTrn002Ver,
                "no CPM frame"},
    TestPurpose{"CPM2-TRN-003", 2, "transport", kTrn003Clause, kTrn003Req, kTrn003Obs, kTrn003Ver, "no CPM frame"},
};

}  // namespace

std::span<const TestPurpose> catalogue() { return kCatalogue; }

const TestPurpose* find_test_purpose(std::string_view id) {
  auto it = std::find_if(kCatalogue.begin(), kCatalogue.end(), [&](const TestPurpose& t) { return t.id == id; });
  return it == kCatalogue.end() ? nullptr : &*it;
}

std::string catalogue_markdown() {
  std::string s =
      "# Conformance test purposes\n\n"
      "Generated by `cpm-conform --list --format markdown` from `conformance/src/catalogue.cpp`;\n"
      "a test keeps the two identical. Verdicts: PASS; FAIL only where the capture proves that a \"shall\"\n"
      "was violated; WARN where a violation is likely but not certain from outside, or where redundancy\n"
      "could be reduced; INCONC where the capture cannot tell. A station's verdict for a test purpose is the\n"
      "highest of its observations (FAIL > WARN > INCONC > PASS). A generation event's time is its\n"
      "reference time when that is on the TimestampIts clock, its capture time otherwise (Tolerances);\n"
      "a capture is assumed complete, and `--lossy` turns the verdicts a lost frame could explain into\n"
      "INCONC.\n\n"
      "Clauses: v2 from ETSI TS 103 324 V2.1.1, whose Annex A is the ASN.1; v1 from ETSI TR 103 562 V2.1.1,\n"
      "where the generation rules' clause numbers (4.3.4.x, Annex D) are those open implementations cite\n"
      "(ms-van3t, Artery): the TR's own text was not at hand when this table was written.\n"
      "The values of T_GenCpmMin, T_GenCpmMax, T_AddSensorInformation and the object inclusion thresholds\n"
      "are those of TS 103 324 Annex F, which the TR's rules share.\n\n"
      "## Running it\n\n"
      "```\n"
      "cpm-conform [--format text|json] [--version auto|1|2] [--cdd auto|2.1.1|2.4.1] [--lossy] [--only PATTERN]... "
      "[--max-size N] CAPTURE...\n"
      "cpm-conform --list [--format text|json|markdown]\n"
      "```\n\n"
      "Exit status 0: no FAIL; 1: at least one FAIL; 2: usage or I/O error (nothing judged). Stations are\n"
      "told apart by the ITS PDU header's station id (and version). A CPM is what BTP port 2009 carries,\n"
      "or any ITS PDU whose header says messageId 14. Several captures are judged as consecutive parts\n"
      "of one, frames numbered across them. Interop quirks (messageID 255, a reference time on another\n"
      "clock, the cpmContainers length form, which the station summary names) are findings, not errors.\n\n"
      "CPM v2 has two wire dialects, by the edition of the Common Data Dictionary the sender compiled\n"
      "against (CDD-EDITIONS.md): CDD 3.1 (TS 102 894-2 V2.1.1, what TS 103 324 imports) and CDD 4.x\n"
      "(V2.2.1 to V2.4.1: vanetza, Artery, Wireshark >= 4.4). cpm-conform works out each station's dialect\n"
      "from its messages that decode in only one, reads the station's ambiguous messages (those that\n"
      "decode completely in both, to different values) in it, and names it in the station summary (3.1,\n"
      "4.x, either, mixed, undetermined); CPM2-FMT-012 says how. An ambiguous message that comes before\n"
      "the station's dialect is known waits, with the station's later messages, until one decides it (at\n"
      "most " +
      std::to_string(kMaxHeldPerStation) +
      " messages per station); what nothing decides is judged in the CDD 3.1 reading and\n"
      "CPM2-FMT-012 is INCONC. `--cdd 2.1.1|2.4.1` reads every v2 message in the given dialect instead.\n\n"
      "## Tolerances\n\n"
      "A generation event's time is its reference time (v2 referenceTime, v1 generationDeltaTime) on the\n"
      "capture clock when that is within the GeoNetworking lifetime of the capture time, i.e. on the\n"
      "TimestampIts clock; otherwise (another clock, CPMn-TIM-004) its capture time. Reference times show\n"
      "when a CPM was generated, whatever DCC did to it after; capture times also carry queueing.\n\n"
      "| what | value | why |\n|---|---|---|\n" +
      cat("| reference-time resolution | ", limits::kClockResolution,
          " ms | TimestampIts counts whole milliseconds (CPMn-TIM-001) |\n") +
      cat("| between two reference times | ", limits::kJitter,
          " ms | rounding and processing (CPMn-TIM-002, CAD-002, OBJ-001..003) |\n") +
      cat("| with a capture time | ", limits::kQueueing,
          " ms | DCC gate keeping and queues delay a frame, not the next one, by up to about one T_GenCpmMin |\n") +
      cat("| a short capture-time interval | WARN, never FAIL | DCC or queueing can bunch frames generated ",
          rules::kGenCpmMin_ms, " ms apart (CPMn-TIM-001) |\n") +
      cat("| T_GenCpmMax | WARN beyond ", rules::kGenCpmMax_ms + limits::kEventGranularity, " ms, FAIL beyond ",
          limits::kLongestSilence,
          " ms + tolerance | a generation event need not produce a CPM, and events come every T_GenCpm <= "
          "T_GenCpmMax (CPMn-TIM-002) |\n") +
      cat("| roadside units | T_GenCpmMin ", rules::kGenCpmMinRsu_ms,
          " ms: WARN between it and T_GenCpmMin | the TS's restatements allow RSUs shorter intervals; not "
          "confirmed in its text |\n") +
      cat("| capture start (CAD-001) | ", limits::kLongestSilence + limits::kQueueing,
          " ms | a capture that ran this long before a station's first frame saw the station start |\n") +
      cat("| objectAge vs the previous event | ", limits::kDetectionLatency,
          " ms | a track confirmed after an event may have been first detected a perception cycle before it "
          "(CPMn-OBJ-004) |\n") +
      cat("| reference time vs capture time | ", limits::kTimeOffset,
          " ms | a CPM's GeoNetworking lifetime is at most 1 s |\n") +
      cat("| UTC-instead-of-TAI hint | -5000 +- ", limits::kLeapSecondSlack,
          " ms | TimestampIts counts the 5 leap seconds inserted since 2004 |\n") +
      cat("| object change thresholds | ", rules::kPositionChange_m, " m - ", limits::kPositionSlack_m * 100, " cm, ",
          rules::kSpeedChange_mps, " - ", limits::kSpeedSlack_mps, " m/s, ", rules::kDirectionChange_deg, " - ",
          limits::kDirectionSlack_deg, " deg | what the DEs' rounding (0.01 m, 0.01 m/s) can hide |\n") +
      cat("| velocity direction | ignored below ", rules::kMinSpeedForDirection_mps,
          " m/s | the direction of a near-zero velocity is noise |\n") +
      cat("| identifier jump (OBJ-006) | speed x t + (", limits::kMaxAcceleration_mps2, " m/s^2) t^2 / 2 + ",
          limits::kIdJump_m, " m | measurement noise and braking or accelerating road users |\n") +
      cat("| messageRateRange (FMT-013) | +- ", limits::kRateSlack * 100,
          " % | a rate measured over one capture is an estimate |\n") +
      cat("| object memory | ", limits::kObjectMemory / 1000,
          " s | an identifier unseen for longer is a new object (memory bounded by live objects) |\n\n") +
      "Object positions are compared in a local East/North frame around the station's first reference\n"
      "position: the reference position plus the object's offset (v2: East/North already; v1: the station's\n"
      "frame, rotated by the heading for a vehicle). Type-A objects (TS 103 324 clause 6.1.2.3: VRU\n"
      "pedestrian, bicyclist, animal, group, other; v1: person, animal) are told by their most confident\n"
      "class; everything else, unclassified objects included, is Type-B.\n";
  s += "\n" + std::string(kSources);
  for (int version : {1, 2}) {
    s += version == 1 ? "\n## CPM v1 (ETSI TR 103 562 V2.1.1)\n" : "\n## CPM v2 (ETSI TS 103 324 V2.1.1)\n";
    s += "\n| id | group | clause | requirement | observation | verdicts |\n|---|---|---|---|---|---|\n";
    for (auto& t : kCatalogue) {
      if (t.version != version) continue;
      auto cell = [](std::string_view v) {
        std::string c;
        for (char ch : v) c += ch == '|' ? std::string("\\|") : std::string(1, ch);
        return c;
      };
      s += "| " + cell(t.id) + " | " + cell(t.group) + " | " + cell(t.clause) + " | " + cell(t.requirement) + " | " +
           cell(t.observation) + " | " + cell(t.verdicts) + " |\n";
    }
  }
  s += "\n" + std::string(kNotJudged);
  return s;
}

}  // namespace cpm::conform
