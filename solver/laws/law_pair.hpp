// The two instances of one contact law a run uses: particle–particle and
// particle–wall (its own friction, the wall's moduli), plus optional per-wall laws.
#pragma once
#include <cstddef>
#include <vector>

namespace fbvv::laws {

template <class Model>
struct LawPair {
  using model_type = Model;
  Model particle;  ///< particle–particle
  Model wall;      ///< particle–wall (its own friction, rigid-wall moduli)
  /// Per-wall laws (walls of a finite stiffness: E*, G* of the particle and the wall's
  /// material); empty, or one per wall. Walls without an entry use `wall`.
  std::vector<Model> walls = {};

  /// The particle–wall law of wall w.
  const Model& wall_law(std::size_t w) const { return w < walls.size() ? walls[w] : wall; }
  /// The law of a pair (w < 0) or of wall w.
  const Model& law_of(int w) const {
    return w < 0 ? particle : wall_law(static_cast<std::size_t>(w));
  }
};

}  // namespace fbvv::laws
