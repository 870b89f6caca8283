#pragma once
// Written by validation/ibm_drag/calibrate_retraction (its report: validation/ibm_drag/calibration.md);
// do not edit. Marker retraction (cells) against cells per diameter, Roma's kernel, forcing solved.
namespace cloglb::coupling {
inline constexpr double kSolvedForcingRetraction[][2] = {
    {6, 0.5930},
    {8, 0.5189},
    {12, 0.4654},
    {16, 0.4391},
};
}  // namespace cloglb::coupling
