#!/usr/bin/env python3
"""Removes from CPM v2 JER the constructs that Wireshark 4.4 decodes differently from TS 103 324 V2.1.1.

usage: wireshark_flaws.py [IN.jsonl [OUT.jsonl]]      (default: standard input / standard output)

IN holds JSON Lines: a bare X.697 JER CPM (an object with "header") or a cpm-dump capture line
({"frame", "time", ..., "cpm": JER}; a bare v1 JER also has a top-level "cpm" member, so the two
are told apart by "header"). OUT gets the same lines, in the same order and form, with every v2
CPM (header.protocolVersion 2) edited as below; v1 lines pass through unchanged. How many edits of
each kind were made goes to standard error. Every edit keeps the message a valid value of the
TS 103 324 V2.1.1 schema and changes as little as possible; nothing else is touched, so the rest
of the message is still compared field by field (tools/test/agreement.sh, tshark_agree.py).

Why Wireshark 4.4 differs. Its CPM v2 dissector is generated (asn2wrs) from the TS 103 324 V2.1.1
CPM modules, which import the CDD by object identifier `ETSI-ITS-CDD {... major-version-3 (3)
minor-version-1 (1)}` (TS 102 894-2 V2.1.1, the modules this project builds). But Wireshark's copy
of ETSI-ITS-CDD (epan/dissectors/asn1/its/ETSI-ITS-CDD.asn) is `major-version-4 (4) minor-version-1
(1)`, i.e. TS 102 894-2 V2.2.1, and asn2wrs resolves types by name, ignoring the import's module
identifier. The container modules import the CDD types they use (PerceivedObject, Shape, ...)
without WITH SUCCESSORS, i.e. exactly major-version-3 minor-version-1, and V2.2.1 changed the
encoding of some of them (its @revision notes say so), so Wireshark's reading is not TS 103 324
V2.1.1. On top of that, asn2wrs drops a SIZE constraint applied to a referenced SEQUENCE OF type.
Our codec agrees with X.691 and the V2.1.1 modules in each case (and with asn1c and with Erlang/OTP
asn1 once its own flaws are patched, codec/test/erlang/erlang-modules.patch).

The constructs (bits shown for the example in each; "ours" = X.691 + the V2.1.1 modules):

 1. vru-pedestrian, vru-motorcyclist, vru-animal (ObjectClass.vruSubClass):
    V2.1.1: VruSubProfilePedestrian ::= ENUMERATED {unavailable(0), ordinary-pedestrian(1),
    road-worker(2), first-responder(3), max(15)}: 5 root enumerators, so X.691 clause 14 encodes
    the enumeration index (0..4) as a 3-bit constrained whole number; Motorcyclist has 6 (3 bits),
    Animal 5 (3 bits). V2.2.1 ("type changed from ENUMERATED to INTEGER in V2.2.1") makes all of
    them INTEGER {...} (0..15): 4 bits. ordinary-pedestrian, confidence 83: ours 001 1010010,
    Wireshark reads 0011 = first-responder(3), then confidence 0100100 + 1 = 37, and every later
    field one bit off (usually "Malformed Packet"). No value of these types is read right, so the
    classification entry is dropped (the classification member too when no entry is left:
    ObjectClassDescription is SIZE(1..8)).
 2. vru-bicyclist-max: VruSubProfileBicyclist is ENUMERATED with 10 root enumerators in V2.1.1
    (4-bit index; max(15) has index 9) and INTEGER (0..15) in V2.2.1, also 4 bits. Values 0..8 have
    index = value and agree; max is sent as index 9 = 1001, which Wireshark shows as 9 = roadbike
    (a value V2.2.1 added). Only that entry is dropped.
 3. lowerTriangularCorrelationMatrices (PerceivedObject): V2.1.1 has
    LowerTriangularPositiveSemidefiniteMatrixColumns ::= SEQUENCE SIZE (1..13) OF CorrelationColumn
    (no extension marker: a 4-bit count); V2.2.1 made it SIZE (1..13,...) ("extension indicator
    added in V2.2.1"), so Wireshark reads an extension bit before the count and is one bit off from
    there on. One column holding one cell 50: ours count 0000, column ext 0 + count 0000, cell
    10010110; Wireshark: ext 0, count 000|0 = 1 column, column ext 0, count 000|1 = 2 cells, ...
    No matrix is read right, so the OPTIONAL member is dropped.
 4. polygonal->circular (Shape of SensorInformation.perceptionRegionShape and
    PerceptionRegion.perceptionRegionShape): PolygonalShape.polygon is
    `SequenceOfCartesianPosition3d (SIZE(3..16,...))` with SequenceOfCartesianPosition3d ::=
    SEQUENCE (SIZE(1..16, ...)) OF CartesianPosition3d (same text in Wireshark's copy). The
    constraint applied to the referenced type makes the effective root 3..16 (whichever of the two
    extension markers counts), so X.691 clause 20 encodes the count as extension bit + 4 bits of
    n-3. asn2wrs emits dissect_per_size_constrained_type() for it, which only pushes the bounds on
    a stack that a hand-written .cnf hook must read (get_size_constraint_from_stack); the generated
    SEQUENCE OF dissector keeps its own bounds, so Wireshark reads n-1 (it shows "Min: 1, Range: 16"):
    3 vertices = 0 0000, shown as 1 vertex, and the rest of the shape is read from the wrong bits.
    No count is read right, so the shape is replaced by a CircularShape (an alternative
    whose fields have the same names and encoding on both sides): the same shapeReferencePoint and
    height when present, radius = the largest vertex distance (CartesianCoordinate 0.01 m,
    StandardLength12b 0.1 m, rounded up, at most 4095).

Not edited (same bits, only other identifiers, so tshark_agree.py maps them back): RadialShape's
stationaryHorizontalOpeningAngleStart/End (Wgs84AngleValue 0..3601) are named
horizontalOpeningAngleStart/End (CartesianAngleValue 0..3601) in V2.2.1, and RectangularShape's
centerPoint is named shapeReferencePoint; RectangularShape/EllipticalShape.orientation changed
from Wgs84AngleValue to CartesianAngleValue, both 0..3601. Also known and handled elsewhere:
Wireshark reads WrappedCpmContainers without the extension bit (cpm-craft's default form).
"""

