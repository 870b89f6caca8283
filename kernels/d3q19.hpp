#pragma once
// D3Q19 lattice constants (Qian, d'Humieres & Lallemand 1992).
// Directions come in opposite pairs (1,2), (3,4), ..., (17,18) so that opposite(q) is a bit flip;
// halfway bounce-back and the TRT split rely on that pairing.
#include <cstdint>

namespace cloglb::d3q19 {

inline constexpr int Q = 19;
inline constexpr int cx[Q] = {0, 1, -1, 0, 0, 0, 0, 1, -1, 1, -1, 1, -1, 1, -1, 0, 0, 0, 0};
inline constexpr int cy[Q] = {0, 0, 0, 1, -1, 0, 0, 1, -1, -1, 1, 0, 0, 0, 0, 1, -1, 1, -1};
inline constexpr int cz[Q] = {0, 0, 0, 0, 0, 1, -1, 0, 0, 0, 0, 1, -1, -1, 1, 1, -1, -1, 1};
inline constexpr double w[Q] = {1.0 / 3,  1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18,
                                1.0 / 18, 1.0 / 18, 1.0 / 36, 1.0 / 36, 1.0 / 36,
                                1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36,
                                1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36};
inline constexpr double cs2 = 1.0 / 3.0;  // lattice speed of sound squared

constexpr int opposite(int q) { return q == 0 ? 0 : ((q & 1) ? q + 1 : q - 1); }

// Linear offset of the neighbour along c_q in an x-fastest array with row length sx and plane
// size sxy.
constexpr std::int64_t offset(int q, std::int64_t sx, std::int64_t sxy) {
  return cx[q] + cy[q] * sx + cz[q] * sxy;
}

}  // namespace cloglb::d3q19
