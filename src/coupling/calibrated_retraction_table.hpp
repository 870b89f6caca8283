#pragma once
// Written by `build/release/validation/ibm_drag/calibrate_retraction src/coupling/calibrated_retraction_table.hpp > validation/ibm_drag/calibration.md`;
// do not edit. Marker retraction (cells) against cells per diameter, Roma's kernel, forcing solved.
namespace cloglb::coupling {
inline constexpr double kSolvedForcingRetraction[][2] = {
    {6, 0.4123},
    {8, 0.3979},
    {12, 0.3746},
    {16, 0.3589},
};
}  // namespace cloglb::coupling
