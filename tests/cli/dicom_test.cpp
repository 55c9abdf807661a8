// DICOM in the command line tool: series written with GDCM from the sample CT, with patient
// tags holding a known name. No output (images, videos, TFs, reports, projects, logs) carries
// any of them; bad series are one line, exit 2, nothing written.
#include <algorithm>
#include <functional>

#include "cli_harness.h"
#include "dicom_series_writer.h"
#include "tfs/core/views.h"
#include "tfs/io/volume_io.h"
#include "tfs/render/annotations.h"

namespace tfs::test {
namespace {

class DicomCli : public CliTest {
  protected:
    fs::path series(const std::string& name, int slices = 8) {
        DicomSeriesSpec spec;
        spec.depths.clear();
        for (int k = 0; k < slices; ++k) spec.depths.push_back(4.0 * k);
        spec.origin = {-48.0, -40.0, -16.0};
        spec.syntax = DicomSyntax::JpegLossless;
        writeDicomSeries(dir_ / name, spec, centredCtField());
        return dir_ / name;
    }
    const std::vector<std::string> phi_ = {"Testperson", "Jane", "TFS-PHI-0001", "19700101",
                                           "ACC-PHI-0001"};

    /// Every file under `root` (except the DICOM input) and both logs, scanned for each field.
    void expectNoPhi(const fs::path& root, const fs::path& input, const RunResult& r) {
        int scanned = 0;
        for (const auto& e : fs::recursive_directory_iterator(root)) {
            if (!e.is_regular_file()) continue;
            const auto rel = fs::relative(e.path(), input);
            if (!rel.empty() && *rel.begin() != "..") continue;  // the input series itself
            const std::string bytes = readText(e.path());
            for (const auto& f : phi_)
                EXPECT_EQ(bytes.find(f), std::string::npos) << f << " in " << e.path();
            ++scanned;
        }
        EXPECT_GT(scanned, 0);
        for (const auto& f : phi_) {
            EXPECT_EQ(r.out.find(f), std::string::npos) << f << " on stdout";
            EXPECT_EQ(r.err.find(f), std::string::npos) << f << " on stderr";
        }
    }
};

TEST_F(DicomCli, NoPatientDataInAnyOutputOrLog) {
    const fs::path input = series("ct");
    const fs::path skinPath = sourceDir() / "samples/tf/ct-skin.json";
    const fs::path bonePath = sourceDir() / "samples/tf/ct-bone.json";
    const std::string skin = quote(skinPath), bone = quote(bonePath);
    // As JSON strings, for the spec and the project.
    const std::string skinJson = "\"" + skinPath.string() + "\"";
    const std::string boneJson = "\"" + bonePath.string() + "\"";
    fs::create_directories(dir_ / "out");

    RunResult r = run("render " + quote(input) + " --tf " + skin + " --size 48 -o " +
                      quote(dir_ / "out" / "ct.png"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    expectNoPhi(dir_, input, r);

    r = run("info " + quote(input) + " --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    expectNoPhi(dir_, input, r);

    writeText(dir_ / "spec.json", R"({"volume": "ct", "size": 32,
        "operations": [{"op": "fuse", "sources": [{"tf": )" +
                                      skinJson + R"(}, {"tf": )" + boneJson + R"(}]}],
        "ga": {"population": 4, "max_generations": 2, "seed": 1}})");
    r = run("edit " + quote(dir_ / "spec.json") + " -o " + quote(dir_ / "out" / "edit") +
            " --final-size 32 -q");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    expectNoPhi(dir_, input, r);

    writeText(dir_ / "project.json", R"({"version": 1, "volume": "ct", "size": [32, 32],
        "camera": {"view": "anterior", "zoom": 1.2}, "fps": 10,
        "keyframes": [{"tf": )" + skinJson +
                                         R"(}, {"tf": )" + boneJson +
                                         R"(, "camera": {"view": "left"}}],
        "segments": [{"method": "linear", "frames": 3}]})");
    r = run("export " + quote(dir_ / "project.json") + " -o " + quote(dir_ / "out" / "ct.mp4") +
            " -q --preset ultrafast --captions");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir_ / "out" / "ct.mp4"));
    expectNoPhi(dir_, input, r);
    r = run("tween " + quote(dir_ / "project.json") + " -o " + quote(dir_ / "out" / "tween"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    expectNoPhi(dir_, input, r);

    // Only on request.
    r = run("info " + quote(input) + " --phi");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("Testperson^Jane"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("ACC-PHI-0001"), std::string::npos) << r.out;
}

TEST_F(DicomCli, SeveralSeriesAreListedAndTheChoiceSaidInOneLine) {
    const fs::path input = series("two", 6);
    DicomSeriesSpec scout;
    scout.seriesUid = "1.2.826.0.1.3680043.2.1125.70.9";
    scout.seriesNumber = 2;
    scout.description = "scout";
    scout.depths = {0.0, 10.0};
    scout.names = {"s0", "s1"};
    writeDicomSeries(input, scout, centredCtField());
    RunResult r = run("info " + quote(input));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("series    2 in the folder"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(scout.seriesUid + "  CT  2 slices  48x40  scout"), std::string::npos)
        << r.out;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("reading the largest, number 1 (CT, 6 slices"), std::string::npos)
        << r.err;
    r = run("info " + quote(input) + " --series 2 --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\"dims\": [\n    48,\n    40,\n    2"), std::string::npos) << r.out;
    EXPECT_EQ(r.err, "");
    const fs::path png = dir_ / "x.png";
    expectBadInput(run("render " + quote(input) + " --series 7 --tf " +
                       quote(sourceDir() / "samples/tf/ct-skin.json") + " -o " + quote(png)),
                   "no DICOM series '7'", png);
}

TEST_F(DicomCli, BadSeriesAreOneLineExitTwoNothingWritten) {
    const std::string tf = quote(sourceDir() / "samples/tf/ct-skin.json");
    const fs::path png = dir_ / "out.png";
    fs::create_directories(dir_ / "empty");
    writeText(dir_ / "empty" / "notes.txt", "not DICOM");
    expectBadInput(run("render " + quote(dir_ / "empty") + " --tf " + tf + " -o " + quote(png)),
                   "no readable DICOM", png);
    const fs::path cut = series("cut", 4);
    fs::resize_file(cut / "slice-002.dcm", fs::file_size(cut / "slice-002.dcm") / 2);
    expectBadInput(run("render " + quote(cut) + " --tf " + tf + " -o " + quote(png)),
                   "slice-002.dcm: DICOM file is truncated", png);
    const fs::path mixed = series("mixed", 3);
    DicomSeriesSpec small;
    small.columns = 16;
    small.depths = {20.0};
    small.names = {"small.dcm"};
    writeDicomSeries(mixed, small, centredCtField());
    expectBadInput(run("render " + quote(mixed) + " --tf " + tf + " -o " + quote(png)),
                   "small.dcm: DICOM image of 16x40 pixels in a series of 48x40", png);
    const fs::path ok = series("ok", 3);
    expectBadInput(run("render " + quote(ok) + " --tf " + tf + " --view frontal -o " + quote(png)),
                   "--view: unknown view 'frontal'", png);
}

}  // namespace
}  // namespace tfs::test

namespace tfs::test {
namespace {

TEST_F(DicomCli, WithoutATfTheMatchingPresetAndTheAnteriorViewAreUsed) {
    const fs::path input = series("ct", 4);
    const fs::path png = dir_ / "default.png";
    RunResult r = run("render " + quote(input) + " --size 32 -o " + quote(png));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "tfstudio-cli: note: no --tf given: preset ct-bone\n");
    EXPECT_TRUE(fs::exists(png));
    // The default camera of an oriented volume is the anterior view: the same image.
    const fs::path anterior = dir_ / "anterior.png";
    r = run("render " + quote(input) + " --preset ct-bone --view anterior --size 32 -o " +
            quote(anterior));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readText(png), readText(anterior));
    const fs::path left = dir_ / "left.png";
    r = run("render " + quote(input) + " --preset ct-bone --view left --size 32 -o " + quote(left));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(readText(png), readText(left));
    const fs::path bad = dir_ / "bad.png";
    expectBadInput(run("render " + quote(input) + " --preset ct-brain -o " + quote(bad)),
                   "--preset: unknown preset 'ct-brain'", bad);
}

}  // namespace
}  // namespace tfs::test

namespace tfs::test {
namespace {

TEST_F(DicomCli, BurnInDrawsOnlyTheNamedFieldsAndNoFileCarriesThemAsText) {
    const fs::path input = series("ct", 4);
    fs::create_directories(dir_ / "out");
    const std::string base = "render " + quote(input) + " --preset ct-bone --size 128 -o ";
    const fs::path plainPng = dir_ / "out" / "plain.png", namedPng = dir_ / "out" / "named.png";
    RunResult r = run(base + quote(plainPng));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = run(base + quote(namedPng) + " --burn-in name");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    expectNoPhi(dir_, input, r);  // drawn as pixels, never written as text
    // The name as people write it, drawn at the top left by the library; nothing else changed.
    const Volume volume = loadVolume(input);
    Image expected = readPng(plainPng);
    Annotations a;
    a.burnIn = {"Name: Testperson, Jane"};
    drawAnnotations(expected, volume, viewCamera(volume, NamedView::Anterior), a,
                    text::Font(annotationFontHeight(128, 128)));
    const Image named = readPng(namedPng);
    EXPECT_EQ(expected.rgb, named.rgb);
    EXPECT_NE(readPng(plainPng).rgb, named.rgb);

    // All four fields, in a video too: still no byte of any output or log holds them.
    const fs::path skin = sourceDir() / "samples/tf/ct-skin.json";
    writeText(dir_ / "project.json", R"({"version": 1, "volume": "ct", "size": [48, 48],
        "fps": 10, "keyframes": [{"tf": ")" +
                                         skin.string() + R"("}, {"tf": ")" + skin.string() + R"("}],
        "segments": [{"method": "linear", "frames": 2}]})");
    r = run("render " + quote(input) + " --size 64 --burn-in name,id,birthdate,accession -o " +
            quote(dir_ / "out" / "all.png"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    expectNoPhi(dir_, input, r);
    const std::string exportBase =
        "export " + quote(dir_ / "project.json") + " -q --preset ultrafast --no-cache -o ";
    r = run(exportBase + quote(dir_ / "out" / "burned.mp4") + " --burn-in name,id,birthdate");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    expectNoPhi(dir_, input, r);
    r = run(exportBase + quote(dir_ / "out" / "plain-frames") + " --codec png");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = run(exportBase + quote(dir_ / "out" / "named-frames") + " --codec png --burn-in id");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    expectNoPhi(dir_, input, r);
    const Image plainFrame = readPng(dir_ / "out" / "plain-frames" / "frame_00000.png");
    const Image idFrame = readPng(dir_ / "out" / "named-frames" / "frame_00000.png");
    int top = 0, below = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x)
            (y < 14 ? top : below) += plainFrame.pixel(x, y)[0] != idFrame.pixel(x, y)[0];
    EXPECT_GT(top, 10);
    EXPECT_EQ(below, 0);
}

TEST_F(DicomCli, BurnInOfAnUnknownFieldOrOfAFileWithoutPatientFieldsIsBadInput) {
    const fs::path input = series("ct", 3);
    const fs::path png = dir_ / "out.png";
    expectBadInput(run("render " + quote(input) + " --burn-in name,ssn -o " + quote(png)),
                   "--burn-in: unknown field 'ssn'", png);
    const fs::path nrrd = dir_ / "sphere.nhdr";
    writeNhdr(dir_, "sphere", tfs::test::sphere(16, 5.0));
    expectBadInput(run("render " + quote(nrrd) + " --burn-in name -o " + quote(png)),
                   "is not DICOM: it holds no patient fields", png);
    const fs::path mp4 = dir_ / "out.mp4";
    writeText(dir_ / "p.json", R"({"version": 1, "volume": "sphere.nhdr", "size": 32,
        "keyframes": [{"tf": "a.json"}, {"tf": "a.json"}], "segments": [{"frames": 2}]})");
    expectBadInput(run("export " + quote(dir_ / "p.json") + " --burn-in birth -o " + quote(mp4)),
                   "--burn-in: unknown field 'birth'", mp4);
}

}  // namespace
}  // namespace tfs::test

