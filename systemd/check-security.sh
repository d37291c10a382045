#!/usr/bin/env bash
# check-security.sh UNIT BOUND: `systemd-analyze security --offline=true` on the generated unit;
# fails when the overall exposure exceeds BOUND (docs/reliability.md, "Security"). Exits 77
# (ctest: skipped) when systemd-analyze, or its --offline mode (systemd >= 250), is absent.
set -euo pipefail
unit=$1
bound=$2
if ! command -v systemd-analyze >/dev/null 2>&1; then
  echo "SKIP: systemd-analyze not installed"
  exit 77
fi
if ! systemd-analyze security --help 2>/dev/null | grep -q -- '--offline'; then
  echo "SKIP: systemd-analyze $(systemd-analyze --version | head -n1) has no --offline"
  exit 77
fi
report=$(systemd-analyze security --offline=true --no-pager "$unit" 2>&1) || {
  echo "$report"
  echo "FAIL: systemd-analyze security failed on $unit"
  exit 1
}
echo "$report" | grep -F '✗' || true  # the remaining exposure items, for the log
score=$(echo "$report" | sed -n 's/.*Overall exposure level for [^:]*: \([0-9.]*\).*/\1/p')
if [[ -z "$score" ]]; then
  echo "$report"
  echo "FAIL: no overall exposure level in the output"
  exit 1
fi
echo "exposure $score (bound $bound) for $unit"
if awk -v s="$score" -v b="$bound" 'BEGIN { exit !(s <= b) }'; then
  exit 0
fi
echo "FAIL: exposure $score above $bound"
exit 1
