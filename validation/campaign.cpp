// Campaign definitions, case generation and the resumable runner (campaign.hpp).
#include "validation/campaign.hpp"

#include <fmt/core.h>

#include <omp.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <sstream>

#include "common/error.hpp"
#include "results/atomic_dir.hpp"
#include "results/result_target.hpp"
#include "solver/io/case_file.hpp"
#include "solver/sim/progress.hpp"
#include "solver/sim/run_case.hpp"
#include "toml_input/hardened_toml.hpp"
#include "validation/campaign_lock.hpp"

namespace fbvv::validation {
namespace fs = std::filesystem;
namespace {

/// The table of "dotted.key" = value overrides at `key` of `t` (empty when absent).
io::TomlValue read_overrides(io::TableReader& t, std::string_view key) {
  const io::TomlValue* v = t.find(key);
  if (v == nullptr) return io::TomlValue(toml::table{});
  if (!v->is_table())
    t.fail(key, "expected a table of \"dotted.key\" = value overrides of the base case");
  return *v;
}

std::map<std::string, double> read_params(io::TableReader& t) {
  std::map<std::string, double> out;
  const io::TomlValue* v = t.find("params");
  if (v == nullptr) return out;
  if (!v->is_table()) t.fail("params", "expected a table of numbers");
  for (const auto& [k, x] : v->as_table()) {
    if (!x.is_integer() && !x.is_floating())
      t.fail_at(x, t.key_path("params") + "." + k,
                "expected a number, found " + io::describe_value(x));
    out[k] = x.is_integer() ? static_cast<double>(x.as_integer()) : x.as_floating();
  }
  return out;
}

/// A plain name (a folder and a command-line word): letters, digits, '-' and '_',
/// starting with a letter or a digit, at most 64 characters.
bool plain_name(const std::string& s) {
  if (s.empty() || s.size() > 64 || !std::isalnum(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin(), s.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_';
  });
}

/// InputError at `node` unless `key` is a dotted key without empty parts.
void check_dotted_key(io::TableReader& t, const io::TomlValue& node, const std::string& full_key,
                      const std::string& key) {
  bool ok = !key.empty() && key.front() != '.' && key.back() != '.' &&
            key.find("..") == std::string::npos;
  if (!ok)
    t.fail_at(node, full_key,
              "'" + key + "' is not a dotted case key (e.g. \"gas.mapping\": non-empty parts)");
}

/// Overrides of a variant at `key`: a non-empty table of dotted keys.
io::TomlValue read_variant_overrides(io::TableReader& v, const io::TomlValue& table,
                                     const std::string& full_key) {
  if (!table.is_table())
    v.fail_at(table, full_key,
              "expected a table of \"dotted.key\" = value overrides of the base case, found " +
                  io::describe_value(table));
  if (table.as_table().empty())
    v.fail_at(table, full_key,
              "is empty: give the \"dotted.key\" = value overrides the variant makes (or "
              "remove the table)");
  for (const auto& [k, x] : table.as_table()) check_dotted_key(v, x, full_key, k);
  return table;
}

CampaignVariant read_variant(io::TableReader& v, const CampaignDefinition& d) {
  CampaignVariant cv;
  cv.id = v.required_string("id", "the variant id (`fbvv validate --variant ID`)");
  if (!plain_name(cv.id))
    v.fail("id", "'" + cv.id +
                     "' is not a plain name: give letters, digits, '-' and '_', starting with a "
                     "letter or a digit (at most 64 characters): it names the variant's folder");
  for (const auto& other : d.variants)
    if (other.id == cv.id) v.fail("id", "variant '" + cv.id + "' is defined twice");
  cv.title = v.required_string("title", "one line saying what the variant changes");
  cv.description = v.required_string(
      "description", "which choice of the paper the variant changes and why that choice is open");
  cv.overrides = io::TomlValue(toml::table{});
  if (const io::TomlValue* set = v.find("set"))
    cv.overrides = read_variant_overrides(v, *set, v.key_path("set"));
  if (const io::TomlValue* u = v.find("unset")) {
    if (!u->is_array() || u->as_array().empty())
      v.fail("unset", "expected a non-empty array of dotted case keys to remove");
    for (const auto& x : u->as_array()) {
      if (!x.is_string())
        v.fail_at(x, v.key_path("unset"),
                  "expected a dotted case key (a string), found " + io::describe_value(x));
      const std::string key = x.as_string();
      check_dotted_key(v, x, v.key_path("unset"), key);
      if (std::find(cv.unset.begin(), cv.unset.end(), key) != cv.unset.end())
        v.fail_at(x, v.key_path("unset"), "'" + key + "' is listed twice");
      if (cv.overrides.as_table().count(key))
        v.fail_at(x, v.key_path("unset"),
                  "'" + key + "' is both removed (unset) and set by [variant.set]: choose one");
      cv.unset.push_back(key);
    }
  }
  if (const io::TomlValue* ts = v.find("tier_set")) {
    if (!ts->is_table() || ts->as_table().empty())
      v.fail("tier_set",
             "expected a non-empty table [variant.tier_set.<tier>] of per-tier overrides");
    for (const auto& [tier, x] : ts->as_table()) {
      const bool known = std::any_of(d.tiers.begin(), d.tiers.end(),
                                     [&](const CampaignTier& t) { return t.id == tier; });
      if (!known) {
        std::string allowed;
        for (const auto& t : d.tiers) allowed += (allowed.empty() ? "" : ", ") + t.id;
        v.fail_at(x, v.key_path("tier_set") + "." + tier,
                  fmt::format("'{}' is not a tier of the campaign; allowed: {}", tier, allowed));
      }
      cv.tier_overrides[tier] = read_variant_overrides(v, x, v.key_path("tier_set") + "." + tier);
    }
  }
  if (cv.overrides.as_table().empty() && cv.unset.empty())
    v.missing("set",
              "the overrides of the variant: a [variant.set] table of \"dotted.key\" = value "
              "(or `unset`, the keys it removes); a variant that changes nothing is the campaign");
  v.finish();
  return cv;
}

/// A case result is complete if its metrics.json reads back and was made from the
/// same case text (its provenance carries the text's hash) by the same build (commit,
/// "-dirty" marked), unless any build is accepted: results of other code run again.
bool complete(const fs::path& dir, const std::string& sha, bool any_build) {
  std::error_code ec;
  if (!fs::exists(dir / "metrics.json", ec)) return false;
  try {
    const auto p = results::read_case_result(dir).provenance;
    return p.case_sha256 == sha &&
           (any_build || p.git_commit == results::current_provenance("", 1).git_commit);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

const CampaignTier& CampaignDefinition::tier(const std::string& id) const {
  for (const auto& t : tiers)
    if (t.id == id) return t;
  std::string known;
  for (const auto& t : tiers) known += (known.empty() ? "" : ", ") + t.id;
  throw InputError(fmt::format("campaign {}: unknown tier '{}'; allowed: {}", name, id, known));
}

void set_seed_count(CampaignTier& tier, int n) {
  if (n < 1 || n > max_seed_count)
    throw InputError(fmt::format("--seeds {}: allowed 1 .. {} seeds per case", n, max_seed_count));
  std::vector<std::int64_t> seeds(tier.seeds.begin(),
                                  tier.seeds.begin() + std::min<std::size_t>(tier.seeds.size(), n));
  std::int64_t next =
      tier.seeds.empty() ? 1 : *std::max_element(tier.seeds.begin(), tier.seeds.end()) + 1;
  while (static_cast<int>(seeds.size()) < n) seeds.push_back(next++);
  tier.seeds = std::move(seeds);
}

const CampaignVariant& CampaignDefinition::variant(const std::string& id) const {
  for (const auto& v : variants)
    if (v.id == id) return v;
  std::string known;
  for (const auto& v : variants) known += (known.empty() ? "" : ", ") + v.id;
  throw InputError(
      fmt::format("campaign {}: unknown variant '{}'; allowed: {}", name, id,
                  known.empty() ? "none (the campaign defines no [[variant]])" : known));
}

std::string variant_folder(const CampaignTier& tier, const CampaignVariant* variant) {
  return variant ? tier.id + "-variant-" + variant->id : tier.id;
}

std::string variants_comparison_folder(const CampaignTier& tier) {
  return tier.id + "-variants";
}

double AnalysisInput::param(const std::string& key) const {
  const auto it = tier->params.find(key);
  if (it == tier->params.end())
    throw InputError(fmt::format("campaign {}: tier '{}' lacks params.{} in campaign.toml",
                                 campaign->name, tier->id, key));
  return it->second;
}

CampaignDefinition load_campaign(const fs::path& folder) {
  const fs::path file = folder / "campaign.toml";
  std::error_code ec;
  if (!fs::exists(file, ec))
    throw InputError(fmt::format("{}: no such campaign definition", file.string()));
  const std::string text = toml_input::read_input_file(file, "campaign definition");
  const io::TomlValue doc = io::parse_toml(text, file.string());
  io::SourceMap sources(file.string());
  io::TableReader root(doc, "", sources);
  CampaignDefinition d;
  d.folder = folder;
  d.name = root.required_string("name", "the campaign name");
  d.title = root.required_string("title", "one line saying what the campaign reproduces");
  d.base_case = folder / root.required_string(
                             "base_case", "the base case file, relative to the campaign folder");
  if (!fs::exists(d.base_case, ec))
    root.fail("base_case", "names no file: " + d.base_case.string());
  for (auto& c : root.table_array("case")) {
    CampaignCase cc;
    cc.id = c.required_string("id", "the case id");
    if (cc.id.empty() || cc.id.find('/') != std::string::npos || cc.id == "campaign" ||
        cc.id[0] == '.')
      c.fail("id", "'" + cc.id +
                       "' cannot name a case folder: give a non-empty id without '/', not starting "
                       "with '.' and not 'campaign' (the folder of the analysis)");
    cc.title = c.required_string("title", "one line");
    cc.overrides = read_overrides(c, "set");
    c.finish();
    d.cases.push_back(std::move(cc));
  }
  for (auto& t : root.table_array("tier")) {
    CampaignTier ct;
    ct.id = t.required_string("id", "the tier id (smoke, standard, full)");
    if (ct.id.find("-variant") != std::string::npos)
      t.fail("id", "'" + ct.id +
                       "' contains '-variant', which names the folders of the variants "
                       "(<tier>-variant-<id>, <tier>-variants): choose another tier id");
    ct.description = t.required_string("description", "what the tier reduces");
    ct.overrides = read_overrides(t, "set");
    ct.params = read_params(t);
    if (const io::TomlValue* v = t.find("cases")) {
      if (!v->is_array()) t.fail("cases", "expected an array of case ids");
      for (const auto& x : v->as_array()) {
        const bool known = x.is_string() &&
                           std::any_of(d.cases.begin(), d.cases.end(), [&](const CampaignCase& c) {
                             return c.id == std::string(x.as_string());
                           });
        if (!known) {
          std::string allowed;
          for (const auto& c : d.cases) allowed += (allowed.empty() ? "" : ", ") + c.id;
          t.fail_at(x, t.key_path("cases"),
                    fmt::format("expected the id of a [[case]] ({}), found {}", allowed,
                                io::describe_value(x)));
        }
        const std::string id = x.as_string();
        if (std::find(ct.cases.begin(), ct.cases.end(), id) != ct.cases.end())
          t.fail_at(x, t.key_path("cases"), "case '" + id + "' is listed twice");
        ct.cases.push_back(id);
      }
      if (ct.cases.empty())
        t.fail("cases", "expected at least one case id (omit it for every case)");
    }
    if (const io::TomlValue* v = t.find("seeds")) {
      if (!v->is_array() || v->as_array().empty())
        t.fail("seeds", "expected a non-empty array of integer seeds >= 0");
      for (const auto& x : v->as_array()) {
        if (!x.is_integer() || x.as_integer() < 0)
          t.fail_at(x, t.key_path("seeds"),
                    "expected an integer seed >= 0, found " + io::describe_value(x));
        if (std::find(ct.seeds.begin(), ct.seeds.end(), x.as_integer()) != ct.seeds.end())
          t.fail_at(x, t.key_path("seeds"), "seed listed twice");
        ct.seeds.push_back(x.as_integer());
      }
    }
    t.finish();
    d.tiers.push_back(std::move(ct));
  }
  for (auto& v : root.table_array("variant")) d.variants.push_back(read_variant(v, d));
  if (d.cases.empty()) root.missing("case", "at least one [[case]]");
  if (d.tiers.empty()) root.missing("tier", "at least one [[tier]]");
  root.finish();
  return d;
}

void set_dotted(io::TomlValue& doc, const std::string& dotted_key, const io::TomlValue& value,
                const std::string& origin) {
  io::TomlValue* node = &doc;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = dotted_key.find('.', start);
    const std::string part = dotted_key.substr(start, dot == std::string::npos ? dot : dot - start);
    if (part.empty())
      throw InputError(fmt::format("{}: override key '{}' has an empty part", origin, dotted_key));
    if (!node->is_table())
      throw InputError(
          fmt::format("{}: override key '{}': '{}' lies under a value that is not a "
                      "table",
                      origin, dotted_key, part));
    auto& table = node->as_table();
    if (dot == std::string::npos) {
      table[part] = value;
      return;
    }
    if (table.find(part) == table.end()) table[part] = io::TomlValue(toml::table{});
    node = &table[part];
    start = dot + 1;
  }
}

void unset_dotted(io::TomlValue& doc, const std::string& dotted_key, const std::string& origin) {
  io::TomlValue* node = &doc;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = dotted_key.find('.', start);
    const std::string part = dotted_key.substr(start, dot == std::string::npos ? dot : dot - start);
    const bool found = !part.empty() && node->is_table() && node->as_table().count(part) == 1;
    if (!found)
      throw InputError(fmt::format(
          "{}: unset key '{}' is not in the case (nothing to remove): check the key against "
          "docs/case-format.md and the base case",
          origin, dotted_key));
    auto& table = node->as_table();
    if (dot == std::string::npos) {
      table.erase(part);
      return;
    }
    node = &table.at(part);
    start = dot + 1;
  }
}

std::vector<CampaignRun> CampaignDefinition::runs(const CampaignTier& tier) const {
  std::vector<CampaignRun> out;
  for (const auto& c : cases) {
    if (!tier.cases.empty() &&
        std::find(tier.cases.begin(), tier.cases.end(), c.id) == tier.cases.end())
      continue;
    if (tier.seeds.empty()) out.push_back({&c, c.id, std::nullopt});
    for (const auto seed : tier.seeds) out.push_back({&c, fmt::format("{}-s{}", c.id, seed), seed});
  }
  return out;
}

std::string case_text(const CampaignDefinition& d, const CampaignTier& tier, const CampaignCase& c,
                      std::optional<std::int64_t> seed, const CampaignVariant* variant) {
  const std::string base = toml_input::read_input_file(d.base_case, "campaign base case");
  io::TomlValue doc = io::parse_toml(base, d.base_case.string());
  const std::string where = (d.folder / "campaign.toml").string();
  for (const auto& [k, v] : tier.overrides.as_table())
    set_dotted(doc, k, v, where + " [tier " + tier.id + "]");
  for (const auto& [k, v] : c.overrides.as_table())
    set_dotted(doc, k, v, where + " [case " + c.id + "]");
  // The variant after the tier and the case (its choice wins), before the seed.
  if (variant) {
    const std::string origin = where + " [variant " + variant->id + "]";
    for (const auto& k : variant->unset) unset_dotted(doc, k, origin);
    for (const auto& [k, v] : variant->overrides.as_table()) set_dotted(doc, k, v, origin);
    if (const auto it = variant->tier_overrides.find(tier.id); it != variant->tier_overrides.end())
      for (const auto& [k, v] : it->second.as_table())
        set_dotted(doc, k, v, where + " [variant " + variant->id + ", tier_set." + tier.id + "]");
  }
  const std::string run = seed ? fmt::format("{}-s{}", c.id, *seed) : c.id;
  if (seed)
    set_dotted(doc, "simulation.seed", io::TomlValue(*seed), where + " [tier " + tier.id + "]");
  const std::string tier_name = variant ? tier.id + "-variant-" + variant->id : tier.id;
  set_dotted(doc, "name", io::TomlValue(d.name + "-" + tier_name + "-" + run), where);
  std::ostringstream out;
  // The header names the campaign's files relative to the campaign, so the same run has
  // the same case text (and is found complete) wherever the campaign folder lives: in
  // another checkout, or on another machine of an mpirun or a Slurm job.
  const std::string campaign_file = d.name + "/campaign.toml";
  out << "# Generated by fbvv validate from " << d.name << "/" << d.base_case.filename().string()
      << " with the overrides of\n"
      << "# tier '" << tier.id << "' and case '" << c.id << "'"
      << (variant ? ", then variant '" + variant->id + "'" : std::string())
      << (seed ? fmt::format(", seed {}", *seed) : std::string()) << " (" << campaign_file << ").\n"
      << toml::format(doc);
  return out.str();
}

void check_case_selection(const CampaignDefinition& d, const CampaignTier& tier,
                          const std::vector<std::string>& only_cases) {
  const std::vector<CampaignRun> runs = d.runs(tier);
  for (const auto& id : only_cases) {
    bool known = false;
    for (const auto& r : runs) known = known || r.c->id == id || r.id == id;
    if (!known) {
      std::vector<std::string> ids;
      for (const auto& r : runs)
        if (std::find(ids.begin(), ids.end(), r.c->id) == ids.end()) ids.push_back(r.c->id);
      std::string allowed;
      for (const auto& i : ids) allowed += (allowed.empty() ? "" : ", ") + i;
      if (!tier.seeds.empty()) allowed += " (or one run: <case>-s<seed>)";
      throw InputError(fmt::format("campaign {}: unknown case '{}' in tier '{}'; allowed: {}",
                                   d.name, id, tier.id, allowed));
    }
  }
}

bool is_selected(const CampaignRun& run, const std::vector<std::string>& only_cases) {
  return only_cases.empty() ||
         std::find_if(only_cases.begin(), only_cases.end(), [&](const std::string& id) {
           return id == run.id || id == run.c->id;
         }) != only_cases.end();
}

CampaignOutcome run_campaign(const CampaignDefinition& d, const std::string& tier_id,
                             const CampaignRunOptions& options) {
  const CampaignTier& tier = d.tier(tier_id);
  const auto& registry = analyses();
  const auto analysis = registry.find(d.name);
  if (analysis == registry.end())
    throw InputError(fmt::format("campaign {}: no analysis is registered under this name", d.name));
  const CampaignVariant* variant = options.variant;
  const std::string folder = variant_folder(tier, variant);
  const fs::path root = options.output / folder;
  const std::vector<CampaignRun> runs = d.runs(tier);
  check_case_selection(d, tier, options.only_cases);
  const auto selected = [&](const CampaignRun& r) { return is_selected(r, options.only_cases); };
  // The case texts first: an override that cannot apply (a variant unsetting a key the
  // case lacks) is refused before anything is created.
  std::vector<std::string> texts;
  for (const auto& run : runs) texts.push_back(case_text(d, tier, *run.c, run.seed, variant));
  // Only now, with the arguments checked, is anything created.
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec || !fs::is_directory(root, ec))
    throw InputError(fmt::format("validate: cannot create the results folder '{}': {}",
                                 root.string(),
                                 ec ? ec.message() : std::string("a part of the path is a file")));
  // Load (validate) every case first: bad overrides fail before hours of running.
  struct Planned {
    const CampaignRun* run;
    io::Case loaded;
    fs::path file, dir;
    std::string sha;
  };
  std::vector<Planned> plan;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const CampaignRun& run = runs[k];
    const std::string& text = texts[k];
    const fs::path file = root / (run.id + ".toml");
    // Staged and renamed: processes sharing the tier never read a half file.
    results::write_file_atomically(file, text);
    plan.push_back(
        {&run, io::load_case_file(file), file, root / run.id, results::sha256_hex(text)});
  }
  // The folders this process will write must be its own to replace, before any run.
  const std::string suite = "validation/" + d.name + "/" + folder;
  for (const auto& p : plan)
    if (selected(*p.run)) results::check_result_target(p.dir, suite, p.run->id, "validate");
  CampaignOutcome outcome;
  AnalysisInput input;
  input.campaign = &d;
  input.tier = &tier;
  input.variant = variant;
  // The selected runs, in campaign order: the queue hands out indexes into this list,
  // the same on every process (it depends on the arguments only, not on the folders).
  std::vector<std::size_t> chosen;
  for (std::size_t k = 0; k < plan.size(); ++k)
    if (selected(*plan[k].run)) chosen.push_back(k);
  SerialRunQueue serial;
  RunQueue& queue = options.queue != nullptr ? *options.queue : serial;
  const std::string prefix = queue.log_prefix();
  // Whether a run is complete is judged when it is taken: each run is taken once.
  while (const auto i = queue.next(chosen.size())) {
    const std::size_t k = chosen.at(*i);
    Planned& p = plan[k];
    const bool done = complete(p.dir, p.sha, options.any_build);
    if (!options.rerun && done) {
      ++outcome.cases_skipped;
      if (options.progress)
        fmt::print(stderr, "{}{} {} [{}/{}] {}: complete, skipped\n", prefix, d.name, folder, k + 1,
                   plan.size(), p.run->id);
    } else {
      if (options.progress)
        fmt::print(stderr, "{}{} {} [{}/{}] {}: {}\n", prefix, d.name, folder, k + 1, plan.size(),
                   p.run->id, p.run->c->title);
      sim::RunOptions ro;
      ro.progress = options.progress;
      ro.suite = suite;
      ro.case_id = p.run->id;
      const auto r = sim::run_case(p.loaded, p.dir, ro);
      outcome.case_wall_times.emplace_back(p.run->id, r.wall_time_s);
      ++outcome.cases_run;
    }
  }
  // Under MPI, rank 0 alone goes on, once every rank has finished its runs.
  if (!queue.wait_for_all() || !options.analyse) {
    outcome.analysis_left = true;
    return outcome;
  }
  // Which cases are complete is decided now, after this process's cases ran, and under
  // the tier's lock: of processes sharing the tier, the last to finish sees every case
  // complete and runs the analysis, and no two write it at once.
  const CampaignLock lock(root);
  for (const auto& p : plan)
    if (!complete(p.dir, p.sha, options.any_build)) outcome.pending.push_back(p.run->id);
  if (!outcome.analysed()) return outcome;
  for (const auto& p : plan) {
    input.runs[p.run->id] = results::read_case_result(p.dir);
    input.run_dirs[p.run->id] = p.dir;
    input.case_runs[p.run->c->id].push_back(p.run->id);
  }
  const auto start = std::chrono::steady_clock::now();
  results::CaseResult r = analysis->second(input);
  r.suite = "validation/" + d.name;
  r.case_id = folder;
  if (variant) {
    // Which variant it is, in the result itself: the report and the gate see its own
    // case id, never the committed tier's.
    const auto one_line = [](const io::TomlValue& v) {
      std::string text = toml::format(v);
      std::replace(text.begin(), text.end(), '\n', ' ');
      while (!text.empty() && text.back() == ' ') text.pop_back();
      return text;
    };
    std::string changes;
    for (const auto& k : variant->unset) changes += (changes.empty() ? "" : ", ") + k + " removed";
    for (const auto& [k, v] : variant->overrides.as_table())
      changes += (changes.empty() ? "" : ", ") + k + " = " + one_line(v);
    if (const auto it = variant->tier_overrides.find(tier.id); it != variant->tier_overrides.end())
      for (const auto& [k, v] : it->second.as_table())
        changes += (changes.empty() ? "" : ", ") + k + " = " + one_line(v) + " (this tier)";
    r.title += ", variant " + variant->id + ": " + variant->title;
    r.description = fmt::format(
        "Variant '{}' of the campaign, not the committed campaign (never its baseline): {} "
        "Changes: {}. Tier: {}",
        variant->id, variant->description, changes, r.description);
  }
  std::string hashes;
  for (const auto& p : plan) hashes += p.sha;
  r.provenance = results::current_provenance(results::sha256_hex(hashes), omp_get_max_threads());
  double total = 0;
  for (const auto& [id, run] : input.runs) total += run.wall_time_s;
  r.wall_time_s =
      total + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  results::write_case_result(r, root / "campaign");
  outcome.result = std::move(r);
  return outcome;
}

namespace {
std::map<std::string, AnalysisFunction>& registry() {
  static std::map<std::string, AnalysisFunction> m;
  return m;
}
}  // namespace

const std::map<std::string, AnalysisFunction>& analyses() {
  return registry();
}

AnalysisRegistrar::AnalysisRegistrar(const std::string& name, AnalysisFunction f) {
  registry()[name] = std::move(f);
}

}  // namespace fbvv::validation
