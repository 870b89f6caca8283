#pragma once
// Drag correlations for a sphere in a random array (suspension), as used by unresolved CFD-DEM
// (docs/formulas.md). phi = 1 - eps is the solid fraction, Re the particle Reynolds number as each
// correlation defines it. Pure functions, no state.
#include "core/names.hpp"

namespace cloglb::coupling {

// The drag closures of the unresolved coupling (drag_force in unresolved_coupling.hpp).
// koch_hill_integer_division: the study's Koch-Hill as a widely used CFD-DEM code evaluates it,
// with 135/64 written as an integer division (= 2), for comparisons with that code's results.
enum class DragLaw { koch_hill, koch_hill_integer_division, hill_koch_ladd, beetstra };
inline constexpr Named<DragLaw> kDragLawNames[] = {
    {DragLaw::koch_hill, "koch_hill"},
    {DragLaw::koch_hill_integer_division, "koch_hill_integer_division"},
    {DragLaw::hill_koch_ladd, "hill_koch_ladd"},
    {DragLaw::beetstra, "beetstra"}};

// Koch & Hill (2001), Hill, Koch & Ladd (2001), in the reference study's form (docs/formulas.md):
//   phi < 0.4:  F0 = (1 + 3 sqrt(phi/2) + (135/64) phi ln(phi) + 16.14 phi)
//                    / (1 + 0.681 phi - 8.48 phi^2 + 8.16 phi^3)
//   phi >= 0.4: F0 = 10 phi / eps^3
//   F3 = 0.0673 + 0.212 phi + 0.0232 / eps^5
// 135/64 is a real division; integer_division: the integer 2 a widely used implementation
// writes (F0 then about 1% higher at phi = 0.05-0.35, where phi ln phi < 0).
double koch_hill_f0(double phi, bool integer_division = false);
double koch_hill_f3(double phi);
// The factor F0 + F3 Re/2 of the drag F_d = 3 pi mu d eps^2 (F0 + F3 Re/2) (u_f - u_p), with
// Re = d eps |u_f - u_p| / nu (diameter-based: Koch & Hill define Re with the radius).
double koch_hill_factor(double phi, double reynolds, bool integer_division = false);

// The full Hill, Koch & Ladd (2001b, J. Fluid Mech. 448:243) fit in the form of Benyahia,
// Syamlal & O'Brien (2006, Powder Technol. 162:166), which joins its two Reynolds ranges where
// they meet. Re_a = a eps |u_f - u_p| / nu (radius-based, = Re/2 of koch_hill_factor); the
// blending weight w = exp(-10 (0.4 - phi) / phi) takes F0 and F2 to the dense limit 10 phi/eps^3:
//   F0 = (1-w) (1 + 3 sqrt(phi/2) + (135/64) phi ln phi + 17.14 phi)
//              / (1 + 0.681 phi - 8.48 phi^2 + 8.16 phi^3) + w 10 phi / eps^3
//   F1 = sqrt(2/phi) / 40 (phi <= 0.1),  0.11 + 5.1e-4 exp(11.6 phi) (phi > 0.1)
//   F2 = (1-w) (1 + 3 sqrt(phi/2) + (135/64) phi ln phi + 17.89 phi)
//              / (1 + 0.681 phi - 11.03 phi^2 + 15.41 phi^3) + w 10 phi / eps^3
//   F3 = 0.9351 phi + 0.03667 (phi < 0.0953),  0.0673 + 0.212 phi + 0.0232 / eps^5 (otherwise)
//   F = F0 + F1 Re_a^2 below the Re_a where it meets F2 + F3 Re_a, F2 + F3 Re_a above;
//   phi <= 0.01: F = 1 + (3/8) Re_a (Oseen) until it meets F2 + F3 Re_a.
// (The reference study's Koch-Hill above is the review's variant: 16.14, no blending, F0 + F3 Re_a;
// this F0 is 2-4% higher at phi = 0.1-0.3.) Same normalisation and Re as koch_hill_factor.
double hill_koch_ladd_factor(double phi, double reynolds);

// Beetstra, van der Hoef & Kuipers (2007), as F / (3 pi mu d eps U) (docs/formulas.md):
//   10 phi/eps^2 + eps^2 (1 + 1.5 sqrt(phi))
//   + [0.413 Re / (24 eps^2)] (1/eps + 3 eps phi + 8.4 Re^-0.343) / (1 + 10^(3 phi)
//   Re^-(1+4phi)/2),
// Re = eps rho d |v| / mu.
double beetstra_factor(double phi, double reynolds);

}  // namespace cloglb::coupling
