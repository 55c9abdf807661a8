// A PNG sequence: frame_00000.png, ... plus durations.json (the frame rate and each file's
// duration in seconds, which a PNG cannot hold), all in a folder renamed into place at the end.
#include <cstdio>
#include <nlohmann/json.hpp>
#include <vector>

#include "encoder_sink.h"
#include "tfs/core/atomic_file.h"

namespace tfs::video {
namespace {

class PngSequenceSink : public FrameSink {
  public:
    PngSequenceSink(std::filesystem::path folder, const EncoderSettings& s, TimeBase tb)
        : folder_(std::move(folder)), fps_(s.fps), vfr_(s.vfr), tick_(double(tb.num) / tb.den) {}

    void write(const Image& frame, std::int64_t /*pts*/, std::int64_t duration,
               int count) override {
        for (int k = 0; k < count; ++k) {
            char name[32];
            std::snprintf(name, sizeof name, "frame_%05zu.png", durations_.size());
            writePng(folder_ / name, frame);
            durations_.push_back(static_cast<double>(duration) * tick_);
        }
    }

    void finish() override {
        const nlohmann::json doc{
            {"fps", fps_}, {"vfr", vfr_}, {"frames", durations_.size()}, {"durations", durations_}};
        writeFileAtomic(folder_ / "durations.json", doc.dump(2) + "\n");
    }

  private:
    std::filesystem::path folder_;
    double fps_;
    bool vfr_;
    double tick_;  // seconds per timestamp tick
    std::vector<double> durations_;
};

}  // namespace

std::unique_ptr<FrameSink> makePngSequenceSink(const std::filesystem::path& folder,
                                               const EncoderSettings& settings, TimeBase timeBase) {
    return std::make_unique<PngSequenceSink>(folder, settings, timeBase);
}

}  // namespace tfs::video
