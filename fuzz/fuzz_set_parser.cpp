// libFuzzer target: --set and `catapult set` assignments (PATH=VALUE, model
// paths, values with units) applied to the default model, then the edited
// model read back. Bad input must end in InputError. Seeds: assignments of
// the README and the tests (scripts/fuzz.sh), one per line of an input.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "model/errors.h"
#include "model/reader.h"

namespace {

const std::string& defaultModel() {
    static const std::string text = [] {
        std::ifstream in(CATAPULT_SOURCE_DIR "/data/models/uav20t.xml", std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }();
    return text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> overrides;
    std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
    for (std::string line; std::getline(lines, line);) overrides.push_back(line);
    try {
        catapult::ModelDocument doc = catapult::ModelDocument::parse(defaultModel(), "uav20t.xml");
        catapult::applyOverrides(doc, overrides);
        (void)catapult::readModel(doc);
    } catch (const catapult::InputError&) {
    }
    return 0;
}
