#!/usr/bin/env bash
# package_test (ctest): package_test.sh BUILD_DIR ARCH OUTDIR. Packages BUILD_DIR as it is and
# checks the result (tools/check-deb.sh); OUTDIR is emptied first, nothing is installed.
set -euo pipefail
build=$1 arch=$2 out=$3
rm -rf "$out"
bash tools/build-deb.sh --no-build --build-dir "$build" "$arch" "$out"
bash tools/check-deb.sh "$out" "$arch"
