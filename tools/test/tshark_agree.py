#!/usr/bin/env python3
"""Checks that Wireshark's tshark and our decoder (cpm-dump's JER) agree on every CPM of a capture.

usage: tshark_agree.py --tshark BIN --pcap FILE --jer FILE.jsonl [--min-fields N]
                      [--require IDENTIFIER ...] [--verbose]

FILE is a pcap of radio frames (Ethernet + GeoNetworking + BTP-B + CPM) or of bare UPER CPMs
(linktype USER0 = 147, handed to tshark's "its" dissector). FILE.jsonl holds one JSON object per
frame, {"frame": N, ..., "cpm": <X.697 JER of the CPM>}, in frame order.

The check runs `BIN -r FILE -T pdml` and asserts
  * as many frames as JSONL lines (paired by "frame" when every line has it, else by order);
  * no frame is malformed (_ws.malformed) or has an expert item of severity Error, and tshark
    dissected the CPM itself (not only the ITS PDU header, as tshark 4.0 does with a v2 CPM or any
    message id other than cpm(14));
  * for every ASN.1 identifier that both tshark (inside the "its" protocol tree) and the JER show,
    the occurrences in document order are equally many, and where tshark's field is numeric
    (FT_[U]INTn, FT_BOOLEAN) the values agree:
      JER number   = tshark value              (INTEGER; tshark's 'show' is the raw value, the
                                                units and names in its display are ignored)
      JER string   = tshark value's name       (ENUMERATED: the name tshark displays, "name (n)";
                                                cpm-dump --lenient's "_outsideRoot<k>" = tshark's index k)
      JER boolean  = tshark boolean            (BOOLEAN)
      JER array    = tshark value as a count   (SEQUENCE OF: tshark's field is the item count)
      JER object with one member = the name tshark displays for the CHOICE index (CHOICE)
    Occurrences where tshark's field is not numeric (SEQUENCE/NULL: FT_NONE; OCTET/BIT STRING:
    FT_BYTES; strings) only count towards the number of occurrences.
  * the items of a SEQUENCE OF are compared too, under the identifier of the SEQUENCE OF with "[]"
    appended (sensorIdList[], matrix[][] for the cells of a correlation matrix's columns): in the
    JER they are the array's elements, in tshark the fields named after their type
    (its.Identifier1B, its.CorrelationCellValue) inside an "Item N" of the SEQUENCE OF.

tshark field naming: an abbreviation is <module prefix>.<identifier>[_element]: ItsPduHeader
under "its", the v1 CPM (TR 103 562) under "cpm" in 4.0 and "cpmv1" in 4.4, the v2 CPM (TS 103
324) under "cpm" in 4.4, the common data dictionary under "its"/"itsv1", the ISO TS 19091 types
under "dsrc"; "-" in an identifier becomes "_" (dsrc.node_XY1_element is node-XY1). The identifier
used here is the field's registered name (tshark -G fields), which keeps the "-". Abbreviations with
a further dot (its.AccelerationControl.accEngaged) are named bits of a BIT STRING and are ignored,
as are PER encoding details (per.*). tshark 4.4 renamed a few v1 CPM identifiers with a "v1" suffix
(vehicleWidthv1, ...); they are mapped back (V1_SUFFIX_NAMES). tshark 4.4 dissects a v2 CPM with the
CDD of TS 102 894-2 V2.2.1, i.e. in the CDD 4.x dialect: give it a JER of the 4.x reading
(cpm-dump --cdd 2.4.1), which uses tshark's names. A JER in CDD 3.1 names (a message without
dialect-dependent bits, read by cpm-dump --cdd auto or 2.1.1) has three components under their 3.1
names with the same bits (RadialShape's stationaryHorizontalOpeningAngleStart/End, RectangularShape's
centerPoint); they are mapped back by their parent (V221_RENAMED). The one construct tshark 4.4
misreads in either dialect, a PolygonalShape's vertex count, is taken out of the messages
beforehand (wireshark_flaws.py).

Members whose name starts with "_" (cpm-dump's "_violations", "_stopped") are no ASN.1 identifiers
and are left out.

Identifiers only one side shows are listed, not compared (e.g. the JER's header/cpm/payload,
tshark's type-named fields outside a SEQUENCE OF (CpmPayload), or a DEFAULT member the JER spells
out although it was absent on the wire: that one shows as a different number of occurrences when
tshark shows it elsewhere).

Exit status: 0 agreement; 1 a mismatch, a malformed/error frame, a frame count difference, fewer
than --min-fields (default 1) numeric fields compared, or an identifier given with --require (may
be repeated) compared in no frame; 2 usage error (tshark missing, unreadable
file, bad JSONL, tshark failing on the capture).
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from collections import Counter, OrderedDict

PROG = "tshark_agree"
USER0_UAT = 'uat:user_dlts:"User 0 (DLT=147)","its","0","","0",""'
NUMERIC_TYPES = re.compile(r"^FT_U?INT(8|16|24|32|40|48|56|64)$")
SEVERITY_ERROR = 0x00800000  # PI_ERROR in epan/proto.h
# tshark 4.4's cpmv1 module renamed these TR 103 562 identifiers (clashes with the v2 module).
V1_SUFFIX_NAMES = {
    "CollectivePerceptionMessagev1": "CollectivePerceptionMessage",
    "PerceivedObjectv1": "PerceivedObject",
    "SensorInformationv1": "SensorInformation",
    "pitchAnglev1": "pitchAngle",
    "rollAnglev1": "rollAngle",
    "trailerDataContainerv1": "trailerDataContainer",
    "vehicleHeightv1": "vehicleHeight",
    "vehicleLengthv1": "vehicleLength",
    "vehicleWidthv1": "vehicleWidth",
}
# tshark 4.4 dissects a v2 CPM with TS 102 894-2 V2.2.1 (CDD 4.x), whose names for these
# components differ from CDD 3.1's (same position, same bits): (tshark's parent, tshark's
# identifier) -> the CDD 3.1 identifier. Applied only where the JER has the 3.1 identifier.
V221_RENAMED = {
    ("radial", "horizontalOpeningAngleStart"): "stationaryHorizontalOpeningAngleStart",
    ("radial", "horizontalOpeningAngleEnd"): "stationaryHorizontalOpeningAngleEnd",
    ("rectangular", "shapeReferencePoint"): "centerPoint",
}
LABEL = re.compile(r":\s(.*)\s\((-?\d+)\)$")
ASN1_IDENTIFIER = re.compile(r"^[A-Za-z][A-Za-z0-9-]*$")


class UsageError(Exception):
    pass


def run_tshark(tshark, args, env):
    try:
        p = subprocess.run([tshark] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    except OSError as e:
        raise UsageError(f"cannot run {tshark}: {e}")
    if p.returncode != 0:
        err = "; ".join(l for l in p.stderr.decode(errors="replace").splitlines()
                        if l.strip() and not l.startswith("Running as user"))
        raise UsageError(f"'{tshark} {' '.join(args)}' exited with {p.returncode}: {err}")
    return p.stdout


def field_table(tshark, env):
    """abbreviation -> (registered name, set of types), for the fields of the ITS dissector."""
    out = run_tshark(tshark, ["-G", "fields"], env).decode(errors="replace")
    table = {}
    for line in out.splitlines():
        cols = line.split("\t")
        if len(cols) < 4 or cols[0] != "F":
            continue
        name, abbrev, ftype = cols[1], cols[2], cols[3]
        entry = table.setdefault(abbrev, [name, set()])
        entry[1].add(ftype)
    return table


class Occurrence:
    __slots__ = ("kind", "value", "label", "where", "seq")

    def __init__(self, kind, value, label=None, where="", seq=0):
        self.kind, self.value, self.label, self.where, self.seq = kind, value, label, where, seq


def tshark_frames(tshark, pcap, table, env):
    """[(frame number, problems, OrderedDict identifier -> [Occurrence])] from tshark's PDML."""
    pdml = run_tshark(tshark, ["-n", "-o", USER0_UAT, "-r", pcap, "-T", "pdml"], env)
    try:
        root = ET.fromstring(pdml)
    except ET.ParseError as e:
        raise UsageError(f"cannot parse tshark's PDML output: {e}")
    frames = []
    for packet in root.iter("packet"):
        number, problems, malformed = None, [], []
        for node in packet.iter():
            name = node.get("name", "")
            if name == "frame.number":
                number = int(node.get("show"))
            elif name == "_ws.malformed" and node.tag == "proto":
                malformed.append(node.get("showname") or "Malformed Packet")
            elif name == "_ws.expert":
                sev = [c for c in node if c.get("name") == "_ws.expert.severity"]
                if sev and int(sev[0].get("show", "0")) >= SEVERITY_ERROR:
                    problems.append(node.get("showname", "expert info of severity Error"))
        if malformed:   # tshark adds the expert item "Malformed Packet" and a hidden copy
            problems = [max(malformed, key=len)] + [p for p in problems if "Malformed" not in p]
        its = [p for p in packet.findall("proto") if p.get("name") == "its"]
        occ = OrderedDict()
        if not its:
            problems.append("no ITS layer (not an ITS frame for tshark: check the link type, "
                            "GeoNetworking/BTP headers and BTP port 2009)")
            frames.append((number, problems, occ))
            continue
        body = [False]

        def walk(node, path, owner="", in_item=False):
            # owner: the nearest enclosing component identifier (a SEQUENCE OF's name); in_item:
            # node is an "Item N" of a SEQUENCE OF, whose field is named after its type
            for child in node:
                if child.tag != "field":
                    continue
                abbrev = child.get("name", "")
                if abbrev == "":            # "Item N" of a SEQUENCE OF
                    walk(child, path + "/" + (child.get("show") or "item").replace(" ", ""), owner, True)
                    continue
                prefix, _, rest = abbrev.partition(".")
                name, types = table.get(abbrev, ("", None))
                if (prefix in ("_ws", "per", "data") or "." in rest or types is None
                        or not ASN1_IDENTIFIER.match(name)):
                    # expert items, PER details, undissected bytes, named bits of a BIT STRING,
                    # other non-ASN.1 items (its.no_subdissector)
                    walk(child, path, owner, in_item)
                    continue
                if prefix in ("cpm", "cpmv1"):
                    body[0] = True
                if prefix == "cpmv1":
                    name = V1_SUFFIX_NAMES.get(name, name)
                if in_item and name[0].isupper() and owner:
                    name = owner + "[]"     # an item of the SEQUENCE OF `owner` (JER: owner[])
                show = child.get("show", "")
                where = f"{path}/{name}"
                if types == {"FT_BOOLEAN"}:
                    o = Occurrence("bool", show in ("1", "True", "true"), where=where)
                elif types and all(NUMERIC_TYPES.match(t) for t in types) and re.fullmatch(r"-?\d+", show):
                    m = LABEL.search(child.get("showname", ""))
                    label = m.group(1) if m and m.group(2) == show else None
                    o = Occurrence("int", int(show), label, where)
                else:
                    o = Occurrence("other", show, where=where)
                o.seq = sum(len(v) for v in occ.values())
                occ.setdefault(name, []).append(o)
                walk(child, where, name if name[0].islower() else owner)

        walk(its[0], "")
        if not body[0]:
            problems.append("tshark did not dissect the CPM (only the ITS PDU header; a message id "
                            "other than cpm(14), or a v2 CPM given to tshark 4.0?)")
        frames.append((number, problems, occ))
    return frames


