// SPDX-License-Identifier: BSD-3-Clause
/* The plain C interface between quartic_render3d (the loader) and the quartic_render3d_gl
 * module it loads. Only these structs cross it; bump QR3D_ABI_VERSION on any change. The
 * loader asks the factory for its version (plugin/loader.hpp), once: the calls then carry
 * none. Matrices are column-major floats (OpenGL order). */
#ifndef QUARTIC_RENDER3D_MODULE_ABI_H
#define QUARTIC_RENDER3D_MODULE_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define QR3D_ABI_VERSION 3u
#define QR3D_MAX_LIGHTS 4
#define QR3D_FACTORY_SYMBOL "quartic_render3d_gl_api"

/* One mesh to draw, already in eye coordinates through model_view. */
typedef struct qr3d_draw {
    const float* vertices; /* vertex_count * 6: position xyz, normal xyz */
    uint32_t vertex_count;
    const uint32_t* indices; /* index_count, three per triangle */
    uint32_t index_count;
    float model_view[16];   /* object -> eye */
    float normal_matrix[9]; /* object normals -> eye normals */
    float color[4];         /* straight RGBA */
    float specular;
    float shininess;
    int32_t translucent; /* blended, no depth writes, back faces first */
    int32_t mirrored;    /* model_view has det < 0: clockwise is the front */
    int32_t closed;      /* a closed surface: back faces may be culled */
} qr3d_draw;

typedef struct qr3d_light {
    float direction[3]; /* eye coordinates, unit, towards the light */
    float color[3];
} qr3d_light;

typedef struct qr3d_frame {
    int32_t width, height;
    int32_t samples;      /* 1: no multisampling; 2: two passes at 1x (see gl/draw.cpp) */
    float projection[16]; /* eye -> clip */
    int32_t orthographic; /* the view direction is constant */
    float background[4];  /* straight RGBA */
    float ambient[3];
    int32_t light_count;
    qr3d_light lights[QR3D_MAX_LIGHTS];
    int32_t draw_count;
    const qr3d_draw* draws; /* opaque ones first, then translucent ones back to front */
    /* The pixels the draws can touch (x, y from the bottom-left, width, height): only
     * these are cleared multisampled and resolved; the rest is background. */
    int32_t region[4];
} qr3d_frame;

typedef struct qr3d_api {
    uint32_t abi_version; /* QR3D_ABI_VERSION */
    /* Renders into rgba (width * height * 4 bytes, rows bottom-up, PREMULTIPLIED alpha)
     * with this thread's context. 0 on success; otherwise a message in error. */
    int (*render)(const qr3d_frame* frame, uint8_t* rgba, char* error, size_t error_size);
    /* "renderer; GL version" of this thread's context, creating it if needed. */
    int (*describe)(char* text, size_t text_size, char* error, size_t error_size);
} qr3d_api;

/* The one symbol the module exports: its table of that version, or NULL. */
typedef const qr3d_api* (*qr3d_factory)(uint32_t abi_version);

#ifdef __cplusplus
}
#endif

#endif
