// Errors the harness reports to its users. InputError is bad input (exit code 2):
// it names the key or file that is wrong and says what is allowed.
#pragma once
#include <stdexcept>
#include <string>

namespace fbvv {

/// Bad user input: a malformed or invalid case file, an unknown key, an
/// unphysical or unstable parameter, a missing or unreadable file.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A numerical failure inside a computation (a reference integrator that did not
/// converge, a root that could not be bracketed). Reported as a failed check.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The particle motion itself became non-finite (an unstable DEM time step, a
/// diverging force): a NumericalError that wrappers of other solvers (the gas) pass
/// on unchanged rather than blame on themselves.
class ParticleDivergence : public NumericalError {
 public:
  using NumericalError::NumericalError;
};

}  // namespace fbvv
