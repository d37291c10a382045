// Precompiled header for the GoogleTest programs: the library set plus gtest (see precompiled.hpp).
#pragma once
#pragma GCC system_header

#include "precompiled.hpp"

#include <random>

#include <gtest/gtest.h>
