// SPDX-License-Identifier: BSD-3-Clause
#include "report/recipe.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "report/provenance.hpp"
#include "report/sha256.hpp"
#include "report/yaml_text.hpp"
#include "report/yaml_tree.hpp"

namespace quartic::report {

// The experiment is at most YamlReadOptions' 1 MiB; its iTXt chunk adds the keyword and
// five bytes. The largest PNG `run` writes holds 16384² RGBA pixels (1 GiB and a filter
// byte a row before compression; libdeflate's stored blocks and the IDAT chunks' headers
// add under 0.2 %) and its text chunks: 1.25 GiB leaves room. A figure's JSON holds its data
// (summaries of tens of kilobytes for the paper's figures) and the experiment escaped
// (at most 6 bytes a byte, \u001f, though run refuses those: 2 bytes a byte for '"').
const RecipeLimits recipe_limits{std::uint64_t{5} << 28, (std::uint64_t{1} << 20) + 1024,
                                 std::uint64_t{64} << 20};

namespace {

[[noreturn]] void refuse(std::string_view message) {
    throw std::invalid_argument(std::string(message));
}

constexpr std::string_view cut_short = "expected a whole PNG file, got one that is cut short";

std::string damaged(std::string_view what) {
    return fmt::format("expected a whole PNG file, got one that is damaged ({})", what);
}

// Bytes in order from the start of a figure file.
class Input {
public:
    virtual ~Input() = default;
    // Exactly n bytes into `into`; false when the input ends first.
    virtual bool read(char* into, std::size_t n) = 0;
    // Past n bytes, unread.
    virtual void skip(std::uint64_t n) = 0;
};

class BytesInput final : public Input {
public:
    explicit BytesInput(std::string_view bytes) : bytes_(bytes) {}
    bool read(char* into, std::size_t n) override {
        if (bytes_.size() - at_ < n) return false;
        std::copy_n(bytes_.data() + at_, n, into);
        at_ += n;
        return true;
    }
    void skip(std::uint64_t n) override {
        at_ += std::size_t(std::min<std::uint64_t>(n, bytes_.size() - at_));
    }

private:
    std::string_view bytes_;
    std::size_t at_ = 0;
};

// A regular file's descriptor, read a block at a time; skip seeks.
class FileInput final : public Input {
public:
    explicit FileInput(int fd) : fd_(fd) {}
    ~FileInput() override { ::close(fd_); }
    FileInput(const FileInput&) = delete;
    FileInput& operator=(const FileInput&) = delete;

    bool read(char* into, std::size_t n) override {
        while (n > 0) {
            if (at_ == end_ && !refill()) return false;
            const std::size_t k = std::min(n, end_ - at_);
            std::memcpy(into, block_.data() + at_, k);
            into += k;
            n -= k;
            at_ += k;
        }
        return true;
    }
    void skip(std::uint64_t n) override {
        const std::size_t k = std::size_t(std::min<std::uint64_t>(n, end_ - at_));
        at_ += k;
        if (n > k && ::lseek(fd_, off_t(n - k), SEEK_CUR) < 0) failed();
    }

private:
    bool refill() {
        ssize_t r = 0;
        do r = ::read(fd_, block_.data(), block_.size());
        while (r < 0 && errno == EINTR);
        if (r < 0) failed();
        at_ = 0;
        end_ = std::size_t(r);
        return r > 0;
    }
    [[noreturn]] static void failed() {
        refuse(fmt::format("expected a readable file, got an error reading it ({})",
                           std::generic_category().message(errno)));
    }

