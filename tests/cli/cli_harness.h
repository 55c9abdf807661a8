#pragma once
// Runs the real tfstudio-cli binary (TFS_CLI_PATH) with stdout and stderr captured, and writes the
// small input files the end-to-end tests feed it: detached NRRD volumes, TF presets, PNGs, specs.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "phantoms.h"
#include "test_paths.h"
#include "tfs/core/image.h"
#include "tfs/core/volume.h"

namespace tfs::test {

namespace fs = std::filesystem;

struct RunResult {
    int exitCode = -1;  ///< -1 when the process died from a signal
    int signal = 0;     ///< the signal that killed it, 0 if none
    std::string out, err;
};

inline std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void writeText(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
}

/// Single-quoted for /bin/sh.
inline std::string quote(const std::string& text) {
    std::string q = "'";
    for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}
inline std::string quote(const fs::path& path) { return quote(path.string()); }

/// Lines of stderr: a one-line message is text ending in the only '\n', with no '\r' (a progress
/// line overwritten in place would still be a second line on a log file).
inline int lineCount(const std::string& text) {
    if (text.empty()) return 0;
    int lines = 0;
    for (char c : text) lines += c == '\n' || c == '\r';
    return lines + (text.back() != '\n' && text.back() != '\r');
}

/// Detached NRRD: NAME.nhdr + NAME.raw (little-endian float32) in `dir`. `sizes` overrides the
/// header's sizes line (to make it disagree with the data), `type` the type line.
inline fs::path writeNhdr(const fs::path& dir, const std::string& name, const Volume& v,
                          const std::string& sizes = "", const std::string& type = "float") {
    const fs::path header = dir / (name + ".nhdr");
    std::ostringstream h;
    h << "NRRD0004\ntype: " << type << "\ndimension: 3\nsizes: ";
    if (sizes.empty())
        h << v.dims[0] << " " << v.dims[1] << " " << v.dims[2];
    else
        h << sizes;
    h << "\nspacings: " << v.spacing[0] << " " << v.spacing[1] << " " << v.spacing[2]
      << "\nencoding: raw\nendian: little\ndata file: " << name << ".raw\n";
    writeText(header, h.str());
    std::ofstream raw(dir / (name + ".raw"), std::ios::binary | std::ios::trunc);
    raw.write(reinterpret_cast<const char*>(v.data.data()),
              static_cast<std::streamsize>(v.data.size() * sizeof(float)));
    return header;
}

/// dir/ball.nhdr: a ball (radius 7 voxels of 24, spacing 1.5, 1, 2 mm) with a patient frame:
/// voxel axes left, anterior, superior (not the identity in LPS).
inline fs::path writeOrientedBall(const fs::path& dir) {
    writeNhdr(dir, "ball", tfs::test::sphere(24, 7.0, 1000.0f, 0.0f, {1.5, 1.0, 2.0}));
    const fs::path header = dir / "ball.nhdr";
    std::string text = readText(header);
    const std::string spacings = "spacings: 1.5 1 2\n";
    text.replace(text.find(spacings), spacings.size(),
                 "space: left-anterior-superior\nspace directions: (1.5,0,0) (0,1,0) (0,0,2)\n");
    writeText(header, text);
    return header;
}

/// A 1D TF in ParaView preset form. The first is opaque red inside the phantom sphere (value
/// 1000 in 0), the second a green shell on its 1-voxel edge ramp.
inline const char* kInteriorTf =
    R"([{"Name":"a","ColorSpace":"RGB","RGBPoints":[0,1,0,0, 1000,1,0.2,0.1],)"
    R"("Points":[0,0,0.5,0, 400,0,0.5,0, 1000,0.8,0.5,0]}])";
inline const char* kEdgeTf =
    R"([{"Name":"b","ColorSpace":"RGB","RGBPoints":[0,0,1,0, 1000,0.2,1,0.3],)"
    R"("Points":[0,0,0.5,0, 200,0,0.5,0, 500,0.6,0.5,0, 800,0,0.5,0, 1000,0,0.5,0]}])";

/// Files directly in `dir` whose name starts with '.' and holds ".tmp": leftovers of an atomic
/// write that did not clean up.
inline std::vector<std::string> tempLeftovers(const fs::path& dir) {
    std::vector<std::string> found;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return found;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        if (!n.empty() && n[0] == '.' && n.find(".tmp") != std::string::npos) found.push_back(n);
    }
    return found;
}

/// Each test gets its own scratch folder; captures of the CLI's output go to a subfolder so that
/// they never show up among a command's outputs.
class CliTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = scratchDir();
        fs::create_directories(dir_ / "_capture");
    }

    /// Runs `tfstudio-cli ARGS` (a shell-quoted argument string), stdin from /dev/null;
    /// `shellPrefix` (e.g. "ulimit -f 1; exec ") goes before the command.
    RunResult run(const std::string& args, const std::string& shellPrefix = "") {
        const fs::path out = dir_ / "_capture" / ("out" + std::to_string(runs_));
        const fs::path err = dir_ / "_capture" / ("err" + std::to_string(runs_));
        ++runs_;
        const std::string command = shellPrefix + quote(std::string(TFS_CLI_PATH)) + " " + args +
                                    " >" + quote(out) + " 2>" + quote(err) + " </dev/null";
        const int status = std::system(command.c_str());
        RunResult r;
        if (WIFEXITED(status)) {
            r.exitCode = WEXITSTATUS(status);
            // /bin/sh reports a child killed by signal N as 128 + N.
            if (r.exitCode > 128) r.signal = r.exitCode - 128;
        } else if (WIFSIGNALED(status)) {
            r.signal = WTERMSIG(status);
        }
        r.out = readText(out);
        r.err = readText(err);
        return r;
    }

    /// The project's bad-input contract: exit 2, no crash, exactly one line on stderr naming
    /// `names`, nothing on stdout, `output` (if given) absent and no temporary file beside it.
    static void expectBadInput(const RunResult& r, const std::string& names,
                               const fs::path& output = {}) {
        EXPECT_EQ(r.signal, 0) << "crashed; stderr: " << r.err;
        EXPECT_EQ(r.exitCode, 2) << "stderr: " << r.err;
        EXPECT_EQ(lineCount(r.err), 1) << "stderr: [" << r.err << "]";
        EXPECT_NE(r.err.find(names), std::string::npos)
            << "stderr does not name '" << names << "': " << r.err;
        EXPECT_EQ(r.out, "");
        if (!output.empty()) {
            EXPECT_FALSE(fs::exists(output)) << output << " was written";
            EXPECT_TRUE(tempLeftovers(output.parent_path()).empty())
                << "temporary file left in " << output.parent_path();
        }
    }

    fs::path sphere(int n = 24) {
        return writeNhdr(dir_, "sphere", tfs::test::sphere(n, n * 0.3, 1000.0f, 0.0f, {1.5, 1, 2}));
    }

    fs::path tf(const std::string& name, const std::string& json) {
        writeText(dir_ / name, json);
        return dir_ / name;
    }

    fs::path dir_;
    int runs_ = 0;
};

/// The sphere phantom with its two TFs (a.json opaque inside, b.json the edge shell): what the
/// edit, tween, chunk and farm tests start from.
class SphereCliTest : public CliTest {
  protected:
    void SetUp() override {
        CliTest::SetUp();
        sphere();
        tf("a.json", kInteriorTf);
        tf("b.json", kEdgeTf);
    }
};

}  // namespace tfs::test
