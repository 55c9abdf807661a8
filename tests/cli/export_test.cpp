// `tfstudio-cli export`: bad input (one line, exit 2, no file) and a small export that a second
// run takes from the frame cache.
#include "cli_harness.h"

namespace tfs::test {
namespace {

class ExportCli : public CliTest {
  protected:
    /// A two-keyframe linear project of the sphere phantom at 32 px.
    fs::path project() {
        const fs::path volume = sphere(20);
        tf("interior.json", kInteriorTf);
        tf("edge.json", kEdgeTf);
        const fs::path p = dir_ / "project.json";
        writeText(p, R"({"version": 1, "volume": ")" + volume.filename().string() + R"(",
            "size": [32, 32], "fps": 10,
            "keyframes": [{"tf": "interior.json", "label": "Interior", "hold": 0.3},
                          {"tf": "edge.json", "label": "Edge", "role": "focus"}],
            "segments": [{"method": "linear", "frames": 4}]})");
        return p;
    }
    std::string base() { return "export " + quote(project()) + " -q --preset ultrafast"; }
};

TEST_F(ExportCli, CtrlCCancelsLeavingNoTemporaryBehind) {
    // A long export (1000 frames at 256 px), interrupted after 1.5 s: exit 130, no video and
    // no temporary file beside it (the encoder removes it on the way out).
    const fs::path volume = sphere(20);
    tf("interior.json", kInteriorTf);
    tf("edge.json", kEdgeTf);
    const fs::path p = dir_ / "long.json";
    writeText(p, R"({"version": 1, "volume": ")" + volume.filename().string() + R"(",
        "size": [256, 256], "fps": 30,
        "keyframes": [{"tf": "interior.json"}, {"tf": "edge.json"}],
        "segments": [{"method": "linear", "frames": 1000}]})");
    const fs::path out = dir_ / "long.mp4";
    const std::string command = "timeout --preserve-status -s INT 1.5 " +
                                quote(std::string(TFS_CLI_PATH)) + " export " + quote(p) + " -o " +
                                quote(out) + " -q --no-cache --preset ultrafast " +
                                "</dev/null >/dev/null 2>" + quote(dir_ / "_capture" / "ctrlc");
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130) << readText(dir_ / "_capture" / "ctrlc");
    EXPECT_FALSE(fs::exists(out));
    for (const auto& e : fs::directory_iterator(dir_))
        EXPECT_EQ(e.path().filename().string().find(".long.mp4.tmp"), std::string::npos)
            << "left behind: " << e.path();
}

TEST_F(ExportCli, ALeftoverOfAKilledExportIsSweptByTheNextRun) {
    // kill -9 leaves ".NAME.tmp-<pid>-<n>"; the next export removes it when that process is
    // gone, however young the file (no live process has this pid: it exceeds pid_max).
    const fs::path out = dir_ / "out.mp4";
    const fs::path stale = dir_ / ".out.mp4.tmp-2147483000-17";
    writeText(stale, "partial");
    const RunResult r = run(base() + " -o " + quote(out));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(out));
    EXPECT_FALSE(fs::exists(stale));
}

TEST_F(ExportCli, ACacheThatCannotBeAFolderIsBadInputBeforeAnyWork) {
    const fs::path out = dir_ / "out.mp4";
    writeText(dir_ / "file", "not a folder");
    expectBadInput(run(base() + " -o " + quote(out) + " --cache " + quote(dir_ / "file")),
                   "--cache", out);
    expectBadInput(run(base() + " -o " + quote(out) + " --cache " + quote(dir_ / "file" / "sub")),
                   "--cache", out);
}

TEST_F(ExportCli, AFullDiskIsOneLineNamingTheVideoAndLeavesNothing) {
    // The shell stops every file at 512 bytes with SIGXFSZ ignored, so write(2) fails with
    // EFBIG as it fails with ENOSPC on a full disk (issue 17: "internal error", exit 1).
    for (const char* name : {"out.mp4", "out.gif"}) {
        const fs::path out = dir_ / name;
        const RunResult r =
            run(base() + " --no-cache -o " + quote(out), "trap '' XFSZ; ulimit -f 1; exec ");
        expectBadInput(r, out.string(), out);
        EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
    }
}

TEST_F(ExportCli, UnknownCodecIsRejected) {
    const fs::path out = dir_ / "out.mp4";
    expectBadInput(run(base() + " -o " + quote(out) + " --codec mpeg1"), "--codec", out);
}

TEST_F(ExportCli, UnwritableFolderIsRejected) {
    const fs::path out = dir_ / "missing" / "out.mp4";
    expectBadInput(run(base() + " -o " + quote(out)), out.string());
}

TEST_F(ExportCli, BadSizeIsRejected) {
    const fs::path out = dir_ / "out.mp4";
    expectBadInput(run(base() + " -o " + quote(out) + " --size 0x20"), "--size", out);
    expectBadInput(run(base() + " -o " + quote(out) + " --size 20xfoo"), "--size", out);
}

TEST_F(ExportCli, BadFpsAndCrfAreRejected) {
    const fs::path out = dir_ / "out.mp4";
    expectBadInput(run(base() + " -o " + quote(out) + " --fps 0"), "--fps", out);
    expectBadInput(run(base() + " -o " + quote(out) + " --crf 99"), "--crf", out);
}

TEST_F(ExportCli, MissingProjectIsRejected) {
    const fs::path out = dir_ / "out.mp4";
    expectBadInput(run("export " + quote(dir_ / "nope.json") + " -o " + quote(out)), "nope.json",
                   out);
}

TEST_F(ExportCli, ExportsAndReusesTheFrameCache) {
    const fs::path out = dir_ / "clip.mp4";
    const std::string args = base() + " -o " + quote(out) + " --size 40 --captions --progress-bar";
    const RunResult first = run(args);
    ASSERT_EQ(first.exitCode, 0) << first.err;
    EXPECT_EQ(first.err, "");  // -q
    EXPECT_TRUE(fs::is_regular_file(out));
    EXPECT_GT(fs::file_size(out), 0u);
    EXPECT_NE(first.out.find("5 frames (5 rendered, 0 from the frame cache"), std::string::npos)
        << first.out;
    EXPECT_TRUE(fs::is_directory(dir_ / ".tfs-cache" / "frames"));
    const RunResult second = run(args);
    ASSERT_EQ(second.exitCode, 0) << second.err;
    EXPECT_NE(second.out.find("(0 rendered, 5 from the frame cache"), std::string::npos)
        << second.out;
    EXPECT_TRUE(tempLeftovers(dir_).empty());
}

TEST_F(ExportCli, ProgressGoesToStderrUnlessQuiet) {
    const fs::path out = dir_ / "clip.gif";  // the codec follows the extension
    const RunResult r = run("export " + quote(project()) + " -o " + quote(out) + " --no-cache");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("encoding frame 5 / 5"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("gif"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir_ / ".tfs-cache"));
}

TEST_F(ExportCli, CompareAlsoWritesTheComparisonVideo) {
    const fs::path out = dir_ / "cmp";
    const RunResult r = run("compare " + quote(project()) + " -o " + quote(out) +
                            " --generations 2 --population 8 --seed 1");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::is_regular_file(out / "comparison.mp4"));
    EXPECT_GT(fs::file_size(out / "comparison.mp4"), 0u);
    EXPECT_NE(r.out.find("comparison video"), std::string::npos) << r.out;
    EXPECT_TRUE(tempLeftovers(out).empty());
}

}  // namespace
}  // namespace tfs::test
