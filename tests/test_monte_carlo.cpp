// Monte Carlo studies: the statistics against closed forms (moments and
// quantiles of known samples, Wilson's interval, Spearman's ρ on monotone
// maps and with ties), the distributions' inverse functions and moments
// from their samples, truncation, the study file's draws (reproducible from
// the seed, stratified by the Latin hypercube, in the path's unit) and its
// bad input (file, line and element).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/errors.h"
#include "study/distributions.h"
#include "study/statistics.h"
#include "study/study_file.h"
#include "tests/scratch_files.h"

namespace catapult {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Statistics, MomentsAndQuantilesOfAKnownSample) {
    std::vector<double> x{7, 1, 10, 4, 2, 9, 3, 8, 6, 5};  // 1 … 10, shuffled
    const stats::Summary s = stats::summarise(x);
    EXPECT_EQ(s.n, 10u);
    EXPECT_DOUBLE_EQ(s.mean, 5.5);
    EXPECT_NEAR(s.sd, std::sqrt(55.0 / 6.0), 1e-14);  // Σ(i − 5.5)² = 82.5, over 9
    EXPECT_DOUBLE_EQ(s.min, 1);
    EXPECT_DOUBLE_EQ(s.max, 10);
    // Definition 7: h = 9p; q = x[⌊h⌋] + frac(h)·(x[⌊h⌋+1] − x[⌊h⌋]).
    EXPECT_NEAR(s.q05, 1.45, 1e-14);
    EXPECT_NEAR(s.q50, 5.5, 1e-14);
    EXPECT_NEAR(s.q95, 9.55, 1e-14);
    std::sort(x.begin(), x.end());
    EXPECT_DOUBLE_EQ(stats::quantile(x, 0), 1);
    EXPECT_DOUBLE_EQ(stats::quantile(x, 1), 10);
    EXPECT_DOUBLE_EQ(stats::quantile(x, 0.25), 3.25);
    const stats::Summary one = stats::summarise({4.0});
    EXPECT_EQ(one.sd, 0);
    EXPECT_EQ(one.q05, 4);
    EXPECT_THROW(stats::summarise({}), std::invalid_argument);
}

TEST(Statistics, WilsonIntervalAsItsClosedForm) {
    // 0 of n: [0, z²/(n + z²)]; n of n the mirror.
    const double z2 = stats::kZ95 * stats::kZ95;
    const stats::Interval none = stats::wilson(0, 10);
    EXPECT_EQ(none.lower, 0);
    EXPECT_NEAR(none.upper, z2 / (10 + z2), 1e-15);
    const stats::Interval all = stats::wilson(20, 20);
    EXPECT_NEAR(all.lower, 20 / (20 + z2), 1e-15);
    EXPECT_EQ(all.upper, 1);
    // 5 of 10 is symmetric about 1/2: half-width z·√(1/40 + z²/400)/(1 + z²/10).
    const stats::Interval half = stats::wilson(5, 10);
    const double w = stats::kZ95 * std::sqrt(0.25 / 10 + z2 / 400) / (1 + z2 / 10);
    EXPECT_NEAR(half.lower, 0.5 - w, 1e-15);
    EXPECT_NEAR(half.upper, 0.5 + w, 1e-15);
    EXPECT_NEAR(half.lower, 0.2366, 1e-4);  // the tabulated value
    // Its ends are where the score test is at its level: the p with
    // (k/n − p)² = z²·p(1 − p)/n.
    for (const auto& [k, n] : {std::make_pair(3, 200), std::make_pair(17, 40), std::make_pair(1, 7)}) {
        const stats::Interval c = stats::wilson(static_cast<std::size_t>(k), static_cast<std::size_t>(n));
        const double hat = static_cast<double>(k) / n;
        for (double end : {c.lower, c.upper})
            EXPECT_NEAR((hat - end) * (hat - end), z2 * end * (1 - end) / n, 1e-15) << k << " of " << n;
        EXPECT_LT(c.lower, hat);
        EXPECT_GT(c.upper, hat);
    }
}

