// SPDX-License-Identifier: BSD-3-Clause
#include "plot/png.hpp"

#include <libdeflate.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <memory>
#include <optional>
#include <fmt/format.h>

#include "plot/detail/kept.hpp"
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

// A libdeflate compressor of its level, kept for the next image (detail::Kept).
struct Compressor {
    int level = -1;
    std::unique_ptr<libdeflate_compressor, decltype(&libdeflate_free_compressor)> state{
        nullptr, libdeflate_free_compressor};
};

detail::Kept<Compressor>& kept_compressors() {
    static detail::Kept<Compressor> kept;
    return kept;
}

Compressor take_compressor(int level) {
    std::optional<Compressor> c =
        kept_compressors().take([level](const Compressor& k) { return k.level == level ? 1 : 0; });
    if (c) return std::move(*c);
    Compressor made{level};
    made.state.reset(libdeflate_alloc_compressor(level));
    if (!made.state) throw Error("plot::encode_png: libdeflate could not start");
    return made;
}

// The image's rows, each after its filter-type byte 0 (no filter: flat colours repeat
// whole runs of bytes, which a SUB or UP filter would turn into noise), compressed as one
// zlib stream. With `storage` (the raster's own pixels, given up by the caller), RGB rows
// are written over them: row y's 3w + 1 bytes start at y(3w + 1) <= 4wy, and each pixel
// is read before any byte over it is written.
// The compressed stream, in a buffer of its bound of which only the bytes written are
// touched (no image-sized zeroing).
struct Compressed {
    std::unique_ptr<png_byte[]> bytes;
    std::size_t size = 0;
};

Compressed image_data(const Raster& r, bool alpha, int level, png_byte* storage) {
    const std::size_t line = std::size_t(r.width) * (alpha ? 4 : 3) + 1;
    if (alpha) storage = nullptr;
    std::unique_ptr<png_byte[]> own(storage ? nullptr : new png_byte[line * r.height]);
    png_byte* rows = storage ? storage : own.get();
    for (int y = 0; y < r.height; ++y) {
        png_byte* out = rows + line * y;
        convert_row(&r.pixels[std::size_t(y) * r.width], r.width, alpha, out + 1);
        out[0] = 0;
    }
    Compressor deflate = take_compressor(level);
    const std::size_t in = line * r.height;
    const std::size_t bound = libdeflate_zlib_compress_bound(deflate.state.get(), in);
    Compressed z{std::unique_ptr<png_byte[]>(new png_byte[bound])};
    z.size = libdeflate_zlib_compress(deflate.state.get(), rows, in, z.bytes.get(), bound);
    kept_compressors().give_back(std::move(deflate));
    if (z.size == 0) throw Error("plot::encode_png: libdeflate failed");
    return z;
}

void append(png_structp png, png_bytep data, png_size_t length) {
    auto* out = static_cast<std::string*>(png_get_io_ptr(png));
    out->append(reinterpret_cast<const char*>(data), length);
}

void no_flush(png_structp) {}

struct Job {
    const Raster* raster;
    double dpi;
    const PngOptions* options;
    bool alpha;
    const Compressed* z;  // the image data
    std::string* out;
};

// All libpng calls of the writer live here, behind setjmp: no object with a destructor
// is created between the setjmp and a possible longjmp. libpng writes every chunk; the
// image data it is given compressed, as IDAT chunks of at most 2^31 - 1 bytes (PNG 1.2
// §3.2), then IEND.
bool write_chunks(png_structp png, png_infop info, const Job& job, png_text* text) {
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
    const auto& texts = job.options->text;
    for (std::size_t i = 0; i < texts.size(); ++i) {
        text[i] = png_text{};
        text[i].compression = PNG_ITXT_COMPRESSION_NONE;
        text[i].key = const_cast<char*>(texts[i].key.c_str());
        text[i].text = const_cast<char*>(texts[i].value.c_str());
        text[i].itxt_length = texts[i].value.size();
    }
    if (!texts.empty()) png_set_text(png, info, text, int(texts.size()));
    png_write_info(png, info);
    constexpr std::size_t most = PNG_UINT_31_MAX;
    for (std::size_t at = 0; at < job.z->size; at += most)
        png_write_chunk(png, reinterpret_cast<png_const_bytep>("IDAT"), job.z->bytes.get() + at,
                        std::min(most, job.z->size - at));
    png_write_chunk(png, reinterpret_cast<png_const_bytep>("IEND"), nullptr, 0);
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
    for (const PngText& t : options.text)  // libpng would truncate a longer one
        if (t.key.empty() || t.key.size() > 79)
            throw Error(fmt::format("plot::encode_png: text keyword of {} bytes, not 1 to 79",
                                    t.key.size()));
    const bool alpha = !opaque(raster);
    const Compressed z = image_data(raster, alpha, options.compression, storage);
    std::string out;
    out.reserve(z.size + 1024);
    std::vector<png_text> text(options.text.size());
    png_structp png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, quiet_error, quiet_warning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        throw Error("plot::encode_png: libpng could not start");
    }
    const bool ok =
        write_chunks(png, info, Job{&raster, dpi, &options, alpha, &z, &out}, text.data());
    png_destroy_write_struct(&png, &info);
    if (!ok) throw Error("plot::encode_png: libpng failed");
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
