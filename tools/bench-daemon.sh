#!/usr/bin/env bash
# Daemon benchmarks of issue 6 (prints the figures; not part of the test command):
#   throughput  `linsd replay --speed max` (threaded, mapping on) on a 60 s VLP-16 + 400 Hz city
#               drive: wall time and speed relative to real time (target >= 10x), median of 3.
#   latency     IMU frame complete at the serial-log source -> pose datagram handed to the
#               socket, over a 5-minute replay at real-time speed (--speed realtime --publish):
#               p50 / p99 from stats.json (target p99 <= 200 us). With LINS_BENCH_FIFO=1 the
#               threads run SCHED_FIFO (realtime.*.priority, as the systemd unit permits).
#   scan        per-scan CPU on real drives (issues 4 and 5): `linsd replay --deterministic` (one
#               thread: each stage's time is its CPU time) on the five 60 s lins-sim scenes, 3 runs
#               each; prints the median over runs of each stage's per-scan median (stats.json) and
#               of scan_total = extraction + LIO + mapping of the same scan (target <= 8 ms).
# usage: bash tools/bench-daemon.sh [throughput|latency|scan|all] [latency seconds, default 300]
set -euo pipefail
cd "$(dirname "$0")/.."
b=${LINS_BUILD_DIR:-build}
what=${1:-all}
latency_s=${2:-300}
work="$b/bench-daemon"
mkdir -p "$work"
sim() {  # scene seconds seed -> dir
  local d="$work/sim-$1-$2-$3"
  [ -f "$d/meta.json" ] || "$b/tools/lins-sim/lins-sim" --scene "$1" --seconds "$2" --seed "$3" \
    --out "$d" >"$work/sim.log"
  echo "$d"
}
json() {  # file dotted.key -> number
  python3 - "$1" "$2" <<'PY'
import json, sys
v = json.load(open(sys.argv[1]))
for k in sys.argv[2].split('.'):
    v = v[k]
print(v)
PY
}
if [ "$what" = throughput ] || [ "$what" = all ]; then
  d=$(sim city 60 1)
  walls=()
  for i in 1 2 3; do
    "$b/src/app/linsd" replay -c "$d/config.yaml" --lidar "$d/lidar.pcap" --imu "$d/imu.xlog" \
      --out "$work/max-$i" --speed max --log-level warn
    walls+=("$(json "$work/max-$i/stats.json" values.wall_time_s)")
  done
  median=$(printf '%s\n' "${walls[@]}" | sort -g | sed -n 2p)
  echo "throughput: --speed max, 60 s city, mapping on: wall ${walls[*]} s; median $median s =" \
    "$(python3 -c "print(f'{60/$median:.1f}')")x real time (target >= 10x)"
  echo "  per-scan (last run): $(python3 - "$work/max-3/stats.json" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))["stage_timing_ms"]
print(", ".join(f"{k} {t[k]['median']:.2f} ms" for k in ("extraction", "lio", "mapping")))
PY
)"
fi
if [ "$what" = scan ] || [ "$what" = all ]; then
  for scene in city port park forest parking; do
    d=$(sim "$scene" 60 1)
    for i in 1 2 3; do
      "$b/src/app/linsd" replay -c "$d/config.yaml" --lidar "$d/lidar.pcap" --imu "$d/imu.xlog" \
        --out "$work/scan-$scene-$i" --deterministic --no-progress --log-level warn
    done
    python3 - "$scene" "$work"/scan-"$scene"-{1,2,3}/stats.json <<'PY'
import json, statistics, sys
runs = [json.load(open(f))["stage_timing_ms"] for f in sys.argv[2:]]
keys = ("extraction", "lio", "mapping", "scan_total")
med = {k: statistics.median(r[k]["median"] for r in runs) for k in keys}
p99 = statistics.median(r["scan_total"]["p99"] for r in runs)
print(f"scan CPU, {sys.argv[1]:8s} 60 s (median of 3 runs): " +
      ", ".join(f"{k} {med[k]:.2f} ms" for k in keys) + f"; scan_total p99 {p99:.2f} ms" +
      f" (target scan_total <= 8 ms: {'met' if med['scan_total'] <= 8.0 else 'NOT met'})")
PY
  done
fi
if [ "$what" = latency ] || [ "$what" = all ]; then
  d=$(sim city "$latency_s" 2)
  fifo=()
  if [ "${LINS_BENCH_FIFO:-0}" = "1" ]; then
    fifo=(--set realtime.imu_rx.priority=80 --set realtime.lidar_rx.priority=75
          --set realtime.output.priority=70 --set realtime.estimator.priority=60
          --set realtime.mapping.priority=50)
  fi
  "$b/src/app/linsd" replay -c "$d/config.yaml" --lidar "$d/lidar.pcap" --imu "$d/imu.xlog" \
    --out "$work/realtime" --speed realtime --publish --log-level warn "${fifo[@]}"
  s="$work/realtime/stats.json"
  p50=$(json "$s" stage_timing_ms.imu_to_datagram.median)
  p99=$(json "$s" stage_timing_ms.imu_to_datagram.p99)
  n=$(json "$s" stage_timing_ms.imu_to_datagram.count)
  echo "latency: IMU frame -> pose datagram over $latency_s s at real time ($n samples):" \
    "p50 $(python3 -c "print(f'{$p50*1e3:.1f}')") us, p99 $(python3 -c "print(f'{$p99*1e3:.1f}')") us (target p99 <= 200 us)"
fi
