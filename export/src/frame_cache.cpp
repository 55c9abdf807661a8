#include "tfs/export/frame_cache.h"

#include <sstream>

#include "tfs/core/error.h"
#include "tfs/tf/tf_io.h"
#include "tfs/timeline/tween.h"

namespace tfs::video {

std::string frameKey(const std::string& volumeKey, const TransferFunction& tf, const Camera& c,
                     const RenderSettings& r) {
    std::ostringstream k;
    k.precision(17);
    k << "tfstudio-frame-1\n"
      << volumeKey << '\n'
      << serializeTransferFunction(tf) << '\n'
      << c.azimuth << ',' << c.elevation << ',' << c.roll << ',' << c.zoom << ','
      << static_cast<int>(c.projection) << ',' << c.viewAngle;
    // Only a panned camera says so: the keys of every frame cached before pans stay valid.
    if (c.panX != 0.0 || c.panY != 0.0) k << ",pan " << c.panX << ',' << c.panY;
    k << '\n'
      << r.width << 'x' << r.height << ',' << r.samplesPerVoxel << ',' << r.opacityUnitDistance
      << ',' << r.background[0] << ',' << r.background[1] << ',' << r.background[2] << ','
      << r.shading.enabled << ',' << r.shading.ambient << ',' << r.shading.diffuse << ','
      << r.shading.specular << ',' << r.shading.specularPower << ',' << r.earlyTermination << ','
      << r.valueBins << ',' << r.gradientBins << clippingText(r.clipping) << '\n';
    return timeline::contentHash(k.str());
}

FrameCache::FrameCache(std::filesystem::path folder) : folder_(std::move(folder)) {}

std::filesystem::path FrameCache::file(const std::string& key) const {
    return folder_ / ("frame-" + key + ".png");
}

std::optional<Image> FrameCache::load(const std::string& key, int width, int height) const {
    if (!enabled()) return std::nullopt;
    std::error_code ec;
    const std::filesystem::path path = file(key);
    if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
    try {
        Image image = readPng(path);
        if (image.width != width || image.height != height) return std::nullopt;
        return image;
    } catch (const Error&) {
        return std::nullopt;  // a damaged entry is rendered again
    }
}

bool FrameCache::contains(const std::string& key) const {
    std::error_code ec;
    return enabled() && std::filesystem::is_regular_file(file(key), ec);
}

void FrameCache::store(const std::string& key, const Image& image) const {
    if (!enabled()) return;
    std::error_code ec;
    std::filesystem::create_directories(folder_, ec);
    if (ec) throw InputError(folder_.string(), "cannot create the frame cache: " + ec.message());
    writePng(file(key), image);
}

}  // namespace tfs::video
