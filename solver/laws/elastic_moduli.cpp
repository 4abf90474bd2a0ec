// Effective moduli of a case's contacts (see elastic_moduli.hpp).
#include "solver/laws/elastic_moduli.hpp"

#include <cmath>

#include "solver/contact/hertz_mindlin.hpp"
#include "solver/io/case.hpp"

namespace fbvv::laws {
namespace {

EffectiveModuli combine(double e_i, double nu_i, double e_j, double nu_j) {
  return {contact::effective_youngs_modulus(e_i, nu_i, e_j, nu_j),
          contact::effective_shear_modulus(e_i, nu_i, e_j, nu_j)};
}

}  // namespace

EffectiveModuli particle_pair_moduli(const io::Case& c) {
  const auto& m = c.material;
  return combine(m.youngs_modulus, m.poisson_ratio, m.youngs_modulus, m.poisson_ratio);
}

EffectiveModuli rigid_wall_moduli(const io::Case& c) {
  const auto& m = c.material;
  return combine(m.youngs_modulus, m.poisson_ratio, INFINITY, 0);
}

EffectiveModuli wall_moduli(const io::Case& c, const io::WallSpec& w) {
  const auto& m = c.material;
  switch (w.material) {
    case io::WallMaterial::particles:
      return particle_pair_moduli(c);
    case io::WallMaterial::own:
      return combine(m.youngs_modulus, m.poisson_ratio, w.youngs_modulus, w.poisson_ratio);
    case io::WallMaterial::rigid:
      break;
  }
  return rigid_wall_moduli(c);
}

}  // namespace fbvv::laws
