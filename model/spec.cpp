#include "model/spec.h"

#include <stdexcept>

namespace catapult {

const GearSpec& ModelSpec::gear(const std::string& name) const {
    for (const GearSpec& g : gears)
        if (g.name == name) return g;
    std::string known;
    for (const GearSpec& g : gears) known += (known.empty() ? "" : ", ") + g.name;
    throw std::out_of_range("the model has no gear named '" + name + "' (gears: " +
                            (known.empty() ? std::string("none") : known) + ")");
}

}  // namespace catapult
