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
  // The inverse, used for the wall density of the Adami model; clamped at vanishing density.
  double density(double p) const {
    const double b = c_m_s * c_m_s * rho0_kg_m3 / gamma;
    const double ratio = 1 + p / b;
    return ratio > 0 ? rho0_kg_m3 * std::pow(ratio, 1 / gamma) : 1e-3 * rho0_kg_m3;
  }
};

}  // namespace twinmix::sph
