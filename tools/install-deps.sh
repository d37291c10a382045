#!/usr/bin/env bash
# Installs every Debian 12 package that linsd's build, tests, benchmarks and tools need.
# Idempotent: apt-get skips what is already installed. Run as root.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libboost-dev libboost-program-options-dev libboost-system-dev
  libpcap-dev libspdlog-dev libfmt-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libsystemd-dev
  clang clang-format clang-tidy libclang-rt-14-dev
  python3 python3-numpy python3-matplotlib
  file
  # The arm64 cross build and its tests under emulation (docs/packaging.md): Debian's cross
  # compilers, qemu-user, and the :arm64 builds of the libraries (multiarch; header-only ones
  # such as Eigen are architecture-independent). yaml-cpp: see below.
  crossbuild-essential-arm64 qemu-user
  libboost-program-options-dev:arm64 libpcap-dev:arm64 libspdlog-dev:arm64 libfmt-dev:arm64
  libyaml-cpp0.7:arm64 libgtest-dev:arm64 libbenchmark-dev:arm64
)
# The :arm64 packages need arm64 as a foreign architecture (dpkg multiarch).
if ! dpkg --print-foreign-architectures | grep -qx arm64; then
  dpkg --add-architecture arm64
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# libyaml-cpp-dev is not Multi-Arch: same in Debian 12, so its arm64 build cannot be installed
# beside the amd64 one: its arm64 .deb (CMake package files, headers) and the library's are
# unpacked, not installed, into /opt/lins-arm64 (tools/cmake/aarch64-linux-gnu.cmake looks there),
# matching the installed libyaml-cpp0.7:arm64 (idempotent: redone only when that version changes).
arm64_prefix=/opt/lins-arm64
yaml_version=$(dpkg-query -W -f='${Version}' libyaml-cpp0.7:arm64)
if [ "$(cat "$arm64_prefix/.yaml-cpp-version" 2>/dev/null)" != "$yaml_version" ]; then
  debs=$(mktemp -d)
  download() {
    (cd "$debs" && apt-get download -qq -o APT::Sandbox::User=root \
       "libyaml-cpp-dev:arm64=$yaml_version" "libyaml-cpp0.7:arm64=$yaml_version")
  }
  download || { apt-get update -qq && download; }  # stale or cleaned package lists
  rm -rf "$arm64_prefix" && mkdir -p "$arm64_prefix"
  for deb in "$debs"/*.deb; do dpkg-deb -x "$deb" "$arm64_prefix"; done
  rm -rf "$debs"
  echo "$yaml_version" >"$arm64_prefix/.yaml-cpp-version"
fi
# An independent MAVLink implementation for the pose-stream cross-check (tests/pipeline):
# node-mavlink from the npm registry, into /opt/lins-node (idempotent).
if command -v npm >/dev/null 2>&1 && [ ! -d /opt/lins-node/node_modules/node-mavlink ]; then
  mkdir -p /opt/lins-node
  npm install --prefix /opt/lins-node --no-audit --no-fund --silent node-mavlink@2.3.0 >/dev/null 2>&1 \
    || echo "install-deps: warning: npm install node-mavlink failed (the MAVLink cross-check will skip)"
fi
echo "install-deps: all ${#packages[@]} packages present"
