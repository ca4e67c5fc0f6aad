#!/usr/bin/env bash
# (Re)creates the seed corpora of the libFuzzer targets fuzz_<name> (fuzz/corpus/<name>/) and the
# dictionary fuzz/dict/jer.dict.
#
# Usage: fuzz/make_corpus.sh BUILD_DIR
#
# BUILD_DIR is a configured and built tree with tools/cpm-dump/cpm-dump, tools/cpm-craft/cpm-craft,
# tools/bench/cpm-bench-capture and codec/test/cpm-random-corpus. Inputs: the interop vectors of
# ../shared/interop (beside the checkout) and examples/*.uper. The output is deterministic: every run writes the same files, so the
# corpora can be committed and a re-run shows up as a diff only when an input or a tool changed.
#
# Every target folder listed in TARGETS is removed and written anew; other files under
# fuzz/corpus/ are left alone.
set -euo pipefail

if [[ $# -ne 1 ]]; then
  echo "usage: $0 BUILD_DIR" >&2
  exit 2
fi

BUILD=$(cd "$1" && pwd)
FUZZ=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
REPO=$(dirname "$FUZZ")
INTEROP="$REPO/../shared/interop"
CORPUS="$FUZZ/corpus"
DICT="$FUZZ/dict"

DUMP="$BUILD/tools/cpm-dump/cpm-dump"
CRAFT="$BUILD/tools/cpm-craft/cpm-craft"
BENCH="$BUILD/tools/bench/cpm-bench-capture"
RANDOM_CORPUS="$BUILD/codec/test/cpm-random-corpus"
SIGN="$REPO/tools/test/sign_frames.py"

# The corpus folders: fuzz/corpus/<name> for the target fuzz_<name> (fuzz/CMakeLists.txt replays
# them; .clusterfuzzlite/build.sh zips them as fuzz_<name>_seed_corpus.zip).
TARGETS=(decode_v1 decode_v2 decode jer physical capture roundtrip differential)
MAX_LEN=2048   # the fuzzers run with -max_len=2048: seeds are picked to fit where there is a choice

for tool in "$DUMP" "$CRAFT" "$BENCH" "$RANDOM_CORPUS"; do
  [[ -x "$tool" ]] || { echo "make_corpus: $tool is missing (build the project in $BUILD first)" >&2; exit 2; }
done
[[ -f "$SIGN" ]] || { echo "make_corpus: $SIGN is missing" >&2; exit 2; }
ls "$INTEROP"/*.uper >/dev/null 2>&1 || { echo "make_corpus: no interop vectors in $INTEROP" >&2; exit 2; }
ls "$REPO"/examples/*.uper >/dev/null 2>&1 || { echo "make_corpus: no examples/*.uper" >&2; exit 2; }
command -v python3 >/dev/null || { echo "make_corpus: python3 is needed" >&2; exit 2; }

export LC_ALL=C   # stable glob and sort order
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

# run CMD...: runs a tool; its stderr (warnings such as "messageID 255 is not cpm(14)", expected
# for the vanetza vectors) is shown only when it fails.
run() {
  if ! "$@" 2>"$TMP/stderr"; then
    echo "make_corpus: failed: $*" >&2
    cat "$TMP/stderr" >&2
    exit 1
  fi
}

for t in "${TARGETS[@]}"; do
  rm -rf "${CORPUS:?}/$t"
  mkdir -p "$CORPUS/$t"
done
mkdir -p "$DICT"

# ---------------------------------------------------------------------------------------------
# Stage 1: tool outputs into $TMP.
# ---------------------------------------------------------------------------------------------
mkdir -p "$TMP/bare" "$TMP/jer" "$TMP/extbit"

# Bare UPER inputs, named interop-<file> / example-<file>.
for f in "$INTEROP"/*.uper; do cp "$f" "$TMP/bare/interop-$(basename "$f")"; done
for f in "$REPO"/examples/*.uper; do cp "$f" "$TMP/bare/example-$(basename "$f")"; done

# Random valid CPMs: 20 per version (lists of at most 3 elements); the first 5 that fit MAX_LEN
# are the bare seeds, the first 3 whose JER fits are the JER seeds. Plus, with unknown extension
# additions, the first message per version whose JER carries "_unknownExtensions" and fits.
for v in 1 2; do
  run "$RANDOM_CORPUS" --version "$v" --count 20 --seed "100$v" --out "$TMP/rand-v$v" \
    --cpm-message-id --max-list 3 >/dev/null
  run "$RANDOM_CORPUS" --version "$v" --count 40 --seed "200$v" --out "$TMP/randext-v$v" \
    --cpm-message-id --max-list 2 --unknown-extensions >/dev/null
  nbare=0; njer=0
  for f in "$TMP/rand-v$v"/*.uper; do
    name="random-v$v-s100$v-$(basename "$f")"
    if (( nbare < 5 )) && (( $(stat -c %s "$f") <= MAX_LEN )); then
      cp "$f" "$TMP/bare/$name"; nbare=$((nbare + 1))
    fi
    if (( njer < 3 )); then
      run "$DUMP" --format jer "$f" >"$TMP/one.json"
      if (( $(stat -c %s "$TMP/one.json") <= MAX_LEN )); then
        cp "$TMP/one.json" "$TMP/jer/${name%.uper}.json"; njer=$((njer + 1))
      fi
    fi
  done
  for f in "$TMP/randext-v$v"/*.uper; do
    run "$DUMP" --format jer "$f" >"$TMP/one.json"
    if (( $(stat -c %s "$TMP/one.json") <= MAX_LEN )) && grep -q '"_unknownExtensions"' "$TMP/one.json"; then
      name="unknown-extensions-v$v-s200$v-$(basename "$f")"
      cp "$f" "$TMP/bare/$name"
      cp "$TMP/one.json" "$TMP/jer/${name%.uper}.json"
      break
    fi
  done
done

# For the JER dictionary: the JER of every random message made above (not only the seeds).
run "$DUMP" --format jer "$TMP"/rand-v*/*.uper "$TMP"/randext-v*/*.uper >"$TMP/jer-all.jsonl"

# JER of the interop vectors and examples.
for f in "$TMP"/bare/interop-*.uper "$TMP"/bare/example-*.uper; do
  b=$(basename "$f" .uper)
  run "$DUMP" --format jer "$f" >"$TMP/jer/$b.json"
done

# v2 vectors and examples re-encoded with the extension bit in the cpmContainers length.
for f in "$TMP"/bare/interop-*.uper "$TMP"/bare/example-*.uper; do
  [[ $(head -c1 "$f" | od -An -tu1 | tr -d ' ') == 2 ]] || continue
  run "$DUMP" --format uper --cpm-containers-length with-extension-bit "$f" \
    >"$TMP/extbit/extbit-$(basename "$f")"
done

# Captures: 3 interop vectors as Ethernet/GN/BTP frames, signed, and a bench capture.
: >"$TMP/three.jsonl"
for v in tshark-checked-v1-empty tshark-checked-v2-vehicle vanetza_cpm_v1_one_object; do
  run "$DUMP" --format jer "$INTEROP/$v.uper" >>"$TMP/three.jsonl"
done
run "$CRAFT" --from jer "$TMP/three.jsonl" --format pcap --output "$TMP/interop-3frames.pcap"
run python3 "$SIGN" "$TMP/interop-3frames.pcap" "$TMP/interop-3frames-signed.pcap"
run "$BENCH" 2 2 2 "$TMP/bench-v2-2objects-2frames.pcap"
for p in "$TMP"/*.pcap; do run "$DUMP" --format jer "$p" >/dev/null; done   # all decode

# ---------------------------------------------------------------------------------------------
# Stage 2: seeds and variants (python3: byte and JSON edits).
# ---------------------------------------------------------------------------------------------
python3 - "$TMP" "$CORPUS" "$REPO/docs/physical-input.md" <<'PY'
import json, os, random, re, shutil, struct, sys

tmp, corpus, physdoc = sys.argv[1:4]

def out(target, name, data):
    """Writes seed `name` of target `target` (fuzz_<t>) into fuzz/corpus/<t>/."""
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(corpus, target[len("fuzz_"):], name), "wb") as f:
        f.write(data)

def read(path):
    with open(path, "rb") as f:
        return f.read()

def compact(obj):
    return json.dumps(obj, separators=(",", ":"), ensure_ascii=False)

bare = {n: read(os.path.join(tmp, "bare", n)) for n in sorted(os.listdir(os.path.join(tmp, "bare")))}
extbit = {n: read(os.path.join(tmp, "extbit", n)) for n in sorted(os.listdir(os.path.join(tmp, "extbit")))}

# --- bare UPER: fuzz_decode_v1, fuzz_decode_v2, fuzz_decode -------------------------------------
def variants(name, data):
    """Damaged copies of one valid message."""
    stem = name
    v = {}
    v["trunc-half-" + stem] = data[: len(data) // 2]
    v["trunc-minus1-" + stem] = data[:-1]
    n = len(data) * 8
    for bit in (52, n // 2 + 3, n - 13):          # body start, middle, last bits (MSB first)
        d = bytearray(data)
        d[bit // 8] ^= 0x80 >> (bit % 8)
        v["flip-%d-%s" % (bit, stem)] = bytes(d)
    v["trailing-octet-" + stem] = data + b"\x00"
    return v

base = {1: "interop-erlang-checked-v1-2objects.uper", 2: "interop-erlang-checked-v2-3containers.uper"}
for version, target in ((1, "fuzz_decode_v1"), (2, "fuzz_decode_v2")):
    for n, d in bare.items():
        if d[0] == version:
            out(target, n, d)
            out("fuzz_decode", n, d)
    for n, d in variants(base[version], bare[base[version]]).items():
        out(target, n, d)
        out("fuzz_decode", n, d)
for n, d in extbit.items():
    out("fuzz_decode_v2", n, d)
    out("fuzz_decode", n, d)
d = bytearray(bare[base[2]]); d[0] = 3
out("fuzz_decode", "protocol-version-3-" + base[2], bytes(d))   # only fuzz_decode keeps byte 0

# --- fuzz_jer ---------------------------------------------------------------------------------
jerdir = os.path.join(tmp, "jer")
jer = {n: read(os.path.join(jerdir, n)).decode().strip() for n in sorted(os.listdir(jerdir))}
for n, t in jer.items():
    out("fuzz_jer", n, t)

v1 = json.loads(jer["interop-erlang-checked-v1-2objects.json"])
v2 = json.loads(jer["interop-erlang-checked-v2-3containers.json"])
small2 = json.loads(jer["interop-tshark-checked-v2-vehicle.json"])

def edit(obj, fn):
    o = json.loads(json.dumps(obj))
    fn(o)
    return compact(o)

def setp(path, value):
    def fn(o):
        for k in path[:-1]:
            o = o[k]
        o[path[-1]] = value
    return fn

jv = {}
jv["range-stationID-minus1-v1.json"] = edit(v1, setp(["header", "stationID"], -1))
jv["range-stationId-minus1-v2.json"] = edit(v2, setp(["header", "stationId"], -1))
jv["range-stationId-2pow32-v2.json"] = edit(v2, setp(["header", "stationId"], 4294967296))
jv["range-latitude-huge-v1.json"] = edit(
    v1, setp(["cpm", "cpmParameters", "managementContainer", "referencePosition", "latitude"],
             123456789012345678901234567890))
jv["range-containerId-256-v2.json"] = edit(v2, setp(["payload", "cpmContainers", 0, "containerId"], 256))
jv["wrongtype-protocolVersion-string-v2.json"] = edit(v2, setp(["header", "protocolVersion"], "2"))
jv["wrongtype-stationID-float-v1.json"] = edit(v1, setp(["header", "stationID"], 1.5))
jv["wrongtype-cpmContainers-object-v2.json"] = edit(v2, setp(["payload", "cpmContainers"], {}))
jv["wrongtype-altitudeConfidence-number-v2.json"] = edit(
    v2, setp(["payload", "managementContainer", "referencePosition", "altitude", "altitudeConfidence"], 3))
jv["unknown-enumerator-altitudeConfidence-v2.json"] = edit(
    v2, setp(["payload", "managementContainer", "referencePosition", "altitude", "altitudeConfidence"],
             "alt-bogus"))
jv["unknown-member-header-v1.json"] = edit(v1, setp(["header", "bogus"], 1))
jv["unknown-member-container-v2.json"] = edit(v2, setp(["payload", "cpmContainers", 0, "containerData", "bogus"], True))
def drop(path):
    def fn(o):
        for k in path[:-1]:
            o = o[k]
        del o[path[-1]]
    return fn
jv["missing-member-stationId-v2.json"] = edit(v2, drop(["header", "stationId"]))
jv["version-mismatch-v2-body-protocolVersion-1.json"] = edit(v2, setp(["header", "protocolVersion"], 1))
t = jer["interop-erlang-checked-v2-3containers.json"]
jv["truncated-half-v2.json"] = t[: len(t) // 2]
jv["truncated-minus1-v2.json"] = t[:-1]
def add_container(cid, data):
    return lambda o: o["payload"]["cpmContainers"].append({"containerId": cid, "containerData": data})
jv["opaque-containerId-9-v2.json"] = edit(small2, add_container(9, {"_opaque": "00"}))
jv["opaque-containerId-1-known-v2.json"] = edit(small2, add_container(1, {"_opaque": "00"}))
jv["opaque-containerId-9-odd-hex-v2.json"] = edit(small2, add_container(9, {"_opaque": "0G1"}))
jv["empty-object.json"] = "{}"
jv["empty-array.json"] = "[]"
jv["null.json"] = "null"
for n, t in jv.items():
    out("fuzz_jer", n, t)

# --- fuzz_physical ----------------------------------------------------------------------------
# The target fills cpm::physical's typed model from FuzzedDataProvider: its seeds are bytes, as
# fuzz_roundtrip's (all-zero bytes pick the first choice everywhere: a v2 model with in-range values).
rng = random.Random(20261218)
out("fuzz_physical", "zeros-0256.bin", bytes(256))
out("fuzz_physical", "ones-0256.bin", b"\xff" * 256)
for i, size in enumerate((24, 64, 128, 256, 512, 1024, 2048)):
    out("fuzz_physical", "random-%d-%04d.bin" % (i, size), bytes(rng.getrandbits(8) for _ in range(size)))

# --- fuzz_capture -----------------------------------------------------------------------------
def records(pcap):
    le = pcap[:4] in (b"\xd4\xc3\xb2\xa1", b"\x4d\x3c\xb2\xa1")
    e = "<" if le else ">"
    linktype = struct.unpack(e + "I", pcap[20:24])[0]
    pos, recs = 24, []
    while pos < len(pcap):
        sec, frac, incl, _ = struct.unpack(e + "IIII", pcap[pos:pos + 16])
        recs.append((sec, frac, pcap[pos + 16:pos + 16 + incl]))
        pos += 16 + incl
    return linktype, recs

def pcap_file(linktype, recs, big_endian=False, nanosecond=True):
    e = ">" if big_endian else "<"
    magic = 0xA1B23C4D if nanosecond else 0xA1B2C3D4
    o = struct.pack(e + "IHHiIII", magic, 2, 4, 0, 0, 0x40000, linktype)
    for sec, frac, fr in recs:
        o += struct.pack(e + "IIII", sec, frac, len(fr), len(fr)) + fr
    return o

def pcapng_file(linktype, recs):
    def block(btype, body):
        body += b"\0" * ((-len(body)) % 4)
        return struct.pack("<II", btype, 12 + len(body)) + body + struct.pack("<I", 12 + len(body))
    shb = block(0x0A0D0D0A, struct.pack("<IHHq", 0x1A2B3C4D, 1, 0, -1))
    idb = block(1, struct.pack("<HHI", linktype, 0, 0x40000)
                + struct.pack("<HHB3x", 9, 1, 9) + struct.pack("<HH", 0, 0))   # if_tsresol 10^-9
    epbs = b""
    for sec, frac, fr in recs:
        ts = sec * 1000000000 + frac
        epbs += block(6, struct.pack("<IIIII", 0, ts >> 32, ts & 0xFFFFFFFF, len(fr), len(fr)) + fr)
    return shb + idb + epbs

three = read(os.path.join(tmp, "interop-3frames.pcap"))
signed = read(os.path.join(tmp, "interop-3frames-signed.pcap"))
bench = read(os.path.join(tmp, "bench-v2-2objects-2frames.pcap"))
out("fuzz_capture", "interop-3frames.pcap", three)
out("fuzz_capture", "interop-3frames-signed.pcap", signed)
out("fuzz_capture", "bench-v2-2objects-2frames.pcap", bench)
out("fuzz_capture", "trunc-mid-record-interop-3frames.pcap", three[:-20])
out("fuzz_capture", "trunc-record-header-interop-3frames.pcap", three[:30])
lt, recs = records(three)
out("fuzz_capture", "interop-3frames-big-endian-usec.pcap",
    pcap_file(lt, [(s, f // 1000, fr) for s, f, fr in recs], big_endian=True, nanosecond=False))
out("fuzz_capture", "interop-3frames.pcapng", pcapng_file(lt, recs))

# Raw frames: first byte % 6 picks [1 Ethernet, 105 802.11, 113 SLL, 127 radiotap, 147 USER0, 276 SLL2].
eth = recs[0][2]
_, srecs = records(signed)
seth = srecs[0][2]
src, gn = eth[6:12], eth[14:]
llc_snap = b"\xaa\xaa\x03\x00\x00\x00\x89\x47"
wifi = b"\x88\x02\x00\x00" + b"\xff" * 6 + src + src + b"\x00\x00" + b"\x00\x00"   # QoS data, no DS bits
sll = struct.pack(">HHH", 1, 1, 6) + src + b"\x00\x00" + b"\x89\x47"
sll2 = struct.pack(">HHIHBB", 0x8947, 0, 1, 1, 1, 6) + src + b"\x00\x00"
radiotap = struct.pack("<BBHI", 0, 0, 8, 0)
out("fuzz_capture", "raw-0-ethernet-interop-frame1.bin", b"\x00" + eth)
out("fuzz_capture", "raw-0-ethernet-signed-interop-frame1.bin", b"\x00" + seth)
out("fuzz_capture", "raw-1-ieee80211-interop-frame1.bin", b"\x01" + wifi + llc_snap + gn)
out("fuzz_capture", "raw-2-linux-sll-interop-frame1.bin", b"\x02" + sll + gn)
out("fuzz_capture", "raw-3-radiotap-interop-frame1.bin", b"\x03" + radiotap + wifi + llc_snap + gn)
out("fuzz_capture", "raw-4-user0-interop-tshark-checked-v2-vehicle.bin",
    b"\x04" + bare["interop-tshark-checked-v2-vehicle.uper"])
out("fuzz_capture", "raw-5-linux-sll2-interop-frame1.bin", b"\x05" + sll2 + gn)
# The raw seeds as one-frame captures, for the check in stage 3.
os.makedirs(os.path.join(tmp, "rawcheck"))
for lt_, body, name in ((105, wifi + llc_snap + gn, "ieee80211"), (113, sll + gn, "sll"),
                        (127, radiotap + wifi + llc_snap + gn, "radiotap"),
                        (147, bare["interop-tshark-checked-v2-vehicle.uper"], "user0"),
                        (276, sll2 + gn, "sll2")):
    with open(os.path.join(tmp, "rawcheck", name + ".pcap"), "wb") as f:
        f.write(pcap_file(lt_, [(0, 0, body)]))

# --- fuzz_roundtrip ---------------------------------------------------------------------------
rng = random.Random(20240601)
for i, size in enumerate((16, 37, 64, 128, 256, 512, 777, 1024)):
    out("fuzz_roundtrip", "random-%d-%04d.bin" % (i, size), bytes(rng.getrandbits(8) for _ in range(size)))
PY

# ---------------------------------------------------------------------------------------------
# Stage 3: checks that the seeds meant to be valid are, and the opaque-container UPER.
# ---------------------------------------------------------------------------------------------
run "$CRAFT" --from jer "$CORPUS/jer/opaque-containerId-9-v2.json" \
  --output "$CORPUS/decode_v2/opaque-containerId-9-interop-tshark-checked-v2-vehicle.uper"
cp "$CORPUS/decode_v2/opaque-containerId-9-interop-tshark-checked-v2-vehicle.uper" "$CORPUS/decode/"
for p in "$CORPUS"/capture/interop-3frames*.pcap* "$TMP"/rawcheck/*.pcap; do
  run "$DUMP" --format jer "$p" >/dev/null
done
# fuzz_differential: the decode_v1 / decode_v2 seeds, each v2 one under the four selectors of
# its first octet (02 / 06 / 0a / 0e: without / with the cpmContainers extension bit, CDD 3.1 /
# 4.x; fuzz/fuzz_differential.cpp).
python3 - "$CORPUS" <<'PY'
import os, sys
corpus = sys.argv[1]
dst = os.path.join(corpus, "differential")
os.makedirs(dst, exist_ok=True)
for version, sels in (("1", (0x01,)), ("2", (0x02, 0x06, 0x0A, 0x0E))):
    src = os.path.join(corpus, "decode_v" + version)
    for name in sorted(os.listdir(src)):
        data = open(os.path.join(src, name), "rb").read()
        if not data:
            continue
        for s in sels:
            with open(os.path.join(dst, "%02x-%s" % (s, name)), "wb") as f:
                f.write(bytes([s]) + data[1:])
PY

# ---------------------------------------------------------------------------------------------
# Stage 4: dictionaries.
# ---------------------------------------------------------------------------------------------
python3 - "$CORPUS/jer" "$TMP/jer-all.jsonl" "$REPO/docs/physical-input.md" "$DICT" <<'PY'
import collections, json, os, re, sys

jerdir, jerall, physdoc, dictdir = sys.argv[1:5]
CAP = 400
PUNCT = ["{", "}", "[", "]", ":", ",", "\"", "\":", "\":\"", "{\"", "\"}", "},{", "[{", "}]", "[]", "{}",
         "true", "false", "null", "-", ".", "e", "E", "0", "-1"]

def escape(s):
    o = []
    for b in s.encode("utf-8"):
        c = chr(b)
        if c in "\\\"":
            o.append("\\" + c)
        elif 0x20 <= b < 0x7F:
            o.append(c)
        else:
            o.append("\\x%02X" % b)
    return "".join(o)

def write_dict(path, header, groups):
    seen, lines, names = set(), [], collections.Counter()
    for prefix, values in groups:
        for v in values:
            if v in seen or len(v.encode()) > 64 or len(seen) >= CAP:   # libFuzzer drops > 64 bytes
                continue
            seen.add(v)
            base = prefix + "_" + (re.sub(r"[^A-Za-z0-9]+", "_", v).strip("_") or "p")
            names[base] += 1
            name = base if names[base] == 1 else "%s_%d" % (base, names[base])
            lines.append('%s="%s"' % (name, escape(v)))
    with open(path, "w") as f:
        f.write("".join("# " + h + "\n" for h in header))
        f.write("\n".join(lines) + "\n")
    return len(lines)

def check_dict(path):
    """The rules of libFuzzer's ParseOneDictionaryEntry (and AFL's, which is stricter)."""
    line_re = re.compile(r'^[A-Za-z0-9_]+="((?:[\x20-\x21\x23-\x5B\x5D-\x7E]|\\\\|\\"|\\x[0-9A-Fa-f]{2})+)"$')
    n = 0
    for i, line in enumerate(open(path, encoding="ascii"), 1):
        line = line.rstrip("\n")
        if not line or line.startswith("#"):
            continue
        if not line_re.match(line):
            sys.exit("make_corpus: %s:%d is not a valid dictionary line: %r" % (path, i, line))
        n += 1
    return n

# JER: member identifiers (JSON keys) and enumerator names (strings that look like identifiers)
# of the valid JER seeds (not the damaged variants) and of all random messages; most frequent first.
keys, enums = collections.Counter(), collections.Counter()
def walk(v):
    if isinstance(v, dict):
        for k, x in v.items():
            keys[k] += 1
            walk(x)
    elif isinstance(v, list):
        for x in v:
            walk(x)
    elif isinstance(v, str) and re.fullmatch(r"[a-z][A-Za-z0-9]*(-[A-Za-z0-9]+)*", v):
        enums[v] += 1
for n in sorted(os.listdir(jerdir)):
    if n.startswith(("interop-", "example-", "random-", "unknown-extensions-")):
        walk(json.load(open(os.path.join(jerdir, n), encoding="utf-8")))
for line in open(jerall, encoding="utf-8"):
    walk(json.loads(line))
order = lambda c: [k for k, _ in sorted(c.items(), key=lambda kv: (-kv[1], kv[0]))]
q = lambda xs: ['"%s"' % x for x in xs]
n_jer = write_dict(os.path.join(dictdir, "jer.dict"),
    ["libFuzzer/AFL dictionary for fuzz_jer (X.697 JSON of CPM v1/v2). Written by fuzz/make_corpus.sh:",
     "JSON tokens, then the member identifiers and enumerator names of the JER seeds. Do not edit."],
    [("tok", PUNCT), ("key", q(["header", "protocolVersion", "_opaque", "_unknownExtensions",
                               "count", "present", "index", "uper"])),
     ("key", q(order(keys))), ("enum", q(order(enums))),
     ("num", ["4294967295", "65535", "255", "2147483647", "-2147483648", "1e308"])])

for name in ("jer.dict",):
    check_dict(os.path.join(dictdir, name))
print("dictionaries: jer.dict %d entries" % n_jer)
PY

# ---------------------------------------------------------------------------------------------
# Summary.
# ---------------------------------------------------------------------------------------------
total_files=0; total_bytes=0
printf '%-16s %6s %9s %9s\n' target files bytes largest
for t in "${TARGETS[@]}"; do
  n=$(find "$CORPUS/$t" -type f | wc -l)
  b=$(find "$CORPUS/$t" -type f -printf '%s\n' | awk '{s += $1} END {print s + 0}')
  m=$(find "$CORPUS/$t" -type f -printf '%s\n' | sort -n | tail -1)
  printf '%-16s %6d %9d %9d\n' "$t" "$n" "$b" "$m"
  total_files=$((total_files + n)); total_bytes=$((total_bytes + b))
done
printf '%-16s %6d %9d\n' total "$total_files" "$total_bytes"
over=$(find "$CORPUS" -type f -size +"$MAX_LEN"c -printf '  %P (%s bytes)\n')
if [[ -n "$over" ]]; then
  echo "seeds longer than -max_len=$MAX_LEN (cut when fuzzing):"
  echo "$over"
fi
