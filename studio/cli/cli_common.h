#pragma once
// Options shared by several subcommands, and the conversion of parsed text into engine types.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tfs/core/camera.h"
#include "tfs/core/error.h"
#include "tfs/core/mask_ops.h"
#include "tfs/core/views.h"
#include "tfs/io/volume_io.h"
#include "tfs/render/renderer.h"

namespace tfs::cli {

/// Flags for headerless raw volumes (--raw-dims etc.).
struct RawOptions {
    std::string dims, type = "uint8", endian = "little", spacing = "1,1,1";
    std::size_t header = 0;
    void add(CLI::App& app);
    /// The layout when --raw-dims was given. Throws InputError on malformed values.
    [[nodiscard]] std::optional<RawLayout> layout() const;
};

/// Volume flags beyond the path: raw layout and the DICOM series.
struct VolumeOptions {
    RawOptions raw;
    std::string series;
    void add(CLI::App& app);
    /// Loads the volume and prints its notices (series chosen, resampling) to stderr, one line
    /// each. Throws InputError as loadVolume does, and for malformed raw flags.
    [[nodiscard]] Volume load(const std::string& path) const;
};

/// Prints each notice to stderr as "tfstudio-cli: note: ...". Do not throw.
void printNotices(const std::vector<std::string>& notices);
void printNotices(const Volume& volume);

struct CameraOptions {
    Camera camera;
    bool perspective = false;
    std::string view;  ///< a named view (anterior, ...), empty for the angles
    void add(CLI::App& app);
    /// The camera of the flags alone (angles; a named view needs the volume). Does not throw.
    [[nodiscard]] Camera get() const;
    /// The camera for `volume`: the named view of --view, else the angles given; with neither,
    /// the anterior view when the volume has a patient frame, VTK's default otherwise. A view
    /// of a volume without a frame prints the fallback notice to stderr.
    /// Throws InputError for an unknown view name.
    [[nodiscard]] Camera get(const Volume& volume) const;
    /// Throws InputError for an unknown --view name (call before loading anything).
    void check() const;

  private:
    std::vector<CLI::Option*> angles_;
};

/// Parses "256" (square) or "WxH". Throws InputError.
std::pair<int, int> parseSize(const std::string& text);
/// Parses an inclusive index range "A-B" or "A" (0-based, A <= B). Throws InputError naming
/// `flag`.
std::pair<int, int> parseRange(const std::string& text, const std::string& flag);
/// Creates `folder` when missing and checks it takes a file, before any long work. Throws
/// InputError naming `flag` when it is a file or cannot be created or written.
void prepareCacheFolder(const std::filesystem::path& folder, const std::string& flag);
/// Parses "r,g,b" in 0..1 or "#rrggbb". Throws InputError.
Rgb parseColor(const std::string& text);

/// Clipping from --crop "x0,x1,y0,y1,z0,z1" (empty = none), each --clip "nx,ny,nz,d" and
/// --cap. Throws InputError naming the flag (malformed numbers, NaN, a zero normal, an
/// inverted box, more than 6 planes); the volume is checked by validateClipping.
Clipping parseClipping(const std::string& crop, const std::vector<std::string>& clips, bool cap);
/// Checks the clipping against the loaded volume (a crop box outside it). Throws InputError
/// naming --crop.
void validateClipping(const Clipping& clipping, const Volume& volume);

/// `--threads N`, the same on every command that has it: 0 = all cores, at most 1024 (CLI11
/// refuses other values before anything runs). `threads` is an int or an optional<int>.
template <class Threads>
CLI::Option* addThreadsOption(CLI::App& sub, Threads& threads,
                              const std::string& what = "Worker threads") {
    return sub.add_option("--threads", threads, what + " (0 = all cores)")
        ->check(CLI::Range(0, 1024));
}

/// Runs `check`; an InputError it throws is re-thrown prefixed with the flag it came from.
template <class F>
void flagged(const std::string& flag, F&& check) {
    try {
        check();
    } catch (const InputError& e) {
        throw InputError(flag + ": " + e.what());
    }
}

/// Registers each subcommand; main() dispatches.
void addInfoCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addEditCommand(CLI::App& app);
void addSimilarityCommand(CLI::App& app);
void addTweenCommand(CLI::App& app);
void addCompareCommand(CLI::App& app);
void addExportCommand(CLI::App& app);
void addFarmCommand(CLI::App& app);
void addSelectCommand(CLI::App& app);
void addViewpointCommand(CLI::App& app);
void addMetricCheckCommand(CLI::App& app);
void addPresetCommand(CLI::App& app);

}  // namespace tfs::cli
