#pragma once
// One-line messages for JSON errors. The libraries read JSON with nlohmann::json built with
// JSON_DIAGNOSTICS (set for the whole build), so its exceptions carry the JSON pointer of the
// offending value; users get the field's path in the form they read in the docs instead.
#include <string>

namespace tfs {

/// "[json.exception.type_error.302] (/segments/1/frames) type must be number, but is string"
/// becomes "segments[1].frames: expected a number, got a string"; a message without a pointer
/// loses only the library's tag. Never throws anything but std::bad_alloc.
std::string jsonErrorMessage(const std::string& libraryMessage);

/// "/segments/1/frames" -> "segments[1].frames" (RFC 6901 escapes undone); "" -> "".
std::string jsonFieldPath(const std::string& pointer);

}  // namespace tfs
