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
  # The CDD 4.x editions deployed stacks compile the same CPM modules against
  # (CDD-EDITIONS.md): the second wire dialect of CPM v2. V2.2.1 and V2.4.1 give
  # the CPM the same bits; the codec's 4.x schema is built from V2.4.1, and the
  # Erlang oracle compiles both.
  "cdd-v2.2.1|ETSI-ITS-CDD.asn|ETSI TS 102 894-2 V2.2.1, ETSI-ITS-CDD 4.1|5b256fd75281a1403d8c6293409d59096f946faefa784ff99461c98f2c7d72b6|${_ika}/cam_ts103900/cdd/ETSI-ITS-CDD.asn"
  "cdd-v2.4.1|ETSI-ITS-CDD.asn|ETSI TS 102 894-2 V2.4.1, ETSI-ITS-CDD 4.3|b114fc6803190502b28dcc27d61aa92a9d92c3dbce1258b8e33cace797201c55|${_vanetza}/9811d58e1059ba67bd3ce594739a8b966734ead3/asn1/release2/TS102894-2v241-CDD.asn"
)
# The module sets asn1c compiles: v1, v2 (TS 103 324 + CDD 3.1) and v2cdd4
# (the same TS 103 324 modules + CDD 4.x V2.4.1): "folder/file" entries of the manifest.
set(CPM_ASN1C_SETS v1 v2 v2cdd4)
set(CPM_ASN1C_FILES_v1 v1/TR103562v211-CPM.asn v1/ITS-Container.asn v1/CAM-PDU-Descriptions.asn v1/ISO_TS_19091_CPM.asn)
set(CPM_ASN1C_FILES_v2 v2/CPM-PDU-Descriptions.asn v2/CPM-OriginatingStationContainers.asn
    v2/CPM-SensorInformationContainer.asn v2/CPM-PerceivedObjectContainer.asn v2/CPM-PerceptionRegionContainer.asn
    v2/ETSI-ITS-CDD.asn)
set(CPM_ASN1C_FILES_v2cdd4 v2/CPM-PDU-Descriptions.asn v2/CPM-OriginatingStationContainers.asn
    v2/CPM-SensorInformationContainer.asn v2/CPM-PerceivedObjectContainer.asn v2/CPM-PerceptionRegionContainer.asn
    cdd-v2.4.1/ETSI-ITS-CDD.asn)
# Root PDU of each version and the asn1c patch applied before code generation.
set(CPM_ROOT_v1 CPM)
set(CPM_ROOT_v2 CollectivePerceptionMessage)
