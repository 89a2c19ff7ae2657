// Errors the library reports to its shells. Every message is one line that
// names the file (or parameter) and the problem, so the CLI can print it as is.
#pragma once
#include <stdexcept>
#include <string>

namespace photic {

// Bad input data: a missing, unreadable, malformed or unusable file.
// The CLI maps it to exit code 1.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A bad parameter value (a flag, a scene field). The CLI maps it to exit code 2
// when it comes from the command line, 1 when it comes from a scene file.
struct ParameterError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace photic
