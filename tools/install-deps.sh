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
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# An independent MAVLink implementation for the pose-stream cross-check (tests/pipeline):
# node-mavlink from the npm registry, into /opt/lins-node (idempotent).
if command -v npm >/dev/null 2>&1 && [ ! -d /opt/lins-node/node_modules/node-mavlink ]; then
  mkdir -p /opt/lins-node
  npm install --prefix /opt/lins-node --no-audit --no-fund --silent node-mavlink@2.3.0 >/dev/null 2>&1 \
    || echo "install-deps: warning: npm install node-mavlink failed (the MAVLink cross-check will skip)"
fi
echo "install-deps: all ${#packages[@]} packages present"
