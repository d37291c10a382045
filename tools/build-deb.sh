#!/usr/bin/env bash
# Builds the Debian packages linsd and linsd-dbgsym for amd64 (native) or arm64 (cross-built with
# Debian's multiarch tools, tools/cmake/aarch64-linux-gnu.cmake) into OUTDIR (docs/packaging.md).
#   bash tools/build-deb.sh [--build-dir DIR] [--no-build] [--also "TARGETS"] amd64|arm64 OUTDIR
# The build is Release (-O3 -DNDEBUG) with -g added so that CPack can split the debug
# information into linsd-dbgsym (-g does not change the code GCC generates); linsd itself is
# stripped. Default build directory: build-deb-ARCH. --no-build packages an existing build
# directory as it is (any build type: the package test packages ./build); --also builds more
# targets of the same build (the test command's arm64 test programs). Needs tools/install-deps.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="" no_build=0 also=""
while [ $# -gt 0 ] && [ "${1#--}" != "$1" ]; do
  case "$1" in
    --build-dir) build_dir=$2; shift 2 ;;
    --no-build) no_build=1; shift ;;
    --also) also=$2; shift 2 ;;
    *) echo "build-deb: unknown option $1" >&2; exit 2 ;;
  esac
done
if [ $# -ne 2 ] || { [ "$1" != amd64 ] && [ "$1" != arm64 ]; }; then
  echo "usage: $0 [--build-dir DIR] [--no-build] [--also \"TARGETS\"] amd64|arm64 OUTDIR" >&2
  exit 2
fi
arch=$1 out=$2
build_dir=${build_dir:-build-deb-$arch}
host_arch=$(dpkg --print-architecture)
# The packaged programs: every target with an install() rule.
package_targets=(linsd lins-listen lins-sim lins-eval lins-decode lins-record)

configure() {
  local cross=()
  if [ "$arch" != "$host_arch" ]; then
    [ "$arch" = arm64 ] || { echo "build-deb: cannot cross-build $arch on $host_arch" >&2; exit 2; }
    cross=(-DCMAKE_TOOLCHAIN_FILE="$PWD/tools/cmake/aarch64-linux-gnu.cmake")
  fi
  cmake -S . -B "$build_dir" -G Ninja "${cross[@]}" -DCMAKE_BUILD_TYPE=Release \
    "-DCMAKE_CXX_FLAGS_RELEASE=-O3 -DNDEBUG -g" "-DCMAKE_C_FLAGS_RELEASE=-O3 -DNDEBUG -g" \
    -DLINS_BUILD_BENCHMARKS=OFF -DLINS_PCH=OFF >/dev/null
}

if [ "$no_build" = 0 ]; then
  configure
  # shellcheck disable=SC2086  # --also is a space-separated target list
  cmake --build "$build_dir" -j"${LINS_JOBS:-2}" --target "${package_targets[@]}" $also
fi
[ -f "$build_dir/CPackConfig.cmake" ] || { echo "build-deb: no CPackConfig.cmake in $build_dir" >&2; exit 1; }
mkdir -p "$out"
work=$(mktemp -d "$out/.cpack.XXXXXX")
trap 'rm -rf "$work"' EXIT
# DEB_HOST_ARCH: dpkg-shlibdeps resolves the libraries of the target architecture's multiarch
# directory (/usr/lib/aarch64-linux-gnu) and their :arm64 packages.
DEB_HOST_ARCH=$arch cpack -G DEB --config "$build_dir/CPackConfig.cmake" -B "$work" >"$work/cpack.log" 2>&1 \
  || { cat "$work/cpack.log"; echo "build-deb: cpack failed" >&2; exit 1; }
# CPack names the debug package .ddeb (Ubuntu's convention); Debian's is .deb.
shopt -s nullglob
for f in "$work"/*.deb; do mv "$f" "$out/"; done
for f in "$work"/*.ddeb; do mv "$f" "$out/$(basename "$f" .ddeb).deb"; done
ls -l "$out"/linsd*_"$arch".deb
