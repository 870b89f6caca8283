#pragma once
// The DEM's pair-force loop over plain arrays: the particle columns (structure of arrays), the
// neighbour list's pairs and their contact histories. Each pair's force is the contact's (when
// the spheres overlap, dem/contact.hpp) and DLVO's (below its range), summed in that order; it
// goes into a per-thread buffer of forces and torques. The pair resistance (lubrication) is not a
// force here: the integrator solves it implicitly (kernels/resistance_solve.hpp). No allocation,
// no I/O.
#include <cstddef>
#include <utility>

#include "dem/box.hpp"
#include "dem/contact.hpp"
#include "dem/contact_table.hpp"
#include "dem/dlvo.hpp"

namespace cloglb::kernels {

// The particle columns the pair forces read (each of the particle count's length).
struct DemBodies {
  const double* position[3];
  const double* velocity[3];
  const double* omega[3];
  const double* radius;
  const double* mass;
  const int* type;
};

// The neighbour list's pairs (i < j) and the histories kept per pair, in the list's order.
struct DemPairs {
  const std::pair<int, int>* ij;
  std::size_t count;
  char* active;                  // in contact at the last evaluation
  dem::ContactSprings* springs;  // null when no model keeps springs
};

// The pair laws and what they need.
struct DemPairLaws {
  const dem::ContactTable* table;
  const dem::Box* box;
  const dem::DlvoParams* dlvo;  // null: no DLVO
  double dlvo_range;            // m: DLVO is zero beyond (its switch-off's end)
  double dt;                    // DEM step (s)
};

// Force of pair k on its first particle, and the torques on both, into r; updates the pair's
// history. Returns false, r left zero, for a pair neither in contact nor within the DLVO range.
bool dem_pair_force(const DemBodies& b, const DemPairs& pairs, const DemPairLaws& laws,
                    std::size_t k, dem::ContactResult& r);

// Adds every pair's force and torques to `buffer` ([6][particles]: force x, y, z, torque x, y,
// z): +F on i, -F on j. Called inside a parallel region it shares the pairs among the threads
// (static schedule, each thread its own buffer); outside one it runs them all.
void accumulate_dem_pair_forces(const DemBodies& b, const DemPairs& pairs, const DemPairLaws& laws,
                                int particles, double* buffer);

}  // namespace cloglb::kernels
