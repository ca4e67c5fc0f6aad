#include "cpm/reference/cav/reception.hpp"

#include <cmath>

#include "cpm/capture/its_packet.hpp"
#include "cpm/codec.hpp"
#include "cpm/confidence.hpp"
#include "cpm/rules.hpp"

namespace cpm::reference::cav {

const char* to_string(ReceptionError::Kind k) {
  switch (k) {
    case ReceptionError::Kind::not_its: return "not-its";
    case ReceptionError::Kind::not_cpm: return "not-cpm";
    case ReceptionError::Kind::undecodable: return "undecodable";
    case ReceptionError::Kind::no_pose: return "no-pose";
  }
  return "?";
}

std::string ReceptionError::to_string() const {
  std::string s = cav::to_string(kind);
  s += ": ";
  if (!path.empty()) s += path + ": ";
  return s + message;
}

namespace {

ReceptionResult fail(ReceptionError::Kind k, std::string path, std::string message) {
  ReceptionResult r;
  r.error = ReceptionError{k, std::move(path), std::move(message)};
  return r;
}

}  // namespace

ReceptionResult receive(std::span<const std::uint8_t> frame, const LocalFrame& local, const GaussianOptions& options) {
  const auto p = capture::parse_its_packet(capture::linktype::ethernet, frame);
  using S = capture::ItsPacketResult::Status;
  if (p.status == S::NotCpm) return fail(ReceptionError::Kind::not_cpm, "", p.message);
  if (p.status != S::Packet) return fail(ReceptionError::Kind::not_its, "", p.message);
  return receive_cpm(p.packet->payload, local, options);
}

ReceptionResult receive_cpm(std::span<const std::uint8_t> uper, const LocalFrame& local,
                            const GaussianOptions& options) {
  const DecodeResult d = decode(uper);
  if (!d) return fail(ReceptionError::Kind::undecodable, d.error->path, d.error->message);
  const CpmGaussiansResult g = cpm_gaussians(*d.message, local, options);
  if (!g) return fail(ReceptionError::Kind::no_pose, g.error->path, g.error->message);
  // The velocities, which cpm_gaussians leaves out, from the same view (same objects by path).
  const PerceptionView v = view(*d.message);
  Reception r;
  r.version = g.value->version;
  r.station_id = g.value->station_id;
  r.station = g.value->station;
  r.sensing = g.value->frame;
  r.reference_time_s = g.value->reference_time_s;
  r.warnings = d.warnings;
  r.warnings.insert(r.warnings.end(), g.value->skipped.begin(), g.value->skipped.end());
  for (const auto& o : g.value->objects) {
    ReceivedObject out;
    out.id = o.id;
    out.pose = o.pose;
    out.measurement_time_offset_s = o.measurement_time_offset_s;
    if (auto c = road_user_class(o.class_name)) out.cls = *c, out.classified = true;
    for (const auto& vo : v.objects) {
      if (vo.path != o.path) continue;
      const auto usable = [](const std::optional<Measured>& m) {
        return m && !m->value_out_of_range && m->conf95 && std::isfinite(*m->conf95);
      };
      if (usable(vo.vx_mps) && usable(vo.vy_mps)) {
        out.velocity_known = true;
        out.velocity_mps << vo.vx_mps->value, vo.vy_mps->value;
        const double sx = *vo.vx_mps->conf95 / confidence::k1_95, sy = *vo.vy_mps->conf95 / confidence::k1_95;
        out.velocity_cov.diagonal() << sx * sx, sy * sy;
      }
      break;
    }
    r.objects.push_back(out);
  }
  ReceptionResult res;
  res.value = std::move(r);
  return res;
}

double generation_time_its_s(const Reception& r, double receiver_its_s) {
  if (r.version != 1) return r.reference_time_s;
  constexpr double wrap = 65.536;
  return r.reference_time_s + wrap * std::round((receiver_its_s - r.reference_time_s) / wrap);
}

}  // namespace cpm::reference::cav
