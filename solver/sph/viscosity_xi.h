// The factor xi of the Cleary (1998) viscous term, eq. (6).
#pragma once

namespace twinmix::sph {

// xi = d + 2 = 5 makes the continuum limit of the term the true viscosity. On the particle lattice
// the sum falls short of the integral (by 4 % at h = 1.5 dp), so xi is calibrated: 5 times the
// ratio of the continuum value to the lattice sum of the term for simple shear u_x = y^2 on a
// simple cubic lattice of spacing dp, with the scene's h / dp and eta^2 / h^2 (docs/physics.md).
double calibrated_viscosity_xi(double h_over_dp, double eta2_over_h2);

}  // namespace twinmix::sph
