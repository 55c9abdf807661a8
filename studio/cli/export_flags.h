#pragma once
// The video flags `export` and `farm` share: parsed and checked here, and given back as
// arguments for the export jobs a farm writes.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "annotation_flags.h"
#include "tfs/export/video_encoder.h"

namespace tfs::cli {

struct ExportFlags {
    std::string codec, size, preset = "medium";
    std::optional<int> crf;
    std::optional<double> fps;
    bool vfr = false, captions = false, progressBar = false;
    AnnotationFlags annotations;  ///< --orientation-marker, --scale-bar, --burn-in

    /// Registers --codec, --crf, --preset, --fps, --size, --vfr, --captions, --progress-bar and
    /// the annotation flags.
    void add(CLI::App& sub);
    /// The encoder settings for `out` (the codec from its extension without --codec); fps 0 =
    /// the project's. Checks the annotation flags too. Throws InputError naming the flag.
    [[nodiscard]] video::EncoderSettings encoder(const std::string& out) const;
    /// The flags as command-line arguments (only those given).
    [[nodiscard]] std::vector<std::string> args() const;
};

}  // namespace tfs::cli
