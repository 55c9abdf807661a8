#include "tfs/tf/tf_io.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "test_paths.h"
#include "tfs/core/error.h"

namespace tfs {
namespace {

constexpr float kEpsF = 1e-6f;

// ParaView's "Cool to Warm" as the colour-map editor exports it, opacity included.
const char* kCoolToWarm = R"([
    {
        "ColorSpace" : "Diverging",
        "Creator" : "Kenneth Moreland",
        "Name" : "Cool to Warm",
        "NanColor" : [1, 1, 0],
        "Points" : [0, 0, 0.5, 0, 1, 1, 0.5, 0],
        "RGBPoints" : [0, 0.23137254902, 0.298039215686, 0.752941176471,
                       0.5, 0.865, 0.865, 0.865,
                       1, 0.705882352941, 0.0156862745098, 0.149019607843]
    }
])";

TransferFunction1D awkward1D() {
    TransferFunction1D tf;
    tf.name = "awkward \"quoted\" name";
    tf.colorSpace = "Lab";
    tf.color = {{-1234.5678, {0.3f, 1.0f / 3.0f, 0.0f}},
                {0.1, {7.038531e-26f, 0.999999f, 1.0f}},
                {1.0 / 3.0, {1e-30f, 0.5f, 0.25f}}};
    tf.opacity = {{-1e-300, 0.1, 0.5, 0.0}, {0.1 + 0.2, 1.0 / 3.0, 0.25, 1.0}, {1e300, 1.0}};
    return tf;
}

TransferFunction2D sample2D() {
    TransferFunction2D tf;
    tf.name = "two widgets";
    tf.widgets = {
        {.value = 100.1,
         .width = 40.0 / 3.0,
         .height = 0.7,
         .baseWidth = 0.1,
         .rgb = {1, 0.2f, 0},
         .maxOpacity = 0.3},
        {.value = 250.0, .width = 30.0, .height = 2.5, .rgb = {0, 0.5f, 1}, .maxOpacity = 0.9},
    };
    return tf;
}

void expectSame(const TransferFunction1D& a, const TransferFunction1D& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.colorSpace, b.colorSpace);
    ASSERT_EQ(a.color.size(), b.color.size());
    ASSERT_EQ(a.opacity.size(), b.opacity.size());
    for (std::size_t i = 0; i < a.color.size(); ++i) {
        EXPECT_EQ(a.color[i].x, b.color[i].x) << i;
        EXPECT_EQ(a.color[i].rgb, b.color[i].rgb) << i;
    }
    for (std::size_t i = 0; i < a.opacity.size(); ++i) {
        EXPECT_EQ(a.opacity[i].x, b.opacity[i].x) << i;
        EXPECT_EQ(a.opacity[i].alpha, b.opacity[i].alpha) << i;
        EXPECT_EQ(a.opacity[i].midpoint, b.opacity[i].midpoint) << i;
        EXPECT_EQ(a.opacity[i].sharpness, b.opacity[i].sharpness) << i;
    }
}

TEST(TfIo, RoundTrips1DExactly) {
    const TransferFunction1D tf = awkward1D();
    const TransferFunction back = parseTransferFunction(serializeTransferFunction(tf), "mem");
    ASSERT_FALSE(is2D(back));
    expectSame(std::get<TransferFunction1D>(back), tf);
}

TEST(TfIo, WritesFloatsInTheirShortestForm) {
    const std::string text = serializeTransferFunction(awkward1D());
    EXPECT_NE(text.find("0.3,"), std::string::npos) << text;
    EXPECT_EQ(text.find("0.30000001"), std::string::npos) << text;
}

TEST(TfIo, RoundTrips2DExactly) {
    const TransferFunction2D tf = sample2D();
    const TransferFunction back = parseTransferFunction(serializeTransferFunction(tf), "mem");
    ASSERT_TRUE(is2D(back));
    const auto& b = std::get<TransferFunction2D>(back);
    EXPECT_EQ(b.name, tf.name);
    ASSERT_EQ(b.widgets.size(), tf.widgets.size());
    for (std::size_t i = 0; i < tf.widgets.size(); ++i) {
        EXPECT_EQ(b.widgets[i].value, tf.widgets[i].value);
        EXPECT_EQ(b.widgets[i].width, tf.widgets[i].width);
        EXPECT_EQ(b.widgets[i].height, tf.widgets[i].height);
        EXPECT_EQ(b.widgets[i].baseWidth, tf.widgets[i].baseWidth);
        EXPECT_EQ(b.widgets[i].rgb, tf.widgets[i].rgb);
        EXPECT_EQ(b.widgets[i].maxOpacity, tf.widgets[i].maxOpacity);
    }
}

