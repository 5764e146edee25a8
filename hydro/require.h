// The one precondition helper of towsim: what a definition or argument must satisfy, checked
// where it is validated (a Create(), a constructor, a model build), never while stepping.
#pragma once

#include <stdexcept>
#include <string>

namespace towsim {

/// Throws std::invalid_argument(what) unless `ok`. `what` names the setting or argument and the
/// rule it breaks, e.g. "waves.height: must be >= 0".
inline void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

/// The same, with the offending value appended: "<what> (got <value>)", the value with 17
/// significant digits. The message is only built when the check fails.
void Require(bool ok, const char* what, double value);

}  // namespace towsim
