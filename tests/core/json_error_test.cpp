// JSON errors read as field paths: the message users get for a value of the wrong type.
#include "tfs/core/json_error.h"

#include <gtest/gtest.h>

namespace tfs {
namespace {

TEST(JsonError, PointerBecomesTheFieldPathOfTheDocs) {
    EXPECT_EQ(jsonFieldPath("/segments/1/frames"), "segments[1].frames");
    EXPECT_EQ(jsonFieldPath("/0/RGBPoints/12"), "[0].RGBPoints[12]");
    EXPECT_EQ(jsonFieldPath("/a~1b/c~0d"), "a/b.c~d");
    EXPECT_EQ(jsonFieldPath(""), "");
}

TEST(JsonError, LibraryTagsGoAndTypeNamesReadAsEnglish) {
    EXPECT_EQ(jsonErrorMessage("[json.exception.type_error.302] (/segments/1/frames) type must be "
                               "number, but is string"),
              "segments[1].frames: expected a number, got a string");
    EXPECT_EQ(jsonErrorMessage("[json.exception.type_error.302] (/camera) type must be object, "
                               "but is array"),
              "camera: expected an object, got an array");
    EXPECT_EQ(jsonErrorMessage("[json.exception.type_error.306] cannot use value() with null"),
              "cannot use value() with null");
    EXPECT_EQ(jsonErrorMessage("plain"), "plain");
    const std::string longText(500, 'x');
    EXPECT_LE(jsonErrorMessage(longText).size(), 160u);
}

}  // namespace
}  // namespace tfs
