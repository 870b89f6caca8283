#pragma once
// One contact's force and torques, composed from the table's sub-models (dem/contact_table.hpp):
// Hertz normal force with viscoelastic damping, then Mindlin tangential friction and rolling
// friction where the model has them. Shared by the pair kernel (kernels/dem_pairs.hpp) and the
// walls (dem/dem_system.cpp).
#include <Eigen/Core>

#include "dem/contact_table.hpp"

namespace cloglb::dem {

// The springs a contact carries from step to step; reset when the contact ends. Kept only when a
// model needs them (tangential friction, EPSD rolling friction): with both off a pair holds none.
struct ContactSprings {
  Eigen::Vector3d shear = Eigen::Vector3d::Zero();    // Mindlin tangential displacement
  Eigen::Vector3d rolling = Eigen::Vector3d::Zero();  // EPSD spring torque
};

// Force and torques of one contact: F on the first body (-F on the second).
struct ContactResult {
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), Ti = Eigen::Vector3d::Zero(),
                  Tj = Eigen::Vector3d::Zero();
};

// The two bodies at a contact: velocities, angular velocities and radii (radius_j = 0: a wall,
// at rest). n is the unit normal from body i towards body j.
struct ContactBodies {
  Eigen::Vector3d v_i, v_j, w_i, w_j;
  double radius_i = 0, radius_j = 0;
};

// The contact's force at `overlap` (> 0) with effective radius R, reduced mass m and the rolling
// inertia of the pair; springs may be null when the model keeps none.
ContactResult contact_force(const ContactBodies& b, const Eigen::Vector3d& n, double overlap,
                            double R, double m, ContactSprings* springs, double rolling_inertia,
                            const ContactModel& model, double dt);

}  // namespace cloglb::dem