    int fd_;
    std::array<char, std::size_t{1} << 16> block_{};
    std::size_t at_ = 0, end_ = 0;
};

// What a figure carries beside its experiment, each at most once.
struct Carried {
    std::optional<std::string> text, sha256;
};

void carry(std::optional<std::string>& slot, std::string value, std::string_view name) {
    if (slot) refuse(fmt::format("expected one {}, got two", name));
    slot = std::move(value);
}

// The experiment as `run` would read it, printable on a terminal.
void check_readable(const std::string& text) {
    if (text.size() > YamlReadOptions{}.max_bytes)
        refuse(fmt::format("expected an experiment of at most {} bytes, got {} bytes",
                           YamlReadOptions{}.max_bytes, text.size()));
    if (const auto bad = detail::find_binary(text))
        refuse(fmt::format("expected an experiment of YAML text, got binary data ({} at byte {})",
                           bad->what, bad->offset));
    // C1 controls are UTF-8 (run refuses them in values, not in comments); a terminal
    // may act on them (U+009B is CSI).
    for (std::size_t i = 0; i + 1 < text.size(); ++i)
        if (text[i] == '\xC2' && static_cast<unsigned char>(text[i + 1]) <= 0x9F &&
            static_cast<unsigned char>(text[i + 1]) >= 0x80)
            refuse(
                fmt::format("expected an experiment without control characters, got U+{:04X} "
                            "at byte {}",
                            static_cast<unsigned char>(text[i + 1]), i));
    try {
        (void)parse_yaml(text, "the experiment");
    } catch (const InputError& e) {
        const Position at = e.diagnostics().front().position;
        refuse(fmt::format(
            "expected an experiment `run` reads, got YAML it refuses{}",
            at.known() ? fmt::format(" (line {}, column {})", at.line, at.column) : std::string()));
    }
}

std::string checked_recipe(Carried carried, std::string_view without) {
    if (!carried.text) refuse(without);
    if (!carried.sha256)
        refuse("expected the experiment's SHA-256 beside it, got an experiment without one");
    if (sha256_hex(*carried.text) != *carried.sha256)
        refuse(
            "expected the experiment to have the SHA-256 recorded beside it, got text whose "
            "SHA-256 differs (damaged or edited)");
    check_readable(*carried.text);
    return std::move(*carried.text);
}

// --- PNG (PNG 1.2 §3.2: length, type, data, CRC) ---

constexpr std::string_view png_signature = "\x89PNG\r\n\x1a\n";

std::uint32_t big_endian(const char* p) {
    const auto b = [p](int i) { return std::uint32_t(static_cast<unsigned char>(p[i])); };
    return b(0) << 24 | b(1) << 16 | b(2) << 8 | b(3);
}

struct Chunk {
    std::string type;  // four ASCII letters
    std::string data;  // empty for image data, which is skipped
};

// The next chunk of `left` bytes, its length checked before anything is allocated and
// its CRC checked, unless it is image data: IDAT is skipped unread (the recipe needs no
// pixel, and the text's own CRC and SHA-256 are checked).
Chunk next_chunk(Input& in, std::uint64_t& left) {
    std::array<char, 8> header{};
    if (left < 12 || !in.read(header.data(), header.size())) refuse(cut_short);
    const std::uint32_t length = big_endian(header.data());
    Chunk c{std::string(header.data() + 4, 4), {}};
    const auto letter = [](char x) { return (x >= 'a' && x <= 'z') || (x >= 'A' && x <= 'Z'); };
    if (!std::all_of(c.type.begin(), c.type.end(), letter))
        refuse(damaged("a chunk type that is not four letters"));
    if (length > 0x7FFFFFFFu) refuse(damaged("a chunk length beyond 2^31 - 1"));
    if (std::uint64_t{length} + 12 > left)
        refuse(fmt::format("{} (its {} chunk claims {} bytes where {} remain)", cut_short, c.type,
                           length, left - 12));
    left -= std::uint64_t{length} + 12;
    if (c.type == "IDAT") {
        in.skip(std::uint64_t{length} + 4);
        return c;
    }
    if (length > recipe_limits.chunk)
        refuse(
            fmt::format("expected at most {} bytes in a PNG chunk besides the image data, got "
                        "{} in its {} chunk",
                        recipe_limits.chunk, length, c.type));
    c.data.resize(std::size_t{length} + 4);
    if (!in.read(c.data.data(), c.data.size())) refuse(cut_short);
    auto crc = ::crc32(0, reinterpret_cast<const Bytef*>(c.type.data()), 4);
    crc = ::crc32(crc, reinterpret_cast<const Bytef*>(c.data.data()), length);
    if (crc != big_endian(c.data.data() + length))
        refuse(damaged(fmt::format("a bad CRC in its {} chunk", c.type)));
    c.data.resize(length);
    return c;
}

// Our keywords' values (provenance.hpp), from uncompressed iTXt chunks as `run` writes
// them: keyword, NUL, compression flag, method, language, NUL, translated keyword, NUL,
// text (PNG 1.2 §4.2.3.3). Other keywords are not ours and are passed over.
void take_text(const Chunk& c, Carried& carried) {
    const std::size_t end = c.data.find('\0');
    if (end == std::string::npos || end == 0 || end > 79)
        refuse(damaged(fmt::format("a text chunk ({}) without a keyword", c.type)));
    const std::string_view key(c.data.data(), end);
    const bool text = key == png_key_text;
    if (!text && key != png_key_sha256) return;
    const std::size_t language =
        c.type == "iTXt" && c.data.size() >= end + 3 && c.data[end + 1] == '\0'
            ? c.data.find('\0', end + 3)
            : std::string::npos;
    const std::size_t translated =
        language == std::string::npos ? language : c.data.find('\0', language + 1);
    if (translated == std::string::npos)
        refuse(
            fmt::format("expected '{}' in an uncompressed iTXt chunk, as run writes it, got "
                        "another {} chunk",
                        key, c.type));
    carry(text ? carried.text : carried.sha256, c.data.substr(translated + 1),
          fmt::format("'{}' chunk", key));
}

std::string png_recipe(Input& in, std::uint64_t left) {
    Carried carried;
    bool image = false;
    for (bool first = true;; first = false) {
        const Chunk c = next_chunk(in, left);
        if (first && (c.type != "IHDR" || c.data.size() != 13))
            refuse(damaged("a first chunk that is not IHDR"));
        if (c.type == "IEND") break;
        if (c.type == "IDAT") image = true;
        if (c.type == "tEXt" || c.type == "zTXt" || c.type == "iTXt") take_text(c, carried);
    }
    if (left != 0)
        refuse(damaged(fmt::format("{} byte{} after its IEND chunk", left, left == 1 ? "" : "s")));
    if (!image) refuse(damaged("no image data"));
    return checked_recipe(
        std::move(carried),
        "expected a PNG written by quartic-report run, got one without its experiment");
}

// --- JSON: one pass over the events (nlohmann's SAX parser, which keeps no tree) ---

// Finds provenance.experiment and provenance.sha256 of the root object; each key on that
// path at most once.
class ProvenanceEvents final : public nlohmann::json_sax<nlohmann::json> {
public:
    Carried carried;