TEST(Statistics, SpearmanOnMonotoneMapsAndTies) {
    std::vector<double> x{3.1, -2, 0.5, 8, 4.4, 1};
    std::vector<double> up, down;
    for (double v : x) up.push_back(std::exp(v)), down.push_back(-v * v * v);
    EXPECT_NEAR(stats::spearman(x, up), 1, 1e-15);
    EXPECT_NEAR(stats::spearman(x, down), -1, 1e-15);
    // Ties at their average rank.
    EXPECT_EQ(stats::ranks({10, 20, 20, 30}), (std::vector<double>{1, 2.5, 2.5, 4}));
    // ρ of (1,2,3,4) against (1,3,2,4): 1 − 6·Σd²/(n(n² − 1)) = 1 − 12/60.
    EXPECT_NEAR(stats::spearman({1, 2, 3, 4}, {1, 3, 2, 4}), 0.8, 1e-15);
    EXPECT_TRUE(std::isnan(stats::spearman({1, 2, 3}, {5, 5, 5})));
}

TEST(Distributions, TheNormalQuantileToFullPrecision) {
    EXPECT_NEAR(normalQuantile(0.975), 1.959963984540054, 1e-15);
    EXPECT_NEAR(normalQuantile(0.5), 0, 1e-16);
    EXPECT_NEAR(normalQuantile(1e-10), -6.361340902404056, 1e-13);
    // Round trips, the upper tail through 1 − p (exact there) and 1 − Φ(z).
    for (double p : {1e-300, 1e-20, 1e-5, 0.02, 0.02425, 0.3, 0.7, 0.97575, 0.99, 1 - 1e-9, 1 - 1e-12}) {
        const double z = normalQuantile(p);
        // An error of one rounding of z changes p by z·ulp(z) relative.
        const double tolerance = 2e-15 * std::max(1.0, z * z);
        if (p < 0.5)
            EXPECT_NEAR(normalCdf(z) / p, 1, tolerance) << p;
        else
            EXPECT_NEAR(0.5 * std::erfc(z / std::sqrt(2.0)) / (1 - p), 1, tolerance) << p;
        EXPECT_NEAR(normalQuantile(p < 0.5 ? p : 1 - p), p < 0.5 ? z : -z, 1e-14 * std::max(1.0, std::abs(z)))
            << "symmetry at " << p;
    }
    EXPECT_THROW(normalQuantile(0), std::invalid_argument);
    EXPECT_THROW(normalQuantile(1), std::invalid_argument);
}

// The mean and variance of N = 20000 draws at the strata's middles (the
// Latin hypercube's u, one per stratum, without its jitter) against the
// closed forms: a midpoint rule over u, whose error in the variance is the
// tails it cuts off (6.6e-5 for the normal, 1.7e-4 for this lognormal).
void expectMoments(const Distribution& d, double mean, double variance, double mean_tolerance,
                   double variance_tolerance) {
    const int n = 20000;
    double m = 0, ss = 0;
    std::vector<double> x(n);
    for (int k = 0; k < n; ++k) x[k] = d.quantile((k + 0.5) / n);
    for (double v : x) m += v / n;
    for (double v : x) ss += (v - m) * (v - m);
    EXPECT_NEAR(m, mean, mean_tolerance * std::sqrt(variance));
    EXPECT_NEAR(ss / n / variance, 1, variance_tolerance);
}

