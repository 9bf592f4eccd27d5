// The entry point of quartic_video_mp4.so: the one exported symbol returns the API table;
// every call catches its exceptions and reports them as text.
#include "video/ffmpeg/mp4_writer.hpp"
#include "video/module_abi.h"

#include <cstdio>
#include <exception>
#include <memory>
#include <string>

struct qvid_encoder {
    quartic::video::ffmpeg::Mp4Writer writer;
};

namespace quartic::video::ffmpeg {
namespace {

void write(char* out, size_t size, const char* text) {
    if (out != nullptr && size > 0) std::snprintf(out, size, "%s", text);
}

template <class Body>
int guarded(char* error, size_t error_size, Body body) {
    try {
        body();
        return 0;
    } catch (const std::exception& e) {
        write(error, error_size, e.what());
    } catch (...) {
        write(error, error_size, "video::Mp4Encoder: unknown failure in the MP4 module");
    }
    return 1;
}

int open(const qvid_params* params, qvid_encoder** encoder, char* error, size_t error_size) {
    return guarded(error, error_size, [&] {
        if (params == nullptr || encoder == nullptr) throw std::runtime_error("null argument");
        if (params->abi_version != QVID_ABI_VERSION)
            throw std::runtime_error("parameters of ABI version " +
                                     std::to_string(params->abi_version) + ", module has " +
                                     std::to_string(QVID_ABI_VERSION));
        *encoder = new qvid_encoder{Mp4Writer(*params)};
    });
}

int add(qvid_encoder* encoder, const uint32_t* argb, ptrdiff_t stride, char* error,
        size_t error_size) {
    return guarded(error, error_size, [&] { encoder->writer.add(argb, stride); });
}

int finish(qvid_encoder* encoder, const uint8_t** data, size_t* size, char* error,
           size_t error_size) {
    return guarded(error, error_size, [&] {
        const std::string& bytes = encoder->writer.finish();
        *data = reinterpret_cast<const uint8_t*>(bytes.data());
        *size = bytes.size();
    });
}

void close(qvid_encoder* encoder) { delete encoder; }

const qvid_api api_table = {QVID_ABI_VERSION, &open, &add, &finish, &close};

}  // namespace
}  // namespace quartic::video::ffmpeg

extern "C" __attribute__((visibility("default"))) const qvid_api* quartic_video_mp4_api() {
    return &quartic::video::ffmpeg::api_table;
}
