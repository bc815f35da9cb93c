#pragma once
/// The error of a run that went wrong once it had started (divergence, NaN,
/// an inverted element, a lost constraint): exit status 1, naming the
/// component and the simulated time.
#include <stdexcept>

namespace catapult {

struct RunError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace catapult
