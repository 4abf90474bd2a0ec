// Case-file dispatch over the registered contact-law units (see registry.hpp).
#include "solver/laws/registry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <ostream>

#include "common/error.hpp"
#include "solver/io/case.hpp"
#include "solver/io/toml_reader.hpp"

namespace fbvv::laws {
namespace {

template <class F>
void for_each_unit(F&& f) {
  [&]<class... Us>(UnitList<Us...>) { (f.template operator()<Us>(), ...); }(RegisteredLaws{});
}

/// Calls f.template operator()<Unit>() for the first unit that selects the case.
template <class F>
void with_selected_unit(const io::Case& c, F&& f) {
  bool done = false;
  for_each_unit([&]<class U>() {
    if (!done && U::kModel == c.contact.model && U::selected_by(c)) {
      done = true;
      f.template operator()<U>();
    }
  });
  if (!done)
    throw InputError(fmt::format(
        "contact.model = \"{}\": no registered contact law runs this case (allowed: {})",
        c.contact.model, fmt::join(contact_model_names(), ", ")));
}

}  // namespace

bool selects_some_law(const io::Case& c) {
  bool found = false;
  for_each_unit(
      [&]<class U>() { found = found || (U::kModel == c.contact.model && U::selected_by(c)); });
  return found;
}

std::vector<std::string> models_running(const io::Case& c) {
  std::vector<std::string> out;
  io::Case other = c;
  for (const std::string& m : contact_model_names()) {
    other.contact.model = m;
    if (selects_some_law(other)) out.push_back(m);
  }
  return out;
}

ContactLaws make_contact_laws(const io::Case& c) {
  std::optional<ContactLaws> out;
  with_selected_unit(c, [&]<class U>() { out.emplace(U::build(c)); });
  return std::move(*out);
}

std::vector<std::string> contact_model_names() {
  std::vector<std::string> names;
  for_each_unit([&]<class U>() {
    const std::string m(U::kModel);
    if (std::find(names.begin(), names.end(), m) == names.end()) names.push_back(m);
  });
  return names;
}

void read_contact_law_keys(const std::string& model, io::TableReader& t, io::ContactSettings& c) {
  // The keys of the first unit of this model are read; every other model's own keys
  // are refused, naming the model they belong to.
  std::vector<std::string_view> own;
  bool read = false;
  for_each_unit([&]<class U>() {
    if (read || U::kModel != model) return;
    read = true;
    own.assign(U::kKeys.begin(), U::kKeys.end());
    U::read_keys(t, c);
  });
  std::vector<std::string_view> refused;
  for_each_unit([&]<class U>() {
    if (U::kModel == model) return;
    for (std::string_view k : U::kKeys) {
      if (std::find(own.begin(), own.end(), k) != own.end() ||
          std::find(refused.begin(), refused.end(), k) != refused.end())
        continue;
      refused.push_back(k);
      t.forbid(k, fmt::format("it belongs to {} (contact.model = \"{}\"); this case uses \"{}\"",
                              U::kDescription, U::kModel, model));
    }
  });
}

void check_contact_law(const io::Case& c, const io::Checker& ck) {
  with_selected_unit(c, [&]<class U>() { U::check(c, ck); });
}

void contact_duration(const io::Case& c, const io::Collision& k, io::ContactTimeScale& t) {
  with_selected_unit(c, [&]<class U>() { U::contact_duration(c, k, t); });
}

void liggghts_variables(const io::Case& c, double particle_mass, std::ostream& out) {
  with_selected_unit(c, [&]<class U>() { U::liggghts_variables(c, particle_mass, out); });
}

bool needs_youngs_modulus(const std::string& model) {
  bool needs = false, found = false;
  for_each_unit([&]<class U>() {
    if (found || U::kModel != model) return;
    found = true;
    needs = U::kNeedsYoungsModulus;
  });
  return needs;
}

bool forms_agglomerates(const io::Case& c) {
  bool yes = false;
  with_selected_unit(c, [&]<class U>() { yes = U::kFormsAgglomerates; });
  return yes;
}

}  // namespace fbvv::laws
