#pragma once
// The overlay flags `render` and `export` share: --orientation-marker, --scale-bar and
// --burn-in FIELD,... (patient fields drawn on the image; read from the DICOM only when asked).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "tfs/core/camera.h"
#include "tfs/render/annotations.h"

namespace tfs::cli {

struct AnnotationFlags {
    bool orientationMarker = false, scaleBar = false;
    std::string burnIn;  ///< comma-separated field names

    void add(CLI::App& sub);
    /// Checks the --burn-in field names (before anything is read). Throws InputError naming
    /// --burn-in and the unknown field.
    void check() const;
    /// The annotations for `volume` (a file or DICOM folder; `series` as --series): the
    /// patient fields are read from it only when --burn-in names some. Throws InputError
    /// naming --burn-in for a volume that is not DICOM, and as readPatientFields does.
    [[nodiscard]] Annotations annotations(const std::filesystem::path& volume,
                                          const std::string& series) const;
    /// Prints annotationNotices for these cameras to stderr. Does not throw.
    static void printNotices(const Volume& volume, const std::vector<Camera>& cameras,
                             const Annotations& annotations);
    /// The flags as command-line arguments (only those given).
    [[nodiscard]] std::vector<std::string> args() const;
};

}  // namespace tfs::cli
