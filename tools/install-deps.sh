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
echo "install-deps: all ${#packages[@]} packages present"
