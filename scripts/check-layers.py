#!/usr/bin/env python3
"""check-layers.py [ROOT]: do the sources keep to the layers (README, "Layout")?

Each #include "..." is resolved to the file it names in the tree (beside the including file,
else under an include/ or src/ folder of the tree; generated headers are not in the tree and are
skipped). It is a finding when
  - a folder includes from a layer that is not below it (the table LAYERS): nothing below
    tools/ includes from tools/, and the components have no include cycle;
  - a file includes from a test/ folder or a test-only folder (integration/) of another library;
  - a file includes a private header (src/) of another top-level folder.
Prints one line per finding. Exit 0 none, 1 findings, 2 usage.
"""
import os
import re
import sys

# What each top-level folder may include from, besides itself (asn1/ is below everything).
LAYERS = {
    "asn1": set(),
    "codec": {"asn1"},
    "conformance": {"codec"},
    "reference": {"codec", "conformance"},
    "fuzz": {"codec"},
    "tools": {"codec", "conformance", "reference"},
    "examples": {"codec"},
}
SOURCE = re.compile(r"\.(c|cc|cpp|h|hpp)$")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
TEST_DIRS = ("test", "integration")


def library_of(rel):
    """The library folder a file belongs to: the part before its include/, src/, test/ ..."""
    parts = rel.split("/")
    for i, p in enumerate(parts):
        if p in ("include", "src", "test", "bench", "study") and i > 0:
            return "/".join(parts[:i])
    return "/".join(parts[:-1])


def main():
    if len(sys.argv) == 2 and sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0
    if len(sys.argv) > 2:
        print("usage: check-layers.py [ROOT]", file=sys.stderr)
        return 2
    root = os.path.abspath(sys.argv[1] if len(sys.argv) == 2 else os.path.join(os.path.dirname(__file__), ".."))
    if not os.path.isdir(os.path.join(root, "codec")):
        print(f"check-layers: {root}: not a source tree of this project (no codec/)", file=sys.stderr)
        return 2
    files = []
    for top in LAYERS:
        for d, dirs, names in os.walk(os.path.join(root, top)):
            dirs[:] = [x for x in dirs if not x.startswith(("build", "."))]
            files += [os.path.relpath(os.path.join(d, n), root) for n in names if SOURCE.search(n)]
    by_suffix = {}
    for f in files:
        parts = f.split("/")
        for i in range(len(parts)):
            by_suffix.setdefault("/".join(parts[i:]), []).append(f)

    findings = []
    for f in files:
        with open(os.path.join(root, f), encoding="utf-8", errors="replace") as fh:
            text = fh.read()
        here = os.path.dirname(f)
        for m in INCLUDE.finditer(text):
            name = m.group(1)
            line = text.count("\n", 0, m.start()) + 1
            beside = os.path.normpath(os.path.join(here, name))
            if beside in by_suffix.get(os.path.basename(name), []) and os.path.exists(os.path.join(root, beside)):
                target = beside
            else:
                cands = [c for c in by_suffix.get(name, []) if c.endswith("/" + name)]
                # Through an include path: a public header (include/), or a private folder of the
                # includer's own library.
                own = [c for c in cands if library_of(c) == library_of(f)]
                pub = [c for c in cands if "/include/" in c]
                pick = own or pub or cands
                if not pick:
                    continue  # generated (cpm/v1/model.hpp) or a system header in quotes
                target = pick[0]
            src_top, dst_top = f.split("/")[0], target.split("/")[0]
            if dst_top != src_top and dst_top not in LAYERS[src_top]:
                findings.append(f"{f}:{line}: includes {target} ({src_top}/ may not include from {dst_top}/)")
                continue
            dst_lib = library_of(target)
            test_only = any(p in TEST_DIRS for p in target.split("/")[:-1])
            if test_only and dst_lib != library_of(f) and not f.startswith(dst_lib + "/"):
                findings.append(f"{f}:{line}: includes {target}, a test folder of another library ({dst_lib})")
            elif "/src/" in "/" + target and dst_top != src_top:
                findings.append(f"{f}:{line}: includes {target}, a private header of {dst_top}/")
    for x in findings:
        print(x)
    print(f"check-layers: {len(files)} files, {len(findings)} findings")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
