#pragma once
// The argument check shared by the wave theories' constructors: they throw, and the option
// readers turn the message into an error that names the key.

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mpsflume {

inline void require_positive(double value, const char *what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    std::ostringstream msg;
    msg << what << " must be positive and finite, got " << value;
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace mpsflume