TEST(Distributions, MomentsFromTheirSamplesAsTheClosedForms) {
    const Distribution normal = Distribution::normal(585e6, 17.55e6);
    expectMoments(normal, 585e6, 17.55e6 * 17.55e6, 1e-12, 1e-4);
    EXPECT_DOUBLE_EQ(normal.mean(), 585e6);
    const Distribution lognormal = Distribution::lognormal(2.0, 0.25);
    expectMoments(lognormal, 2 * std::exp(0.25 * 0.25 / 2), lognormal.variance(), 2e-5, 3e-4);
    EXPECT_NEAR(lognormal.variance(), (std::exp(0.0625) - 1) * 4 * std::exp(0.0625), 1e-15);
    const Distribution uniform = Distribution::uniform(-2, 2);
    expectMoments(uniform, 0, 16.0 / 12, 1e-12, 1e-8);
    const Distribution triangular = Distribution::triangular(1, 2, 5);
    expectMoments(triangular, 8.0 / 3, (1 + 4 + 25 - 2 - 5 - 10) / 18.0, 1e-7, 1e-5);
    // The inverse functions at their ends and middles.
    EXPECT_DOUBLE_EQ(uniform.quantile(0.25), -1);
    EXPECT_NEAR(triangular.quantile(0.25), 2, 1e-15);  // F(mode) = (c − a)/(b − a) = 1/4
    EXPECT_NEAR(lognormal.quantile(0.5), 2, 1e-15);     // the median
    for (double u : {0.01, 0.3, 0.8, 0.99})
        for (const Distribution* d : {&normal, &lognormal, &uniform, &triangular})
            EXPECT_NEAR(d->cdf(d->quantile(u)), u, 1e-13) << u;
}

TEST(Distributions, TruncationKeepsTheShapeInsideItsBounds) {
    // The standard normal on [0, ∞): mean √(2/π), variance 1 − 2/π.
    const Distribution half = Distribution::normal(0, 1).truncated(0, std::numeric_limits<double>::infinity());
    EXPECT_NEAR(half.keptProbability(), 0.5, 1e-15);
    const int n = 100000;
    double m = 0, ss = 0;
    for (int k = 0; k < n; ++k) m += half.quantile((k + 0.5) / n) / n;
    for (int k = 0; k < n; ++k) ss += std::pow(half.quantile((k + 0.5) / n) - m, 2);
    EXPECT_NEAR(m, std::sqrt(2 / kPi), 1e-4);
    EXPECT_NEAR(ss / (n - 1), 1 - 2 / kPi, 1e-4);
    const Distribution box = Distribution::normal(10, 2).truncated(9, 12);
    for (double u : {1e-9, 0.2, 0.5, 0.9, 1 - 1e-9}) {
        EXPECT_GE(box.quantile(u), 9);
        EXPECT_LE(box.quantile(u), 12);
    }
    EXPECT_THROW(Distribution::normal(0, 1).truncated(40, 50), std::invalid_argument);  // Φ(40) − Φ(50) = 0
    EXPECT_THROW(Distribution::uniform(0, 1).truncated(2, 3), std::invalid_argument);
    EXPECT_THROW(Distribution::normal(0, -1), std::invalid_argument);
    EXPECT_THROW(Distribution::triangular(1, 0, 2), std::invalid_argument);
}

// --- The study file ----------------------------------------------------------

const std::string& kModel = test_files::kDefaultModelPath;

std::string studyFile(const std::string& name, const std::string& body) {
    const std::string path = test_files::scratch("monte_carlo", name + ".xml").string();
    std::ofstream(path) << "<?xml version=\"1.0\"?>\n<study model=\"" << kModel << "\" fidelity=\"reduced\">\n"
                        << body << "</study>\n";
    return path;
}

const char* kVaried = R"(    <vary path="holdback/release_element@ultimate" distribution="normal" sigma="3 %"/>
    <vary path="aircraft@mass" distribution="lognormal" mean="20 t" sigma="400 kg"/>
    <vary path="deck@wind_over_deck" distribution="uniform" lower="-2 m/s" upper="2 m/s"/>
    <vary path="launch_bar@angle" distribution="triangular" lower="38 deg" mode="40 deg" upper="44 deg" min="39 deg"/>
)";

std::string monteCarlo(const std::string& name, int samples, int seed, const std::string& sampling = "") {
    return studyFile(name, "  <monte_carlo samples=\"" + std::to_string(samples) + "\" seed=\"" + std::to_string(seed) + "\"" +
                               (sampling.empty() ? "" : " sampling=\"" + sampling + "\"") + ">\n" + kVaried +
                               "    <limit metric=\"max_nlg_force_N\" upper=\"360 kN\" reason=\"a test\"/>\n"
                               "  </monte_carlo>\n");
}

