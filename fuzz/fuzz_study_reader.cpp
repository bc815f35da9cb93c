// libFuzzer target: the sweep study and the optimisation study readers on
// arbitrary bytes (written to a scratch file, as the readers take a path;
// the first byte chooses the reader). A study names its model relative to
// its own file: the default model is copied beside it. Bad input must end
// in InputError. Seeds: the shipped studies (scripts/fuzz.sh).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "model/errors.h"
#include "study/optimization_file.h"
#include "study/study_file.h"

namespace {

const std::filesystem::path& scratchDir() {
    static const std::filesystem::path dir = [] {
        const std::filesystem::path d =
            std::filesystem::temp_directory_path() / ("catapult_fuzz_study_" + std::to_string(::getpid()));
        std::filesystem::create_directories(d / "studies");
        std::filesystem::create_directories(d / "models");
        std::filesystem::copy_file(CATAPULT_SOURCE_DIR "/data/models/uav20t.xml", d / "models" / "uav20t.xml",
                                   std::filesystem::copy_options::overwrite_existing);
        return d;
    }();
    return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const bool optimisation = data[0] & 1;
    const std::string path = (scratchDir() / "studies" / "input.xml").string();
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
    }
    try {
        if (optimisation)
            (void)catapult::readOptimization(path);
        else
            (void)catapult::readStudy(path);
    } catch (const catapult::InputError&) {
    }
    return 0;
}
