#pragma once
// The wells of a DLVO energy profile E(D) (dem/dlvo.hpp) that the event detection classifies gaps
// against (the study's Figure 3): the energy barrier (maximum at D_b), the secondary
// minimum beyond it (E_s at D_s), and the outer edge D_o of the secondary well, where the energy
// rises back above -kT (a particle held by less than its thermal energy is not held). A gap is in
// the primary minimum inside the barrier (D < D_b, contact included), in the secondary minimum
// for D_b <= D < D_o, and free beyond. Without a barrier (attraction everywhere) the whole
// attractive range below D_o is the primary minimum.
#include <functional>
#include <vector>

#include "core/names.hpp"

namespace cloglb::analysis {

enum class Well { free = 0, secondary = 1, primary = 2 };
inline constexpr Named<Well> kWellNames[] = {
    {Well::free, "free"}, {Well::secondary, "secondary"}, {Well::primary, "primary"}};
inline const char* to_string(Well w) { return name_of(kWellNames, w); }

struct DlvoWells {
  bool has_barrier = false;
  double barrier_gap = 0, barrier = 0;      // m, J
  double secondary_gap = 0, secondary = 0;  // m, J
  double outer_gap = 0;                     // m
};

// Scans E on a logarithmic grid from min_gap to max_gap (the DLVO range).
DlvoWells find_wells(const std::function<double(double gap)>& energy, double kT, double min_gap,
                     double max_gap);
// The same from a sampled profile E[k] at gaps D[k] (ascending).
DlvoWells find_wells(const std::vector<double>& D, const std::vector<double>& E, double kT);

inline Well classify(double gap, const DlvoWells& w) {
  if (gap < w.barrier_gap) return Well::primary;
  if (gap < w.outer_gap) return w.has_barrier ? Well::secondary : Well::primary;
  return Well::free;
}

}  // namespace cloglb::analysis
