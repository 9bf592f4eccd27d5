// SPDX-License-Identifier: BSD-3-Clause
#include "plot/png.hpp"

#include <libdeflate.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <memory>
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

// Filters one row of `bpp`-byte pixels (PNG 1.2 §6): the filter type byte, then the
// residuals against the pixel to the left (SUB), above (UP) or none.
void filter_row(const png_byte* row, const png_byte* above, std::size_t n, int bpp, PngFilter f,
                png_byte* out) {
    *out++ = png_byte(f);
    switch (f) {
    case PngFilter::none: std::copy_n(row, n, out); return;
    case PngFilter::sub:
        std::copy_n(row, std::min<std::size_t>(bpp, n), out);
        for (std::size_t i = bpp; i < n; ++i) out[i] = png_byte(row[i] - row[i - bpp]);
        return;
    case PngFilter::up:
        for (std::size_t i = 0; i < n; ++i) out[i] = png_byte(row[i] - (above ? above[i] : 0));
        return;
    }
}

void put_u32(std::string& out, std::uint32_t v) {
    const char b[4] = {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
    out.append(b, 4);
}

// A chunk: length, type, data, the CRC of type and data (PNG 1.2 §3.2).
void put_chunk(std::string& out, const char (&type)[5], std::string_view data) {
    put_u32(out, std::uint32_t(data.size()));
    const std::size_t at = out.size();
    out.append(type, 4);
    out.append(data);
    put_u32(out, libdeflate_crc32(0, out.data() + at, 4 + data.size()));
}

std::string ihdr(const Raster& r, bool alpha) {
    std::string d;
    put_u32(d, std::uint32_t(r.width));
    put_u32(d, std::uint32_t(r.height));
    d += char(8);              // bits per channel
    d += char(alpha ? 6 : 2);  // RGBA or RGB
    d.append(3, char(0));      // deflate, adaptive filtering, no interlace
    return d;
}

// iTXt, uncompressed, no language tag (the text as UTF-8).
std::string itxt(const PngText& t) {
    std::string d = t.key;
    d.append(3, char(0));  // keyword end, compression flag, compression method
    d.append(2, char(0));  // empty language tag and translated keyword
    return d + t.value;
}

// libdeflate's compressor of `level`, one per thread, kept for the next image.
libdeflate_compressor* compressor(int level) {
    thread_local std::unique_ptr<libdeflate_compressor, decltype(&libdeflate_free_compressor)> kept{
        nullptr, libdeflate_free_compressor};
    thread_local int kept_level = -1;
    if (!kept || kept_level != level) {
        kept.reset(libdeflate_alloc_compressor(level));
        kept_level = level;
        if (!kept) throw Error("plot::encode_png: libdeflate could not start");
    }
    return kept.get();
}

// The image's rows filtered and compressed as one zlib stream. With `storage` (the
// raster's own pixels, given up by the caller), RGB rows without a filter are written over
// them: row y's 3w + 1 bytes start at y(3w + 1) <= 4wy, and each pixel is read before
// any byte over it is written.
std::string image_data(const Raster& r, bool alpha, const PngOptions& o, png_byte* storage) {
    const int bpp = alpha ? 4 : 3;
    const std::size_t n = std::size_t(r.width) * bpp, line = n + 1;
    if (alpha || o.filter != PngFilter::none) storage = nullptr;
    std::unique_ptr<png_byte[]> own(storage ? nullptr : new png_byte[line * r.height]);
    png_byte* filtered = storage ? storage : own.get();
    std::vector<png_byte> rows(o.filter == PngFilter::none ? 0 : 2 * n);
    png_byte *row = rows.data(), *above = nullptr;
    for (int y = 0; y < r.height; ++y) {
        png_byte* out = filtered + line * y;
        const std::uint32_t* in = &r.pixels[std::size_t(y) * r.width];
        if (o.filter == PngFilter::none) {  // straight into the stream
            convert_row(in, r.width, alpha, out + 1);
            out[0] = 0;
            continue;
        }
        convert_row(in, r.width, alpha, row);
        filter_row(row, above, n, bpp, o.filter, out);
        above = row;
        row = rows.data() + (row == rows.data() ? n : 0);
    }
    libdeflate_compressor* deflate = compressor(o.compression);
    const std::size_t in = line * r.height;
    const std::size_t bound = libdeflate_zlib_compress_bound(deflate, in);
    std::unique_ptr<char[]> z(new char[bound]);
    const std::size_t size = libdeflate_zlib_compress(deflate, filtered, in, z.get(), bound);
    if (size == 0) throw Error("plot::encode_png: libdeflate failed");
    return std::string(z.get(), size);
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

// All libpng calls live here, behind setjmp: no object with a destructor is created
// between the setjmp and a possible longjmp. The text chunks of the whole file, the
// image read through.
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

namespace {

std::string encode(const Raster& raster, double dpi, const PngOptions& options, png_byte* storage) {
    if (raster.width < 1 || raster.height < 1 ||
        raster.pixels.size() != std::size_t(raster.width) * raster.height)
        throw Error(fmt::format("plot::encode_png: bad raster {}x{} with {} pixels", raster.width,
                                raster.height, raster.pixels.size()));
    if (options.compression < 0 || options.compression > 12)
        throw Error(fmt::format("plot::encode_png: libdeflate level {} is not in 0..12",
                                options.compression));
    for (const PngText& t : options.text)
        if (t.key.empty() || t.key.size() > 79)
            throw Error(fmt::format("plot::encode_png: text keyword of {} bytes, not 1 to 79",
                                    t.key.size()));
    const bool alpha = !opaque(raster);
    const std::string z = image_data(raster, alpha, options, storage);
    std::string out("\x89PNG\r\n\x1a\n", 8);
    put_chunk(out, "IHDR", ihdr(raster, alpha));
    if (dpi > 0) {
        const auto ppm = std::uint32_t(std::lround(dpi / 0.0254));
        std::string phys;
        put_u32(phys, ppm);
        put_u32(phys, ppm);
        phys += char(1);  // the unit is the metre
        put_chunk(out, "pHYs", phys);
    }
    for (const PngText& t : options.text) put_chunk(out, "iTXt", itxt(t));
    constexpr std::size_t most = std::size_t{1} << 30;  // a chunk's length is below 2^31
    for (std::size_t at = 0; at < z.size(); at += most)
        put_chunk(out, "IDAT", std::string_view(z).substr(at, most));
    put_chunk(out, "IEND", {});
    return out;
}

}  // namespace

std::string encode_png(const Raster& raster, double dpi, const PngOptions& options) {
    return encode(raster, dpi, options, nullptr);
}

std::string encode_png(Raster&& raster, double dpi, const PngOptions& options) {
    return encode(raster, dpi, options, reinterpret_cast<png_byte*>(raster.pixels.data()));
}

}  // namespace quartic::plot
