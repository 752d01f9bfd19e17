// rollbench tests — the one-place probe's registry entry: the header registry.hpp includes when
// compiled with ROLLBENCH_EXTRA_LAWS_HEADER naming this file (tests/one_place/CMakeLists.txt).
#pragma once

#include "probe_law.hpp"

#define ROLLBENCH_EXTRA_ROLLING_LAWS , OnePlaceProbe
