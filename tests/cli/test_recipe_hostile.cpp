// SPDX-License-Identifier: BSD-3-Clause
// quartic-report recipe on files made to hurt it (report/recipe.hpp): special files
// refused at once, lengths checked before they are allocated, image data never inflated,
// a JSON read in one pass, and only text `run` reads given back: the SHA-256 recorded
// beside it verified, one experiment only, no control character.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "run_binary.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using quartic::cli::test::run;
using quartic::test::read_file;
using quartic::test::run_command;
using quartic::test::TempDir;

namespace {

// --- PNG chunks (PNG 1.2 §3.2), the CRC from zlib ---

struct Chunk {
    std::string type, data;
};

std::string big_endian(std::uint32_t v) {
    return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}

std::uint32_t read_big_endian(const std::string& s, std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(s[at + i]);
    return v;
}

const std::string signature = "\x89PNG\r\n\x1a\n";

std::vector<Chunk> chunks_of(const std::string& png) {
    std::vector<Chunk> out;
    for (std::size_t at = 8; at + 12 <= png.size();) {
        const std::uint32_t n = read_big_endian(png, at);
        out.push_back({png.substr(at + 4, 4), png.substr(at + 8, n)});
        at += 12 + n;
    }
    return out;
}

std::string chunk_bytes(const Chunk& c) {
    const std::string typed = c.type + c.data;
    const auto crc = ::crc32(0, reinterpret_cast<const Bytef*>(typed.data()), uInt(typed.size()));
    return big_endian(std::uint32_t(c.data.size())) + typed + big_endian(std::uint32_t(crc));
}

std::string png_of(const std::vector<Chunk>& chunks) {
    std::string out = signature;
    for (const Chunk& c : chunks) out += chunk_bytes(c);
    return out;
}

// An uncompressed iTXt chunk: keyword, NUL, flag 0, method 0, no language, no translation.
Chunk itxt(const std::string& key, const std::string& text) {
    return {"iTXt", key + std::string("\0\0\0\0\0", 5) + text};
}

const std::string key_text = "quartic-report experiment";
const std::string key_sha256 = "quartic-report experiment SHA-256";

std::string sha256_of(const TempDir& dir, const std::string& text) {
    const fs::path file = dir.write("sha-input", text);
    return run_command("sha256sum '" + file.string() + "'").output.substr(0, 64);
}

// A figure's PNG whose experiment chunks are replaced by `carried` (in order).
std::string with_chunks(const std::string& png, const std::vector<Chunk>& carried) {
    std::vector<Chunk> out;
    for (const Chunk& c : chunks_of(png)) {
        if (c.type == "iTXt" &&
            (c.data.starts_with(key_text + '\0') || c.data.starts_with(key_sha256 + '\0')))
            continue;
        out.push_back(c);
        if (c.type == "IHDR") out.insert(out.end(), carried.begin(), carried.end());
    }
    return png_of(out);
}

// The PNG and JSON of fig1-archetypes, written once for the whole file.
struct Figure {
    TempDir dir;
    std::string png, json, text;
    Figure() {
        REQUIRE(run({"run", QUARTIC_FIGURES "/fig1-archetypes.yaml", "-o", dir.path().string(),
                     "--format", "png", "--quiet"})
                    .status == 0);
        png = read_file(dir / "fig1-archetypes.png");
        json = read_file(dir / "fig1-archetypes.json");
        text = read_file(QUARTIC_FIGURES "/fig1-archetypes.yaml");
    }
};
const Figure& figure() {
    static const Figure f;
    return f;
}

// recipe on `file`: refused with exit 2 naming it, saying `phrase`, printing nothing on
// stdout and no byte of the terminal's escapes on stderr.
void check_refused(const fs::path& file, const std::string& phrase) {
    const auto r = run({"recipe", file.string()});
    INFO(file.filename().string() << ": " << r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find(file.string()) != std::string::npos);
    CHECK(r.err.find(phrase) != std::string::npos);
    CHECK(r.err.find('\x1b') == std::string::npos);
    CHECK(r.peak_rss_kb < 200 * 1024);
}

// A JSON string of `text` (RFC 8259 §7: quotation mark, backslash, and \n escaped; the
// texts here have no other control character unless written as \u escapes already).
std::string json_string(const std::string& text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        out += c == '\n' ? std::string("\\n") : std::string(1, c);
    }
    return out + "\"";
}

#ifdef __SANITIZE_ADDRESS__
constexpr const char* address_space_limit = "";
#else
constexpr const char* address_space_limit = "ulimit -v 2000000; ";
#endif

}  // namespace

