// SPDX-License-Identifier: BSD-3-Clause
// The entry point of quartic_video_mp4.so: the one exported symbol returns the API table
// of the version asked; every call catches its exceptions and reports them as text
// (plugin/boundary.hpp).
#include "video/ffmpeg/mp4_writer.hpp"
#include "video/module_abi.h"
#include "plugin/boundary.hpp"

#include <stdexcept>
#include <string>

struct qvid_encoder {
    quartic::video::ffmpeg::Mp4Writer writer;
};

namespace quartic::video::ffmpeg {
namespace {

constexpr const char* unknown = "video::Mp4Encoder: unknown failure in the MP4 module";

int open(const qvid_params* params, qvid_encoder** encoder, char* error, size_t error_size) {
    return plugin::guarded(error, error_size, unknown, [&] {
        if (params == nullptr || encoder == nullptr) throw std::runtime_error("null argument");
        *encoder = new qvid_encoder{Mp4Writer(*params)};
    });
}

int add(qvid_encoder* encoder, const uint8_t* const planes[3], const int32_t strides[3],
        char* error, size_t error_size) {
    return plugin::guarded(error, error_size, unknown,
                           [&] { encoder->writer.add(planes, strides); });
}

int finish(qvid_encoder* encoder, const uint8_t** data, size_t* size, char* error,
           size_t error_size) {
    return plugin::guarded(error, error_size, unknown, [&] {
        const std::string& bytes = encoder->writer.finish();
        *data = reinterpret_cast<const uint8_t*>(bytes.data());
        *size = bytes.size();
    });
}

void close(qvid_encoder* encoder) { delete encoder; }

const qvid_api api_table = {QVID_ABI_VERSION, &open, &add, &finish, &close};

}  // namespace
}  // namespace quartic::video::ffmpeg

extern "C" __attribute__((visibility("default"))) const qvid_api* quartic_video_mp4_api(
    uint32_t abi_version) {
    return quartic::plugin::table_of_version(quartic::video::ffmpeg::api_table, abi_version);
}
