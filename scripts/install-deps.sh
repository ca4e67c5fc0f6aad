#!/usr/bin/env bash
# Installs the Debian 12 packages the build and the tests need (idempotent:
# does nothing when they are all present). Run as root.
set -euo pipefail
packages=(
  cmake make g++ patch pkg-config  # toolchain; patch applies asn1/patches at configure time
  asn1c                            # compiles the ETSI modules (schema front end + test oracle)
  libgtest-dev librapidcheck-dev   # unit and property tests
  libcli11-dev                     # command-line parsing of the tools
  nlohmann-json3-dev               # JSON (JER, physical input; next issues)
  libbenchmark-dev valgrind        # benchmarks: Google Benchmark, callgrind instruction counts
  erlang-base erlang-asn1          # independent UPER implementation for cross-checks
  libpcap-dev                      # reading pcap/pcapng captures (cpm-dump)
  libeigen3-dev                    # eigen-decomposition of covariances (confidence ellipses)
  libnanoflann-dev                 # KD-tree radius search: the reference IRSU's lidar clustering
  libpugixml-dev                   # XML: the Lanelet2 maps (OSM format) of the reference CAV
  libompl-dev                      # Reeds-Shepp curves: the reference CAV's hybrid A* planner
  tshark                           # Wireshark's dissector: agreement tests (CPM v1 in Debian 12's 4.0)
  python3 xz-utils ca-certificates # test scripts; unpacking Debian 13's tshark 4.4 for the v2 agreement test
  clang-14 libclang-rt-14-dev      # libFuzzer and the sanitizer runtimes (fuzz/)
  clang-format-14                  # the ctest test 'format': the tree follows .clang-format
  libgeographiclib-dev             # WGS84 -> local metric frame of the reference pipeline
  gnuplot-nox                      # the figures of the reference studies
)
missing=()
for p in "${packages[@]}"; do
  [[ $(dpkg-query -W -f='${Status}' "$p" 2>/dev/null) == "install ok installed" ]] || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages: ${missing[*]}; run as root (sudo $0)" >&2
  exit 2
fi
echo "install-deps: installing ${missing[*]}"
apt-get update -qq
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