TEST_CASE("recipe: a FIFO, a directory, /dev/zero: refused at once, exit 2 naming the file",
          "[recipe][hardening]") {
    TempDir dir;
    const std::string fifo = dir / "figure.png";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    fs::create_directory(dir / "figure.json");
    struct Case {
        std::string file, what;
    };
    for (const Case& c : {Case{fifo, "a FIFO"}, Case{dir / "figure.json", "a directory"},
                          Case{"/dev/zero", "a character device"}}) {
        // Bounded, so that a reader that blocks or grows without end fails instead of hanging
        // (the address space too, except under AddressSanitizer, whose shadow needs terabytes).
        const auto r = run_command(std::string(address_space_limit) +
                                   "timeout 20 '" QUARTIC_REPORT_BIN "' recipe '" + c.file + "'");
        INFO(r.output);
        CHECK(r.exit_code == 2);
        CHECK(r.output.find(c.file + ": expected a regular file, got " + c.what) !=
              std::string::npos);
    }
}

TEST_CASE("recipe: a length in the file is checked before anything is allocated",
          "[recipe][hardening]") {
    TempDir dir;
    // 141 bytes: a signature, an IHDR, and an iTXt chunk that claims 2^31 - 1 bytes.
    const Chunk ihdr = chunks_of(figure().png).front();
    std::string claim = signature + chunk_bytes(ihdr) + big_endian(0x7FFFFFFF) + "iTXt" + key_text +
                        std::string(5, '\0');
    claim.resize(141, 'x');
    check_refused(dir.write("claim.png", claim),
                  "cut short (its iTXt chunk claims 2147483647 bytes where 96 remain)");
    // A chunk beside the image beyond any experiment (1 MiB): refused, not read.
    const std::string big = png_of({ihdr, itxt(key_text, std::string(3 << 20, 'a'))});
    check_refused(dir.write("big.png", big),
                  "besides the image data, got 3145758 in its iTXt chunk");
    // A JSON beyond 64 MiB (a sparse file): refused by its size before a byte is parsed.
    const fs::path json = dir.write("big.json", "{\"provenance\": ");
    fs::resize_file(json, (std::uintmax_t{64} << 20) + 1);
    check_refused(json, "expected a JSON of at most 67108864 bytes, got 67108865 bytes");
}

TEST_CASE("recipe: image data is skipped, never inflated (a deflate bomb costs nothing)",
          "[recipe][hardening]") {
    TempDir dir;
    // 16384 x 32768 RGB of zeros, 1.6 GB inflated, from 2.3 MB: each row deflated with a
    // full flush, so that every row after the first gives the same bytes (RFC 1951).
    const std::uint32_t width = 16384, height = 32768;
    const std::string row(1 + 3 * std::size_t(width), '\0');
    z_stream z{};
    REQUIRE(::deflateInit(&z, 9) == Z_OK);
    const auto deflate_row = [&](int flush) {
        std::string out(::deflateBound(&z, uLong(row.size())) + 64, '\0');
        z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(row.data()));
        z.avail_in = uInt(row.size());
        z.next_out = reinterpret_cast<Bytef*>(out.data());
        z.avail_out = uInt(out.size());
        REQUIRE(::deflate(&z, flush) != Z_STREAM_ERROR);
        out.resize(out.size() - z.avail_out);
        return out;
    };
    std::string data = deflate_row(Z_FULL_FLUSH);
    const std::string again = deflate_row(Z_FULL_FLUSH);
    ::deflateEnd(&z);
    uLong adler = ::adler32(1, reinterpret_cast<const Bytef*>(row.data()), uInt(row.size()));
    const uLong row_adler = adler;
    for (std::uint32_t y = 1; y < height; ++y) {
        data += again;
        adler = ::adler32_combine(adler, row_adler, z_off_t(row.size()));
    }
    data += std::string("\x03\x00", 2) + big_endian(std::uint32_t(adler));  // the last block
    const std::string text = figure().text;
    Chunk ihdr{"IHDR", big_endian(width) + big_endian(height) + std::string("\x08\x02\0\0\0", 5)};
    const std::string bomb = png_of({ihdr,
                                     itxt(key_sha256, sha256_of(dir, text)),
                                     itxt(key_text, text),
                                     {"IDAT", data},
                                     {"IEND", ""}});
    const auto r = run({"recipe", dir.write("bomb.png", bomb).string()});
    INFO(r.err);
    CHECK(r.status == 0);
    CHECK(r.out == text);
    CHECK(r.cpu_seconds < 0.5);  // inflating it takes seconds
}