TEST(TfIo, Writes2DWithA1DProjectionForParaView) {
    auto doc = nlohmann::json::parse(serializeTransferFunction(sample2D()));
    doc[0].erase("tfstudio");
    const TransferFunction proj = parseTransferFunction(doc.dump(), "projection");
    ASSERT_FALSE(is2D(proj));
    const auto& p = std::get<TransferFunction1D>(proj);
    // The max over gradient magnitude is each widget's peak on its centre line...
    EXPECT_NEAR(p.opacityAt(100.1), 0.3, 1e-12);
    EXPECT_NEAR(p.opacityAt(250.0), 0.9, 1e-12);
    const Rgb c = p.colorAt(250.0);
    EXPECT_NEAR(c[0], 0.0f, kEpsF);
    EXPECT_NEAR(c[1], 0.5f, kEpsF);
    EXPECT_NEAR(c[2], 1.0f, kEpsF);
    // ...its widest extent is the top width, and nothing lies between the widgets.
    EXPECT_NEAR(p.opacityAt(250.0 + 7.5), 0.45, 0.01);
    EXPECT_EQ(p.opacityAt(180.0), 0.0);
    EXPECT_EQ(p.opacityAt(300.0), 0.0);
}

TEST(TfIo, ReadsAParaViewPreset) {
    const TransferFunction tf = parseTransferFunction(kCoolToWarm, "cool.json");
    ASSERT_FALSE(is2D(tf));
    const auto& t = std::get<TransferFunction1D>(tf);
    EXPECT_EQ(t.name, "Cool to Warm");
    EXPECT_EQ(t.colorSpace, "Diverging");
    ASSERT_EQ(t.color.size(), 3u);
    ASSERT_EQ(t.opacity.size(), 2u);
    // tfstudio interpolates in RGB whatever the ColorSpace says.
    const Rgb q = t.colorAt(0.25);
    EXPECT_NEAR(q[0], (0.23137254902 + 0.865) / 2, kEpsF);
    EXPECT_NEAR(q[1], (0.298039215686 + 0.865) / 2, kEpsF);
    EXPECT_NEAR(q[2], (0.752941176471 + 0.865) / 2, kEpsF);
    EXPECT_NEAR(t.opacityAt(0.75), 0.75, 1e-12);
    EXPECT_EQ(t.opacity[1].midpoint, 0.5);
}

TEST(TfIo, AcceptsABareObject) {
    const std::string bare = R"({"Name": "bare", "RGBPoints": [0, 1, 1, 1, 1, 0, 0, 0],
                                 "Points": [0, 0.5, 0.5, 0, 1, 0.5, 0.5, 0]})";
    const auto tf = std::get<TransferFunction1D>(parseTransferFunction(bare, "bare.json"));
    EXPECT_EQ(tf.name, "bare");
    EXPECT_EQ(tf.colorSpace, "RGB");
    EXPECT_NEAR(tf.opacityAt(0.3), 0.5, 1e-12);
}

TEST(TfIo, MissingPointsMeansOpaque) {
    const std::string text = R"([{"RGBPoints": [-5, 0, 0, 0, 5, 1, 1, 1]}])";
    const auto tf = std::get<TransferFunction1D>(parseTransferFunction(text, "c.json"));
    for (double x : {-100.0, -5.0, 0.0, 5.0, 100.0}) EXPECT_EQ(tf.opacityAt(x), 1.0) << x;
}

TEST(TfIo, ReadsOpacityPairsWhenNotAMultipleOfFour) {
    const std::string text = R"([{"RGBPoints": [0, 0, 0, 0], "Points": [0, 0, 1, 1, 2, 0]}])";
    const auto tf = std::get<TransferFunction1D>(parseTransferFunction(text, "p.json"));
    ASSERT_EQ(tf.opacity.size(), 3u);
    EXPECT_EQ(tf.opacity[1].midpoint, 0.5);
    EXPECT_EQ(tf.opacity[1].sharpness, 0.0);
    EXPECT_NEAR(tf.opacityAt(1.5), 0.5, 1e-12);
}

