# Manifest of the official ETSI ASN.1 modules the codec is generated from.
# One entry per file: version;file;standard;sha256;pinned URL.
# The files are never copied into this repository: the build reads them from
# CPM_ETSI_ASN1_DIR or downloads the pinned URLs and checks the sha256.
set(_ika "https://raw.githubusercontent.com/ika-rwth-aachen/etsi_its_messages-release/32445328d421fa1aff1747d930ea854499f1dc0b/asn1/raw")
set(_vanetza "https://raw.githubusercontent.com/riebl/vanetza")
set(CPM_ETSI_MODULES
  "v1|TR103562v211-CPM.asn|ETSI TR 103 562 V2.1.1 (2019-12), CPM-PDU-Descriptions version 1|0dfb52e0e0f5533c8d21ec77e40a0fe56670da525a2346f3f87575ed6429d381|${_vanetza}/9811d58e1059ba67bd3ce594739a8b966734ead3/asn1/TR103562v211-CPM.asn"
  "v1|ITS-Container.asn|ETSI TS 102 894-2 V1.3.1 (2018-08), ITS-Container version 2|afc658e2ad6382539a7710dd2607051a5416b5ed9cb3e681a6d52328cde8d0f9|${_ika}/cam_en302637_2/cdd/ITS-Container.asn"
  "v1|CAM-PDU-Descriptions.asn|ETSI EN 302 637-2 V1.4.1 (2019-04), CAM-PDU-Descriptions version 2|78e42dbd0dc95d9f2fa7bf1b00d7484dfb8b1b89b064a2f34c60372a775f0449|${_ika}/cam_en302637_2/CAM-PDU-Descriptions.asn"
  "v1|ISO_TS_19091_CPM.asn|ISO TS 19091:2018 DSRC subset used by TR 103 562|68187c3a1a952654dc85be99ac8c49683226405688c61299dd0fc816448594c2|${_vanetza}/2182bf877b4f40d708c9fb1b8357115e3b5b4b43/asn1/ISO_TS_19091_CPM.asn"
  "v2|CPM-PDU-Descriptions.asn|ETSI TS 103 324 V2.1.1, CPM-PDU-Descriptions 1.1|90c6b015bdc99917dd36bc8e7d1ede9355374f5d3a1c12e14bb4d560340fdfa2|${_ika}/cpm_ts103324/asn/CPM-PDU-Descriptions.asn"
  "v2|CPM-OriginatingStationContainers.asn|ETSI TS 103 324 V2.1.1, CPM-OriginatingStationContainers 1.1|333146879622e54a75969ee5d18c0b839ca5426f9f42c05744fc996ba921e10d|${_ika}/cpm_ts103324/asn/CPM-OriginatingStationContainers.asn"
  "v2|CPM-SensorInformationContainer.asn|ETSI TS 103 324 V2.1.1, CPM-SensorInformationContainer 1.1|662653e5854b3d4057b98be70277d12fae2d14e8ea61808a9325b947201da462|${_ika}/cpm_ts103324/asn/CPM-SensorInformationContainer.asn"
  "v2|CPM-PerceivedObjectContainer.asn|ETSI TS 103 324 V2.1.1, CPM-PerceivedObjectContainer 1.1|71f3482ba2a43f874aaa5dce990baeb37c892f277529de83d1275f577ce2d533|${_ika}/cpm_ts103324/asn/CPM-PerceivedObjectContainer.asn"
  "v2|CPM-PerceptionRegionContainer.asn|ETSI TS 103 324 V2.1.1, CPM-PerceptionRegionContainer 1.1|e8fc77e0b10fe8cec191192f49d2049add8f3c1c3c4c63a364e6b64f77750910|${_ika}/cpm_ts103324/asn/CPM-PerceptionRegionContainer.asn"
  "v2|ETSI-ITS-CDD.asn|ETSI TS 102 894-2 V2.1.1, ETSI-ITS-CDD 3.1|13d6893406459a7b99bc322c3bae8e63f95114bad2ffc6e258b53ab35f02c5a0|${_ika}/cpm_ts103324/asn/cdd/ETSI-ITS-CDD.asn"
)
# Root PDU of each version and the asn1c patch applied before code generation.
set(CPM_ROOT_v1 CPM)
set(CPM_ROOT_v2 CollectivePerceptionMessage)
