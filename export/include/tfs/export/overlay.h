#pragma once
// What is burned into a presentation frame: a caption naming the keyframe on screen (fading over
// the in-betweens next to it), a thin timeline progress bar along the bottom edge, and the
// clinical annotations (tfs/render/annotations.h) drawn for each frame's own camera.
#include <string>
#include <vector>

#include "tfs/core/image.h"
#include "tfs/render/annotations.h"
#include "tfs/text/font.h"
#include "tfs/timeline/tween.h"

namespace tfs::video {

struct OverlaySettings {
    bool captions = false;
    bool progressBar = false;
    /// Orientation letters, scale bar, burned-in lines; their bottom margin is set per frame
    /// above the caption and progress bands.
    Annotations annotations;
};

/// Rows at the bottom the captions and the progress bar take for these settings (where the
/// annotations must not draw).
int overlayBottomRows(const OverlaySettings& settings, int width, int height);

/// The caption of one frame: the label of the keyframe nearest in its segment, fully opaque on
/// the keyframe itself and fading out towards the segment's middle (the next label fades in).
struct Caption {
    std::string text;
    double opacity = 0;  ///< 0..1
};

/// One caption per frame of `sequence`, labels from `keyframes` (in order).
std::vector<Caption> captionTrack(const std::vector<std::string>& labels,
                                  const timeline::Sequence& sequence);

/// Rows [top, bottom) an image of this size keeps for its caption; the progress bar lies below.
struct Band {
    int top = 0, bottom = 0;
};
Band captionBand(int width, int height);
Band progressBand(int width, int height);

/// The pixel height a caption font gets for an image this tall.
int captionFontHeight(int height);

/// Draws `caption` centred in the caption band: white text over a darkened strip, both blended
/// by the caption's opacity. An empty text or zero opacity leaves the image untouched.
void drawCaption(Image& image, const Caption& caption, const text::Font& font);

/// Fills the progress band: `fraction` (clamped to 0..1) of its width light, the rest dark.
void drawProgressBar(Image& image, double fraction);

/// Where each frame's bar stands: the middle of its display interval over the total.
std::vector<double> progressFractions(const std::vector<double>& durations);

}  // namespace tfs::video
