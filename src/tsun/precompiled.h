// The headers nearly every file of tsun includes, compiled once per target (CMake's
// target_precompile_headers, in CMakeLists.txt): the standard library, fmt, TBB and Imath.
// Each file still includes what it uses; this only saves parsing them a hundred times.
#pragma once
#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <Imath/ImathBox.h>
#include <Imath/ImathMatrix.h>
#include <Imath/ImathVec.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>
