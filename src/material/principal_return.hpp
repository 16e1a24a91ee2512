#pragma once
// What a return mapping in principal stresses gives back (model.md 3.3): the returned principal
// stresses, the principal plastic strain increment and the region of the surface reached.
#include <cstdint>

namespace wheelsoil {

// The returns' bound of round-off, relative to the stress scale: a trial whose yield function lies
// below it is elastic. A yield function is a sum of a few products of stresses, so its round-off
// is a few 1e-16 of the scale; 1e-12 lies far above it and far below any violation that matters.
inline constexpr double kReturnRoundOff = 1e-12;

struct IsotropicModuli {
  double bulk = 0.0;   // K, Pa
  double shear = 0.0;  // G, Pa
};

// Which part of the surface a return reached: none (elastic), a plane, an edge of two planes, or
// a corner of three (the apex of the cone, or a corner of the cut-off).
enum class ReturnRegion : std::uint8_t { elastic = 0, plane = 1, edge = 2, apex = 3 };

struct PrincipalReturn {
  double stress[3];         // returned principal stresses, in the order of the trial
  double plastic_strain[3]; // principal plastic strain increment D^-1 (s_trial - s)
  ReturnRegion region = ReturnRegion::elastic;
};

// r.plastic_strain = D^-1 (trial - r.stress), with D^-1 = I / (2G) - (K - 2G/3) / (2G 3K) 1 x 1.
inline void set_plastic_strain(const IsotropicModuli& m, const double trial[3], PrincipalReturn& r) {
  const double g2 = 2.0 * m.shear, lambda = m.bulk - m.shear * 2.0 / 3.0;
  const double ds[3] = {trial[0] - r.stress[0], trial[1] - r.stress[1], trial[2] - r.stress[2]};
  const double volumetric = lambda / (g2 * 3.0 * m.bulk) * (ds[0] + ds[1] + ds[2]);
  for (int d = 0; d < 3; ++d) r.plastic_strain[d] = ds[d] / g2 - volumetric;
}

}  // namespace wheelsoil
