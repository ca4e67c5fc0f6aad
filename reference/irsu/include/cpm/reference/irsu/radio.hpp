// The IRSU's radio: a CPM as it goes on the air (and into a capture). Shared by the run's
// cpm.pcap and by the V2X link of the CAV (reference/cav), so that both see the same bytes.
#pragma once
#include "cpm/capture/types.hpp"
#include "cpm/reference/irsu/pipeline.hpp"

namespace cpm::reference::irsu {

/// The radio frame (LINKTYPE_ETHERNET) of a CPM the IRSU sends: Ethernet + GeoNetworking
/// single-hop broadcast from a roadside unit (station type 15, MID from the station id) at its
/// surveyed position + BTP-B to port 2009. Empty when the CPM is too large for one frame.
capture::Bytes radio_frame(const SentCpm& cpm, const IrsuOptions& options);

/// A Unix time (s) as a capture timestamp, rounded to the nanosecond.
capture::Timestamp capture_timestamp(double unix_s);

}  // namespace cpm::reference::irsu
