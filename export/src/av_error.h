#pragma once
// libav return codes turned into tfs::Error with av_strerror's text and what was being done.
#include <string>

namespace tfs::video {

/// av_strerror's text for a libav error code.
std::string avErrorText(int code);

/// Throws when `code` < 0, "<what>: <av_strerror text>": EnvironmentError for a full disk or
/// quota, an I/O error, a read-only, forbidden or vanished path; Error otherwise. Returns `code`.
int avCheck(int code, const std::string& what);

}  // namespace tfs::video
