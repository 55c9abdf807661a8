// Command-line parse errors (CLI11): exit 2 and one line naming the offending flag or argument;
// --help and --version succeed.
#include "cli_harness.h"

namespace tfs::test {
namespace {

using ParseTest = CliTest;

TEST_F(ParseTest, UnknownOptionOfASubcommand) {
    const auto out = dir_ / "out.png";
    expectBadInput(run("render " + quote(sphere()) + " --tf " + quote(tf("a.json", kInteriorTf)) +
                       " -o " + quote(out) + " --bogus 3"),
                   "--bogus", out);
    expectBadInput(run("info " + quote(sphere()) + " --frobnicate"), "--frobnicate");
}

TEST_F(ParseTest, MissingRequiredArguments) {
    // (--tf is optional: without it the volume's default preset is rendered.)
    expectBadInput(run("render " + quote(sphere()) + " --tf " + quote(tf("a.json", kInteriorTf))),
                   "--output");
    expectBadInput(run("info"), "volume");
    expectBadInput(run("similarity " + quote(dir_ / "a.png")), "source");
    expectBadInput(run("edit " + quote(dir_ / "spec.json")), "--output");
}

TEST_F(ParseTest, NoSubcommand) { expectBadInput(run(""), "subcommand"); }

TEST_F(ParseTest, UnknownSubcommandIsNamed) { expectBadInput(run("paint"), "paint"); }

TEST_F(ParseTest, NonNumericOptionValue) {
    expectBadInput(run("render " + quote(sphere()) + " --tf " + quote(tf("a.json", kInteriorTf)) +
                       " -o " + quote(dir_ / "out.png") + " --azimuth left"),
                   "--azimuth", dir_ / "out.png");
}

// One --threads rule on every command that has it (issue 17: `--threads -5` ran).
TEST_F(ParseTest, ThreadsOutsideZeroTo1024IsRefusedByEveryCommand) {
    const std::string volume = quote(sphere()), tfFile = quote(tf("a.json", kInteriorTf));
    const auto out = dir_ / "out.png";
    for (const char* bad : {"-5", "1025", "two"}) {
        SCOPED_TRACE(bad);
        const std::string t = std::string(" --threads ") + bad;
        expectBadInput(run("render " + volume + " --tf " + tfFile + " -o " + quote(out) + t),
                       "--threads", out);
        expectBadInput(run("viewpoint " + volume + " --tf " + tfFile + t), "--threads");
        expectBadInput(run("metric-check" + t), "--threads");
        expectBadInput(run("edit " + quote(dir_ / "spec.json") + " -o " + quote(dir_ / "e") + t),
                       "--threads");
    }
}

TEST_F(ParseTest, HelpAndVersionSucceed) {
    const RunResult help = run("--help");
    EXPECT_EQ(help.exitCode, 0);
    for (const char* sub : {"info", "render", "edit", "similarity"})
        EXPECT_NE(help.out.find(sub), std::string::npos) << sub;
    const RunResult version = run("--version");
    EXPECT_EQ(version.exitCode, 0);
    EXPECT_NE(version.out.find("0.1.0"), std::string::npos) << version.out;
}

}  // namespace
}  // namespace tfs::test
