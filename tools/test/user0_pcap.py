#!/usr/bin/env python3
"""usage: user0_pcap.py OUT.pcap CPM.uper...: a pcap of LINKTYPE_USER0 (147) frames, one bare CPM
each (cpm-dump and tshark_agree.py read such frames as bare CPMs), one second apart."""
import struct
import sys

with open(sys.argv[1], "wb") as out:
    out.write(struct.pack("<IHHiIII", 0xa1b2c3d4, 2, 4, 0, 0, 65535, 147))
    for i, name in enumerate(sys.argv[2:]):
        with open(name, "rb") as f:
            b = f.read()
        out.write(struct.pack("<IIII", 1700000000 + i, 0, len(b), len(b)) + b)
