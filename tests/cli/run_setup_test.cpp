// The run options the command line builds from its flags (tween, compare, export, farm).
#include "run_setup.h"

#include <gtest/gtest.h>

#include "tfs/core/error.h"

namespace tfs::cli {
namespace {

using timeline::Pace;
using timeline::TweenMethod;

TEST(RunSetup, RunOptionsRejectBadFlags) {
    RunChoices c;
    c.outDir = "out";
    EXPECT_EQ(runOptions(c, {}).tween.cacheDir, std::filesystem::path("out") / ".cache");
    c.method = "cubic";
    EXPECT_THROW(runOptions(c, {}), InputError);
    c.method = "linear";
    EXPECT_EQ(*runOptions(c, {}).method, TweenMethod::Linear);
    c.method = "ot";
    EXPECT_EQ(*runOptions(c, {}).method, TweenMethod::OptimalTransport);
    EXPECT_EQ(runOptions(c, {}).pace, Pace::Alpha);
    c.pace = "even";
    EXPECT_EQ(runOptions(c, {}).pace, Pace::Even);
    c.pace = "bogus";
    EXPECT_THROW(runOptions(c, {}), InputError);
    c.pace = "alpha";
    c.coherence = -1;
    EXPECT_THROW(runOptions(c, {}), InputError);
}

TEST(RunSetup, RunOptionsCarryTheSearchFlags) {
    RunChoices c;
    c.outDir = "out";
    c.cacheDir = "elsewhere";
    c.seed = 7;
    c.generations = 12;
    c.population = 20;
    c.noWarmStart = true;
    const auto o = runOptions(c, "volume-1");
    EXPECT_EQ(o.tween.cacheDir, std::filesystem::path("elsewhere"));
    EXPECT_EQ(o.tween.optimizer.seed, 7u);
    EXPECT_EQ(o.tween.optimizer.maxGenerations, 12);
    EXPECT_EQ(o.tween.optimizer.population, 20);
    EXPECT_FALSE(o.tween.warmStart);
    EXPECT_EQ(o.tween.volumeKey, "volume-1");
    c.noCache = true;
    EXPECT_TRUE(runOptions(c, {}).tween.cacheDir.empty());
}

}  // namespace
}  // namespace tfs::cli
