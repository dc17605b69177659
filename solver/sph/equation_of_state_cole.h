// Cole (1948) equation of state, the paper's eq. (4): P = c^2 rho0 / gamma ((rho / rho0)^gamma - 1).
#pragma once

#include <cmath>

namespace twinmix::sph {

struct EquationOfStateCole {
  double rho0_kg_m3;
  double c_m_s;
  double gamma = 7;

  double pressure(double rho) const {
    const double b = c_m_s * c_m_s * rho0_kg_m3 / gamma;
    return b * (std::pow(rho / rho0_kg_m3, gamma) - 1);
  }
  // The density of the fluid at rest at depth d under gravity g (dP = rho g dd), from
  // g_depth = g d: (rho / rho0)^(gamma - 1) = 1 + (gamma - 1) g d / c^2.
  double hydrostatic_density(double g_depth_m2_s2) const {
    return rho0_kg_m3 * std::pow(1 + (gamma - 1) * g_depth_m2_s2 / (c_m_s * c_m_s), 1 / (gamma - 1));
  }
  // d rho / d rho_linear of that state: the factor (rho / rho0)^(2 - gamma) by which the
  // hydrostatic density gradient at density rho differs from the linearised rho0 g / c^2.
  double hydrostatic_gradient_scale(double rho) const {
    return std::pow(rho / rho0_kg_m3, 2 - gamma);
  }
  // The inverse, used for the wall density of the Adami model; clamped at vanishing density.
  double density(double p) const {
    const double b = c_m_s * c_m_s * rho0_kg_m3 / gamma;
    const double ratio = 1 + p / b;
    return ratio > 0 ? rho0_kg_m3 * std::pow(ratio, 1 / gamma) : 1e-3 * rho0_kg_m3;
  }
};

}  // namespace twinmix::sph
