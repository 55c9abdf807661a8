#include "av_error.h"

extern "C" {
#include <libavutil/error.h>
}

#include <cerrno>

#include "tfs/core/error.h"

namespace tfs::video {

std::string avErrorText(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    if (av_strerror(code, text, sizeof text) < 0) return "libav error " + std::to_string(code);
    return text;
}

int avCheck(int code, const std::string& what) {
    if (code >= 0) return code;
    // What the file system says about a valid request is the machine's problem, not ours.
    for (int e : {ENOSPC, EDQUOT, EFBIG, EIO, EROFS, EACCES, EPERM, ENOENT})
        if (code == AVERROR(e)) throw EnvironmentError(what + ": " + avErrorText(code));
    throw Error(what + ": " + avErrorText(code));
}

}  // namespace tfs::video
