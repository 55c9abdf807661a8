#include "av_format.h"

extern "C" {
#include <libavutil/dict.h>
}

#include <utility>

#include "av_error.h"
#include "tfs/core/error.h"

namespace tfs::video {

AvOutputFormat::AvOutputFormat(const std::string& formatName, const std::filesystem::path& path) {
    const std::string url = path.string();
    avCheck(avformat_alloc_output_context2(&ctx_, nullptr, formatName.c_str(), url.c_str()),
            "creating a " + formatName + " muxer");
    try {
        avCheck(avio_open(&ctx_->pb, url.c_str(), AVIO_FLAG_WRITE), "opening " + url);
    } catch (...) {
        release();
        throw;
    }
}

AvOutputFormat::~AvOutputFormat() { release(); }

void AvOutputFormat::release() noexcept {
    if (!ctx_) return;
    avio_closep(&ctx_->pb);
    avformat_free_context(ctx_);
    ctx_ = nullptr;
}

AvOutputFormat::AvOutputFormat(AvOutputFormat&& o) noexcept
    : ctx_(std::exchange(o.ctx_, nullptr)), headerWritten_(o.headerWritten_) {}

AvOutputFormat& AvOutputFormat::operator=(AvOutputFormat&& o) noexcept {
    std::swap(ctx_, o.ctx_);
    std::swap(headerWritten_, o.headerWritten_);
    return *this;
}

void AvOutputFormat::writeHeader(const std::string& options) {
    AVDictionary* dict = nullptr;
    if (!options.empty()) av_dict_parse_string(&dict, options.c_str(), "=", ":", 0);
    const int ret = avformat_write_header(ctx_, &dict);
    av_dict_free(&dict);
    avCheck(ret, std::string("writing the ") + ctx_->oformat->name + " header");
    headerWritten_ = true;
}

void AvOutputFormat::close() {
    const std::string what = std::string("writing the ") + ctx_->oformat->name + " file";
    if (headerWritten_) avCheck(av_write_trailer(ctx_), what);
    headerWritten_ = false;
    avio_flush(ctx_->pb);
    const int pending = ctx_->pb->error;
    avCheck(pending, what);
    avCheck(avio_closep(&ctx_->pb), what);
}

AvInputFormat::AvInputFormat(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw InputError(path.string(),
                         std::filesystem::exists(path, ec) ? "is not a file" : "file not found");
    const int ret = avformat_open_input(&ctx_, path.c_str(), nullptr, nullptr);
    if (ret < 0) throw InputError(path.string(), "not a readable video: " + avErrorText(ret));
    const int info = avformat_find_stream_info(ctx_, nullptr);
    if (info < 0) {
        avformat_close_input(&ctx_);  // the destructor does not run for a throwing constructor
        throw InputError(path.string(), "corrupt video: " + avErrorText(info));
    }
}

}  // namespace tfs::video
