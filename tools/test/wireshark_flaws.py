#!/usr/bin/env python3
"""Takes out of CPM v2 JER the one construct Wireshark 4.4 misreads: a PolygonalShape's vertex count.

usage: wireshark_flaws.py [IN.jsonl [OUT.jsonl]]      (default: standard input / standard output)

IN holds JSON Lines: a bare X.697 JER CPM (an object with "header") or a cpm-dump capture line
({"frame", "time", ..., "cpm": JER}; a bare v1 JER also has a top-level "cpm" member, so the two
are told apart by "header"). OUT gets the same lines, in the same order and form, with every v2
CPM (header.protocolVersion 2) edited as below; v1 lines pass through unchanged. How many edits
were made goes to standard error. The edit keeps the message a valid value of both CDD dialects
and nothing else is touched, so the rest of the message is still compared field by field
(tools/test/agreement.sh, tshark_agree.py). The JER may use the member names of either dialect.

Which dialect Wireshark reads. Wireshark 4.4 and 4.6 compile the TS 103 324 V2.1.1 CPM modules
against their own copy of ETSI-ITS-CDD, which is TS 102 894-2 V2.2.1 (CDD 4.1), not the V2.1.1
(CDD 3.1) the modules import; so they read CPM v2 in the CDD 4.x dialect, as vanetza and Artery
send it (../shared/etsi-asn1/CDD-EDITIONS.md). The differences an earlier version of this script
took out (the VRU sub-profiles of pedestrians, motorcyclists and animals read with 4 bits instead
of 3, the bicyclist code 9 read as roadbike instead of max, the extension bit before the count of
a correlation matrix's columns) are exactly the five wire differences between CDD 3.1 and 4.x: the
3.1 dialect read as 4.x, not faults of Wireshark. asn1c and Erlang/OTP agreed with the 3.1
reading only because they were compiled from the 3.1 modules. agreement.sh now sends tshark 4.4
its messages in the 4.x dialect, and tshark agrees on all of those fields.

The one real flaw (asn2wrs, present in the 4.x dialect as in 3.1: the text is the same in CDD
V2.1.1, V2.2.1 and V2.4.1). PolygonalShape.polygon (the Shape of
SensorInformation.perceptionRegionShape and of PerceptionRegion.perceptionRegionShape) is
    polygon  SequenceOfCartesianPosition3d (SIZE(3..16,...))
    SequenceOfCartesianPosition3d ::= SEQUENCE (SIZE(1..16, ...)) OF CartesianPosition3d
The constraint applied to the referenced type makes the effective root SIZE(3..16) (whichever of
the two extension markers counts), so X.691 clause 20 encodes a count n of 3..16 as the
extension bit 0 and n-3 in 4 bits; so does asn1c (its code generated from the 4.x modules has
{ APC_CONSTRAINED | APC_EXTENSIBLE, 4, 4, 3, 16 } for polygon). Wireshark 4.4 reads the 4 bits
with the bounds of SequenceOfCartesianPosition3d: its PER tree (-o
per.display_internal_per_fields:TRUE) shows "Min: 1, Range: 16, Bitfield length: 4" and n-3+1,
i.e. n-2 vertices, although its field table names the type SequenceOfCartesianPosition3d_SIZE_3_16_
(asn2wrs saw the constraint, the generated SEQUENCE OF dissector does not use it). Measured with
tshark 4.4.19 on a PerceptionRegion whose polygon has n = 3..16 vertices (CDD 4.x encoding):

    n    bits after the two presence bits (ext, count)    tshark shows
    3    0 0000                                            1 item
    4    0 0001                                            2 items
    ...
    16   0 1101                                            14 items

In that example tshark then reads the first vertex right (zCoordinate absent 0, x 1000000001100100
= 100, y 0111111111001110 = -50) and takes the first bit of the second vertex as shadowingApplies:
whatever follows the vertices it counts (the rest of the shape, the region's or sensor's later
fields) is read from the wrong bits. The container's open-type length keeps the damage inside that
container. Without this edit, agreement.sh's 63 v2 CPMs (4.x) disagree with tshark in exactly the
40 that hold a polygon, 36 of them "Malformed Packet"; the others agree. agreement.sh also checks
the n-2 reading above, so it notices when a Wireshark reads the count right. No count of 3..16
is read right (counts beyond 16, in the extension, are encoded alike by both readings), so the
shape is replaced by a CircularShape, whose fields have the same names and encoding on both sides:
the same shapeReferencePoint and height when present, radius = the largest vertex distance
(CartesianCoordinate 0.01 m, StandardLength12b 0.1 m, rounded up, at most 4095).

Not edited: the names CDD 4.x gave to components with the same bits (RadialShape's
horizontalOpeningAngleStart/End, RectangularShape's shapeReferencePoint): cpm-dump --cdd 2.4.1
prints them as tshark 4.4 does, and tshark_agree.py maps them back for a JER in 3.1 names.
Wireshark reads WrappedCpmContainers without the extension bit (cpm-craft's default form).
"""

