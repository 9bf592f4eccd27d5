// SPDX-License-Identifier: BSD-3-Clause
/* The plain C interface between quartic_video (the loader) and the quartic_video_mp4
 * module it loads, the only code linked to libavcodec/libavformat. Only these types cross
 * it; bump QVID_ABI_VERSION on any change. The loader asks the factory for its version
 * (plugin/loader.hpp), once: the calls then carry none. */
#ifndef QUARTIC_VIDEO_MODULE_ABI_H
#define QUARTIC_VIDEO_MODULE_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define QVID_ABI_VERSION 3u
#define QVID_FACTORY_SYMBOL "quartic_video_mp4_api"

typedef struct qvid_params {
    int32_t width, height; /* even, checked by the loader */
    int32_t fps;
    int32_t crf;        /* x264 constant rate factor, 0..51 */
    const char* preset; /* x264 preset name, e.g. "ultrafast" */
    int32_t threads;    /* x264 threads, 1..16 */
} qvid_params;

typedef struct qvid_encoder qvid_encoder; /* opaque, owned by the module */

typedef struct qvid_api {
    uint32_t abi_version; /* QVID_ABI_VERSION */
    /* Each returns 0 on success; otherwise a message in error (NUL-terminated). */
    int (*open)(const qvid_params* params, qvid_encoder** encoder, char* error, size_t error_size);
    /* One frame as 8-bit yuv420p (BT.709, limited range): planes Y, U, V, rows top-down,
     * strides in bytes; the loader converts from ARGB32 (detail/yuv.hpp). */
    int (*add)(qvid_encoder* encoder, const uint8_t* const planes[3], const int32_t strides[3],
               char* error, size_t error_size);
    /* Flushes and writes the file; *data, *size stay valid until close. */
    int (*finish)(qvid_encoder* encoder, const uint8_t** data, size_t* size, char* error,
                  size_t error_size);
    void (*close)(qvid_encoder* encoder); /* accepts NULL */
} qvid_api;

/* The one symbol the module exports: its table of that version, or NULL. */
typedef const qvid_api* (*qvid_factory)(uint32_t abi_version);

#ifdef __cplusplus
}
#endif

#endif
