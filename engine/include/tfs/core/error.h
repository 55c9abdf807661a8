#pragma once
// The one root exception type of tfstudio. Every throwing function in the libraries documents
// which of these it throws; the CLI maps InputError to exit code 2.
#include <stdexcept>
#include <string>

namespace tfs {

/// Root of every exception the tfstudio libraries throw.
class Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Bad user input: a missing, corrupt or inconsistent file, an out-of-range parameter, an
/// unwritable output. The message is one line and names the file (when there is one) and the
/// problem, e.g. "head.nhdr: data file 'head.raw' holds 1000 bytes, dims need 2048".
class InputError : public Error {
  public:
    using Error::Error;
    /// Builds "<file>: <problem>".
    InputError(const std::string& file, const std::string& problem)
        : Error(file.empty() ? problem : file + ": " + problem) {}
};

/// The operation was cancelled through a progress callback.
class Cancelled : public Error {
  public:
    Cancelled() : Error("cancelled") {}
};

}  // namespace tfs
