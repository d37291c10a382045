#!/usr/bin/env bash
# measure-rss.sh: runs a command and samples its resident set size (VmRSS of the command's own
# process, from /proc/PID/status) every interval into a CSV; at the end prints the maximum RSS,
# the kernel's peak (VmHWM) and the RSS growth between 25 % and 100 % of the run (the start-up
# allocations are over by 25 %; growth after that is what a long run would accumulate), as the
# difference last - first and as a fitted slope (MiB/h).
#
# Usage: tools/measure-rss.sh [-o rss.csv] [-i seconds] [--] command [args...]
#   -o FILE   CSV output (default rss.csv): elapsed_s,rss_kib
#   -i SEC    sampling interval in seconds (default 1)
# Exit status: the command's. The summary goes to stderr, prefixed "measure-rss:".
# Example (docs/reliability.md, "Memory over long runs"):
#   tools/measure-rss.sh -o /tmp/rss.csv -- build/src/app/linsd replay -c cfg.yaml \
#       --lidar lidar.pcap --imu imu.xlog --out /tmp/run --deterministic
set -euo pipefail

csv=rss.csv
interval=1
while [[ $# -gt 0 ]]; do
  case "$1" in
    -o) csv="$2"; shift 2 ;;
    -i) interval="$2"; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --) shift; break ;;
    -*) echo "measure-rss: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
if [[ $# -eq 0 ]]; then
  echo "measure-rss: no command given (see --help)" >&2
  exit 2
fi

# status_kib FIELD: the field (VmRSS, VmHWM) of the command in KiB, empty once it has exited.
status_kib() {
  awk -v f="$1:" '$1 == f { print $2; exit }' "/proc/$pid/status" 2>/dev/null || true
}

# Microseconds since the epoch (bash 5 EPOCHREALTIME; its decimal point follows the locale).
now_us() {
  local t=${EPOCHREALTIME/[.,]/}
  echo $((10#$t))
}

interval_us=$(awk -v s="$interval" 'BEGIN { printf "%d", s * 1e6 }')
if (( interval_us <= 0 )); then
  echo "measure-rss: bad interval $interval" >&2
  exit 2
fi
"$@" &
pid=$!
trap 'kill -TERM "$pid" 2>/dev/null || true' INT TERM
start=$(now_us)
echo "elapsed_s,rss_kib" > "$csv"
hwm=
k=0
while kill -0 "$pid" 2>/dev/null; do
  rss=$(status_kib VmRSS)
  [[ -z "$rss" ]] && break  # exited (a zombie has no VmRSS)
  h=$(status_kib VmHWM)
  [[ -n "$h" ]] && hwm=$h
  elapsed=$(( $(now_us) - start ))
  printf '%d.%06d,%s\n' $((elapsed / 1000000)) $((elapsed % 1000000)) "$rss" >> "$csv"
  # Sample on a fixed grid (start + k * interval), not drifting by the loop's own cost.
  k=$((k + 1))
  wait_us=$(( start + k * interval_us - $(now_us) ))
  if (( wait_us > 0 )); then
    sleep "$(printf '%d.%06d' $((wait_us / 1000000)) $((wait_us % 1000000)))"
  fi
done
set +e
wait "$pid"
rc=$?
set -e
trap - INT TERM

# Summary: max; RSS at the first sample at or after 25 % of the sampled span vs the last sample.
awk -F, -v hwm="${hwm:-0}" -v rc="$rc" -v csv="$csv" '
  NR > 1 { t[n] = $1; r[n] = $2; n++; if ($2 > max) { max = $2; tmax = $1 } }
  END {
    if (n == 0) { printf "measure-rss: no samples (command ran < 1 interval), exit %d\n", rc; exit }
    span = t[n - 1] - t[0]
    q = 0
    while (q < n - 1 && t[q] - t[0] < 0.25 * span) q++
    growth = r[n - 1] - r[q]
    rate = (t[n - 1] - t[q]) > 0 ? growth / (t[n - 1] - t[q]) * 3600 : 0
    printf "measure-rss: %d samples over %.1f s, exit %d, csv %s\n", n, span, rc, csv
    printf "measure-rss: max RSS %.1f MiB (%d KiB at %.1f s), peak VmHWM %.1f MiB\n", \
           max / 1024, max, tmax, hwm / 1024
    printf "measure-rss: growth 25%%..100%% (%.1f s -> %.1f s): %+d KiB (%.1f MiB -> %.1f MiB,", \
           t[q], t[n - 1], growth, r[q] / 1024, r[n - 1] / 1024
    printf " %+.1f MiB/h)\n", rate / 1024
    # Least-squares slope over the same samples: not moved by a last-second spike (map save).
    sx = sy = sxx = sxy = 0
    for (i = q; i < n; i++) { sx += t[i]; sy += r[i]; sxx += t[i] * t[i]; sxy += t[i] * r[i] }
    m = n - q
    den = m * sxx - sx * sx
    if (m >= 2 && den > 0)
      printf "measure-rss: fitted slope 25%%..100%%: %+.1f MiB/h\n", (m * sxy - sx * sy) / den * 3600 / 1024
  }' "$csv" >&2
exit "$rc"
