// The edit energy's parts with known answers: energy names, blend progress in CIELAB, the
// visibility presence of a phantom's layers, and a fuse 1/1 that only the search can balance.
#include "tfs/edit/energy.h"

#include <gtest/gtest.h>

#include <cmath>

#include "phantoms.h"
#include "tfs/core/color.h"
#include "tfs/core/error.h"
#include "tfs/core/phantoms.h"
#include "tfs/edit/edit.h"
#include "tfs/edit/edit_problem.h"
#include "tfs/tf/lut.h"

namespace tfs {
namespace {

TEST(EnergyNames, MetricWithOptionalTerms) {
    EXPECT_EQ(defaultEnergy(), "edge+visibility");
    const EnergySpec d = parseEnergy(defaultEnergy());
    EXPECT_EQ(d.metric, "edge");
    EXPECT_TRUE(d.visibility);
    EXPECT_FALSE(d.smooth);
    EXPECT_TRUE(parseEnergy("edge+visibility+smooth").smooth);
    const EnergySpec paper = parseEnergy("contour-paper");
    EXPECT_EQ(paper.metric, "contour-paper");
    EXPECT_FALSE(paper.visibility || paper.smooth);
    EXPECT_EQ(parseEnergy("ssim+smooth").name(), "ssim+smooth");
    for (const char* bad : {"psnr", "edge+visible", "edge+smooth+smooth", "edge+"})
        EXPECT_THROW((void)parseEnergy(bad), InputError) << bad;
    for (const auto& name : energyNames()) EXPECT_NO_THROW((void)parseEnergy(name)) << name;
}

Image grey(int n, std::uint8_t v) {
    Image image(n, n);
    std::fill(image.rgb.begin(), image.rgb.end(), v);
    return image;
}

TEST(BlendProgress, PositionAlongTheLineInLab) {
    const Image a = grey(16, 0), b = grey(16, 200);
    const auto term = makeBlendProgress(0, 1, a, b, nullptr, 0.5);
    ASSERT_TRUE(term.has_value());
    EXPECT_NEAR(0.0, blendProgress(*term, a), 1e-6);
    EXPECT_NEAR(1.0, blendProgress(*term, b), 1e-6);
    // Greys lie on the L* axis: progress is the L* fraction (OpenCV's 8-bit Lab: ~0.4 L*).
    const double expected = srgbToLab(90, 90, 90)[0] / srgbToLab(200, 200, 200)[0];
    EXPECT_NEAR(expected, blendProgress(*term, grey(16, 90)), 0.01);
    // Beyond either end it saturates (per pixel at -0.5 and 1.5).
    EXPECT_NEAR(1.5 * 1.0, blendProgress(*term, grey(16, 255)), 0.5);
    // Images that do not differ leave nothing to measure.
    EXPECT_FALSE(makeBlendProgress(0, 1, a, a, nullptr, 0.5).has_value());
}

TEST(BlendProgress, OnlyTheRegionCounts) {
    Image a = grey(16, 0), b = grey(16, 200), half = grey(16, 0);
    for (int y = 0; y < 16; ++y)
        for (int x = 8; x < 16; ++x) std::fill_n(half.pixel(x, y), 3, std::uint8_t{200});
    Mask right(16, 16);
    for (int y = 0; y < 16; ++y)
        for (int x = 8; x < 16; ++x) right.values[std::size_t(y) * 16 + x] = 255;
    const auto whole = makeBlendProgress(0, 1, a, b, nullptr, 0.5);
    const auto masked = makeBlendProgress(0, 1, a, b, &right, 0.5);
    EXPECT_NEAR(0.5, blendProgress(*whole, half), 1e-6);
    EXPECT_NEAR(1.0, blendProgress(*masked, half), 1e-6);
}

TransferFunction1D band(double lo, double hi, double alpha, Rgb rgb) {
    TransferFunction1D tf;
    tf.color = {{lo, rgb}, {hi, rgb}};
    tf.opacity = {{lo, 0.0}, {lo + 50, alpha}, {hi - 50, alpha}, {hi, 0.0}};
    return tf;
}

EditSource source(const std::string& label, const TransferFunction1D& tf, double vote) {
    EditSource s;
    s.label = label;
    s.tf = tf;
    s.weight = vote;
    return s;
}

// The head-like phantom's shell (500) and core (1500), fused 1/1.
struct HeadLike : ::testing::Test {
    PreparedVolume volume{test::headLike(64)};
    TransferFunction1D shell = band(250, 750, 0.6, {0.9f, 0.6f, 0.5f});
    TransferFunction1D core = band(1100, 1700, 0.9, {1.0f, 1.0f, 0.9f});
    EditRequest request() const {
        EditRequest r;
        r.render.width = r.render.height = 96;
        r.operations = {{EditOp::Fuse, {source("shell", shell, 1.0), source("core", core, 1.0)}}};
        return r;
    }
};

TEST_F(HeadLike, EachSourceIsFullyPresentInItsOwnImageAndAbsentInTheOther) {
    const EditProblem problem(volume, request(), {.restrictToGenome = false});
    ASSERT_EQ(problem.energy().visibilityTerms().size(), 2u);
    const auto shellAlone = problem.evaluate(buildLut(shell, problem.domain()), 0);
    const auto coreAlone = problem.evaluate(buildLut(core, problem.domain()), 0);
    EXPECT_NEAR(1.0, shellAlone.presence[0], 1e-6);
    EXPECT_NEAR(0.0, shellAlone.presence[1], 1e-6);  // the opaque shell hides the core
    EXPECT_NEAR(0.0, coreAlone.presence[0], 1e-6);
    EXPECT_NEAR(1.0, coreAlone.presence[1], 1e-6);
    // Each alone misses the other's share (1/2 of the votes) entirely: visibility term 1.
    EXPECT_NEAR(1.0, shellAlone.visibility, 1e-6);
    EXPECT_NEAR(1.0, coreAlone.visibility, 1e-6);
    // Without +visibility the term is off.
    EditRequest paper = request();
    paper.metric = "edge";
    const EditProblem imageOnly(volume, paper, {.restrictToGenome = false});
    EXPECT_EQ(0.0, imageOnly.evaluate(buildLut(shell, imageOnly.domain()), 0).visibility);
}

TEST_F(HeadLike, ATranslucentShellShowsBothAndScoresBelowEither) {
    const EditProblem problem(volume, request(), {.restrictToGenome = false});
    TransferFunction1D both = band(250, 750, 0.05, {0.9f, 0.6f, 0.5f});
    for (const auto& p : core.opacity) both.opacity.push_back(p);
    for (const auto& c : core.color) both.color.push_back(c);
    VisibleWeights visible;
    const auto value = problem.evaluate(buildLut(both, problem.domain()), 0, nullptr, &visible);
    const auto shares = problem.visibilityShares(visible);
    EXPECT_GT(shares[0], 0.2);
    EXPECT_GT(shares[1], 0.2);
    const auto whole = visible.shares();  // all of the opacity is the two sources'
    EXPECT_NEAR(1.0, whole[0] + whole[1], 1e-3);
    EXPECT_LT(value.energy, problem.evaluate(buildLut(shell, problem.domain()), 0).energy);
    EXPECT_LT(value.energy, problem.evaluate(buildLut(core, problem.domain()), 0).energy);
}

TEST(FuseShowsBoth, TheSearchBalancesWhatNoLinearCombinationCan) {
    // A thick, dense outer layer (radius 0.2n..0.45n, opacity 1 per mm): the linear grid's
    // smallest non-zero weight (0.1) still hides most of the core, so no linear combination
    // gives both sources a quarter of the screen; the search, free per value, can.
    Volume v = phantom::shell(64, 0.2 * 64, 0.45 * 64, 500.0f);
    const Volume core = phantom::sphere(64, 0.12 * 64, 1500.0f);
    for (std::size_t i = 0; i < v.data.size(); ++i) v.data[i] += core.data[i];
    const PreparedVolume volume(v);
    EditRequest r;
    r.render.width = r.render.height = 96;
    r.operations = {{EditOp::Fuse,
                     {source("outer", band(250, 750, 1.0, {0.9f, 0.6f, 0.5f}), 1.0),
                      source("core", band(1100, 1700, 1.0, {1.0f, 1.0f, 0.9f}), 1.0)}}};
    r.optimizerSettings.seed = 3;
    r.optimizerSettings.maxGenerations = 40;
    const EditResult result = runEdit(volume, r);
    ASSERT_EQ(result.linear.visibilityShares.size(), 2u);
    EXPECT_LT(std::min(result.linear.visibilityShares[0], result.linear.visibilityShares[1]), 0.25);
    EXPECT_GE(result.terms[0].visibilityShare, 0.25);
    EXPECT_GE(result.terms[1].visibilityShare, 0.25);
    EXPECT_LE(result.energy, 0.9 * result.linear.energy);
}

TEST(Roughness, GrainAboveTheSourcesCosts) {
    LutDomain d;
    d.valueBins = 8;
    Lut smooth, rough;
    smooth.domain = rough.domain = d;
    for (int i = 0; i < 8; ++i) {
        smooth.rgba.push_back({1, 1, 1, i < 4 ? 0.5f : 0.0f});
        rough.rgba.push_back({1, 1, 1, i % 2 ? 0.5f : 0.0f});
    }
    EXPECT_NEAR(0.5, opacityVariation(smooth), 1e-6);
    EXPECT_NEAR(3.5, opacityVariation(rough), 1e-6);
    EXPECT_EQ(0.0, roughnessPenalty(0.5, 0.5));
    EXPECT_NEAR(kSmoothnessWeight * 6.0, roughnessPenalty(3.5, 0.5), 1e-9);
}

}  // namespace
}  // namespace tfs
