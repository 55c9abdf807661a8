// The metric registry, input checks, SSIM and the hybrid metric, on images with known answers.
#include "tfs/similarity/metric.h"

#include <gtest/gtest.h>

#include <cstdint>

#include "tfs/similarity/metrics.h"

namespace tfs {
namespace {

void fillRect(Image& image, int x0, int y0, int w, int h, std::uint8_t v) {
    for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x) {
            std::uint8_t* p = image.pixel(x, y);
            p[0] = p[1] = p[2] = v;
        }
}

Image uniform(int n, std::uint8_t v) {
    Image image(n, n);
    fillRect(image, 0, 0, n, n, v);
    return image;
}

Mask rectMask(int n, int x0, int y0, int w, int h) {
    Mask mask(n, n);
    for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x) mask.values[y * n + x] = 255;
    return mask;
}

// SSIM of two constant images: only the luminance term is left.
double constantSsim(double a, double b) {
    const double c1 = (0.01 * 255) * (0.01 * 255);
    return (2 * a * b + c1) / (a * a + b * b + c1);
}

TEST(Registry, NamesTheFiveMetricsDefaultFirst) {
    const std::vector<std::string> expected{"edge", "contour", "contour-paper", "ssim", "hybrid"};
    EXPECT_EQ(metricNames(), expected);
    for (const auto& name : metricNames()) EXPECT_EQ(makeMetric(name)->name(), name);
}

TEST(Registry, UnknownNameListsTheKnownOnes) {
    try {
        (void)makeMetric("psnr");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'psnr'"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("edge, contour, contour-paper, ssim, hybrid"),
                  std::string::npos);
    }
}

TEST(Registry, InvalidOptionsAreInputErrors) {
    MetricOptions zeroThreshold;
    zeroThreshold.threshold = 0;
    MetricOptions evenWindow;
    evenWindow.windowOverride = 4;
    MetricOptions heavyEdges;
    heavyEdges.edgeWeight = 1.5;
    MetricOptions swappedCanny;
    swappedCanny.cannyLow = 200;
    for (const auto& options : {zeroThreshold, evenWindow, heavyEdges, swappedCanny})
        EXPECT_THROW((void)makeMetric("contour", options), InputError);
}

TEST(Inputs, BadMasksAndSizesAreInputErrors) {
    const auto metric = makeMetric("contour");
    Image image(32, 32);
    fillRect(image, 8, 8, 16, 16, 200);
    const Mask wrongSize(16, 32, 1);
    const Mask empty(32, 32, 0);
    EXPECT_THROW((void)metric->prepareSource(image, &wrongSize), InputError);
    EXPECT_THROW((void)metric->prepareSource(image, &empty), InputError);
    EXPECT_THROW((void)metric->prepareSource(Image(), nullptr), InputError);
    EXPECT_THROW((void)metric->prepareTarget(Image()), InputError);
    const auto source = metric->prepareSource(image, nullptr);
    const auto smaller = metric->prepareTarget(Image(16, 16));
    EXPECT_THROW((void)metric->score(*source, *smaller), InputError);
}

TEST(Inputs, PreparedObjectsOfAnotherMetricAreRejected) {
    const auto contour = makeMetric("contour");
    const auto ssim = makeMetric("ssim");
    Image image(32, 32);
    fillRect(image, 8, 8, 16, 16, 200);
    const auto source = contour->prepareSource(image, nullptr);
    const auto target = ssim->prepareTarget(image);
    try {
        (void)contour->score(*source, *target);
        FAIL() << "expected Error";
    } catch (const InputError&) {
        FAIL() << "a programming error, not bad input";
    } catch (const Error&) {
    }
}

