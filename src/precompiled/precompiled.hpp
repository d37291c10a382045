// Precompiled header (GCC builds only; LINS_PCH): the standard library and Eigen headers that
// most translation units include, parsed once per build instead of once per file (measured:
// about 10 % of a clean build's compile time, 1-3 s of the 11-15 s a typical file takes here).
// Nothing here may depend on a project macro. Every file still includes what it uses; a build
// with -DLINS_PCH=OFF, and the clang fuzz build, which never uses it, compile without it.
#pragma once
#pragma GCC system_header

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
