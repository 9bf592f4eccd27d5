#include "plot/png.hpp"

#include <png.h>

#include <cmath>
#include <csetjmp>
#include <fmt/format.h>

#include "plot/error.hpp"

namespace quartic::plot {
namespace {

bool opaque(const Raster& r) {
    for (std::uint32_t p : r.pixels)
        if ((p >> 24) != 0xff) return false;
    return true;
}

// One row of ARGB32 (premultiplied, native endian) as RGB or RGBA bytes.
void convert_row(const std::uint32_t* in, int width, bool alpha, png_byte* out) {
    for (int x = 0; x < width; ++x) {
        const std::uint32_t p = in[x];
        const unsigned a = p >> 24;
        unsigned r = (p >> 16) & 0xff, g = (p >> 8) & 0xff, b = p & 0xff;
        if (a != 255 && a != 0) {  // undo the premultiplication, rounding to nearest
            r = (r * 255 + a / 2) / a;
            g = (g * 255 + a / 2) / a;
            b = (b * 255 + a / 2) / a;
        }
        *out++ = png_byte(r);
        *out++ = png_byte(g);
        *out++ = png_byte(b);
        if (alpha) *out++ = png_byte(a);
    }
}

void append(png_structp png, png_bytep data, png_size_t length) {
    auto* out = static_cast<std::string*>(png_get_io_ptr(png));
    out->append(reinterpret_cast<const char*>(data), length);
}

void no_flush(png_structp) {}

struct Job {
    const Raster* raster;
    double dpi;
    PngOptions options;
    bool alpha;
    std::vector<png_byte>* row;
    std::string* out;
};

// All libpng calls live here, behind setjmp: no object with a destructor is created
// between the setjmp and a possible longjmp.
bool encode(png_structp png, png_infop info, const Job& job) {
    if (setjmp(png_jmpbuf(png))) return false;
    const Raster& r = *job.raster;
    png_set_write_fn(png, job.out, append, no_flush);
    png_set_IHDR(png, info, png_uint_32(r.width), png_uint_32(r.height), 8,
                 job.alpha ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (job.dpi > 0) {
        const auto ppm = png_uint_32(std::lround(job.dpi / 0.0254));
        png_set_pHYs(png, info, ppm, ppm, PNG_RESOLUTION_METER);
    }
    png_set_compression_level(png, job.options.compression);
    png_set_filter(png, PNG_FILTER_TYPE_BASE,
                   job.options.sub_filter ? PNG_FILTER_SUB : PNG_ALL_FILTERS);
    png_write_info(png, info);
    for (int y = 0; y < r.height; ++y) {
        convert_row(&r.pixels[std::size_t(y) * r.width], r.width, job.alpha, job.row->data());
        png_write_row(png, job.row->data());
    }
    png_write_end(png, info);
    return true;
}

}  // namespace

std::string encode_png(const Raster& raster, double dpi, const PngOptions& options) {
    if (raster.width < 1 || raster.height < 1 ||
        raster.pixels.size() != std::size_t(raster.width) * raster.height)
        throw Error(fmt::format("plot::encode_png: bad raster {}x{} with {} pixels", raster.width,
                                raster.height, raster.pixels.size()));
    if (options.compression < 0 || options.compression > 9)
        throw Error(
            fmt::format("plot::encode_png: zlib level {} is not in 0..9", options.compression));
    const bool alpha = !opaque(raster);
    std::vector<png_byte> row(std::size_t(raster.width) * (alpha ? 4 : 3));
    std::string out;
    out.reserve(raster.pixels.size());
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        throw Error("plot::encode_png: libpng could not start");
    }
    const bool ok = encode(png, info, Job{&raster, dpi, options, alpha, &row, &out});
    png_destroy_write_struct(&png, &info);
    if (!ok) throw Error("plot::encode_png: libpng failed");
    return out;
}

}  // namespace quartic::plot