def jer_occurrences(value):
    """OrderedDict identifier -> [JER values], document order (JSON member order)."""
    occ = OrderedDict()

    def is_bitstring(v):
        return (isinstance(v, dict) and set(v) == {"value", "length"}
                and isinstance(v["value"], str) and isinstance(v["length"], int))

    def walk(v, key):
        if isinstance(v, dict):
            if is_bitstring(v):
                return
            for k, member in v.items():
                if k.startswith("_"):   # not an ASN.1 identifier: cpm-dump's own members (_violations)
                    continue
                occ.setdefault(k, []).append(member)
                walk(member, k)
        elif isinstance(v, list):
            for item in v:              # the items of SEQUENCE OF `key` are named key[]
                if key is not None:
                    occ.setdefault(key + "[]", []).append(item)
                walk(item, None if key is None else key + "[]")

    walk(value, None)
    return occ


def describe(v):
    s = json.dumps(v)
    return s if len(s) <= 60 else s[:57] + "..."


def compare(t, j):
    """None when the tshark occurrence t agrees with the JER value j, else a message."""
    if t.kind == "other":
        return None
    if t.kind == "bool":
        if isinstance(j, bool):
            return None if j == t.value else f"tshark {t.value}, JER {describe(j)}"
        if isinstance(j, int):
            return None if j == int(t.value) else f"tshark {t.value}, JER {describe(j)}"
        return f"tshark boolean {t.value}, JER {describe(j)}"
    shown = f"{t.value}" + (f" ({t.label})" if t.label is not None else "")
    if isinstance(j, bool):
        return None if int(j) == t.value else f"tshark {shown}, JER {describe(j)}"
    if isinstance(j, int):
        return None if j == t.value else f"tshark {shown}, JER {describe(j)}"
    if isinstance(j, str) and j.startswith("_outsideRoot"):   # cpm-dump --lenient: index k beyond the root
        return None if j == f"_outsideRoot{t.value}" else f"tshark index {shown}, JER {describe(j)}"
    if isinstance(j, str):          # ENUMERATED
        if t.label is None:
            return f"tshark {shown} has no name, JER {describe(j)}"
        return None if j == t.label else f"tshark {shown}, JER {describe(j)}"
    if isinstance(j, list):         # SEQUENCE OF: tshark shows the number of items
        return None if len(j) == t.value else f"tshark {t.value} items, JER {len(j)} items"
    if isinstance(j, dict) and len(j) == 1:   # CHOICE
        alt = next(iter(j))
        if t.label is None:
            return f"tshark {shown} has no alternative name, JER alternative {alt!r}"
        return None if alt == t.label else f"tshark alternative {shown}, JER alternative {alt!r}"
    return f"tshark number {shown}, JER {describe(j)}"


