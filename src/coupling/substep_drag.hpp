#pragma once
// The fluid's drag on the part of a resolved particle's motion that its fluid step cannot see.
//
// A fluid step gives the immersed boundary the particle's velocity v_n at the start of the step;
// the force F_c it returns is held over the DEM sub-steps that follow, while contacts, DLVO and
// the lubrication solve change the velocity. The grid answers that change only in later steps.
// For motion slower than about eight fluid steps the delay is harmless; faster motion - a
// particle ringing on a stiff Hertz/DLVO contact (period about six fluid steps for a 5 um
// colloid held in the primary minimum) - meets a held force that lags it by more than a quarter
// period, and the "drag" then does positive work on it. Measured with an imposed oscillation
// next to a wall at 6 cells per diameter, the work the held F_c does per cycle corresponds to a
// damping of -1.9, -0.9, +0.5, +1.8 times 6 pi mu R at periods of 4, 6, 11 and 22 fluid steps
// (Stokes's value is +4.8 ... +2.6): without lubrication, such a particle was pumped (0.04 m/s
// rms) instead of coming to rest (docs/coupling-notes.md).
//
// Within the sub-steps the particle therefore also feels the drag of the motion the grid has not
// seen, -c (v - v_n) and -c_r (omega - omega_n), integrated exactly by the DEM. The
// coefficients are the dissipative parts of the oscillatory Stokes drag and torque at the
// fastest motion a fluid step of dt resolves, its Nyquist frequency pi/dt, with the Stokes layer
// delta = sqrt(2 nu dt / pi):
//   translation  c   = 6 pi mu R (1 + R/delta)         (Stokes 1851; Landau & Lifshitz, Fluid
//                                                        Mechanics, section 24, problem 5)
//   rotation     c_r = 8 pi mu R^3 (1 + R/(3 delta))   (steady rotation plus the boundary-layer
//                                                        shear mu omega R sin(theta) / delta)
// For faster motion the true drag is larger still, so these are lower bounds. The terms act on
// the departure from v_n and omega_n only: for motion the grid resolves they are of order c a dt,
// which vanishes as the grid is refined at fixed tau (c dt ~ dx), and the grid's own answer to
// the new velocity replaces them at the next step.
namespace cloglb::coupling {

struct SubstepDrag {
  double translational;  // c (N s/m)
  double rotational;     // c_r (N m s)
};

// For a sphere of radius R in a fluid of dynamic and kinematic viscosity mu, nu, with fluid steps
// of dt.
SubstepDrag substep_drag(double dynamic_viscosity, double kinematic_viscosity, double radius,
                         double fluid_dt);

}  // namespace cloglb::coupling
