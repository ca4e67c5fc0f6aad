#include "cpm/reference/cav/link.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cpm/capture/pcap_writer.hpp"
#include "cpm/reference/irsu/radio.hpp"

namespace cpm::reference::cav {

V2xLink::V2xLink(LinkOptions options) : options_(options), rng_(options.seed) {
  if (!std::isfinite(options_.latency_s) || options_.latency_s < 0)
    throw std::invalid_argument("V2xLink: latency must be finite and >= 0 s");
  if (!(options_.loss_probability >= 0 && options_.loss_probability <= 1))
    throw std::invalid_argument("V2xLink: loss probability must be in [0, 1]");
}

bool V2xLink::send(capture::Bytes frame, double t_s, capture::Timestamp capture_time) {
  // One draw per frame whatever the outcome, so that the losses of a seed do not depend on
  // whether the link is on. 53 bits into [0, 1): the same on every standard library.
  const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
  const bool lost = u < options_.loss_probability;
  AirFrame a{t_s, capture_time, frame, options_.enabled && !lost};
  if (a.received) {
    DeliveredFrame d{t_s, t_s + options_.latency_s, std::move(frame)};
    // After every frame arriving no later: the order of sending for equal arrivals.
    auto at = std::upper_bound(queue_.begin(), queue_.end(), d.arrival_s,
                               [](double t, const DeliveredFrame& q) { return t < q.arrival_s; });
    queue_.insert(at, std::move(d));
  } else if (options_.enabled) {
    ++lost_;
  }
  air_.push_back(std::move(a));
  return air_.back().received;
}

bool V2xLink::send(const irsu::SentCpm& cpm, const irsu::IrsuOptions& irsu, double t_s) {
  capture::Bytes f = irsu::radio_frame(cpm, irsu);
  if (f.empty()) return false;
  return send(std::move(f), t_s, irsu::capture_timestamp(cpm.capture_unix_s));
}

std::vector<DeliveredFrame> V2xLink::deliver(double t_s) {
  auto end = std::upper_bound(queue_.begin(), queue_.end(), t_s,
                              [](double t, const DeliveredFrame& q) { return t < q.arrival_s; });
  std::vector<DeliveredFrame> out(std::make_move_iterator(queue_.begin()), std::make_move_iterator(end));
  queue_.erase(queue_.begin(), end);
  return out;
}

capture::Bytes V2xLink::pcap() const {
  capture::Bytes out;
  capture::PcapWriter w(out);
  w.write_header();
  for (const auto& a : air_) w.write(a.capture_time, a.frame);  // failures only before 1970 / after 2106
  return out;
}

}  // namespace cpm::reference::cav
