// `tfstudio-cli farm` without a cluster: the bad-input contract before anything is written or
// submitted, and the scripts of --dry-run run by hand as Slurm would run them (one array task
// at a time, SLURM_ARRAY_TASK_ID set) make the video and leave a marker per piece. The run on a
// real Slurm is tests/farm/slurm_farm_test.sh.
#include <nlohmann/json.hpp>

#include "cli_harness.h"

namespace tfs::test {
namespace {

using nlohmann::json;

class FarmCli : public SphereCliTest {
  protected:
    void SetUp() override {
        SphereCliTest::SetUp();
        const json p = {
            {"version", 1},
            {"volume", "sphere.nhdr"},
            {"size", {32, 32}},
            {"fps", 10},
            {"keyframes", {{{"tf", "a.json"}}, {{"tf", "b.json"}}, {{"tf", "a.json"}}}},
            {"segments",
             {{{"method", "similarity"}, {"frames", 2}}, {{"method", "linear"}, {"frames", 3}}}}};
        project_ = dir_ / "project.json";
        writeText(project_, p.dump(2));
    }

    RunResult farm(const std::string& args) {
        return run("farm " + quote(project_) + " " + args +
                   " --generations 2 --population 8 --preset ultrafast");
    }

    /// Runs a piece's script with bash as a Slurm array task would.
    static int runScript(const fs::path& script, int task) {
        const std::string command = "SLURM_ARRAY_TASK_ID=" + std::to_string(task) + " bash " +
                                    quote(script) + " >/dev/null 2>&1";
        const int status = std::system(command.c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

    fs::path project_;
};

TEST_F(FarmCli, BadInputIsOneLineAndWritesNothing) {
    const fs::path out = dir_ / "out.mp4", farmDir = dir_ / "out.mp4.farm";
    expectBadInput(farm("-o " + quote(out)), "--slurm", out);
    expectBadInput(farm("-o " + quote(out) + " --slurm --dry-run --chunks 0"), "--chunks", out);
    expectBadInput(farm("-o " + quote(out) + " --slurm --dry-run --chunks 7"),
                   "7 chunks for 6 frames", out);
    expectBadInput(farm("-o " + quote(out) + " --slurm --dry-run --codec mpeg1"), "--codec", out);
    expectBadInput(farm("-o " + quote(out) + " --slurm --dry-run --no-cache"), "--no-cache", out);
    expectBadInput(farm("-o " + quote(dir_ / "missing" / "out.mp4") + " --slurm --dry-run"),
                   "missing");
    writeText(dir_ / "file", "x");
    expectBadInput(farm("-o " + quote(out) + " --slurm --dry-run --cache " + quote(dir_ / "file")),
                   "--cache", out);
    EXPECT_FALSE(fs::exists(farmDir));
    expectBadInput(run("farm status " + quote(dir_)), "farm.json");
    expectBadInput(run("farm resubmit " + quote(dir_)), "farm.json");
}

TEST_F(FarmCli, DryRunScriptsRunByHandMakeTheVideo) {
    const fs::path out = dir_ / "out.mp4", farmDir = dir_ / "out.mp4.farm";
    const RunResult r = farm("-o " + quote(out) + " --slurm --dry-run --chunks 3 --time 0:10:00");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("6 frames in 3 chunks, similarity segments to solve: 1"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("--array=0,1,2 --dependency=afterok:<tween>"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("--dependency=afterok:<frames>"), std::string::npos) << r.out;
    const json plan = json::parse(readText(farmDir / "farm.json"));
    EXPECT_EQ(plan.at("chunks"), json::parse("[[0,1],[2,3],[4,5]]"));
    EXPECT_EQ(plan.at("tween_segments"), json::parse("[0]"));
    EXPECT_TRUE(plan.at("submissions").empty());
    EXPECT_NE(readText(farmDir / "frames.sbatch").find("#SBATCH --time=0:10:00"),
              std::string::npos);

    // Assembly before the frames: fails, no video, no marker.
    EXPECT_EQ(runScript(farmDir / "assemble.sbatch", 0), 2);
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(farmDir / "done" / "assemble-0"));
    ASSERT_EQ(runScript(farmDir / "tween.sbatch", 0), 0);
    for (int k : {2, 0, 1}) ASSERT_EQ(runScript(farmDir / "frames.sbatch", k), 0) << k;
    ASSERT_EQ(runScript(farmDir / "assemble.sbatch", 0), 0);
    EXPECT_TRUE(fs::exists(out));
    for (const char* m : {"tween-0", "frames-0", "frames-1", "frames-2", "assemble-0"})
        EXPECT_TRUE(fs::exists(farmDir / "done" / m)) << m;
}

}  // namespace
}  // namespace tfs::test
