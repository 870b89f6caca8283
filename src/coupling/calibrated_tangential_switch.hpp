#pragma once
// Written by validation/lubrication/calibrate_tangential (its report:
// validation/lubrication/tangential.md); do not edit. The solved forcing's lubrication switch for
// the tangential modes in cells (coupling/lubrication.hpp), Roma's kernel, the markers' slip
// length, calibrated retraction.
namespace cloglb::coupling {
inline constexpr double kSolvedForcingTangentialCutoffCells = 0.174;
inline constexpr double kSolvedForcingTangentialDepartureCells = 0.91;
}  // namespace cloglb::coupling