import json
import math
import sys
from collections import Counter

PROG = "wireshark_flaws"


class Filter:
    def __init__(self):
        self.edits = Counter()

    def shape(self, shape):
        """A polygonal Shape becomes a circular one (in place)."""
        if not isinstance(shape, dict) or "polygonal" not in shape:
            return
        polygonal = shape["polygonal"]
        far = max((math.hypot(p["xCoordinate"], p["yCoordinate"]) for p in polygonal["polygon"]),
                  default=0.0)
        circular = {}
        if "shapeReferencePoint" in polygonal:
            circular["shapeReferencePoint"] = polygonal["shapeReferencePoint"]
        circular["radius"] = min(4095, math.ceil(far / 10))
        if "height" in polygonal:
            circular["height"] = polygonal["height"]
        shape.clear()
        shape["circular"] = circular
        self.edits["polygonal->circular"] += 1

    def cpm_v2(self, cpm):
        for container in cpm["payload"]["cpmContainers"]:
            cid, data = container.get("containerId"), container.get("containerData")
            if cid == 3 and isinstance(data, list):          # SensorInformationContainer
                for sensor in data:
                    if "perceptionRegionShape" in sensor:
                        self.shape(sensor["perceptionRegionShape"])
            elif cid == 4 and isinstance(data, list):        # PerceptionRegionContainer
                for region in data:
                    self.shape(region.get("perceptionRegionShape"))

    def line(self, text):
        record = json.loads(text)
        cpm = record if "header" in record else record.get("cpm")
        if not isinstance(cpm, dict) or not isinstance(cpm.get("header"), dict):
            raise ValueError('neither a JER CPM (with "header") nor a line with a "cpm" object')
        if cpm["header"].get("protocolVersion") != 2:
            return text if text.endswith("\n") else text + "\n"          # v1: unchanged
        self.cpm_v2(cpm)
        return json.dumps(record, separators=(",", ":")) + "\n"


def main(argv):
    if any(a in ("-h", "--help") for a in argv):
        print(__doc__)
        return 0
    if len(argv) > 2 or any(a.startswith("-") and a != "-" for a in argv):
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    try:
        src = open(argv[0], encoding="utf-8") if argv and argv[0] != "-" else sys.stdin
    except OSError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    flt, out, lines = Filter(), [], 0
    with src:
        for n, text in enumerate(src, 1):
            if not text.strip():
                continue
            try:
                out.append(flt.line(text))
            except (ValueError, KeyError, TypeError) as e:
                print(f"{PROG}: error: {getattr(src, 'name', '-')}:{n}: {e}", file=sys.stderr)
                return 2
            lines += 1
    try:
        dst = open(argv[1], "w", encoding="utf-8") if len(argv) > 1 and argv[1] != "-" else sys.stdout
        with dst:
            dst.writelines(out)
    except OSError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    total = sum(flt.edits.values())
    print(f"{PROG}: {lines} lines, {total} edits" + (":" if total else ""), file=sys.stderr)
    for kind, count in sorted(flt.edits.items()):
        print(f"{PROG}:   {kind}: {count}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
