// The metric validity suite: the shipped suite judges the default energy right and catches an
// energy known to be wrong; bad suites are one-line errors.
#include "tfs/edit/validity.h"

#include <gtest/gtest.h>

#include <fstream>

#include "test_paths.h"
#include "tfs/core/error.h"
#include "tfs/edit/energy.h"

namespace tfs {
namespace {

std::filesystem::path suitePath() { return test::sourceDir() / "samples/validity/suite.json"; }

TEST(ValiditySuite, TheDefaultEnergyAgreesWithTheUsersJudgements) {
    ASSERT_TRUE(std::filesystem::exists(test::sourceDir() / "samples/data/ct-head.nhdr"))
        << "the suite's CT cases need ./tfs.sh samples";
    const ValiditySuite suite = loadValiditySuite(suitePath());
    const auto reports = runValiditySuite(suite, {defaultEnergy(), "contour"});
    ASSERT_EQ(reports.size(), 2u);
    const ValidityReport& ours = reports[0];
    SCOPED_TRACE(validitySummary(reports));
    EXPECT_GE(ours.share(), 0.95);
    const auto [fuseOk, fuseAll] = ours.kindPassed("fuse-occlusion");
    EXPECT_GT(fuseAll, 0);
    EXPECT_EQ(fuseOk, fuseAll);
    // The paper's recall-only contour ranks a single source above an image showing both: the
    // suite must see that, or it could not tell a right energy from a wrong one.
    const auto [contourOk, contourAll] = reports[1].kindPassed("fuse-occlusion");
    EXPECT_LT(contourOk, contourAll);
    EXPECT_LT(reports[1].share(), ours.share());
}

std::filesystem::path writeSuite(const std::string& name, const std::string& text) {
    const auto path = test::scratchDir() / name;
    std::ofstream(path) << text;
    return path;
}

TEST(ValiditySuite, BadSuitesNameTheFileAndTheField) {
    const std::string edit =
        R"("edit": {"volume": "phantom:two-material:32", "size": 32, "operations": [{"op": "fuse",
        "sources": [{"tf": ")" +
        (test::sourceDir() / "samples/validity/tf/phantom-left.json").string() + R"("}]}]})";
    auto expectError = [&](const std::string& text, const std::string& fragment) {
        const auto path = writeSuite("suite.json", text);
        try {
            (void)loadValiditySuite(path);
            FAIL() << "expected InputError for " << fragment;
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(path.string()), std::string::npos) << what;
            EXPECT_NE(what.find(fragment), std::string::npos) << what;
            EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        }
    };
    expectError("{", "not valid JSON");
    expectError(R"({"version": 2, "cases": []})", "version");
    const std::string tf = (test::sourceDir() / "samples/validity/tf/phantom-left.json").string();
    expectError(R"({"version": 1, "cases": [{"name": "a", "kind": "k", )" + edit +
                    R"(, "candidates": {"x": {"tf": ")" + tf +
                    R"("}}, "rankings": [{"better": "x", "worse": "y"}]}]})",
                "names no candidate 'y'");
    expectError(R"({"version": 1, "cases": [{"name": "a", "kind": "k", )" + edit +
                    R"(, "candidates": {"x": {"blank": true}, "z": {"noise": 1}},
                    "rankings": [{"better": "x", "worse": "z"}]}]})",
                "rankings compare TF candidates");
    expectError(R"({"version": 1, "cases": [{"name": "a", "kind": "k", )" + edit +
                    R"(, "candidates": {"x": {"sparkle": 1}}, "scores": [{"image": "x",
                    "max": 0.1}]}]})",
                "unknown key 'sparkle'");
}

TEST(ValiditySuite, AnEnergyThatCannotScoreACaseFailsItsChecksWithTheReason) {
    // The selected rectangle holds only background: contour finds no edges there, edge sees a
    // blank source; the checks fail and say why, and the run goes on to the next energy.
    const std::string tf = (test::sourceDir() / "samples/validity/tf/phantom-left.json").string();
    const auto path = writeSuite("empty.json", R"({"version": 1, "cases": [{"name": "empty",
        "kind": "score", "edit": {"volume": "phantom:two-material:32", "size": 48,
        "operations": [{"op": "fuse", "sources": [{"tf": ")" +
                                                   tf + R"(", "rect": [0, 0, 6, 6]}]}]},
        "candidates": {"blank": {"blank": true}}, "scores": [{"image": "blank", "max": 0.1}]}]})");
    const auto reports = runValiditySuite(loadValiditySuite(path), {"contour", "edge"});
    ASSERT_EQ(reports.size(), 2u);
    for (const auto& [report, reason] :
         {std::pair{&reports[0], "no edges"}, {&reports[1], "blank"}}) {
        ASSERT_EQ(report->checks.size(), 1u);
        EXPECT_FALSE(report->checks[0].passed);
        EXPECT_NE(report->checks[0].why.find(reason), std::string::npos) << report->checks[0].why;
    }
}

}  // namespace
}  // namespace tfs
