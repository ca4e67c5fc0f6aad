#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cpm/conform/judge.hpp"

namespace cpm::conform {
namespace {

std::string fmt(const char* f, auto... a) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, a...);
  return buf;
}

std::string opt_ms(const std::optional<double>& v) { return v ? fmt("%.1f", *v) : std::string("-"); }

}  // namespace

std::string to_text(const Report& r) {
  std::string s;
  auto& c = r.capture;
  s += fmt("capture: %llu frames: %llu CPM, %llu other, %llu not decodable (e.g. encrypted), %llu damaged\n",
           (unsigned long long)c.frames, (unsigned long long)c.cpm_frames, (unsigned long long)c.other_frames,
           (unsigned long long)c.undecodable_frames, (unsigned long long)c.damaged_frames);
  for (auto& n : c.notes) s += "  note: " + n + "\n";
  std::array<std::uint64_t, 4> total{};
  for (auto& st : r.stations) {
    s +=
        fmt("\nstation %u (CPM v%d): %llu messages (%llu not decodable), %llu generation events (%llu segmented), "
            "frames %llu..%llu, %.1f s\n",
            st.station, st.version, (unsigned long long)st.messages, (unsigned long long)st.undecodable,
            (unsigned long long)st.events, (unsigned long long)st.segmented_events, (unsigned long long)st.first_frame,
            (unsigned long long)st.last_frame, st.duration_s);
    s +=
        fmt("  interval between events (ms): min %s, mean %s, max %s; %llu objects listed; largest message %llu octets",
            opt_ms(st.interval_min_ms).c_str(), opt_ms(st.interval_mean_ms).c_str(), opt_ms(st.interval_max_ms).c_str(),
            (unsigned long long)st.objects, (unsigned long long)st.max_size);
    if (!st.cpm_containers_length.empty()) s += "; cpmContainers length " + st.cpm_containers_length;
    if (!st.cdd.empty()) {
      s += "; CDD " + st.cdd;
      if (st.cdd_ambiguous)
        s += fmt(
            " (%llu message%s decoding in both dialects%s)", (unsigned long long)st.cdd_ambiguous,
            st.cdd_ambiguous == 1 ? "" : "s",
            st.cdd_undetermined
                ? fmt(", %llu of them undetermined: read in CDD 3.1", (unsigned long long)st.cdd_undetermined).c_str()
                : ", read in the station's dialect");
    }
    s += "\n";
    for (auto& v : r.verdicts) {
      if (v.station != st.station || v.id.compare(0, 4, "CPM" + std::to_string(st.version)) != 0) continue;
      ++total[static_cast<std::size_t>(v.verdict)];
      s += fmt("  %-13s %-6s %s\n", v.id.c_str(), to_string(v.verdict), v.evidence.c_str());
    }
  }
  s += fmt("\n%zu station(s), %zu verdicts: %llu PASS, %llu FAIL, %llu WARN, %llu INCONC\n", r.stations.size(),
           r.verdicts.size(), (unsigned long long)total[0], (unsigned long long)total[3], (unsigned long long)total[2],
           (unsigned long long)total[1]);
  return s;
}

std::string to_json(const Report& r) {
  using nlohmann::json;
  json j;
  auto& c = r.capture;
  j["capture"] = {{"frames", c.frames},
                  {"cpm_frames", c.cpm_frames},
                  {"other_frames", c.other_frames},
                  {"undecodable_frames", c.undecodable_frames},
                  {"damaged_frames", c.damaged_frames},
                  {"unattributed", c.unattributed},
                  {"notes", c.notes}};
  auto opt = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  j["stations"] = json::array();
  for (auto& st : r.stations) {
    json o = {{"station", st.station},
              {"version", st.version},
              {"messages", st.messages},
              {"undecodable", st.undecodable},
              {"events", st.events},
              {"segmented_events", st.segmented_events},
              {"first_frame", st.first_frame},
              {"last_frame", st.last_frame},
              {"duration_s", st.duration_s},
              {"interval_min_ms", opt(st.interval_min_ms)},
              {"interval_mean_ms", opt(st.interval_mean_ms)},
              {"interval_max_ms", opt(st.interval_max_ms)},
              {"objects", st.objects},
              {"max_size", st.max_size}};
    if (!st.cpm_containers_length.empty()) o["cpm_containers_length"] = st.cpm_containers_length;
    if (!st.cdd.empty()) {
      o["cdd"] = st.cdd;
      o["cdd_ambiguous"] = st.cdd_ambiguous;
      o["cdd_undetermined"] = st.cdd_undetermined;
    }
    j["stations"].push_back(std::move(o));
  }
  j["verdicts"] = json::array();
  for (auto& v : r.verdicts)
    j["verdicts"].push_back({{"id", v.id},
                             {"clause", v.clause},
                             {"station", v.station},
                             {"verdict", to_string(v.verdict)},
                             {"count", v.count},
                             {"first_frame", v.first_frame ? json(v.first_frame) : json(nullptr)},
                             {"evidence", v.evidence}});
  // error_handler replace: evidence quotes field values, which could hold any bytes
  return j.dump(1, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace cpm::conform
