// Test support: a complete, valid case file as text, edited line by line to make
// each kind of bad input, and helpers that load it and return the error message.
#pragma once
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "common/error.hpp"
#include "solver/io/case_file.hpp"

namespace fbvv::io::testing {

/// Every table and (nearly) every key, with non-default values, 3D, linear law.
inline const std::string kFullCase = R"(name = "full-case"

[simulation]
dimension = 3
time_step = 1e-6
end_time = 1e-3
output_interval = 1e-4
gravity = [0.0, -9.81, 0.5]
seed = 5
min_steps_per_contact = 10
threads = 1

[domain]
min = [0.0, 0.0, 0.0]
max = [0.01, 0.01, 0.01]
periodic = [false, false, true]

[[walls]]
name = "floor"
point = [0.0, 0.0, 0.0]
normal = [0.0, 2.0, 0.0]
velocity = [0.0, 0.0, 0.0]

[[walls]]
name = "left"
point = [0.0, 0.003, 0.0]
normal = [1.0, 0.0, 0.0]
velocity = [0.0, 0.01, 0.0]

[material]
density = 7800.0
youngs_modulus = 8.0e10
poisson_ratio = 0.28

[contact]
model = "linear"
normal_stiffness = 800
tangential_stiffness = 300.0
restitution = 0.9
tangential_restitution = 0.8
friction = 0.5
wall_friction = 0.25
damping_mass = "particle"
torque_arm = "contact_point"

[[particles.list]]
position = [0.002, 0.002, 0.002]
velocity = [0.1, 0.0, 0.0]
angular_velocity = [0.0, 0.0, 5.0]
radius = 1e-4
fixed = false

[[particles.list]]
position = [0.004, 0.002, 0.002]
diameter = 2e-4
fixed = true

[particles.random]
count = 10
distribution = "constant"
diameter = 1.8e-4
region_min = [0.0, 0.005, 0.0]
region_max = [0.01, 0.01, 0.01]
velocity = [0.0, -0.1, 0.0]
velocity_spread = 0.01
max_attempts = 500

[output]
snapshots = true
energy_series = false
)";

/// Only the required keys: everything else takes its default.
inline const std::string kMinimalCase = R"(name = "minimal"

[simulation]
time_step = 1e-6
end_time = 1e-3

[domain]
min = [0.0, 0.0, 0.0]
max = [0.01, 0.01, 0.01]

[material]
density = 7800.0

[contact]
normal_stiffness = 800.0
restitution = 0.9
friction = inf

[[particles.list]]
position = [0.005, 0.005, 0.005]
radius = 1e-4
)";

/// A 2D case written with [x, y] vectors.
inline const std::string k2DCase = R"(name = "two-d"

[simulation]
dimension = 2
time_step = 1e-6
end_time = 1e-3
gravity = [0.0, -9.81]

[domain]
min = [0.0, 0.0]
max = [0.01, 0.01]

[[walls]]
name = "floor"
point = [0.0, 0.0]
normal = [0.0, 1.0]

[material]
density = 7800.0

[contact]
normal_stiffness = 800.0
restitution = 0.9
friction = inf

[[particles.list]]
position = [0.002, 0.002]
velocity = [0.0, -0.1]
angular_velocity = 3.0
diameter = 2e-4

[particles.random]
count = 50
diameter = 2e-4
region_min = [0.0, 0.004]
region_max = [0.01, 0.01]
)";

/// A Hertz–Mindlin case (particles on a floor).
inline const std::string kHertzCase = R"(name = "hertz"

[simulation]
time_step = 1e-8
end_time = 1e-5

[domain]
min = [0.0, 0.0, 0.0]
max = [0.002, 0.002, 0.002]

[[walls]]
name = "floor"
point = [0.0, 0.0, 0.0]
normal = [0.0, 1.0, 0.0]

[material]
density = 1730.0
youngs_modulus = 1.3e8
poisson_ratio = 0.33

[contact]
model = "hertz_mindlin"
restitution = 0.95
friction = 0.1
reference_impact_velocity = 0.5

[[particles.list]]
position = [0.001, 0.001, 0.001]
velocity = [0.0, -0.2, 0.0]
diameter = 30e-6

[[particles.list]]
position = [0.0011, 0.001, 0.001]
diameter = 30e-6
)";

/// `text` with the first run of whole lines equal to `old_lines` (one line, or
/// several joined by '\n') replaced by `new_lines` (empty: delete them).
inline std::string replace_line(const std::string& text, const std::string& old_lines,
                                const std::string& new_lines) {
  const std::string padded = "\n" + text;
  const auto pos = padded.find("\n" + old_lines + "\n");
  if (pos == std::string::npos) {
    ADD_FAILURE() << "test setup: lines not found: " << old_lines;
    return text;
  }
  std::string out = padded.substr(0, pos + 1);
  if (!new_lines.empty()) out += new_lines + "\n";
  out += padded.substr(pos + old_lines.size() + 2);
  return out.substr(1);
}

/// 1-based number of the n-th line equal to `line`; `line` may end in "@n" to ask
/// for the n-th occurrence (default the first).
inline int line_number(const std::string& text, std::string line) {
  int wanted = 1;
  if (const auto at = line.rfind('@'); at != std::string::npos && at + 1 < line.size() &&
                                       std::isdigit(static_cast<unsigned char>(line[at + 1]))) {
    wanted = std::stoi(line.substr(at + 1));
    line = line.substr(0, at);
  }
  std::istringstream in(text);
  std::string l;
  for (int n = 1; std::getline(in, l); ++n)
    if (l == line && --wanted == 0) return n;
  ADD_FAILURE() << "test setup: line not found: " << line;
  return -1;
}

/// The InputError message of loading `text` (origin "case.toml"); fails the test
/// if it loads.
inline std::string load_error(const std::string& text) {
  try {
    load_case_string(text, "case.toml");
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected fbvv::InputError, got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected an InputError, but the case loaded";
  return {};
}

/// "case.toml:<line>:" — how messages name the file and line.
inline std::string at_line(int line) {
  return "case.toml:" + std::to_string(line) + ":";
}

}  // namespace fbvv::io::testing
