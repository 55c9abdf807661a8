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
