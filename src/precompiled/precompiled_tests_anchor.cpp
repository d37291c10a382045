// Translation unit that owns the precompiled header (see precompiled_tests.hpp); defines nothing.
