// Translation unit that owns the precompiled header (see precompiled.hpp); defines nothing.
