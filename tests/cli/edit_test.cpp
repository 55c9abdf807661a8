// `tfstudio-cli edit`: a tiny fuse edit end to end (outputs, report, reproducibility), and the
// bad-input contract for specs.
#include <nlohmann/json.hpp>

#include "cli_harness.h"
#include "tfs/tf/tf_io.h"

namespace tfs::test {
namespace {

using nlohmann::json;

class EditTest : public SphereCliTest {
  protected:
    // A fuse of the two phantom TFs at 64 px, 3 generations of 10: about a second.
    json spec() const {
        return {{"volume", "sphere.nhdr"},
                {"size", 64},
                {"operations",
                 {{{"op", "fuse"},
                   {"sources",
                    {{{"tf", "a.json"}, {"vote", 1.0}}, {{"tf", "b.json"}, {"vote", 0.5}}}}}}},
                {"ga", {{"max_generations", 3}, {"population", 10}, {"seed", 3}}}};
    }

    fs::path writeSpec(const json& j, const std::string& name = "spec.json") {
        writeText(dir_ / name, j.dump(2));
        return dir_ / name;
    }

    RunResult edit(const fs::path& specPath, const fs::path& out, const std::string& extra = "") {
        return run("edit " + quote(specPath) + " -o " + quote(out) + " --final-size 64 " + extra);
    }

    // A failed edit leaves no output files (the folder itself may have been made).
    static void expectNoOutputs(const fs::path& out) {
        std::error_code ec;
        if (!fs::is_directory(out, ec)) return;
        for (const auto& e : fs::directory_iterator(out))
            ADD_FAILURE() << "left behind: " << e.path();
    }