TEST(MonteCarloStudy, DrawsAreReproducibleStratifiedAndInThePathsUnit) {
    const Study a = readStudy(monteCarlo("a", 40, 7)), again = readStudy(monteCarlo("again", 40, 7)),
                other = readStudy(monteCarlo("other", 40, 8));
    ASSERT_TRUE(a.monte_carlo);
    ASSERT_EQ(a.cases.size(), 40u);
    EXPECT_EQ(a.cases.front().name, "mc_001");
    EXPECT_EQ(a.cases.back().name, "mc_040");
    EXPECT_EQ(a.monte_carlo->sampling, "latin_hypercube");
    ASSERT_EQ(a.monte_carlo->vary.size(), 4u);
    ASSERT_EQ(a.monte_carlo->limits.size(), 1u);
    EXPECT_DOUBLE_EQ(a.monte_carlo->limits[0].upper, 360e3);
    EXPECT_EQ(a.monte_carlo->limits[0].reason, "a test");
    bool differs = false;
    for (std::size_t k = 0; k < 40; ++k) {
        EXPECT_EQ(a.cases[k].overrides, again.cases[k].overrides);
        EXPECT_EQ(a.cases[k].sample, again.cases[k].sample);
        differs = differs || a.cases[k].sample != other.cases[k].sample;
        ASSERT_EQ(a.cases[k].sample.size(), 4u);
        // The override is the draw, written in the path's unit.
        EXPECT_EQ(a.cases[k].overrides[1].rfind("aircraft@mass=", 0), 0u);
        EXPECT_NE(a.cases[k].overrides[1].find(" kg"), std::string::npos) << a.cases[k].overrides[1];
        EXPECT_NEAR(std::stod(a.cases[k].overrides[1].substr(14)), a.cases[k].sample[1], 1e-6 * a.cases[k].sample[1]);
        EXPECT_NE(a.cases[k].overrides[3].find(" deg"), std::string::npos);
        EXPECT_GE(a.cases[k].sample[3], 39 * kPi / 180 - 1e-12);  // truncated at 39 deg
    }
    EXPECT_TRUE(differs) << "another seed, other draws";
    // Stratified: the uniform numbers behind each path's draws, F(x), fall
    // one in each of the 40 strata.
    const Distribution wind = Distribution::uniform(-2, 2);
    const Distribution ultimate = Distribution::normal(585e6, 0.03 * 585e6);
    for (const auto& [index, law] : {std::make_pair(std::size_t{2}, wind), std::make_pair(std::size_t{0}, ultimate)}) {
        std::vector<int> strata;
        for (const StudyCase& c : a.cases) strata.push_back(static_cast<int>(law.cdf(c.sample[index]) * 40));
        std::sort(strata.begin(), strata.end());
        for (int k = 0; k < 40; ++k) EXPECT_EQ(strata[k], k) << "path " << index;
    }
    // Plain random numbers are not stratified (40 draws into 40 strata
    // leave some empty but for a chance of 40!/40^40).
    const Study r = readStudy(monteCarlo("random", 40, 7, "random"));
    std::vector<int> strata;
    for (const StudyCase& c : r.cases) strata.push_back(static_cast<int>(wind.cdf(c.sample[2]) * 40));
    std::sort(strata.begin(), strata.end());
    EXPECT_NE(std::unique(strata.begin(), strata.end()) - strata.begin(), 40);
    // The draws' moments as sampled, close to the distributions' own.
    EXPECT_NEAR(a.monte_carlo->vary[0].mean / 585e6, 1, 0.002);
    EXPECT_NEAR(a.monte_carlo->vary[0].sd / (0.03 * 585e6), 1, 0.05);
    EXPECT_NEAR(a.monte_carlo->vary[1].mean / 20000, 1, 0.001);  // lognormal: mean as given
}

