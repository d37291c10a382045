#!/usr/bin/env bash
# The main job on its embedded default: simulate a 30 s drive through the `city` scene
# (VLP-16 + 400 Hz MTi, real wire formats), replay it through linsd in deterministic mode,
# and print the trajectory summary scored against the ground truth.
#   bash tools/demo.sh [SCENE] [SECONDS] [SEED]      (after building into ./build)
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-city}; seconds=${2:-30}; seed=${3:-1}
b=${LINS_BUILD_DIR:-build}
out="$b/demo/$scene-$seconds-$seed"
rm -rf "$out"; mkdir -p "$out"
echo "== simulating $scene for $seconds s (seed $seed) -> $out/sim"
"$b/tools/lins-sim/lins-sim" --scene "$scene" --seconds "$seconds" --seed "$seed" --out "$out/sim" >"$out/sim.log"
echo "== replaying through linsd (deterministic)"
"$b/src/app/linsd" replay -c "$out/sim/config.yaml" --lidar "$out/sim/lidar.pcap" \
  --imu "$out/sim/imu.xlog" --out "$out/run" --deterministic
for kind in odometry mapped poses; do
  echo "== $kind.tum vs ground truth"
  "$b/tools/lins-eval/lins-eval" --gt "$out/sim/groundtruth.tum" --est "$out/run/$kind.tum"
done
echo "== outputs in $out/run: odometry.tum (PO), mapped.tum (MRO), poses.tum (IMU rate), map.pcd, stats.json"
