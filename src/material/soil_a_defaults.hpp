#pragma once
// The defaults of the soil models: soil A of the thesis (Table 6.2), E2 = 1600 psi, nu = 0.185,
// and, for the elasto-plastic models, undrained clay (docs/plastic-soil.md): its cone index over
// a cone factor of 15, 80 psi / 15 = 36.8 kPa, frictionless (Tresca).

namespace wheelsoil {

inline constexpr double kPsiInPascal = 6894.757293168361;             // 1 psi, Pa
inline constexpr double kSoilAYoungsModulus = 1600.0 * kPsiInPascal;  // Pa
inline constexpr double kSoilAPoisson = 0.185;                         // -
inline constexpr double kSoilAUndrainedStrength = 80.0 * kPsiInPascal / 15.0;  // Pa

}  // namespace wheelsoil
