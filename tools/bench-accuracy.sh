#!/usr/bin/env bash
# Accuracy bench (issue 13; a benchmark, not part of the test command except its `ci` subset):
# simulated drives of every scene class with randomised sensors, mounts, IMU errors, extrinsic
# errors in the config, starts in motion and lidar-IMU time offsets, replayed through
# `linsd replay --deterministic` with the config lins-sim wrote, scored with lins-eval.
#   bash tools/bench-accuracy.sh                 # dev + check sets (66 drives x 60 s), 2 jobs
#   bash tools/bench-accuracy.sh --set check     # the check set only (report, never tune on it)
#   bash tools/bench-accuracy.sh --set ci --bounds tools/bench-accuracy/ci-bounds.txt
#   bash tools/bench-accuracy.sh --markdown docs/accuracy.md --plots docs/accuracy
# Drive lists: tools/bench-accuracy/{dev,check,ci}.tsv. Every option: tools/bench_accuracy.py -h.
# Needs a build (LINS_BUILD_DIR, default ./build) with lins-sim, linsd and lins-eval.
set -euo pipefail
cd "$(dirname "$0")/.."
python=/usr/bin/python3
[ -x "$python" ] || python=python3
exec "$python" tools/bench_accuracy.py "$@"
