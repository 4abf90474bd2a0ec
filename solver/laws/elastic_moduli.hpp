// Effective moduli of the contacts of a case (Hertz contact theory): E*, G* of two
// particles of the case's material, and of a particle on a wall (rigid, of the
// particles' material, or of its own E_w, nu_w; walls[].material). The one place the
// laws built from moduli (Hertz-Mindlin, JKR) combine them.
#pragma once

namespace fbvv::io {
struct Case;
struct WallSpec;
}  // namespace fbvv::io

namespace fbvv::laws {

struct EffectiveModuli {
  double youngs = 0;  ///< E* [Pa]
  double shear = 0;   ///< G* [Pa]
};

/// Two particles of the case's material.
EffectiveModuli particle_pair_moduli(const io::Case& c);
/// A particle on a rigid wall (only the particle deforms).
EffectiveModuli rigid_wall_moduli(const io::Case& c);
/// A particle on wall w (its material: rigid, the particles', or its own).
EffectiveModuli wall_moduli(const io::Case& c, const io::WallSpec& w);

}  // namespace fbvv::laws
