#pragma once
// Test helpers shared by the model-file tests: the default model's text,
// edits of it, and the InputError a bad model must raise.
#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/errors.h"
#include "model/reader.h"

namespace catapult::test_models {

inline const std::string kDefaultModel = std::string(CATAPULT_SOURCE_DIR) + "/data/models/uav20t.xml";

inline std::string defaultText() {
    std::ifstream in(kDefaultModel);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The default model without its tyres' calibration (the <load_point> rows
/// and load_radius that `catapult calibrate` wrote): the tyres on their
/// analytic curves, for tests that write rows of their own.
inline std::string uncalibratedText() {
    std::istringstream in(defaultText());
    std::string out, line;
    while (std::getline(in, line)) {
        if (line.find("<load_point ") != std::string::npos) continue;
        const std::size_t at = line.find(" load_radius=\"");
        if (at != std::string::npos) line.erase(at, line.find('"', at + 15) + 1 - at);
        out += line + "\n";
    }
    return out;
}

/// `text` with the first `from` replaced by `to` (which must be there).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in the model";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

/// 1-based line of the `nth` (0-based) occurrence of `needle`.
inline int lineOf(const std::string& text, const std::string& needle, int nth = 0) {
    std::size_t at = text.find(needle);
    for (int i = 0; i < nth && at != std::string::npos; ++i) at = text.find(needle, at + 1);
    EXPECT_NE(at, std::string::npos) << "'" << needle << "' is not in the text";
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(std::min(at, text.size())), '\n'));
}

/// Parses and reads `text` as "bad.xml"; the InputError must point at `line`
/// and its message must hold every fragment.
inline void expectInputError(const std::string& text, int line, const std::vector<std::string>& fragments) {
    try {
        readModel(ModelDocument::parse(text, "bad.xml"));
        ADD_FAILURE() << "no InputError; expected one at line " << line;
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_EQ(e.file, "bad.xml") << m;
        EXPECT_EQ(e.line, line) << m;
        EXPECT_EQ(m.rfind("bad.xml:" + std::to_string(line) + ": error: ", 0), 0u) << m;
        for (const std::string& f : fragments) EXPECT_NE(m.find(f), std::string::npos) << "'" << f << "' not in: " << m;
    }
}

}  // namespace catapult::test_models
