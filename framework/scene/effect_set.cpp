#include "effect_set.h"

namespace rst {

effect_set pipeline_effects(const effects& e) {
  effect_set f;
  f.clipping = e.clipping;
  f.wireframe = e.wireframe;
  if (e.wireframe) return f;
  f.visibility = e.visibility;
  f.multisample = e.msaa > 1;
  f.texture = e.texture;
  const bool lit = e.lighting == lighting::blinn_phong;
  switch (e.shading) {
    case shading::none: f.shade = shade_model::none; break;
    case shading::flat: f.shade = lit ? shade_model::flat_lit : shade_model::flat; break;
    case shading::gouraud: f.shade = lit ? shade_model::gouraud_lit : shade_model::none; break;
    case shading::phong: f.shade = lit ? shade_model::phong_lit : shade_model::none; break;
  }
  return f;
}

}  // namespace rst
