# Cross-compiling linsd for 64-bit Arm (Debian arm64) on an amd64 Debian 12 with multiarch:
#   cmake -S . -B build-arm64 -G Ninja -DCMAKE_TOOLCHAIN_FILE=tools/cmake/aarch64-linux-gnu.cmake
# The compilers come from crossbuild-essential-arm64, the libraries are Debian's ':arm64'
# packages in /usr/lib/aarch64-linux-gnu (tools/install-deps.sh installs both). Header-only
# packages (Eigen) are architecture-independent and found in /usr/share as usual.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
# Multiarch: CMake searches <prefix>/lib/aarch64-linux-gnu (and its cmake/ package folders)
# first; the amd64 libraries in /usr/lib/x86_64-linux-gnu are never on the search path.
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
# pkg-config (libpcap) must read the arm64 .pc files: Debian's triplet wrapper does that.
set(PKG_CONFIG_EXECUTABLE aarch64-linux-gnu-pkg-config CACHE FILEPATH "pkg-config for arm64")
# libyaml-cpp-dev is not co-installable for two architectures in Debian 12 (not Multi-Arch:
# same), so tools/install-deps.sh unpacks its arm64 build (CMake package files and the library)
# under /opt/lins-arm64 instead of installing it over the amd64 one; the run-time library is the
# installed libyaml-cpp0.7:arm64.
list(APPEND CMAKE_PREFIX_PATH /opt/lins-arm64/usr)
# Test programs built here run under user-mode emulation (qemu-user), e.g. for ctest.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64)
