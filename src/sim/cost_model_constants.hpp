#pragma once
// Written by validation/speed_accuracy/report.py from results.json: do not edit by hand
// (tests/sim/check_cost_constants.py recomputes them and fails when they disagree).
// CPU seconds on one core of the project's 2-core machine: per cell update, per marker and
// forcing iteration (a proxy for all the per-particle work of a resolved step), per particle
// and DEM sub-step (the DEM benchmark), per particle and entry of its unresolved map.
namespace cloglb::sim {

constexpr double kPerCell = 3.208e-08, kPerMarkerIteration = 6.968e-07,
                 kPerSubstep = 1.697e-07, kPerMapEntry = 2.930e-08;

// The solved forcing's mean conjugate-gradient iterations per fluid step on the base rung's
// demo (6 cells per diameter, 5 ms); its set-up costs another 1.5 sweeps.
constexpr double kSolvedForcingIterations = 2.58;

// The resolved drag's error on simple cubic arrays against Zick & Homsy (1982) at c = 0.125
// and 0.343, measured by the same study (rungs.cpp array), by cells per diameter.
struct DragError {
  double cells_per_diameter, dilute, dense;
};
constexpr DragError kDragErrors[] = {
    {4, -0.0883, -0.1603},
    {6, 0.0053, -0.0579},
    {8, 0.0017, -0.0255},
    {12, -0.0003, -0.0039},
    {16, -0.0011, 0.0004},
};

}  // namespace cloglb::sim
