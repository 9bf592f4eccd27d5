// SPDX-License-Identifier: BSD-3-Clause
#include "video/ffmpeg/mp4_writer.hpp"

#include "video/ffmpeg/av_log.hpp"
#include "video/ffmpeg/sei.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
}

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace quartic::video::ffmpeg {
namespace {

constexpr int io_buffer_size = 1 << 16;

[[noreturn]] void fail(const std::string& what, int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    throw std::runtime_error("video::Mp4Encoder: " + what + " failed: " + text + last_av_error());
}

void check(int code, const char* what) {
    if (code < 0) fail(what, code);
}

int write_bytes(void* opaque, std::uint8_t* data, int size) {
    auto& file = *static_cast<MemoryFile*>(opaque);
    const std::size_t end = file.position + std::size_t(size);
    if (end > file.bytes.size()) file.bytes.resize(end);
    std::memcpy(file.bytes.data() + file.position, data, std::size_t(size));
    file.position = end;
    return size;
}

std::int64_t seek_bytes(void* opaque, std::int64_t offset, int whence) {
    auto& file = *static_cast<MemoryFile*>(opaque);
    const auto size = std::int64_t(file.bytes.size());
    std::int64_t target;
    switch (whence & ~AVSEEK_FORCE) {
    case AVSEEK_SIZE: return size;
    case SEEK_SET: target = offset; break;
    case SEEK_CUR: target = std::int64_t(file.position) + offset; break;
    case SEEK_END: target = size + offset; break;
    default: return AVERROR(EINVAL);
    }
    if (target < 0) return AVERROR(EINVAL);
    file.position = std::size_t(target);  // past the end: the next write fills the gap
    return target;
}

}  // namespace

Mp4Writer::Mp4Writer(const qvid_params& params) : params_(params) {
    install_av_log();
    try {
        const AVCodec* x264 = avcodec_find_encoder_by_name("libx264");
        if (x264 == nullptr)
            throw std::runtime_error("video::Mp4Encoder: this libavcodec has no libx264 encoder");
        check(avformat_alloc_output_context2(&format_, nullptr, "mp4", nullptr),
              "avformat_alloc_output_context2");
        // fflags +bitexact: no "encoder" tag naming libavformat's version, zero dates.
        format_->flags |= AVFMT_FLAG_BITEXACT;
        open_encoder(x264);
        open_stream();
        allocate_frame();
    } catch (...) {
        release();
        throw;
    }
}

void Mp4Writer::open_encoder(const AVCodec* x264) {
    codec_ = avcodec_alloc_context3(x264);
    if (codec_ == nullptr) throw std::runtime_error("video::Mp4Encoder: out of memory");
    codec_->width = params_.width;
    codec_->height = params_.height;
    codec_->pix_fmt = AV_PIX_FMT_YUV420P;  // 4:2:0, what every browser decodes
    codec_->time_base = AVRational{1, params_.fps};
    codec_->framerate = AVRational{params_.fps, 1};
    codec_->gop_size = 2 * params_.fps;  // a keyframe every 2 s: seeking stays cheap
    // A fixed count (mp4.hpp): x264's output depends on it, and libavcodec's default
    // would follow the machine's cores.
    codec_->thread_count = params_.threads;
    codec_->flags |= AV_CODEC_FLAG_BITEXACT;
    if (format_->oformat->flags & AVFMT_GLOBALHEADER)
        codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;  // SPS/PPS in the avcC box
    // The colours detail/yuv.cpp produces, tagged so players convert back the same way.
    codec_->color_range = AVCOL_RANGE_MPEG;
    codec_->colorspace = AVCOL_SPC_BT709;
    codec_->color_primaries = AVCOL_PRI_BT709;
    codec_->color_trc = AVCOL_TRC_IEC61966_2_1;  // sRGB: what Cairo drew
    check(av_opt_set(codec_->priv_data, "preset", params_.preset, 0), "setting the preset");
    check(av_opt_set_double(codec_->priv_data, "crf", params_.crf, 0), "setting the CRF");
    // No macroblock-tree rate control: with it and B-frames, x264 0.164 reads memory it
    // never wrote, and the bytes changed with whatever the process had freed before
    // (a 320x240 clip, three MALLOC_PERTURB_ values: three files; also with the ffmpeg
    // command). Without it: identical at 64x48 to 1280x720.
    check(av_opt_set_int(codec_->priv_data, "mbtree", 0, 0), "disabling mbtree");
    check(avcodec_open2(codec_, x264, nullptr), "opening libx264");
}

void Mp4Writer::open_stream() {
    stream_ = avformat_new_stream(format_, nullptr);
    if (stream_ == nullptr) throw std::runtime_error("video::Mp4Encoder: out of memory");
    stream_->time_base = codec_->time_base;
    check(avcodec_parameters_from_context(stream_->codecpar, codec_),
          "avcodec_parameters_from_context");

    auto* buffer = static_cast<unsigned char*>(av_malloc(io_buffer_size));
    if (buffer == nullptr) throw std::runtime_error("video::Mp4Encoder: out of memory");
    format_->pb =
        avio_alloc_context(buffer, io_buffer_size, 1, &file_, nullptr, write_bytes, seek_bytes);
    if (format_->pb == nullptr) {
        av_free(buffer);
        throw std::runtime_error("video::Mp4Encoder: out of memory");
    }
    format_->flags |= AVFMT_FLAG_CUSTOM_IO;
    check(avformat_write_header(format_, nullptr), "avformat_write_header");
}

void Mp4Writer::allocate_frame() {
    frame_ = av_frame_alloc();
    packet_ = av_packet_alloc();
    if (frame_ == nullptr || packet_ == nullptr)
        throw std::runtime_error("video::Mp4Encoder: out of memory");
    frame_->format = AV_PIX_FMT_YUV420P;
    frame_->width = params_.width;
    frame_->height = params_.height;
    check(av_frame_get_buffer(frame_, 0), "av_frame_get_buffer");
}

Mp4Writer::~Mp4Writer() { release(); }

void Mp4Writer::release() noexcept {
    av_packet_free(&packet_);
    av_frame_free(&frame_);
    avcodec_free_context(&codec_);
    if (format_ != nullptr) {
        if (format_->pb != nullptr) {
            av_freep(&format_->pb->buffer);
            avio_context_free(&format_->pb);
        }
        avformat_free_context(format_);
        format_ = nullptr;
    }
}

void Mp4Writer::add(const std::uint8_t* const planes[3], const std::int32_t strides[3]) {
    check(av_frame_make_writable(frame_), "av_frame_make_writable");
    const int linesizes[4] = {strides[0], strides[1], strides[2], 0};
    const std::uint8_t* sources[4] = {planes[0], planes[1], planes[2], nullptr};
    av_image_copy(frame_->data, frame_->linesize, sources, linesizes, AV_PIX_FMT_YUV420P,
                  params_.width, params_.height);
    frame_->pts = frames_++;
    check(avcodec_send_frame(codec_, frame_), "avcodec_send_frame");
    drain();
}

void Mp4Writer::drain() {
    for (;;) {
        const int code = avcodec_receive_packet(codec_, packet_);
        if (code == AVERROR(EAGAIN) || code == AVERROR_EOF) return;
        check(code, "avcodec_receive_packet");
        if (!sei_dropped_) {  // the first packet carries x264's version text (sei.hpp)
            check(av_packet_make_writable(packet_), "av_packet_make_writable");
            const std::size_t size = drop_x264_version_sei(packet_->data, packet_->size);
            std::memset(packet_->data + size, 0, std::size_t(packet_->size) - size);
            packet_->size = int(size);
            sei_dropped_ = true;
        }
        // libx264 in libavcodec 59 leaves durations at 0, and the muxer's edit list then
        // ends at the last packet's start: players (and ffprobe) drop the last frame.
        if (packet_->duration == 0) packet_->duration = 1;  // one frame of codec time_base
        av_packet_rescale_ts(packet_, codec_->time_base, stream_->time_base);
        packet_->stream_index = stream_->index;
        check(av_write_frame(format_, packet_), "av_write_frame");
    }
}

const std::string& Mp4Writer::finish() {
    if (frames_ == 0) throw std::runtime_error("video::Mp4Encoder::finish: no frames were added");
    check(avcodec_send_frame(codec_, nullptr), "flushing libx264");
    drain();
    check(av_write_trailer(format_), "av_write_trailer");
    avio_flush(format_->pb);
    return file_.bytes;
}

}  // namespace quartic::video::ffmpeg
