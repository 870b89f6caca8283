#pragma once
// Written by validation/speed_accuracy/report.py from results.json: do not edit by hand
// (tests/sim/check_cost_constants.py recomputes them and fails when they disagree).
// CPU seconds on one core of the project's 2-core machine: per cell update, per marker and
// forcing iteration (a proxy for all the per-particle work of a resolved step), per particle
// and DEM sub-step (the DEM benchmark), per particle and smoothing-stencil cell.
namespace cloglb::sim {

constexpr double kPerCell = 5.445e-08, kPerMarkerIteration = 5.176e-07,
                 kPerSubstep = 1.830e-07, kPerStencilCell = 5.874e-08;

// The solved forcing's mean conjugate-gradient iterations per fluid step on the base rung's
// demo (6 cells per diameter, 5 ms); its set-up costs another 1.5 sweeps.
constexpr double kSolvedForcingIterations = 4.70;

// The resolved drag's error on simple cubic arrays against Zick & Homsy (1982) at c = 0.125
// and 0.343, measured by the same study (rungs.cpp array), by cells per diameter.
struct DragError {
  double cells_per_diameter, dilute, dense;
};
constexpr DragError kDragErrors[] = {
    {4, -0.3302, -0.3152},
    {6, -0.0080, -0.0558},
    {8, 0.0020, -0.0018},
    {12, -0.0024, -0.0008},
    {16, -0.0009, 0.0022},
};

}  // namespace cloglb::sim
