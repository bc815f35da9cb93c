// libFuzzer target: the model reader (strict XML, tinyxml2, the schema's
// structure and values) on arbitrary bytes. Bad input must end in
// InputError (exit status 2 in the program), never a crash, a leak, a hang
// or undefined behaviour. Seeds: the shipped models (scripts/fuzz.sh).
#include <cstddef>
#include <cstdint>
#include <string>

#include "model/errors.h"
#include "model/reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const catapult::ModelDocument doc = catapult::ModelDocument::parse(text, "fuzz.xml");
        (void)catapult::readModel(doc);
    } catch (const catapult::InputError&) {
    }
    return 0;
}
