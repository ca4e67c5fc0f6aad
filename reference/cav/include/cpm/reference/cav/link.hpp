// The V2X link from the IRSU to the CAV: what the IRSU's radio puts on the air (every frame,
// for the run's capture, whether or not the CAV receives it) and what reaches the CAV, after a
// fixed latency, unless the frame is lost (independent losses, seeded) or the link is off.
#pragma once
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "cpm/capture/types.hpp"
#include "cpm/reference/irsu/pipeline.hpp"

namespace cpm::reference::cav {

struct LinkOptions {
  bool enabled = true;  ///< false: frames still go on the air, none is received
  /// Channel access + air time + the receiver's stack; 20 ms is a loaded ITS-G5 channel's order.
  double latency_s = 0.02;
  double loss_probability = 0;  ///< per frame, independent
  std::uint64_t seed = 1;
};

/// A frame as the radio sent it.
struct AirFrame {
  double sent_s = 0;                ///< scene time
  capture::Timestamp capture_time;  ///< the capture clock (UTC) of the run's cpm.pcap
  capture::Bytes frame;             ///< LINKTYPE_ETHERNET
  bool received = false;            ///< queued for the CAV (not lost, link on)
};

/// A frame the CAV received.
struct DeliveredFrame {
  double sent_s = 0, arrival_s = 0;
  capture::Bytes frame;
};

class V2xLink {
 public:
  /// Throws std::invalid_argument for a negative or non-finite latency, or a loss probability
  /// outside [0, 1].
  explicit V2xLink(LinkOptions options = {});
  /// A frame put on the air at scene time `t_s`. Returns whether it will reach the CAV.
  bool send(capture::Bytes frame, double t_s, capture::Timestamp capture_time);
  /// A CPM of the IRSU, framed as its radio frames it (irsu::radio_frame), captured at its
  /// capture time. False also when it is too large for one frame (nothing goes on the air).
  bool send(const irsu::SentCpm& cpm, const irsu::IrsuOptions& irsu, double t_s);
  /// The frames that have arrived by `t_s` and were not delivered before, in order of arrival
  /// (of sending, for equal arrival times).
  std::vector<DeliveredFrame> deliver(double t_s);
  /// Every frame sent, in order: the run's cpm.pcap.
  const std::vector<AirFrame>& on_air() const { return air_; }
  /// on_air() as a pcap file (LINKTYPE_ETHERNET, nanosecond timestamps).
  capture::Bytes pcap() const;
  std::size_t lost() const { return lost_; }
  const LinkOptions& options() const { return options_; }

 private:
  LinkOptions options_;
  std::mt19937_64 rng_;
  std::vector<AirFrame> air_;
  std::vector<DeliveredFrame> queue_;  ///< sorted by arrival, stable
  std::size_t lost_ = 0;
};

}  // namespace cpm::reference::cav
