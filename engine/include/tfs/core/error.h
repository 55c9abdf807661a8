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

/// The machine refused what a valid request needs: a full disk or quota, an output that cannot
/// be written, a missing encoder or font. For the user it is input-side (fix the machine, run
/// again): the CLI reports it like bad input, exit code 2. The message names the path or the
/// resource.
class EnvironmentError : public InputError {
  public:
    using InputError::InputError;
};

/// The operation was cancelled through a progress callback.
class Cancelled : public Error {
  public:
    Cancelled() : Error("cancelled") {}
};

}  // namespace tfs
