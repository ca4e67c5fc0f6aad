#!/usr/bin/env python3
"""Structural comparison of a decoder's JER (X.697) output with the JER Erlang wrote.

usage: jer_compare.py [--expect-cdd 2.1.1|2.2.1|2.4.1] [--require-dialect-member]
                      [--label NAME] EXPECTED.json ACTUAL.json [ALTERNATIVE.json ...]

ACTUAL must equal EXPECTED (or, when given, one of the ALTERNATIVE readings) after
the normalisations below and nothing else; the first difference is printed with its
path (payload.cpmContainers[0].containerData...). Output: "ok LABEL: matches FILE" or
"mismatch LABEL: ..."; exit status 0 on a match, 1 on a mismatch, 2 on usage or
unreadable JSON.

Normalisations, each one a freedom X.697 (or JSON itself) leaves to the encoder:
 1. Text layout: both files are parsed as JSON, so white space between tokens and
    the spelling of string escapes (e.g. "\\u0041" vs "A") do not matter (RFC 8259,
    on which X.697 builds).
 2. Member order: JSON objects are compared as unordered sets of members (RFC 8259
    calls an object an unordered collection; X.697 gives the order of the members
    of a SEQUENCE's object no meaning). Duplicate member names are a mismatch.
 3. Hexadecimal digits: a string that is all upper-case hex digits in EXPECTED
    (Erlang writes OCTET STRING, BIT STRING and open-type hex in upper case; an
    ENUMERATED identifier always starts with a lower-case letter, so it is never
    such a string) is compared case-insensitively: X.697 accepts either case.
 4. BIT STRING as {"value": HEX, "length": N} (a BIT STRING without a fixed size):
    the bits after the first N in the last hex digits are not part of the value
    and are ignored (reported as a note when they are not 0).
 5. The wrapper of the top level: members other than "header" and "payload" at the
    top level are not part of the CPM (cpm-dump adds one naming the CDD dialect);
    they are removed and reported, and {"cpm": {...}} (cpm-dump's form for capture
    frames) is unwrapped. With --expect-cdd, a removed member whose value names a
    CDD edition (2.1.1 / 3.1 for the 3.1 dialect; 2.2.1, 2.4.1, 4.1, 4.3, 4.x, 4 for
    4.x) must name the dialect of the expected reading; with
    --require-dialect-member such a member must exist.
Not normalised: numbers (1, 1.0 and 1e0 differ: X.697 writes an INTEGER as a JSON
number without fraction or exponent; true/false are not numbers), member names,
ENUMERATED identifiers, absent vs present members, array lengths and order.
"""
import json
import re
import sys

HEX = re.compile(r"^[0-9A-F]+$")


def dialect_of(text):
    s = str(text).lower()
    if re.search(r"(^|[^0-9.])(2\.1\.1|3\.1)([^0-9]|$)", s) or "cdd3" in s or "cdd 3" in s:
        return "3.1"
    if re.search(r"(^|[^0-9.])(2\.2\.1|2\.3\.1|2\.4\.1|4\.[0-9x]|4)([^0-9]|$)", s) or "cdd4" in s:
        return "4.x"
    return None


def edition_dialect(e):
    return "3.1" if e in ("2.1.1", "3.1") else "4.x"


def unwrap(doc):
    """(cpm, {removed top-level members})"""
    if not isinstance(doc, dict):
        return doc, {}
    if "header" not in doc and isinstance(doc.get("cpm"), dict):
        extra = {k: v for k, v in doc.items() if k != "cpm"}
        inner, more = unwrap(doc["cpm"])
        extra.update(more)
        return inner, extra
    extra = {k: v for k, v in doc.items() if k not in ("header", "payload")}
    return {k: v for k, v in doc.items() if k in ("header", "payload")}, extra


def mask_bits(hexstr, length):
    try:
        raw = bytes.fromhex(hexstr)
    except ValueError:
        return None, False
    nbytes = (length + 7) // 8
    if length < 0 or len(raw) != nbytes:
        return None, False
    if length % 8 == 0 or nbytes == 0:
        return raw, False
    keep = (0xFF << (8 - length % 8)) & 0xFF
    nonzero = bool(raw[-1] & ~keep & 0xFF)
    return raw[:-1] + bytes([raw[-1] & keep]), nonzero


class Diff(Exception):
    pass


