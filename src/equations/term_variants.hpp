#pragma once
// The compile-time variants of the pair terms, each a named choice rather than a bare bool: an equation
// group is instantiated once per combination a run can ask for (template_switch.hpp picks it once per
// sweep), so the pair loop carries no branch per pair.
namespace gs {

// The viscous part of Eq. (2): the laminar term alone, or with the sub-particle-scale stress of
// Section 3.3 and the velocity gradient the closure reads.
enum class Turbulence { Laminar, SubParticleStress };
// The skeleton's share of Eq. (2)'s pressure term where the porosity changes: as printed, or vertical,
// as grad phi is in a horizontally layered bed (sph_terms.hpp, pressure_term).
enum class SkeletonForce { AsPrinted, Vertical };
// grad_a W_ab as it is, or corrected by L_a (kernel_correction.hpp), in the viscous and stress terms.
enum class KernelGradient { Plain, Corrected };
// Eq. (2)'s symmetric pressure gradient, or the Taylor-series-consistent one (corrected_terms.hpp).
enum class PressureGradient { Symmetric, Consistent };
// Continuity (Eq. 1) as printed, or with the density diffusion of delta-SPH between fluid particles
// (sph_terms.hpp, density_diffusion_term; wcsph.density_diffusion, not in the paper).
enum class DensityDiffusion { Off, Delta };

}  // namespace gs