TEST(TfIo, ReadsOnlyTheFirstPreset) {
    const std::string text = R"([{"Name": "first", "RGBPoints": [0, 0, 0, 0]},
                                 {"Name": "second", "RGBPoints": "not even valid"}])";
    EXPECT_EQ(std::get<TransferFunction1D>(parseTransferFunction(text, "m.json")).name, "first");
}

TEST(TfIo, SavesAndLoadsAFile) {
    const auto path = test::scratchDir() / "tf.json";
    saveTransferFunction(path, sample2D());
    EXPECT_TRUE(is2D(loadTransferFunction(path)));
    saveTransferFunction(path, awkward1D());  // overwrites
    expectSame(std::get<TransferFunction1D>(loadTransferFunction(path)), awkward1D());
}

// The message of the InputError `f` throws, or "" when it throws nothing.
template <typename F>
std::string inputError(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(TfIo, MissingFileNamesThePath) {
    const auto path = test::scratchDir() / "nope.json";
    const std::string msg = inputError([&] { (void)loadTransferFunction(path); });
    EXPECT_NE(msg.find(path.string()), std::string::npos) << msg;
}

TEST(TfIo, BadFileContentNamesThePath) {
    const auto path = test::scratchDir() / "bad.json";
    std::ofstream(path) << R"([{"RGBPoints": [0, 0, 0, 0], "Points": [0, "NaN"]}])";
    const std::string msg = inputError([&] { (void)loadTransferFunction(path); });
    EXPECT_EQ(msg.rfind(path.string() + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find("not a number"), std::string::npos) << msg;
}

TEST(TfIo, SaveRefusesAnInvalidTfAndAnUnwritablePath) {
    const auto dir = test::scratchDir();
    const auto bad = dir / "invalid.json";
    const std::string msg = inputError([&] { saveTransferFunction(bad, TransferFunction2D{}); });
    EXPECT_EQ(msg.rfind(bad.string() + ": ", 0), 0u) << msg;
    EXPECT_FALSE(std::filesystem::exists(bad));
    const auto nowhere = dir / "missing-folder" / "tf.json";
    const std::string msg2 = inputError([&] { saveTransferFunction(nowhere, awkward1D()); });
    EXPECT_NE(msg2.find(nowhere.string()), std::string::npos) << msg2;
}

struct BadInput {
    const char* name;
    const char* json;
    const char* expected;  // a phrase the message must contain
};

class TfIoBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(TfIoBadInput, ThrowsInputErrorNamingTheSource) {
    const BadInput& c = GetParam();
    const std::string msg = inputError([&] { (void)parseTransferFunction(c.json, "bad.json"); });
    ASSERT_FALSE(msg.empty()) << "no InputError";
    EXPECT_EQ(msg.rfind("bad.json: ", 0), 0u) << msg;
    EXPECT_NE(msg.find(c.expected), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

#define RGB1 R"("RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1])"
#define W(fields)                                                                              \
    R"({"RGBPoints": [0,0,0,0], "tfstudio": {"version": 1, "kind": "2d", "widgets": [)" fields \
    "]"                                                                                        \
    "}"                                                                                        \
    "}"
#define GOODW R"("value": 1, "width": 2, "height": 3, "color": [1, 1, 1], "opacity": 1)"

const BadInput kBadInputs[] = {
    {"empty", "", "not valid JSON (byte"},
    {"truncated", "[{\"RGBPoints\": [0, 0", "not valid JSON (byte"},
    {"trailing", "[{" RGB1 "}] x", "not valid JSON (byte"},
    {"nan literal", "[{\"RGBPoints\": [0, NaN, 0, 0]}]", "not valid JSON (byte"},
    {"infinity literal", "[{\"RGBPoints\": [0, Infinity, 0, 0]}]", "not valid JSON"},
    {"overflow", "[{\"RGBPoints\": [1e999, 0, 0, 0]}]", "number overflow"},
    {"nan string", "[{\"RGBPoints\": [0, \"NaN\", 0, 0]}]", "\"RGBPoints\"[1] is not a number"},
    {"null point", "[{" RGB1 ", \"Points\": [0, null]}]", "\"Points\"[1] is not a number"},
    {"number", "42", "not a colour-map preset"},
    {"empty array", "[]", "not a colour-map preset"},
    {"array of numbers", "[1, 2]", "not a colour-map preset"},
    {"no RGBPoints", "[{\"Name\": \"x\"}]", "no \"RGBPoints\""},
    {"indexed", "[{\"IndexedColors\": [1, 0, 0]}]", "indexed"},
    {"RGBPoints not array", "[{\"RGBPoints\": 3}]", "not an array"},
    {"RGBPoints empty", "[{\"RGBPoints\": []}]", "multiple of 4"},
    {"RGBPoints 7", "[{\"RGBPoints\": [0, 0, 0, 0, 1, 1, 1]}]", "multiple of 4"},
    {"Points 3", "[{" RGB1 ", \"Points\": [0, 1, 0.5]}]", "multiple of 4"},
    {"Points empty", "[{" RGB1 ", \"Points\": []}]", "\"Points\" holds 0"},
    {"unsorted colour", "[{\"RGBPoints\": [1, 0, 0, 0, 0, 1, 1, 1]}]", "sorted"},
    {"unsorted opacity", "[{" RGB1 ", \"Points\": [1, 0, 0.5, 0, 0, 1, 0.5, 0]}]", "sorted"},
    {"colour > 1", "[{\"RGBPoints\": [0, 0, 1.5, 0]}]", "green 1.5 is outside [0, 1]"},
    {"opacity < 0", "[{" RGB1 ", \"Points\": [0, -0.25]}]", "outside [0, 1]"},
    {"midpoint > 1", "[{" RGB1 ", \"Points\": [0, 1, 2, 0]}]", "midpoint"},
    {"name not string", "[{\"Name\": 3, " RGB1 "}]", "\"Name\" is not a string"},
    {"colorspace not string", "[{\"ColorSpace\": [], " RGB1 "}]", "\"ColorSpace\""},
    {"ext not object", "[{" RGB1 ", \"tfstudio\": 2}]", "\"tfstudio\" is not an object"},
    {"ext no version", "[{" RGB1 ", \"tfstudio\": {\"kind\": \"2d\"}}]", "\"version\""},
    {"ext version 2", "[{" RGB1 ", \"tfstudio\": {\"version\": 2}}]", "version 2"},
    {"ext kind", "[{" RGB1 ", \"tfstudio\": {\"version\": 1, \"kind\": \"3d\"}}]", "\"3d\""},
    {"no widgets", R"([{"tfstudio": {"version": 1, "kind": "2d"}}])", "\"widgets\""},
    {"empty widgets", W(""), "no widgets"},
    {"widget not object", W("3"), "widget 0 is not an object"},
    {"widget missing width", W(R"({"value": 1, "height": 1, "color": [1,1,1], "opacity": 1})"),
     "widget 0 has no \"width\""},
    {"widget zero width", W(R"({"value": 1, "width": 0, "height": 1, "color": [1,1,1],
                                "opacity": 1})"),
     "width 0 must be > 0"},
    {"widget negative height",
     W("{" GOODW "}, {\"value\": 1, \"width\": 1, \"height\": -1, "
       "\"color\": [1,1,1], \"opacity\": 1}"),
     "widget 1: height -1"},
    {"widget base > width", W("{" GOODW ", \"baseWidth\": 2.5}"), "baseWidth 2.5"},
    {"widget base < 0", W("{" GOODW ", \"baseWidth\": -1}"), "baseWidth -1"},
    {"widget colour size", W(R"({"value": 1, "width": 1, "height": 1, "color": [1,1],
                                 "opacity": 1})"),
     "array of 3"},
    {"widget colour range", W(R"({"value": 1, "width": 1, "height": 1, "color": [1,2,1],
                                  "opacity": 1})"),
     "green 2"},
    {"widget opacity string", W(R"({"value": 1, "width": 1, "height": 1, "color": [1,1,1],
                                    "opacity": "1"})"),
     "\"opacity\" is not a number"},
    {"widget opacity > 1",
     W("{" GOODW "}, "
       R"({"value": 1, "width": 1, "height": 1,
                                   "color": [1,1,1], "opacity": 1.5})"),
     "widget 1: opacity 1.5"},
};

INSTANTIATE_TEST_SUITE_P(AllCases, TfIoBadInput, ::testing::ValuesIn(kBadInputs),
                         [](const auto& info) {
                             std::string n = info.param.name;
                             for (char& ch : n)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return n;
                         });

}  // namespace
}  // namespace tfs
