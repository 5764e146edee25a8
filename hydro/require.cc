#include "towsim/hydro/require.h"

#include <sstream>

namespace towsim {

void Require(bool ok, const char* what, double value) {
  if (ok) return;
  std::ostringstream os;
  os.precision(17);
  os << what << " (got " << value << ")";
  throw std::invalid_argument(os.str());
}

}  // namespace towsim
