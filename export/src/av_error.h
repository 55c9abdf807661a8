#pragma once
// libav return codes turned into tfs::Error with av_strerror's text and what was being done.
#include <string>

namespace tfs::video {

/// av_strerror's text for a libav error code.
std::string avErrorText(int code);

/// Throws Error("<what>: <av_strerror text>") when `code` < 0; returns `code` otherwise.
int avCheck(int code, const std::string& what);

}  // namespace tfs::video