import json
import math
import sys
from collections import Counter

PROG = "wireshark_flaws"
SUBPROFILES_READ_WITH_4_BITS = ("pedestrian", "motorcyclist", "animal")   # construct 1


class Filter:
    def __init__(self):
        self.edits = Counter()

    def shape(self, shape):
        """Construct 4: a polygonal Shape becomes a circular one (in place)."""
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

    @staticmethod
    def misread_class(entry):
        """The kind of a classification entry Wireshark reads wrong (constructs 1, 2), or None."""
        vru = entry.get("objectClass", {}).get("vruSubClass")
        if not isinstance(vru, dict) or len(vru) != 1:
            return None
        (profile, subprofile), = vru.items()
        if profile in SUBPROFILES_READ_WITH_4_BITS:
            return "vru-" + profile
        if profile == "bicyclistAndLightVruVehicle" and subprofile == "max":
            return "vru-bicyclist-max"
        return None

    def perceived_object(self, obj):
        if "lowerTriangularCorrelationMatrices" in obj:                      # construct 3
            del obj["lowerTriangularCorrelationMatrices"]
            self.edits["lowerTriangularCorrelationMatrices dropped"] += 1
        if isinstance(obj.get("classification"), list):                     # constructs 1, 2
            kept = []
            for entry in obj["classification"]:
                kind = self.misread_class(entry)
                if kind is None:
                    kept.append(entry)
                else:
                    self.edits[f"classification entry dropped ({kind})"] += 1
            if kept:
                obj["classification"] = kept
            else:
                del obj["classification"]
                self.edits["classification dropped (no entry left)"] += 1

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
            elif cid == 5 and isinstance(data, dict):        # PerceivedObjectContainer
                for obj in data.get("perceivedObjects", []):
                    self.perceived_object(obj)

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