    bool null() override { return value(nullptr); }
    bool boolean(bool) override { return value(nullptr); }
    bool number_integer(number_integer_t) override { return value(nullptr); }
    bool number_unsigned(number_unsigned_t) override { return value(nullptr); }
    bool number_float(number_float_t, const string_t&) override { return value(nullptr); }
    bool string(string_t& s) override { return value(&s); }
    bool binary(binary_t&) override { return value(nullptr); }
    bool start_object(std::size_t) override { return open(true); }
    bool start_array(std::size_t) override { return open(false); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }
    bool key(string_t& k) override {
        if (depth() == 1 && k == "provenance") once(provenance_seen_, k);
        if (in_provenance() && (k == "experiment" || k == "sha256"))
            once(k == "experiment" ? experiment_seen_ : sha256_seen_, "provenance." + k);
        if (depth() <= 2) key_ = k;
        return true;
    }
    bool parse_error(std::size_t byte, const std::string&,
                     const nlohmann::detail::exception&) override {
        refuse(fmt::format("expected the JSON of a figure, got text that is not JSON (at byte {})",
                           byte));
    }

private:
    std::size_t depth() const { return objects_.size(); }
    bool in_provenance() const { return depth() == 2 && provenance_open_; }
    bool value(std::string* s) {
        if (in_provenance() && (key_ == "experiment" || key_ == "sha256")) {
            if (!s) refuse(fmt::format("expected provenance.{} to be a string", key_));
            (key_ == "experiment" ? carried.text : carried.sha256) = std::move(*s);
        }
        return true;
    }
    static void once(bool& seen, const std::string& member) {
        if (std::exchange(seen, true))
            refuse(fmt::format("expected one member {}, got two", member));
    }
    bool open(bool object) {
        (void)value(nullptr);
        if (depth() == 1) provenance_open_ = object && objects_[0] && key_ == "provenance";
        objects_.push_back(object);
        return true;
    }
    bool close() {
        objects_.pop_back();
        if (depth() <= 1) provenance_open_ = false;
        return true;
    }

