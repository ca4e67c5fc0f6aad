# ClusterFuzzLite builder image for the CPM codec's libFuzzer targets (fuzz/).
FROM gcr.io/oss-fuzz-base/base-builder
RUN apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      cmake make patch pkg-config asn1c libpcap-dev nlohmann-json3-dev libcli11-dev libeigen3-dev zip
COPY . $SRC/cpm
WORKDIR $SRC/cpm
COPY .clusterfuzzlite/build.sh $SRC/
