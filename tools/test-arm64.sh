#!/usr/bin/env bash
# The test command's arm64 stage (docs/packaging.md): cross-builds a Release linsd and a subset of
# the tests for arm64 (tools/cmake/aarch64-linux-gnu.cmake, in build-arm64) and runs them under
# user-mode emulation (qemu-aarch64):
#   - the decoder tests (velodyne_test, robosense_test, xsens_test) and the rings under load
#     (pipeline_ring_test: the SPSC ring and object pool, threaded stress tests included);
#   - an estimator drive: the amd64 lins-sim of LINS_BUILD_DIR (default ./build) simulates a
#     short city drive, the amd64 and the arm64 linsd replay it (`replay --deterministic`),
#     lins-eval scores both; both publish the same number of poses with the same final status,
#     and the arm64 end drift equals the amd64 one within 2 cm or 10 % of the amd64 drift
#     (whichever is larger; the reason: docs/packaging.md and below).
# No qemu or cross compiler is a failure, not a skip (tools/run-tests.sh skips the stage only on
# LINS_SKIP_ARM64=1). LINS_ARM64_PACKAGE=1 also builds and checks the arm64 .deb packages.
set -euo pipefail
cd "$(dirname "$0")/.."
amd64_build=${LINS_BUILD_DIR:-build}
build=build-arm64
start=$(date +%s)
fail() { echo "arm64 stage: FAIL: $*" >&2; exit 1; }
for tool in qemu-aarch64 aarch64-linux-gnu-g++; do
  command -v "$tool" >/dev/null || fail "$tool not found (tools/install-deps.sh installs it; LINS_SKIP_ARM64=1 skips this stage)"
done
for exe in tools/lins-sim/lins-sim tools/lins-eval/lins-eval src/app/linsd; do
  [ -x "$amd64_build/$exe" ] || fail "$amd64_build/$exe missing: the amd64 build comes first"
done

tests=(velodyne_test robosense_test xsens_test pipeline_ring_test)
cmake -S . -B "$build" -G Ninja -DCMAKE_TOOLCHAIN_FILE="$PWD/tools/cmake/aarch64-linux-gnu.cmake" \
  -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O3 -DNDEBUG" "-DCMAKE_C_FLAGS_RELEASE=-O3 -DNDEBUG" \
  -DLINS_BUILD_BENCHMARKS=OFF -DLINS_PCH=OFF >/dev/null
cmake --build "$build" -j"${LINS_JOBS:-2}" --target linsd "${tests[@]}"
file -b "$build/src/app/linsd" | grep -q 'ARM aarch64' || fail "$build/src/app/linsd is not an aarch64 program"
built=$(date +%s)
echo "-- arm64 build: $(( built - start )) s"

# Multiarch: the arm64 loader and libraries are the installed :arm64 packages.
for t in "${tests[@]}"; do
  exe=$(find "$build/tests" -type f -name "$t" -perm -u+x | head -1)
  [ -n "$exe" ] || fail "$t was not built"
  qemu-aarch64 "$exe" --gtest_brief=1 || fail "$t failed under qemu-aarch64"
done

echo "-- decoder and ring tests under qemu-aarch64: $(( $(date +%s) - built )) s"
drive_start=$(date +%s)
drive=$build/drive
rm -rf "$drive"
"$amd64_build/tools/lins-sim/lins-sim" --scene city --seed 1 --seconds 16 --out "$drive/sim" >"$drive.sim.log" 2>&1 \
  || { cat "$drive.sim.log"; fail "lins-sim failed"; }
end_drift() {  # end_drift ARCH LINSD...: replays the drive, prints lins-eval's end drift in metres
  local arch=$1; shift
  "$@" replay -c "$drive/sim/config.yaml" --lidar "$drive/sim/lidar.pcap" --imu "$drive/sim/imu.xlog" \
    --out "$drive/$arch" --deterministic --no-progress --log-level warn >"$drive/$arch.log" 2>&1 \
    || { cat "$drive/$arch.log"; fail "$arch linsd replay failed"; }
  "$amd64_build/tools/lins-eval/lins-eval" --gt "$drive/sim/groundtruth.tum" --est "$drive/$arch/poses.tum" \
    --json "$drive/$arch.eval.json" >/dev/null || fail "lins-eval failed on the $arch poses"
  sed -n 's/^ *"end_drift_m": *\([-0-9.e+]*\),$/\1/p' "$drive/$arch.eval.json"
}
amd64_drift=$(end_drift amd64 "$amd64_build/src/app/linsd")
arm64_drift=$(end_drift arm64 qemu-aarch64 "$build/src/app/linsd")
amd64_poses=$(grep -c '^[0-9]' "$drive/amd64/poses.tum")
arm64_poses=$(grep -c '^[0-9]' "$drive/arm64/poses.tum")
# The last published covariance line: time status c_xx c_xy c_xz c_yy c_yz c_zz (README).
read -r _ amd64_status cxx _ _ cyy _ czz < <(tail -1 "$drive/amd64/poses.cov")
read -r _ arm64_status _ < <(tail -1 "$drive/arm64/poses.cov")
echo "-- estimator drive (city, seed 1, 16 s): end drift amd64 $amd64_drift m, arm64 $arm64_drift m;" \
     "poses $amd64_poses / $arm64_poses, final status $amd64_status / $arm64_status"
[ "$arm64_poses" = "$amd64_poses" ] || fail "arm64 published $arm64_poses poses, amd64 $amd64_poses"
[ "$arm64_status" = "$amd64_status" ] || fail "final pose status arm64 $arm64_status, amd64 $amd64_status"
# The two builds replay the same deterministic drive and differ only in floating-point contraction
# (FMA) and libm: millimetres over the drive (4.3 mm measured). The published 1-sigma bounds the
# error against the truth (0.9 m here), far too loose to catch an arm64-only numeric bug, so the
# bound is 2 cm or 10 % of the amd64 drift, whichever is larger; the 1-sigma is printed beside it.
awk -v a="$amd64_drift" -v b="$arm64_drift" -v cxx="$cxx" -v cyy="$cyy" -v czz="$czz" 'BEGIN {
  sigma = sqrt((cxx + cyy + czz) / 3)  # RMS 1-sigma of the amd64 end position, m
  tol = 0.1 * (a < 0 ? -a : a); if (tol < 0.02) tol = 0.02
  d = b - a; if (d < 0) d = -d
  printf "-- drift difference %.4f m, tolerance %.4f m (amd64 end 1-sigma %.4f m)\n", d, tol, sigma
  exit !(d <= tol) }' \
  || fail "the arm64 end drift differs from the amd64 one by more than 2 cm / 10 %"

echo "-- estimator drive: $(( $(date +%s) - drive_start )) s"

if [ "${LINS_ARM64_PACKAGE:-0}" = 1 ]; then  # its own Release -g build in build-deb-arm64
  rm -rf build-deb-arm64/debs
  bash tools/build-deb.sh arm64 build-deb-arm64/debs
  bash tools/check-deb.sh build-deb-arm64/debs arm64
fi
echo "-- arm64 stage: $(( $(date +%s) - start )) s wall"
