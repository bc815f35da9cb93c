#pragma once
/// Errors in what the user gave us: model files, model paths, values,
/// overrides. The program reports them on stderr and exits with status 2.
#include <stdexcept>
#include <string>
#include <utility>

namespace catapult {

/// Bad input. what() reads `FILE:LINE: error: DETAIL`, the form compilers
/// use, so that editors can jump to the place; the line (or file and line)
/// is left out when there is none (a bad override names the override).
struct InputError : std::runtime_error {
    InputError(std::string file_, int line_, std::string detail_)
        : std::runtime_error(compose(file_, line_, detail_)),
          file(std::move(file_)), line(line_), detail(std::move(detail_)) {}

    explicit InputError(std::string detail_) : InputError({}, 0, std::move(detail_)) {}

    std::string file;    ///< the model file (or the name it was parsed under); may be empty
    int line = 0;        ///< 1-based line, 0 when unknown
    std::string detail;  ///< what is wrong and what is allowed, without the location

    static std::string compose(const std::string& file, int line, const std::string& detail) {
        std::string where;
        if (!file.empty()) where = line > 0 ? file + ":" + std::to_string(line) + ": " : file + ": ";
        return where + "error: " + detail;
    }
};

}  // namespace catapult