void expectStudyError(const std::string& name, const std::string& vary, const std::string& fragment, int line = 4) {
    const std::string path = studyFile(name, "  <monte_carlo samples=\"10\">\n" + vary + "\n  </monte_carlo>\n");
    try {
        readStudy(path);
        ADD_FAILURE() << name << ": no InputError; expected '" << fragment << "'";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file, path) << name;
        EXPECT_EQ(e.line, line) << name << ": " << e.what();
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << name << ": " << e.what();
    }
}

TEST(MonteCarloStudy, BadInputNamesFileLineAndElement) {
    expectStudyError("negative_sigma", R"(    <vary path="aircraft@mass" distribution="normal" sigma="-300 kg"/>)",
                     "<vary> 'aircraft@mass' attribute 'sigma': -300 kg is not > 0");
    expectStudyError("negative_percent", R"(    <vary path="aircraft@mass" distribution="normal" sigma="-3 %"/>)",
                     "is not > 0");
    expectStudyError("no_probability_left",
                     R"(    <vary path="aircraft@mass" distribution="normal" sigma="100 kg" min="30 t" max="31 t"/>)",
                     "leaves no probability");
    expectStudyError("not_a_number", R"(    <vary path="simulation@fidelity" distribution="uniform" lower="0" upper="1"/>)",
                     "'simulation@fidelity' is not a number");
    expectStudyError("unknown_path", R"(    <vary path="aircraft@mas" distribution="uniform" lower="0" upper="1"/>)",
                     "aircraft@mas");
    expectStudyError("wrong_unit", R"(    <vary path="aircraft@mass" distribution="uniform" lower="18 m" upper="22 t"/>)",
                     "attribute 'lower'");
    expectStudyError("unknown_distribution", R"(    <vary path="aircraft@mass" distribution="gaussian" sigma="1 %"/>)",
                     "'gaussian'");
    expectStudyError("wrong_parameter", R"(    <vary path="aircraft@mass" distribution="uniform" mean="20 t" lower="18 t" upper="22 t"/>)",
                     "a uniform distribution takes no 'mean'");
    expectStudyError("upside_down", R"(    <vary path="aircraft@mass" distribution="uniform" lower="22 t" upper="18 t"/>)",
                     "lower < upper");
    expectStudyError("out_of_range_draws", R"(    <vary path="holdback/release_element@ultimate" distribution="normal" mean="300 MPa" sigma="20 MPa"/>)",
                     "truncate the distributions with min and max", 3);
    expectStudyError("twice", "    <vary path=\"aircraft@mass\" distribution=\"normal\" sigma=\"1 %\"/>\n"
                              "    <vary path=\"aircraft@mass\" distribution=\"normal\" sigma=\"2 %\"/>",
                     "varied twice", 5);
    expectStudyError("unknown_limit", "    <vary path=\"aircraft@mass\" distribution=\"normal\" sigma=\"1 %\"/>\n"
                                      "    <limit metric=\"max_nose_force_N\" upper=\"1 kN\"/>",
                     "max_nlg_force_N", 5);
    expectStudyError("limit_without_bounds", "    <vary path=\"aircraft@mass\" distribution=\"normal\" sigma=\"1 %\"/>\n"
                                             "    <limit metric=\"max_nlg_force_N\"/>",
                     "needs lower, upper or both", 5);
    expectStudyError("no_vary", "", "has no <vary>", 3);
    for (const char* samples : {"0", "20000", "-3", "1.5"}) {
        const std::string path = studyFile(std::string("samples_") + samples,
                                           std::string("  <monte_carlo samples=\"") + samples + "\">\n"
                                           "    <vary path=\"aircraft@mass\" distribution=\"normal\" sigma=\"1 %\"/>\n"
                                           "  </monte_carlo>\n");
        try {
            readStudy(path);
            ADD_FAILURE() << "samples " << samples << " taken";
        } catch (const InputError& e) {
            EXPECT_EQ(e.line, 3);
            EXPECT_NE(std::string(e.what()).find("attribute 'samples'"), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace catapult
