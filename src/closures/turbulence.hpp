#pragma once
// Sub-particle-scale turbulence (paper Section 3.3): the eddy viscosity nu_t = l_m^2 |S| of the
// resolved strain rate S, with the three-layer mixing length of Eq. (7) or Smagorinsky's l_m = C_s l0,
// and the stress it gives in the sign convention of Eq. (2), tau = rho <u'w'> = -2 rho nu_t S.
// The isotropic part of the sub-particle stress is left to the pressure.
#include <cmath>

#include "closures/mixing_length.hpp"
#include "equations/sph_terms.hpp"

namespace gs {

enum class TurbulenceModel { MixingLength, Smagorinsky, None };

struct TurbulenceClosure {
  TurbulenceModel model = TurbulenceModel::MixingLength;
  MixingLength mixing;              // Eq. (7), for MixingLength
  double smagorinsky_length = 0.0;  // C_s l0, for Smagorinsky

  [[nodiscard]] double length(double z) const {
    switch (model) {
      case TurbulenceModel::MixingLength:
        return mixing(z);
      case TurbulenceModel::Smagorinsky:
        return smagorinsky_length;
      case TurbulenceModel::None:
        return 0.0;
    }
    return 0.0;
  }
  // |S| = sqrt(2 S_ij S_ij) in the x-z plane.
  [[nodiscard]] static double strain_rate(const VelocityGradient& g) {
    const double sxz = 0.5 * (g.dudz + g.dwdx);
    return std::sqrt(2.0 * (g.dudx * g.dudx + g.dwdz * g.dwdz + 2.0 * sxz * sxz));
  }
  [[nodiscard]] double eddy_viscosity(const VelocityGradient& g, double z) const {
    const double l = length(z);
    return l * l * strain_rate(g);
  }
  [[nodiscard]] Stress stress(double rho, const VelocityGradient& g, double z) const {
    const double k = -2.0 * rho * eddy_viscosity(g, z);
    return {k * g.dudx, k * 0.5 * (g.dudz + g.dwdx), k * g.dwdz};
  }
};

}  // namespace gs