    std::vector<bool> objects_;  // the open containers, true for an object
    std::string key_;            // the last key at depth 1 or 2
    bool provenance_open_ = false;
    bool provenance_seen_ = false, experiment_seen_ = false, sha256_seen_ = false;
};

std::string json_recipe(std::string_view bytes) {
    ProvenanceEvents events;
    (void)nlohmann::json::sax_parse(bytes.begin(), bytes.end(), &events);
    return checked_recipe(std::move(events.carried),
                          "expected the JSON of a figure written by quartic-report run, got one "
                          "without provenance.experiment");
}

// A PNG or a JSON by its first bytes; `size` bytes in all, checked against the limits
// before anything past the first eight is read.
std::string recipe_from(Input& in, std::uint64_t size) {
    std::string head(std::size_t(std::min<std::uint64_t>(size, 8)), '\0');
    if (!in.read(head.data(), head.size())) refuse("expected a readable file, got one cut short");
    if (head == png_signature) {
        if (size > recipe_limits.png)
            refuse(fmt::format("expected a PNG of at most {} bytes, got {} bytes",
                               recipe_limits.png, size));
        return png_recipe(in, size - head.size());
    }
    if (head.starts_with("{")) {
        if (size > recipe_limits.json)
            refuse(fmt::format("expected a JSON of at most {} bytes, got {} bytes",
                               recipe_limits.json, size));
        std::string bytes = head;
        bytes.resize(std::size_t(size));
        if (!in.read(bytes.data() + head.size(), bytes.size() - head.size()))
            refuse("expected a readable file, got one cut short while reading it");
        return json_recipe(bytes);
    }
    refuse("expected a PNG or JSON file written by quartic-report run, got neither");
}

std::string_view file_type(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "a special file";
}

}  // namespace

std::string recipe_of_bytes(std::string_view bytes) {
    BytesInput in(bytes);
    return recipe_from(in, bytes.size());
}

std::string recipe_of(const std::filesystem::path& file) {
    // O_NONBLOCK: opening a FIFO does not wait for a writer; it is refused below.
    const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0)
        refuse(errno == ENOENT ? "expected a readable file, got no such file"
                               : fmt::format("expected a readable file, got an error opening it "
                                             "({})",
                                             std::generic_category().message(errno)));
    FileInput in(fd);
    struct stat st {};
    if (::fstat(fd, &st) != 0)
        refuse(fmt::format("expected a readable file, got {}",
                           std::generic_category().message(errno)));
    if (!S_ISREG(st.st_mode))
        refuse(fmt::format("expected a regular file, got {}", file_type(st.st_mode)));
    return recipe_from(in, std::uint64_t(st.st_size));
}

}  // namespace quartic::report
