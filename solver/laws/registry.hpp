// The registration point of the contact laws: one line per law unit
// (RegisteredLaws below). Everything else is derived from it: the variant of law pairs
// a DEM system runs (visited exhaustively, outside the force loop), the unit of a
// law's physics type (a law missing here does not compile), and the case-file
// dispatch (contact.model values, keys, checks, contact duration, construction,
// peer-code constants). Adding a law: its unit (one .hpp/.cpp pair in this folder, see
// law_unit.hpp), one line below, and its tests.
#pragma once
#include <cstddef>
#include <iosfwd>
#include <string>
#include <tuple>
#include <type_traits>
#include <variant>
#include <vector>

#include "solver/laws/hertz_mindlin_law.hpp"
#include "solver/laws/hertz_mindlin_vdw_law.hpp"
#include "solver/laws/jkr_law.hpp"
#include "solver/laws/law_unit.hpp"
#include "solver/laws/linear_spring_dashpot_law.hpp"
#include "solver/laws/sintering_law.hpp"

namespace fbvv::laws {

template <ContactLawUnit... Units>
struct UnitList {
  using Variant = std::variant<LawPair<typename Units::Model>...>;
  using Tuple = std::tuple<Units...>;
  /// A variant of T<Unit> over the units (per-law data held beside the laws).
  template <template <class> class T>
  using Map = std::variant<std::monostate, T<Units>...>;
  static constexpr std::size_t size = sizeof...(Units);
  /// Position of the unit whose Model is M; size when none.
  template <class M>
  static constexpr std::size_t index_of_model() {
    std::size_t i = 0, found = size;
    ((std::is_same_v<typename Units::Model, M> && found == size ? (found = i, ++i) : ++i), ...);
    return found;
  }
};

// ---- The contact laws, one line each (the case-file dispatch takes the first unit
// ---- whose contact.model value and selected_by() match). ----
using RegisteredLaws = UnitList<LinearSpringDashpotLaw,  // contact.model = "linear"
                                HertzMindlinVdwLaw,      // "hertz_mindlin" + [cohesion]
                                HertzMindlinLaw,         // "hertz_mindlin"
                                SinteringLaw,            // "linear" + [sintering]/[cohesion]
                                JkrLaw>;                 // "jkr"

/// The law pair a run uses: one alternative per registered law.
using ContactLaws = RegisteredLaws::Variant;

/// The unit of a law's physics type (fails to compile for a law not registered).
template <class Model>
struct UnitOfModel {
  static constexpr std::size_t index = RegisteredLaws::index_of_model<Model>();
  static_assert(index < RegisteredLaws::size, "contact law not registered in RegisteredLaws");
  using type =
      std::tuple_element_t<(index < RegisteredLaws::size ? index : 0), RegisteredLaws::Tuple>;
};
template <class Model>
using UnitOf = typename UnitOfModel<Model>::type;

using SinteringLaws = LawPair<contact::SinteringLinear>;
using JkrLaws = LawPair<contact::JkrDem>;

/// Some registered unit runs the case.
bool selects_some_law(const io::Case& c);
/// The contact.model values with a registered unit that runs the case as it is
/// otherwise (its [sintering], [cohesion], ...): for messages.
std::vector<std::string> models_running(const io::Case& c);
/// The laws of a case (the one registered unit that selects it).
ContactLaws make_contact_laws(const io::Case& c);
/// Allowed values of contact.model, in registration order.
std::vector<std::string> contact_model_names();
/// Reads the [contact] keys of `model` (a contact_model_names() value) and refuses the
/// keys of the other models by name, saying which model they belong to.
void read_contact_law_keys(const std::string& model, io::TableReader& t, io::ContactSettings& c);
/// The checks of the case's law (naming the key).
void check_contact_law(const io::Case& c, const io::Checker& ck);
/// Duration and formula of collision k under the case's law.
void contact_duration(const io::Case& c, const io::Collision& k, io::ContactTimeScale& t);
/// LIGGGHTS variables of the case's law (fbvv bench --export-liggghts).
void liggghts_variables(const io::Case& c, double particle_mass, std::ostream& out);
/// The first unit of contact.model = `model` is built from moduli (E is required).
bool needs_youngs_modulus(const std::string& model);
/// The case's law is cohesive: the agglomerate analysis runs without being asked.
bool forms_agglomerates(const io::Case& c);

}  // namespace fbvv::laws

namespace fbvv::dem {
using laws::ContactLaws;
using laws::JkrLaws;
using laws::LawPair;
using laws::SinteringLaws;
}  // namespace fbvv::dem
