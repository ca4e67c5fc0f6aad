#!/usr/bin/env python3
"""A stand-in for cpm-dump, to test run_cdd4_vectors.sh and jer_compare.py before
cpm-dump has --cdd. It decodes nothing: it answers from the files
make_cdd4_vectors.escript wrote next to each vector (NAME.jer.json, NAME.as-E.jer.json,
MANIFEST.tsv), the way a correct cpm-dump with --cdd and dialect detection would.

usage: fake_cpm_dump.py [--format jer|uper] [--cdd 2.1.1|2.2.1|2.4.1]
                        [--cpm-containers-length FORM] FILE

--format jer (default) prints the reading of FILE in the dialect asked for (without
--cdd: the vector's own dialect; for a vector that reads completely in both, the
CDD 3.1 reading, to exercise the "other reading" path of the test), in a layout that
differs from Erlang's only where X.697 allows (indented, members in reverse order,
lower-case hex digits), with a top-level member "cdd" naming the dialect. Exit 1
(and a message on stderr) when the vector does not decode in that dialect.
--format uper copies FILE to stdout (exit 1 likewise).
FAKE_CPM_DUMP_BREAK=value|dialect|uper makes it wrong on purpose (a changed number,
a wrong dialect member, a changed byte), to check that the test notices.
"""
import json
import os
import sys


def reverse_members(v):
    if isinstance(v, dict):
        return {k: reverse_members(v[k]) for k in reversed(list(v))}
    if isinstance(v, list):
        return [reverse_members(x) for x in v]
    if isinstance(v, str) and v and all(c in "0123456789ABCDEF" for c in v):
        return v.lower()
    return v


def break_value(v):
    """Adds 1 to the last number met in document order (depth first)."""
    done = [False]

    def walk(x):
        if isinstance(x, dict):
            for k in reversed(list(x)):
                x[k] = walk(x[k])
        elif isinstance(x, list):
            for i in reversed(range(len(x))):
                x[i] = walk(x[i])
        elif isinstance(x, int) and not isinstance(x, bool) and not done[0]:
            done[0] = True
            return x + 1
        return x

    return walk(v)


def main(argv):
    fmt, cdd, path = "jer", None, None
    it = iter(argv)
    for a in it:
        if a == "--format":
            fmt = next(it)
        elif a == "--cdd":
            cdd = next(it)
        elif a == "--cpm-containers-length":
            next(it)
        elif a.startswith("--"):
            print(f"fake_cpm_dump: unknown option {a}", file=sys.stderr)
            return 2
        else:
            path = a
    if not path or fmt not in ("jer", "uper"):
        print("usage: fake_cpm_dump.py [--format jer|uper] [--cdd E] FILE", file=sys.stderr)
        return 2
    d, base = os.path.split(path)
    name = base[:-5] if base.endswith(".uper") else base
    own = None
    with open(os.path.join(d, "MANIFEST.tsv"), encoding="utf-8") as f:
        head = f.readline().rstrip("\n").split("\t")
        for line in f:
            row = dict(zip(head, line.rstrip("\n").split("\t")))
            if row["name"] == name:
                own = row
    if own is None:
        print(f"fake_cpm_dump: {name} is not in MANIFEST.tsv", file=sys.stderr)
        return 2
    own_cdd = own["cdd"]
    other_cdd = own["other"].split("@")[1]
    readings = {("3.1" if own_cdd == "2.1.1" else "4.x"): os.path.join(d, name + ".jer.json")}
    alt = os.path.join(d, f"{name}.as-{other_cdd}.jer.json")
    if os.path.exists(alt):
        readings["3.1" if other_cdd == "2.1.1" else "4.x"] = alt
    if cdd is None:
        want = "3.1" if "3.1" in readings else "4.x"
    else:
        want = "3.1" if cdd == "2.1.1" else "4.x"
    if want not in readings:
        print(f"cpm-dump: {path}: error: does not decode in the CDD {want} dialect", file=sys.stderr)
        return 1
    brk = os.environ.get("FAKE_CPM_DUMP_BREAK", "")
    if fmt == "uper":
        with open(path, "rb") as f:
            data = bytearray(f.read())
        if brk == "uper":
            data[-1] ^= 0x01
        sys.stdout.buffer.write(bytes(data))
        return 0
    with open(readings[want], encoding="utf-8") as f:
        doc = json.load(f)
    if brk == "value":
        doc = break_value(doc)
    told = want if brk != "dialect" else ("4.x" if want == "3.1" else "3.1")
    out = {"cdd": "CDD 3.1 (TS 102 894-2 V2.1.1)" if told == "3.1" else "CDD 4.x (TS 102 894-2 V2.4.1)"}
    out.update(reverse_members(doc))
    json.dump(out, sys.stdout, indent=2)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