    void expectSpecRejected(const json& j, const std::string& names) {
        const auto path = writeSpec(j);
        expectBadInput(edit(path, dir_ / "out"), names);
        expectNoOutputs(dir_ / "out");
    }
};

TEST_F(EditTest, WritesTargetAndReport) {
    const auto out = dir_ / "out";
    const RunResult r = edit(writeSpec(spec()), out, "-q");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");  // -q: no progress lines
    EXPECT_NE(r.out.find("energy"), std::string::npos) << r.out;

    EXPECT_NO_THROW(loadTransferFunction(out / "target.tf.json"));
    const Image target = readPng(out / "target.png");
    EXPECT_EQ(target.width, 64);
    EXPECT_EQ(target.height, 64);
    const json report = json::parse(readText(out / "report.json"));
    for (const char* key : {"energy", "similarities", "metric", "floors", "generations",
                            "evaluations", "seconds", "best_energy_per_generation"})
        EXPECT_TRUE(report.contains(key)) << key;
    EXPECT_EQ(report["similarities"].size(), 2u);
    EXPECT_EQ(report["floors"].size(), 2u);
    for (const auto& s : report["similarities"]) {
        EXPECT_GE(s.get<double>(), 0.0);
        EXPECT_LE(s.get<double>(), 1.0);
    }
    EXPECT_EQ(report["metric"], "edge+visibility");
    // Per source, its share of what reaches the screen; the energy's parts add up.
    ASSERT_EQ(report["visibility_shares"].size(), 2u);
    for (const auto& s : report["visibility_shares"]) {
        EXPECT_GE(s.get<double>(), 0.0);
        EXPECT_LE(s.get<double>(), 1.0);
    }
    const auto& parts = report["energy_parts"];
    EXPECT_NEAR(report["energy"].get<double>(),
                parts["image"].get<double>() + parts["visibility"].get<double>() +
                    parts["smoothness"].get<double>() + parts["coherence"].get<double>(),
                1e-9);
    EXPECT_GE(report["generations"].get<int>(), 1);
    EXPECT_LE(report["generations"].get<int>(), 3);
    EXPECT_GE(report["evaluations"].get<long>(), 10);
    // The search starts from the best linear combination and keeps its best: never worse.
    EXPECT_LE(report["energy"].get<double>(), report["linear_energy"].get<double>() + 1e-12);
    const auto& best = report["best_energy_per_generation"];
    ASSERT_FALSE(best.empty());
    for (std::size_t g = 1; g < best.size(); ++g)
        EXPECT_LE(best[g].get<double>(), best[g - 1].get<double>() + 1e-12) << "generation " << g;
    EXPECT_FALSE(fs::exists(out / "linear.png"));
    EXPECT_TRUE(tempLeftovers(out).empty());
}

TEST_F(EditTest, BadFlagsFailBeforeAnyWork) {
    // --final-size used to be checked only after the search, with target.tf.json written.
    const auto path = writeSpec(spec());
    for (const char* size : {"0", "-1", "100000"}) {
        const RunResult r =
            run("edit " + quote(path) + " -o " + quote(dir_ / "out") + " --final-size " + size);
        expectBadInput(r, "--final-size");
        expectNoOutputs(dir_ / "out");
    }
    expectBadInput(run("edit " + quote(path) + " -o " + quote(dir_ / "out") + " --threads -5"),
                   "--threads");
    expectBadInput(
        run("edit " + quote(path) + " -o " + quote(dir_ / "out") + " --population 1000000000"),
        "--population");
}

TEST_F(EditTest, CompareLinearWritesBaseline) {
    const auto out = dir_ / "out";
    const RunResult r = edit(writeSpec(spec()), out, "-q --compare-linear");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json report = json::parse(readText(out / "report.json"));
    ASSERT_TRUE(report.contains("linear_energy"));
    ASSERT_TRUE(report.contains("linear_weights"));
    EXPECT_EQ(report["linear_weights"].size(), 2u);
    const Image linear = readPng(out / "linear.png");
    EXPECT_EQ(linear.width, 64);
    EXPECT_EQ(linear.height, 64);
    EXPECT_TRUE(fs::exists(out / "comparison.png"));
}

TEST_F(EditTest, SameSeedSameResult) {
    const auto specPath = writeSpec(spec());
    const RunResult first = edit(specPath, dir_ / "one", "-q --seed 11");
    const RunResult second = edit(specPath, dir_ / "two", "-q --seed 11");
    ASSERT_EQ(first.exitCode, 0) << first.err;
    ASSERT_EQ(second.exitCode, 0) << second.err;
    const json a = json::parse(readText(dir_ / "one" / "report.json"));
    const json b = json::parse(readText(dir_ / "two" / "report.json"));
    EXPECT_EQ(a["energy"].get<double>(), b["energy"].get<double>());
    EXPECT_EQ(a["best_energy_per_generation"], b["best_energy_per_generation"]);
    EXPECT_EQ(readText(dir_ / "one" / "target.tf.json"), readText(dir_ / "two" / "target.tf.json"));
}

TEST_F(EditTest, VotesAndAlphasOutsideUnitInterval) {
    json j = spec();
    j["operations"][0]["sources"][0]["vote"] = 1.5;
    expectSpecRejected(j, (dir_ / "spec.json").string());
    j = spec();
    j["operations"][0]["sources"][1]["vote"] = -0.25;
    expectSpecRejected(j, (dir_ / "spec.json").string());
    j = spec();
    j["operations"] = {
        {{"op", "blend"},
         {"sources", {{{"tf", "a.json"}, {"alpha", 0.5}}, {{"tf", "b.json"}, {"alpha", 1.01}}}}}};
    expectSpecRejected(j, (dir_ / "spec.json").string());
}

TEST_F(EditTest, UnknownOpAndMalformedSpecs) {
    json j = spec();
    j["operations"][0]["op"] = "merge";
    expectSpecRejected(j, (dir_ / "spec.json").string());
    j = spec();
    j["colour"] = "red";
    expectSpecRejected(j, (dir_ / "spec.json").string());
    writeText(dir_ / "broken.json", R"({"volume": "sphere.nhdr", "operations": [)");
    expectBadInput(edit(dir_ / "broken.json", dir_ / "out"), (dir_ / "broken.json").string());
    expectBadInput(edit(dir_ / "no-spec.json", dir_ / "out"), (dir_ / "no-spec.json").string());
    expectNoOutputs(dir_ / "out");
}

TEST_F(EditTest, SpecWithUnknownMetricOrOptimizer) {
    json j = spec();
    j["metric"] = "bogus";
    expectSpecRejected(j, (dir_ / "spec.json").string());
    j = spec();
    j["ga"]["optimizer"] = "annealing";
    expectSpecRejected(j, (dir_ / "spec.json").string());
}

TEST_F(EditTest, SpecNamingMissingFiles) {
    json j = spec();
    j["operations"][0]["sources"][1]["tf"] = "gone.json";
    expectSpecRejected(j, (dir_ / "gone.json").string());
    j = spec();
    j["operations"][0]["sources"][0]["mask"] = "gone-mask.png";
    expectSpecRejected(j, (dir_ / "gone-mask.png").string());
    j = spec();
    j["volume"] = "gone.nhdr";
    expectSpecRejected(j, (dir_ / "gone.nhdr").string());
}

TEST_F(EditTest, EmptyMask) {
    writePng(dir_ / "empty.png", Mask(64, 64));
    json j = spec();
    j["operations"][0]["sources"][0]["mask"] = "empty.png";
    expectSpecRejected(j, (dir_ / "empty.png").string());
}

TEST_F(EditTest, MaskOfTheWrongShape) {
    // Scaling a mask drawn at another resolution of this view is fine; a mask of another aspect
    // ratio cannot belong to the 64 x 64 edit view.
    writePng(dir_ / "strip.png", Mask(64, 16, 255));
    json j = spec();
    j["operations"][0]["sources"][0]["mask"] = "strip.png";
    expectSpecRejected(j, (dir_ / "strip.png").string());
}

TEST_F(EditTest, SourceWithNoEdges) {
    // Opacity 0 everywhere: the source image is blank background, nothing to match.
    tf("clear.json", R"([{"RGBPoints":[0,1,1,1, 1000,1,1,1],"Points":[0,0,0.5,0, 1000,0,0.5,0]}])");
    json j = spec();
    j["operations"][0]["sources"][1]["tf"] = "clear.json";
    expectSpecRejected(j, "clear.json");
}

TEST_F(EditTest, UnwritableOutputFolder) {
    writeText(dir_ / "plain-file", "x");
    const auto out = dir_ / "plain-file" / "out";
    expectBadInput(edit(writeSpec(spec()), out), out.string());
}

TEST_F(EditTest, BadFlagValues) {
    const auto specPath = writeSpec(spec());
    expectBadInput(edit(specPath, dir_ / "out", "--size 8"), "--size");
    expectBadInput(edit(specPath, dir_ / "out", "--metric bogus"), "--metric");
    expectBadInput(edit(specPath, dir_ / "out", "--optimizer annealing"), "--optimizer");
    expectNoOutputs(dir_ / "out");
}

}  // namespace
}  // namespace tfs::test
