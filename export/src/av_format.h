#pragma once
// Move-only owners of an output AVFormatContext (with its AVIOContext: opened by the constructor,
// closed by the destructor) and of an input one.
extern "C" {
#include <libavformat/avformat.h>
}

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace tfs::video {

class AvOutputFormat {
  public:
    /// A muxer of `formatName` ("mp4", "webm", "mov", "gif") writing to `path`; the format comes
    /// from the name, never from the path (which is a temporary name). Throws as avCheck.
    AvOutputFormat(const std::string& formatName, const std::filesystem::path& path);
    ~AvOutputFormat();
    AvOutputFormat(AvOutputFormat&&) noexcept;
    AvOutputFormat& operator=(AvOutputFormat&&) noexcept;
    AvOutputFormat(const AvOutputFormat&) = delete;
    AvOutputFormat& operator=(const AvOutputFormat&) = delete;

    AVFormatContext* get() const { return ctx_; }
    AVFormatContext* operator->() const { return ctx_; }
    /// avformat_write_header with muxer options like "movflags=+faststart". Throws Error.
    void writeHeader(const std::string& options);
    /// Writes the trailer and closes the file, reporting any buffered write that failed.
    /// Throws Error.
    void close();

  private:
    void release() noexcept;
    AVFormatContext* ctx_ = nullptr;
    bool headerWritten_ = false;
};

class AvInputFormat {
  public:
    /// Opens and probes a media file. Throws InputError naming it when missing or unreadable.
    explicit AvInputFormat(const std::filesystem::path& path);
    ~AvInputFormat() { avformat_close_input(&ctx_); }
    AvInputFormat(const AvInputFormat&) = delete;
    AvInputFormat& operator=(const AvInputFormat&) = delete;

    AVFormatContext* get() const { return ctx_; }
    AVFormatContext* operator->() const { return ctx_; }

  private:
    AVFormatContext* ctx_ = nullptr;
};

}  // namespace tfs::video
