#pragma once
// Files the tests write and read back: a scratch folder per test process
// (tests of one suite run as separate processes under CTest, so each needs
// its own), the default model's path, and a file's whole text.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace catapult::test_files {

inline const std::string kDefaultModelPath = std::string(CATAPULT_SOURCE_DIR) + "/data/models/uav20t.xml";

// TMP/catapult_PREFIX_PID/NAME, the folder created.
inline std::filesystem::path scratch(const std::string& prefix, const std::string& name) {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("catapult_" + prefix + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d / name;
}

inline std::string readFile(const std::string& path) {
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

}  // namespace catapult::test_files