def compare(e, a, path, notes):
    where = path or "(top level)"
    if isinstance(e, bool) or isinstance(a, bool):
        if not (isinstance(e, bool) and isinstance(a, bool) and e == a):
            raise Diff(f"{where}: expected {json.dumps(e)}, got {json.dumps(a)}")
        return
    if isinstance(e, dict):
        if not isinstance(a, dict):
            raise Diff(f"{where}: expected an object, got {json.dumps(a)[:80]}")
        if set(e) == {"value", "length"} and set(a) == {"value", "length"} and \
                isinstance(e["length"], int) and isinstance(e["value"], str) and isinstance(a["value"], str):
            compare(e["length"], a["length"], path + ".length", notes)
            me, _ = mask_bits(e["value"], e["length"])
            ma, nz = mask_bits(a["value"], a["length"])
            if me is None or ma is None or me != ma:
                raise Diff(f"{where}: BIT STRING expected {json.dumps(e)}, got {json.dumps(a)}")
            if nz:
                notes.append(f"{where}: non-zero bits after the length in {a['value']}")
            return
        missing = [k for k in e if k not in a]
        extra = [k for k in a if k not in e]
        if missing:
            raise Diff(f"{where}: member {missing[0]!r} missing (got members {sorted(a)})")
        if extra:
            raise Diff(f"{where}: unexpected member {extra[0]!r}")
        for k in e:
            compare(e[k], a[k], f"{path}.{k}" if path else k, notes)
        return
    if isinstance(e, list):
        if not isinstance(a, list):
            raise Diff(f"{where}: expected an array, got {json.dumps(a)[:80]}")
        if len(e) != len(a):
            raise Diff(f"{where}: expected {len(e)} elements, got {len(a)}")
        for i, (x, y) in enumerate(zip(e, a)):
            compare(x, y, f"{path}[{i}]", notes)
        return
    if isinstance(e, str):
        if not isinstance(a, str):
            raise Diff(f"{where}: expected {json.dumps(e)}, got {json.dumps(a)}")
        if e == a or (HEX.match(e) and e == a.upper()):
            return
        raise Diff(f"{where}: expected {json.dumps(e)}, got {json.dumps(a)}")
    # numbers and null: same JSON type and value
    if type(e) is not type(a) or e != a:
        raise Diff(f"{where}: expected {json.dumps(e)}, got {json.dumps(a)}")


def no_duplicates(pairs):
    d = {}
    for k, v in pairs:
        if k in d:
            raise ValueError(f"duplicate member {k!r}")
        d[k] = v
    return d


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f, object_pairs_hook=no_duplicates)


def main(argv):
    expect_cdd = None
    require = False
    label = None
    files = []
    it = iter(argv)
    for arg in it:
        if arg == "--expect-cdd":
            expect_cdd = next(it, None)
        elif arg == "--require-dialect-member":
            require = True
        elif arg == "--label":
            label = next(it, None)
        elif arg.startswith("--"):
            print(f"jer_compare.py: unknown option {arg}", file=sys.stderr)
            return 2
        else:
            files.append(arg)
    if len(files) < 2:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    label = label or files[1]
    try:
        actual_doc = load(files[1])
        readings = [(files[0], load(files[0]))] + [(f, load(f)) for f in files[2:]]
    except (OSError, ValueError) as e:
        print(f"mismatch {label}: cannot read JSON: {e}")
        return 2
    actual, extra = unwrap(actual_doc)
    told = {k: dialect_of(v) for k, v in extra.items() if dialect_of(v)}
    problems = []
    matches = []  # (file, dialect of that reading or None, notes)
    for i, (name, doc) in enumerate(readings):
        expected, _ = unwrap(doc)
        notes = []
        try:
            compare(expected, actual, "", notes)
        except Diff as d:
            problems.append(f"{name}: {d}")
            continue
        # Which dialect is this reading? EXPECTED has --expect-cdd; an alternative
        # NAME.as-E.jer.json has E in its name.
        if i == 0:
            want = edition_dialect(expect_cdd) if expect_cdd else None
        else:
            m = re.search(r"\.as-([0-9.]+)\.jer\.json$", name)
            want = edition_dialect(m.group(1)) if m else None
        matches.append((name, want, notes))
    said = ", ".join(f"{k}={json.dumps(v)}" for k, v in extra.items()) or "none"
    if matches:
        if require and not told:
            print(f"mismatch {label}: no top-level member names the CDD dialect (extra members: {said})")
            return 1
        # Readings can be equal (a message without the types that differ): the
        # dialect member may then name either.
        agree = [m for m in matches if not told or m[1] is None or all(d == m[1] for d in told.values())]
        if not agree:
            print(f"mismatch {label}: the values are the CDD {matches[0][1]} reading ({matches[0][0]}), "
                  f"but the top-level member(s) say {said}")
            return 1
        name, _, notes = agree[0]
        note = f"; notes: {'; '.join(notes)}" if notes else ""
        print(f"ok {label}: matches {name} (top-level extra members: {said}){note}")
        return 0
    print(f"mismatch {label}: " + " | ".join(problems))
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
