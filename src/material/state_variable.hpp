#pragma once
// A model's per-element state as named variables, so that the remap of an ALE soil (model.md
// 2.10) moves every history a model keeps without knowing the model: the variable's name, its
// element_count values and how it is remapped.
namespace wheelsoil {

// How a per-element value moves with the material (solver/swept_remap.hpp):
//   per_volume: an intensive value per unit volume (stress, strain, hereditary integral);
//   per_mass: an intensive value per unit mass;
//   extensive: the element's total (a dissipated energy, J/m);
//   kept: not remapped (a flag the next update sets again).
enum class RemapKind { per_volume, per_mass, extensive, kept };

struct StateVariable {
  const char* name;  // a static string
  double* values;    // one per element
  RemapKind remap;
};

}  // namespace wheelsoil