namespace tfs::test {
namespace {

TEST_F(DicomCli, ACorruptSliceAmongGoodOnesIsNamed) {
    // Cut inside its header (GDCM would abort), zeroed, or cut at an element's end (GDCM
    // would skip it and the gap be resampled over): each is one line naming the file.
    const std::string tf = quote(sourceDir() / "samples/tf/ct-skin.json");
    const fs::path png = dir_ / "out.png";
    const std::pair<std::function<void(const fs::path&)>, std::string> damage[] = {
        {[](const fs::path& f) { fs::resize_file(f, 400); }, "DICOM file is truncated or corrupt"},
        {[](const fs::path& f) { writeText(f, std::string(fs::file_size(f), '\0')); },
         "named as DICOM but not a DICOM file GDCM can read"},
        {[](const fs::path& f) { fs::resize_file(f, 150); },
         "DICOM file is truncated or corrupt (it ends inside its meta header)"}};
    int n = 0;
    for (const auto& [cut, message] : damage) {
        const fs::path d = series("s" + std::to_string(n++), 6);
        cut(d / "slice-004.dcm");
        expectBadInput(run("render " + quote(d) + " --tf " + tf + " -o " + quote(png)),
                       "slice-004.dcm: " + message, png);
        expectBadInput(run("info " + quote(d)), "slice-004.dcm: " + message);
    }
}

}  // namespace
}  // namespace tfs::test
