#pragma once
// Episode records and summaries round their metrics alike, to 4 decimals: one definition for both
// (they also share a unity-build batch, where two private copies would collide).
#include <cmath>

namespace haif::eval {

inline double round4(double x) { return std::round(x * 10000.0) / 10000.0; }

}  // namespace haif::eval
