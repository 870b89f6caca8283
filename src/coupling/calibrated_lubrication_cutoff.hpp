#pragma once
// Written by validation/lubrication/calibrate_cutoff (its report: validation/lubrication/calibration.md);
// do not edit. The lubrication cutoff h_c in cells, Roma's kernel, forcing solved with the markers' slip
// length, calibrated retraction.
namespace cloglb::coupling {
inline constexpr double kSolvedForcingCutoffCells = 0.547;
}  // namespace cloglb::coupling
