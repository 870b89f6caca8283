#include "analysis/dlvo_wells.hpp"

#include <cmath>

namespace cloglb::analysis {

DlvoWells find_wells(const std::function<double(double)>& energy, double kT, double min_gap,
                     double max_gap) {
  const int n = 4000;
  std::vector<double> D(n), E(n);
  for (int k = 0; k < n; ++k) {
    D[k] = min_gap * std::pow(max_gap / min_gap, double(k) / (n - 1));
    E[k] = energy(D[k]);
  }
  return find_wells(D, E, kT);
}

DlvoWells find_wells(const std::vector<double>& D, const std::vector<double>& E, double kT) {
  const int n = int(D.size());
  DlvoWells w;
  int top = 0;
  for (int k = 1; k < n; ++k)
    if (E[k] > E[top]) top = k;
  // a barrier is a maximum with lower energy on both sides: closer in (the primary minimum) and
  // further out; at the ends of the scan there is none
  w.has_barrier = top > 0 && top < n - 1 && E[top] > E[0];
  w.barrier_gap = w.has_barrier ? D[top] : 0.0;
  w.barrier = E[top];
  const int from = w.has_barrier ? top : 0;
  int low = from;
  for (int k = from; k < n; ++k)
    if (E[k] < E[low]) low = k;
  w.secondary_gap = D[low];
  w.secondary = E[low];
  w.outer_gap = D[low];
  if (E[low] < -kT) {
    int k = low;
    while (k < n - 1 && E[k] < -kT) ++k;
    w.outer_gap = D[k];
  }
  return w;
}

}  // namespace cloglb::analysis