TEST(Inputs, ContourVariantsDoNotMix) {
    // contour and contour-paper share prepared types; their maps mean different things.
    const auto contour = makeMetric("contour");
    const auto paper = makeMetric("contour-paper");
    Image image(32, 32);
    fillRect(image, 8, 8, 16, 16, 200);
    const auto source = contour->prepareSource(image, nullptr);
    EXPECT_THROW((void)contour->score(*source, *paper->prepareTarget(image)), Error);
    EXPECT_THROW((void)paper->score(*source, *paper->prepareTarget(image)), Error);
}

TEST(Ssim, IdenticalScoresOne) {
    const auto metric = makeMetric("ssim");
    Image image(128, 128);
    fillRect(image, 20, 30, 60, 50, 220);
    fillRect(image, 70, 10, 30, 100, 90);
    EXPECT_NEAR(metric->similarity(image, nullptr, image), 1.0, 1e-6);
}

TEST(Ssim, ConstantImagesLeaveTheLuminanceTerm) {
    const auto metric = makeMetric("ssim");
    EXPECT_NEAR(metric->similarity(uniform(64, 100), nullptr, uniform(64, 150)),
                constantSsim(100, 150), 1e-5);
}

TEST(Ssim, MaskSelectsWhereTheMeanIsTaken) {
    // Left half 100, right half 200; masks stay > 5 px (the window radius) from the step.
    const int n = 128;
    Image source = uniform(n, 100);
    fillRect(source, n / 2, 0, n / 2, n, 200);
    const Mask left = rectMask(n, 0, 0, n / 2 - 8, n);
    const Mask right = rectMask(n, n / 2 + 8, 0, n / 2 - 8, n);
    const auto metric = makeMetric("ssim");
    EXPECT_NEAR(metric->similarity(source, &left, uniform(n, 100)), 1.0, 1e-5);
    EXPECT_NEAR(metric->similarity(source, &right, uniform(n, 100)), constantSsim(200, 100), 1e-5);
}

TEST(Ssim, AntiCorrelatedStructureClampsToZero) {
    const int n = 64;
    Image checker(n, n), inverted(n, n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const bool on = ((x / 4) + (y / 4)) % 2 == 0;
            fillRect(checker, x, y, 1, 1, on ? 200 : 55);
            fillRect(inverted, x, y, 1, 1, on ? 55 : 200);
        }
    EXPECT_DOUBLE_EQ(makeMetric("ssim")->similarity(checker, nullptr, inverted), 0.0);
}

TEST(Hybrid, EdgeFreeSourceIsScoredByIntensity) {
    const auto metric = makeMetric("hybrid");
    const auto source = metric->prepareSource(uniform(64, 200), nullptr);
    EXPECT_EQ(source->edgePixels(), 0u);
    EXPECT_TRUE(source->scorable());
    EXPECT_NEAR(metric->score(*source, *metric->prepareTarget(uniform(64, 100))),
                1.0 - 100.0 / 255.0, 1e-12);
    EXPECT_NEAR(metric->score(*source, *metric->prepareTarget(uniform(64, 200))), 1.0, 1e-12);
}

TEST(Hybrid, WeighsContourAndIntensity) {
    // Black left half, white right half against a blank black target: the contour term is 0,
    // the mean grey difference is half of 255, so S = 0.5 * 0 + 0.5 * 0.5.
    const int n = 256;
    Image step(n, n);
    fillRect(step, n / 2, 0, n / 2, n, 255);
    EXPECT_NEAR(makeMetric("hybrid")->similarity(step, nullptr, Image(n, n)), 0.25, 1e-3);
    EXPECT_NEAR(makeMetric("hybrid")->similarity(step, nullptr, step), 1.0, 1e-12);

    MetricOptions edgesOnly;
    edgesOnly.edgeWeight = 1.0;
    Image shifted(n, n);
    fillRect(shifted, n / 2 + 3, 0, n / 2 - 3, n, 255);
    EXPECT_DOUBLE_EQ(makeMetric("hybrid", edgesOnly)->similarity(step, nullptr, shifted),
                     makeMetric("contour")->similarity(step, nullptr, shifted));
}

}  // namespace
}  // namespace tfs
