#include "av_error.h"

extern "C" {
#include <libavutil/error.h>
}

#include "tfs/core/error.h"

namespace tfs::video {

std::string avErrorText(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    if (av_strerror(code, text, sizeof text) < 0) return "libav error " + std::to_string(code);
    return text;
}

int avCheck(int code, const std::string& what) {
    if (code < 0) throw Error(what + ": " + avErrorText(code));
    return code;
}

}  // namespace tfs::video