def main(argv):
    ap = argparse.ArgumentParser(prog="tshark_agree.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("--tshark", required=True, help="tshark binary (or wrapper)")
    ap.add_argument("--pcap", required=True, help="capture (pcap/pcapng)")
    ap.add_argument("--jer", required=True, help="JSONL, one cpm-dump JSON object per frame")
    ap.add_argument("--min-fields", type=int, default=1, help="fail when fewer numeric fields were compared")
    ap.add_argument("--require", action="append", default=[], metavar="IDENTIFIER",
                    help="fail unless this identifier was compared at least once (repeatable)")
    ap.add_argument("--verbose", "-v", action="store_true", help="list every comparison")
    try:
        args = ap.parse_args(argv)
    except SystemExit as e:
        return 2 if e.code else 0

    try:
        tshark = shutil.which(args.tshark) or args.tshark
        if not (os.path.isfile(tshark) and os.access(tshark, os.X_OK)):
            raise UsageError(f"tshark not found or not executable: {args.tshark}")
        for f in (args.pcap, args.jer):
            if not os.path.isfile(f) or not os.access(f, os.R_OK):
                raise UsageError(f"cannot read {f}")
        records = []
        with open(args.jer, encoding="utf-8") as fh:
            for n, line in enumerate(fh, 1):
                if not line.strip():
                    continue
                try:
                    rec = json.loads(line, object_pairs_hook=OrderedDict)
                except json.JSONDecodeError as e:
                    raise UsageError(f"{args.jer}:{n}: not JSON: {e}")
                if not isinstance(rec, dict) or not isinstance(rec.get("cpm"), dict):
                    raise UsageError(f"{args.jer}:{n}: no \"cpm\" object")
                records.append((n, rec))

        env = dict(os.environ)
        with tempfile.TemporaryDirectory(prefix="tshark_agree.") as tmp:
            # tshark must not read the user's preferences (decode-as, disabled protocols, ...);
            # the setup-tshark44 wrapper brings its own configuration folder.
            env.setdefault("WIRESHARK_CONFIG_DIR", tmp)
            version = run_tshark(tshark, ["-v"], env).decode(errors="replace").splitlines()[0]
            table = field_table(tshark, env)
            frames = tshark_frames(tshark, args.pcap, table, env)
    except UsageError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2

    print(f"{PROG}: {version} ({args.tshark})")
    print(f"{PROG}: {args.pcap}: {len(frames)} frames; {args.jer}: {len(records)} lines")
    failures = []
    if len(frames) != len(records):
        failures.append(f"frame count: tshark reads {len(frames)} frames, the JSONL has {len(records)} lines")

    by_frame = all(isinstance(r.get("frame"), int) and not isinstance(r.get("frame"), bool) for _, r in records)
    if by_frame:
        jer_by_number = {r["frame"]: (n, r) for n, r in records}
        if len(jer_by_number) != len(records):
            failures.append("the JSONL has the same \"frame\" number twice")
    compared, identifiers, skipped, log = 0, Counter(), 0, []
    tshark_only, jer_only, case_mapped = {}, {}, set()
    for index, (number, problems, tocc) in enumerate(frames):
        for p in problems:
            failures.append(f"frame {number}: {p}")
        if by_frame:
            match = jer_by_number.get(number)
        else:
            match = records[index] if index < len(records) else None
        if match is None:
            if by_frame:
                failures.append(f"frame {number}: no JSONL line with \"frame\": {number}")
            continue
        line, rec = match
        jocc = jer_occurrences(rec["cpm"])
        # Same identifier, other case: tshark 4.4 shows a v1 CPM's header with the v2 names
        # (messageId, stationId; TS 102 894-2 V1.3.1 and so the JER have messageID, stationID).
        folded = {}
        for name in jocc:
            if name not in tocc:
                folded.setdefault(name.lower(), []).append(name)
        for name in [n for n in tocc if n not in jocc]:
            alias = folded.get(name.lower(), [])
            if len(alias) == 1:
                tocc[alias[0]] = tocc.pop(name)
                case_mapped.add(f"{name}->{alias[0]}")
        for (parent, name), v211 in V221_RENAMED.items():
            if name in tocc and v211 in jocc:
                moved = [o for o in tocc[name] if o.where.rsplit("/", 2)[-2] == parent]
                if moved:
                    tocc[name] = [o for o in tocc[name] if o not in moved]
                    if not tocc[name]:
                        del tocc[name]
                    tocc.setdefault(v211, []).extend(moved)
                    case_mapped.add(f"{parent}.{name}->{v211}")
        for name in tocc:
            if name not in jocc:
                tshark_only[name] = tshark_only.get(name, 0) + len(tocc[name])
        for name in jocc:
            if name not in tocc:
                jer_only[name] = jer_only.get(name, 0) + len(jocc[name])
        log.clear()
        for name, tlist in tocc.items():
            jlist = jocc.get(name)
            if jlist is None:
                continue
            if len(tlist) != len(jlist):
                # No pairing then: an occurrence is missing on one side (a DEFAULT member the JER
                # spells out although it was absent on the wire, or a real difference).
                tvals = [t.value if t.kind != "other" else "..." for t in tlist]
                jvals = [j if isinstance(j, (int, str, bool)) or j is None else "..." for j in jlist]
                failures.append(f"frame {number}: {name}: tshark shows it {len(tlist)} times "
                                f"{describe(tvals)}, the JER (line {line}) {len(jlist)} times "
                                f"{describe(jvals)}")
                continue
            for i, (t, j) in enumerate(zip(tlist, jlist)):
                if t.kind == "other":
                    skipped += 1
                    continue
                compared += 1
                identifiers[name] += 1
                msg = compare(t, j)
                if args.verbose:
                    shown = f"{t.value}" + ("" if t.label is None else f" ({t.label})")
                    log.append((t.seq, f"  frame {number} {t.where}: " + (f"ok {shown}" if msg is None else msg)))
                if msg is not None:
                    failures.append(f"frame {number}: {name} (occurrence {i + 1}, {t.where}): {msg}")
        for _, text in sorted(log):
            print(text)

    if compared < args.min_fields:
        failures.append(f"only {compared} numeric fields compared, fewer than --min-fields {args.min_fields}")
    for name in args.require:
        if not identifiers[name]:
            failures.append(f"{name}: compared in no frame (--require)")
    print(f"{PROG}: compared {compared} numeric fields ({len(identifiers)} identifiers); "
          f"{skipped} non-numeric occurrences (SEQUENCE, strings) only counted")
    if args.require:
        print(f"{PROG}: required identifiers compared: "
              + ", ".join(f"{n} x{identifiers[n]}" for n in args.require))
    if case_mapped:
        print(f"{PROG}: matched by case or CDD 3.1 name (tshark->JER): " + ", ".join(sorted(case_mapped)))
    if tshark_only:
        print(f"{PROG}: only in tshark (not compared): "
              + ", ".join(f"{k} x{v}" for k, v in sorted(tshark_only.items())))
    if jer_only:
        print(f"{PROG}: only in the JER (not compared): "
              + ", ".join(f"{k} x{v}" for k, v in sorted(jer_only.items())))
    for f in failures:
        print(f"{PROG}: FAIL {f}")
    print(f"{PROG}: {'FAIL' if failures else 'PASS'}"
          + (f" ({len(failures)} problems)" if failures else ""))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
