#include "av_format.h"

extern "C" {
#include <libavutil/dict.h>
}

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <utility>

#include "av_error.h"
#include "tfs/core/error.h"

namespace tfs::video {

// A file written through plain write(2) that fails once `limit` bytes are reached: the test
// hook standing in for a full disk. Seeks are supported since the mp4 muxer rewrites sizes.
struct AvOutputFormat::LimitedWriter {
    int fd = -1;
    std::int64_t limit = 0;
    std::int64_t position = 0;
    AVIOContext* io = nullptr;

    ~LimitedWriter() {
        if (io) av_freep(&io->buffer);
        avio_context_free(&io);
        if (fd >= 0) ::close(fd);
    }
    static int write(void* opaque, std::uint8_t* buf, int size) {
        auto* w = static_cast<LimitedWriter*>(opaque);
        if (w->position + size > w->limit) return AVERROR(ENOSPC);
        const ssize_t n = ::pwrite(w->fd, buf, static_cast<size_t>(size), w->position);
        if (n != size) return AVERROR(errno ? errno : EIO);
        w->position += size;
        return size;
    }
    static std::int64_t seek(void* opaque, std::int64_t offset, int whence) {
        auto* w = static_cast<LimitedWriter*>(opaque);
        if (whence == AVSEEK_SIZE) return ::lseek(w->fd, 0, SEEK_END);
        if ((whence & ~AVSEEK_FORCE) == SEEK_SET) return w->position = offset;
        if ((whence & ~AVSEEK_FORCE) == SEEK_CUR) return w->position += offset;
        return AVERROR(EINVAL);
    }
};

AvOutputFormat::AvOutputFormat(const std::string& formatName, const std::filesystem::path& path,
                               std::int64_t failAfterBytes) {
    const std::string url = path.string();
    avCheck(avformat_alloc_output_context2(&ctx_, nullptr, formatName.c_str(), url.c_str()),
            "creating a " + formatName + " muxer");
    try {
        openIo(url, failAfterBytes);
    } catch (...) {
        release();
        throw;
    }
}

void AvOutputFormat::openIo(const std::string& url, std::int64_t failAfterBytes) {
    if (failAfterBytes < 0) {
        avCheck(avio_open(&ctx_->pb, url.c_str(), AVIO_FLAG_WRITE), "opening " + url);
        return;
    }
    writer_ = std::make_unique<LimitedWriter>();
    writer_->fd = ::open(url.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (writer_->fd < 0) avCheck(AVERROR(errno), "opening " + url);
    writer_->limit = failAfterBytes;
    constexpr int bufferSize = 4096;
    auto* buffer = static_cast<std::uint8_t*>(av_malloc(bufferSize));
    writer_->io = avio_alloc_context(buffer, bufferSize, 1, writer_.get(), nullptr,
                                     &LimitedWriter::write, &LimitedWriter::seek);
    if (!writer_->io) {
        av_free(buffer);
        throw Error("allocating an output buffer: out of memory");
    }
    ctx_->pb = writer_->io;
    ctx_->flags |= AVFMT_FLAG_CUSTOM_IO;
}

AvOutputFormat::~AvOutputFormat() { release(); }

void AvOutputFormat::release() noexcept {
    if (!ctx_) return;
    if (!writer_) avio_closep(&ctx_->pb);
    avformat_free_context(ctx_);
    ctx_ = nullptr;
    writer_.reset();
}

AvOutputFormat::AvOutputFormat(AvOutputFormat&& o) noexcept
    : ctx_(std::exchange(o.ctx_, nullptr)),
      writer_(std::move(o.writer_)),
      headerWritten_(o.headerWritten_) {}

AvOutputFormat& AvOutputFormat::operator=(AvOutputFormat&& o) noexcept {
    std::swap(ctx_, o.ctx_);
    std::swap(writer_, o.writer_);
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
    if (!writer_) avCheck(avio_closep(&ctx_->pb), what);
}

AvInputFormat::AvInputFormat(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw InputError(path.string(),
                         std::filesystem::exists(path, ec) ? "is not a file" : "file not found");
    const int ret = avformat_open_input(&ctx_, path.c_str(), nullptr, nullptr);
    if (ret < 0) throw InputError(path.string(), "not a readable video: " + avErrorText(ret));
    const int info = avformat_find_stream_info(ctx_, nullptr);
    if (info < 0) throw InputError(path.string(), "corrupt video: " + avErrorText(info));
}

}  // namespace tfs::video
