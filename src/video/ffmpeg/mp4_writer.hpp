// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// H.264 (libx264 through libavcodec) in an MP4 (libavformat), written into memory.
#include "video/module_abi.h"

#include <cstdint>
#include <string>

struct AVCodec;
struct AVCodecContext;
struct AVFormatContext;
struct AVFrame;
struct AVPacket;
struct AVStream;

namespace quartic::video::ffmpeg {

// The file in memory behind a seekable AVIOContext: the MP4 muxer seeks back to patch
// box sizes and writes the index (moov) at the end.
struct MemoryFile {
    std::string bytes;
    std::size_t position = 0;
};

class Mp4Writer {
public:
    explicit Mp4Writer(const qvid_params& params);  // throws std::runtime_error
    ~Mp4Writer();
    Mp4Writer(const Mp4Writer&) = delete;
    Mp4Writer& operator=(const Mp4Writer&) = delete;

    void add(const std::uint8_t* const planes[3], const std::int32_t strides[3]);  // yuv420p
    const std::string& finish();  // flushes the encoder, writes the trailer

private:
    // The steps of the constructor: libx264 configured and opened, the MP4 stream with
    // its in-memory file and header, the frame and packet reused for every picture.
    void open_encoder(const AVCodec* x264);
    void open_stream();
    void allocate_frame();
    void drain();  // writes every packet the encoder has ready
    void release() noexcept;

    qvid_params params_;
    MemoryFile file_;
    AVFormatContext* format_ = nullptr;
    AVCodecContext* codec_ = nullptr;
    AVStream* stream_ = nullptr;
    AVFrame* frame_ = nullptr;
    AVPacket* packet_ = nullptr;
    std::int64_t frames_ = 0;
    bool sei_dropped_ = false;
};

}  // namespace quartic::video::ffmpeg
