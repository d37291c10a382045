#!/usr/bin/env python3
"""Seeds for fuzz_replay (tests/reliability/fuzz_replay.cpp) cut from real lins-sim drives.

A seed is: u32 little-endian word (bit 31: mapping off, bits 0-30: length N), N bytes of pcap,
then an IMU log (.xlog or raw .mtb), the layout fuzz_replay splits its input by. Each seed keeps a window of a drive: the IMU log
over the window and every K-th lidar data packet inside it (whole revolutions, thinned, so a
seed stays under 100 kB and still holds several scans), plus the position packets in it.

Usage (from the repository root, with lins-sim built):
  tests/reliability/make_fuzz_replay_seeds.py build/tools/lins-sim/lins-sim \
      tests/reliability/fuzz_replay_corpus
"""
import os
import struct
import subprocess
import sys
import tempfile

VLP16_DATA_PORT = 2368
VLP16_AUX_PORT = 8308
XLOG_HEADER = 16
XLOG_RECORD_HEADER = 12

# name, lins-sim options, window start and length (s after the first IMU record), keep every
# K-th data packet, IMU log format, mapping on.
SEEDS = [
    ("still_start_xlog", ["--seed", "3", "--still", "0.3"], 0.0, 0.42, 5, "xlog", True),
    ("still_start_mtb_nomap", ["--seed", "3", "--still", "0.3"], 0.0, 0.42, 5, "mtb", False),
    ("short_moving_xlog", ["--seed", "3", "--still", "0.3"], 0.6, 0.22, 5, "xlog", True),
    ("moving_dual_xlog", ["--seed", "4", "--still", "0.3", "--return", "dual"], 0.8, 0.42, 10,
     "xlog", True),
]
MAPPING_OFF = 0x80000000


def pcap_records(data):
    """(global header, [(time_ns, record bytes, udp dst port)])."""
    magic = struct.unpack_from("<I", data, 0)[0]
    nano = magic == 0xA1B23C4D
    if magic not in (0xA1B23C4D, 0xA1B2C3D4):
        raise SystemExit("not a little-endian pcap")
    out, off = [], 24
    while off + 16 <= len(data):
        sec, frac, incl, _ = struct.unpack_from("<IIII", data, off)
        rec = data[off:off + 16 + incl]
        frame = rec[16:]
        port = None
        if len(frame) >= 42 and frame[12:14] == b"\x08\x00":
            ihl = (frame[14] & 0x0F) * 4
            port = struct.unpack_from(">H", frame, 14 + ihl + 2)[0]
        out.append((sec * 1_000_000_000 + (frac if nano else frac * 1000), rec, port))
        off += 16 + incl
    return data[:24], out


def xlog_records(data):
    """[(time_ns, record bytes)] after the 16-byte header."""
    out, off = [], XLOG_HEADER
    while off + XLOG_RECORD_HEADER <= len(data):
        t, n = struct.unpack_from("<qI", data, off)
        out.append((t, data[off:off + XLOG_RECORD_HEADER + n]))
        off += XLOG_RECORD_HEADER + n
    return out


def make_seed(sim, options, start_s, length_s, keep_every, imu_format, mapping):
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([sim, "--scene", "city", "--seconds", "1.5", "--out", tmp] + options,
                       check=True, stdout=subprocess.DEVNULL)
        pcap = open(os.path.join(tmp, "lidar.pcap"), "rb").read()
        xlog = open(os.path.join(tmp, "imu.xlog"), "rb").read()
    imu = xlog_records(xlog)
    t0 = imu[0][0] + int(start_s * 1e9)
    t1 = t0 + int(length_s * 1e9)
    imu_window = [r for t, r in imu if t0 <= t < t1]
    if imu_format == "xlog":
        imu_bytes = xlog[:XLOG_HEADER] + b"".join(imu_window)
    else:  # raw .mtb: the frames without the xlog record headers
        imu_bytes = b"".join(r[XLOG_RECORD_HEADER:] for r in imu_window)
    header, records = pcap_records(pcap)
    # The lidar starts 0.1 s into the window: the start-up window (0.1 s in fuzz_replay) first.
    lidar_t0 = t0 + 100_000_000
    kept, data_index = [], 0
    for t, rec, port in records:
        if not lidar_t0 <= t < t1:
            continue
        if port == VLP16_AUX_PORT:
            kept.append(rec)
        elif port == VLP16_DATA_PORT:
            if data_index % keep_every == 0:
                kept.append(rec)
            data_index += 1
    pcap_bytes = header + b"".join(kept)
    word = len(pcap_bytes) | (0 if mapping else MAPPING_OFF)
    return struct.pack("<I", word) + pcap_bytes + imu_bytes


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    sim, out_dir = sys.argv[1], sys.argv[2]
    os.makedirs(out_dir, exist_ok=True)
    for name, *spec in SEEDS:
        seed = make_seed(sim, *spec)
        if len(seed) >= 100_000:
            raise SystemExit(f"{name}: {len(seed)} bytes, over 100 kB")
        with open(os.path.join(out_dir, name), "wb") as f:
            f.write(seed)
        print(f"{name}: {len(seed)} bytes")


if __name__ == "__main__":
    main()
