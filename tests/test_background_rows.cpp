// Integration: the rows recorded on a second thread (BackgroundRows, what
// `catapult run` does) are the rows recorded in line, to the bit, and so are
// the summary and the failure of a run that goes wrong.
#include <string>

#include <gtest/gtest.h>

#include "model/reader.h"
#include "model/spec.h"
#include "study/launch.h"
#include "study/run_error.h"
#include "model_input_errors.h"

namespace catapult {
namespace {

LaunchResult launch(const ModelSpec& spec, bool background) {
    LaunchOptions o;
    o.background_rows = background;
    return runLaunch(spec, o);
}

// The default launch through release, stroke end (the restart after an
// event) and lift-off to its end.
TEST(BackgroundRows, TheDefaultLaunchsRowsAndSummaryAreTheInLineOnesToTheBit) {
    const ModelSpec spec = loadModel(test_models::kDefaultModel, {"simulation@fidelity=reduced"});
    const LaunchResult a = launch(spec, false), b = launch(spec, true);
    ASSERT_EQ(a.series.columns, b.series.columns);
    ASSERT_EQ(a.series.rows.size(), b.series.rows.size());
    for (std::size_t i = 0; i < a.series.rows.size(); ++i)
        ASSERT_EQ(a.series.rows[i], b.series.rows[i]) << "row " << i << " (t = " << a.series.rows[i][0] << " s)";
    for (const auto& [key, value] : a.summary) {
        if (key.find("wall_time") != std::string::npos) continue;
        ASSERT_TRUE(b.summary.count(key)) << key;
        EXPECT_EQ(value, b.summary.at(key)) << key;
    }
    EXPECT_EQ(a.summary.size(), b.summary.size());
    EXPECT_EQ(a.events, b.events);
}

// A run that goes wrong at a row (a nose tyre pressed down to its rim after
// release, as in the CLI test) fails with the same message, not with a
// later failure of the integrator's thread.
TEST(BackgroundRows, ARunThatGoesWrongFailsAsInLine) {
    ModelDocument doc = ModelDocument::parse(test_models::uncalibratedText(), test_models::kDefaultModel);
    applyOverrides(doc, {"simulation@fidelity=reduced", "gear[nose]/tyre@stiffness=0.19 MN/m"});
    const ModelSpec spec = readModel(doc);
    std::string in_line, background;
    try {
        launch(spec, false);
    } catch (const RunError& e) {
        in_line = e.what();
    }
    try {
        launch(spec, true);
    } catch (const RunError& e) {
        background = e.what();
    }
    EXPECT_NE(in_line.find("pressed down to its rim"), std::string::npos) << in_line;
    EXPECT_EQ(in_line, background);
}

}  // namespace
}  // namespace catapult
