// Per-type-pair constants of a contact law: the masses, radius and law coefficients
// (e.g. the dashpots eta = 2 gamma sqrt(k m*)) of every pair of particle types and of
// every type on every wall, computed once per particle set instead of per contact.
// A type is one (radius, mass, fixed) triple (DemSystem::assign_particle_types).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "solver/laws/pair_masses.hpp"

namespace fbvv::dem {

template <class Unit>
struct PairTable {
  struct Entry {
    laws::PairMasses masses;
    typename Unit::Coefficients coefficients{};
  };
  std::size_t types = 0;         ///< particle types; 0: no table (constants per contact)
  std::vector<Entry> pairs;      ///< [type_i * types + type_j]
  std::vector<Entry> walls;      ///< [wall * types + type]
  std::uint64_t generation = 0;  ///< the type assignment it was built for
};

}  // namespace fbvv::dem
