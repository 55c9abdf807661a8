#pragma once
// Exports in pieces, for a farm: a range of frames rendered into the frame cache (no video), and
// the check an assembly from the cache alone makes first. Any split of the frames gives the
// pixels of one local run: a frame's render depends only on its TF, camera and settings.
#include <filesystem>

#include "tfs/export/pipeline.h"

namespace tfs::video {

/// The settings the pipeline renders a sequence's frames with at the encoder's size (0 x 0 = the
/// animation's), `workers` frames at a time. Throws InputError naming `out` for a size below 1
/// pixel.
RenderSettings exportRenderSettings(const timeline::Animation& animation,
                                    const EncoderSettings& encoder, int workers,
                                    const std::filesystem::path& out);

struct FrameRangeStats {
    int rendered = 0, cacheHits = 0;
    double seconds = 0;  ///< wall clock
};

/// Renders frames first..last (inclusive, sequence order) at the export size into
/// settings.cacheDir, frames in parallel (settings.pipeline.workers); captions and the progress
/// bar are not drawn (they are applied after the cache). Throws InputError for an empty
/// cacheDir or a range outside the sequence, Cancelled when settings.pipeline.progress says so,
/// and what the renderer and the cache throw.
FrameRangeStats renderFrameRange(const PreparedVolume& volume, const timeline::Animation& animation,
                                 const timeline::Sequence& sequence, int first, int last,
                                 const ExportSettings& settings);

/// The index of the first frame whose image at the export size is not in settings.cacheDir,
/// -1 when all are there. Reads no image: a damaged file is found when it is loaded.
int firstMissingFrame(const timeline::Animation& animation, const timeline::Sequence& sequence,
                      const ExportSettings& settings);

}  // namespace tfs::video
