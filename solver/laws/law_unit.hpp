// What one contact law provides, as one unit (one .hpp/.cpp pair in solver/laws/ and
// one line in registry.hpp): the force loop of the DEM (dem/dem_system.cpp), the case
// reader and checks (io/), the stability rule (io/contact_time_scale.cpp), the system
// builder (sim/) and the peer-code export (fbvv bench) ask the unit, never restate it.
//
// DEM face (inline in the unit's header: it is the force loop's hot path):
//   Model                      the verified contact physics (solver/contact/)
//   Coefficients               what depends only on the pair's masses and radii,
//                              computed once per pair of particle types
//   coefficients(m, masses)    those values for one pair of types (or a type on a wall)
//   range(m)                   largest surface gap at which an unbonded pair acts [m]
//   out_of_reach(m, d2, rsum, state)  cheap test on the centre distance^2 (no sqrt)
//   interacts(m, overlap, R*, state)  exact test once the overlap is known
//   force(m, c, g, state, t, dt)      force on i; advances the pair's history
//   elastic_energy(m, g, state)       stored energy of the contact [J]
// Case face (the unit's .cpp, compiled with io/):
//   kModel, kDescription, kKeys       contact.model value, its words, its own [contact] keys
//   selected_by(case)                 this unit runs the case
//   read_keys(table, contact)         reads its keys (the others' are refused by name)
//   check(case, checker)              its physical checks, naming the key
//   contact_duration(case, collision, scale)   its contact time and formula
//   build(case)                       the particle and wall laws of the case
//   liggghts_variables(case, m, out)  constants for the LIGGGHTS decks of fbvv bench
//   kFormsAgglomerates                cohesive: the agglomerate analysis runs by default
//   kNeedsYoungsModulus               material.youngs_modulus is a required key
#pragma once
#include <concepts>
#include <iosfwd>
#include <string_view>

#include "solver/contact/contact_geometry.hpp"
#include "solver/laws/law_pair.hpp"
#include "solver/laws/pair_masses.hpp"
#include "solver/laws/pair_state.hpp"

namespace fbvv::io {
struct Case;
struct WallSpec;
struct ContactSettings;
struct Collision;
struct ContactTimeScale;
class TableReader;
class Checker;
}  // namespace fbvv::io

namespace fbvv::laws {

template <class U>
concept ContactLawUnit = requires(const typename U::Model& m, const PairMasses& pm,
                                  const typename U::Coefficients& c, contact::ContactGeometry& g,
                                  PairState& s, const io::Case& kase, io::TableReader& t,
                                  io::ContactSettings& cs, const io::Checker& ck,
                                  const io::Collision& k, io::ContactTimeScale& ts,
                                  std::ostream& out, double x) {
  // DEM face
  { U::coefficients(m, pm) } -> std::same_as<typename U::Coefficients>;
  { U::range(m) } -> std::same_as<double>;
  { U::out_of_reach(m, x, x, s) } -> std::same_as<bool>;
  { U::interacts(m, x, x, s) } -> std::same_as<bool>;
  { U::force(m, c, g, s, x, x) } -> std::same_as<contact::ContactForce>;
  { U::elastic_energy(m, g, s) } -> std::same_as<double>;
  // Case face
  { U::kModel } -> std::convertible_to<std::string_view>;
  { U::kDescription } -> std::convertible_to<std::string_view>;
  { U::selected_by(kase) } -> std::same_as<bool>;
  { U::read_keys(t, cs) } -> std::same_as<void>;
  { U::check(kase, ck) } -> std::same_as<void>;
  { U::contact_duration(kase, k, ts) } -> std::same_as<void>;
  { U::build(kase) } -> std::same_as<LawPair<typename U::Model>>;
  { U::liggghts_variables(kase, x, out) } -> std::same_as<void>;
  { U::kFormsAgglomerates } -> std::convertible_to<bool>;
  { U::kNeedsYoungsModulus } -> std::convertible_to<bool>;
  U::kKeys.size();
};

/// No per-pair constants (a law that needs none).
struct NoCoefficients {};

}  // namespace fbvv::laws