TEST_CASE("recipe: a JSON is read in one pass (5 MB in little memory), one member each",
          "[recipe][hardening]") {
    TempDir dir;
    const Figure& f = figure();
    // 5 MB of numbers in a member of its own, which a tree of nodes holds at 200 bytes each.
    std::string padding = "{\"padding\": [0";
    for (int i = 0; i < 2'500'000; ++i) padding += ",0";
    const std::string big = padding + "], " + f.json.substr(1);
    const auto r = run({"recipe", dir.write("big.json", big).string()});
    INFO(r.err);
    CHECK(r.status == 0);
    CHECK(r.out == f.text);
    CHECK(r.peak_rss_kb < 150 * 1024);
    CHECK(r.cpu_seconds < 2);

    const std::string sha = sha256_of(dir, f.text);
    const auto doc = [&](const std::string& provenance) {
        return "{\"name\": \"x\", \"provenance\": {" + provenance + "}}\n";
    };
    const std::string good = "\"sha256\": \"" + sha + "\", \"experiment\": " + json_string(f.text);
    REQUIRE(run({"recipe", dir.write("good.json", doc(good)).string()}).out == f.text);
    check_refused(dir.write("twice.json", doc(good + ", \"experiment\": \"kind: wick\\n\"")),
                  "expected one member provenance.experiment, got two");
    check_refused(
        dir.write("two-provenances.json", "{\"provenance\": {" + good + "}, \"provenance\": {}}"),
        "expected one member provenance, got two");
    check_refused(dir.write("edited.json", doc("\"sha256\": \"" + sha + "\", \"experiment\": " +
                                               json_string(f.text + "# edited\n"))),
                  "SHA-256 differs");
    check_refused(dir.write("no-sha.json", doc("\"experiment\": " + json_string(f.text))),
                  "without one");
    const std::string escape = "kind: archetypes\ntitle: \"\x1b]0;owned\x07\"\n";
    const std::string escaped = "kind: archetypes\\ntitle: \\\"\\u001b]0;owned\\u0007\\\"\\n";
    check_refused(dir.write("escape.json", doc("\"sha256\": \"" + sha256_of(dir, escape) +
                                               "\", \"experiment\": \"" + escaped + "\"")),
                  "binary data (byte 0x1b at byte 25)");
    check_refused(dir.write("not-json.json", "{\"provenance\": [\x1b[2J"),
                  "got text that is not JSON");
}

TEST_CASE("recipe: a PNG's experiment only when run would read it and its SHA-256 matches",
          "[recipe][hardening]") {
    TempDir dir;
    const Figure& f = figure();
    const std::string sha = sha256_of(dir, f.text);
    REQUIRE(run({"recipe", dir.write("same.png", with_chunks(f.png, {itxt(key_sha256, sha),
                                                                     itxt(key_text, f.text)}))
                               .string()})
                .out == f.text);
    // Two experiments: the first no longer wins.
    check_refused(
        dir.write("two.png", with_chunks(f.png, {itxt(key_sha256, sha), itxt(key_text, f.text),
                                                 itxt(key_text, "kind: wick\n")})),
        "expected one 'quartic-report experiment' chunk, got two");
    // Edited after it was written, or carried without its SHA-256.
    check_refused(dir.write("edited.png", with_chunks(f.png, {itxt(key_sha256, sha),
                                                              itxt(key_text, f.text + "#\n")})),
                  "SHA-256 differs");
    check_refused(dir.write("no-sha.png", with_chunks(f.png, {itxt(key_text, f.text)})),
                  "without one");
    // Terminal escapes (OSC, CSI, BEL), and a C1 CSI in a comment, with matching SHA-256s.
    for (const std::string& text :
         {std::string("kind: archetypes\ntitle: \"\x1b]0;owned\x07\x1b[2J\"\n"),
          std::string("kind: archetypes\n# \xC2\x9B"
                      "2J\n")}) {
        const fs::path file = dir.write(
            "escape.png",
            with_chunks(f.png, {itxt(key_sha256, sha256_of(dir, text)), itxt(key_text, text)}));
        check_refused(file, "expected an experiment");
    }
    // YAML run refuses (an alias), carried faithfully: not given back either.
    const std::string alias = "kind: archetypes\ntitle: &t x\ncaption: *t\n";
    check_refused(
        dir.write("alias.png", with_chunks(f.png, {itxt(key_sha256, sha256_of(dir, alias)),
                                                   itxt(key_text, alias)})),
        "expected an experiment `run` reads, got YAML it refuses (line 2, column 8)");
    // The experiment compressed (zTXt), or after the end.
    check_refused(dir.write("ztxt.png", with_chunks(f.png, {{"zTXt", key_text + '\0' + '\0'}})),
                  "in an uncompressed iTXt chunk");
    check_refused(dir.write("trailing.png", f.png + "x"), "1 byte after its IEND chunk");
    std::string bad_crc = f.png;
    bad_crc[8 + 8 + 2] ^= 1;  // in IHDR's data
    check_refused(dir.write("crc.png", bad_crc), "a bad CRC in its IHDR chunk");
}
