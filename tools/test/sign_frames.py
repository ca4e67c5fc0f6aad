#!/usr/bin/env python3
"""Test aid: rewrites a pcap of unsecured GeoNetworking frames (Ethernet +
basic header NH=1 + common header ...) as secured packets, the way a station
signs them (ETSI TS 103 097 V1.3.1 / IEEE 1609.2, COER): basic header NH=2, then
Ieee1609Dot2Data { protocolVersion 3, content signedData { hashId sha256,
tbsData { payload { data Ieee1609Dot2Data { 3, unsecuredData Opaque(common
header + extended header + BTP + CPM) } }, headerInfo { psid 639 (CPM),
generationTime } }, signer digest, signature ecdsaNistP256 x-only } }.
The signature is filler: nothing here (or in cpm-dump) checks signatures.
Usage: sign_frames.py IN.pcap OUT.pcap"""
import struct
import sys


def oer_length(n):
    if n < 128:
        return bytes([n])
    body = n.to_bytes((n.bit_length() + 7) // 8, "big")
    return bytes([0x80 | len(body)]) + body


def sign(frame):
    eth, basic, rest = frame[:14], frame[14:18], frame[18:]
    if eth[12:14] != b"\x89\x47" or basic[0] & 0x0F != 1:
        raise SystemExit("sign_frames: not an unsecured GeoNetworking frame over Ethernet")
    secured_basic = bytes([(basic[0] & 0xF0) | 2]) + basic[1:]
    inner = b"\x03\x80" + oer_length(len(rest)) + rest          # Ieee1609Dot2Data, unsecuredData
    tbs = b"\x40" + inner                                       # SignedDataPayload: data present
    tbs += b"\x40" + b"\x02\x02\x7f" + bytes(8)                 # HeaderInfo: psid 639, generationTime
    signer = b"\x80" + bytes(range(0x11, 0x19))                 # digest HashedId8
    signature = b"\x80\x80" + bytes(range(0xA0, 0xC0)) + bytes(range(0xC0, 0xE0))
    return eth + secured_basic + b"\x03\x81\x00" + tbs + signer + signature


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    data = open(sys.argv[1], "rb").read()
    magic = data[:4]
    endian = "<" if magic in (b"\xd4\xc3\xb2\xa1", b"\x4d\x3c\xb2\xa1") else ">"
    out = bytearray(data[:24])
    pos = 24
    while pos < len(data):
        sec, frac, incl, orig = struct.unpack(endian + "IIII", data[pos:pos + 16])
        frame = sign(data[pos + 16:pos + 16 + incl])
        out += struct.pack(endian + "IIII", sec, frac, len(frame), len(frame)) + frame
        pos += 16 + incl
    open(sys.argv[2], "wb").write(out)


main()
