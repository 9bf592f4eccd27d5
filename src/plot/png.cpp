// SPDX-License-Identifier: BSD-3-Clause
#include "plot/png.hpp"

#include <png.h>

#include <algorithm>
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
    std::vector<png_text> text(job.options.text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        text[i] = png_text{};
        text[i].compression = PNG_ITXT_COMPRESSION_NONE;
        text[i].key = const_cast<char*>(job.options.text[i].key.c_str());
        text[i].text = const_cast<char*>(job.options.text[i].value.c_str());
        text[i].itxt_length = job.options.text[i].value.size();
    }
    if (!text.empty()) png_set_text(png, info, text.data(), int(text.size()));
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

// libpng's default handlers print to stderr; the caller says what went wrong instead.
[[noreturn]] void quiet_error(png_structp png, png_const_charp) { png_longjmp(png, 1); }
void quiet_warning(png_structp, png_const_charp) {}

struct Source {
    std::string_view bytes;
    std::size_t at = 0;
};

void read_bytes(png_structp png, png_bytep data, png_size_t length) {
    auto* s = static_cast<Source*>(png_get_io_ptr(png));
    if (s->bytes.size() - s->at < length) png_error(png, "the file ends inside a chunk");
    std::copy_n(s->bytes.data() + s->at, length, reinterpret_cast<char*>(data));
    s->at += length;
}

// Behind setjmp as encode(): the text chunks of the whole file, the image read through.
bool read_text(png_structp png, png_infop info, Source* source, std::vector<PngText>* out,
               std::vector<png_byte>* row) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_read_fn(png, source, read_bytes);
    // A bad CRC ends the read in every chunk (libpng only warns for text chunks).
    png_set_crc_action(png, PNG_CRC_ERROR_QUIT, PNG_CRC_ERROR_QUIT);
    png_read_info(png, info);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    row->resize(png_get_rowbytes(png, info));
    const int passes = png_set_interlace_handling(png);
    for (int p = 0; p < passes; ++p)
        for (png_uint_32 y = 0; y < png_get_image_height(png, info); ++y)
            png_read_row(png, row->data(), nullptr);
    png_read_end(png, info);
    png_textp text = nullptr;
    const int n = png_get_text(png, info, &text, nullptr);
    for (int i = 0; i < n; ++i)
        out->push_back({text[i].key,
                        std::string(text[i].text, text[i].compression > 0 ? text[i].itxt_length
                                                                          : text[i].text_length)});
    return true;
}

}  // namespace

std::vector<PngText> read_png_text(std::string_view bytes) {
    if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8))
        throw Error("expected a PNG file, got bytes without the PNG signature");
    png_structp png =
        png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, quiet_error, quiet_warning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        throw Error("plot::read_png_text: libpng could not start");
    }
    Source source{bytes};
    std::vector<PngText> out;
    std::vector<png_byte> row;
    const bool ok = read_text(png, info, &source, &out, &row);
    png_destroy_read_struct(&png, &info, nullptr);
    if (!ok) throw Error("expected a whole PNG file, got one that is cut short or damaged");
    return out;
}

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
