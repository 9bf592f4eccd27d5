// SPDX-License-Identifier: BSD-3-Clause
#include "video/detail/gif_palette.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace quartic::video::detail {
namespace {

constexpr int bins = 1 << 15;

// Sums of the pixels given to one palette entry.
struct Sums {
    std::uint64_t count = 0, r = 0, g = 0, b = 0;
};

inline std::uint32_t bin_of(std::uint32_t c) {
    return (c >> 9 & 0x7c00) | (c >> 6 & 0x03e0) | (c >> 3 & 0x001f);
}

// Channel k (0 red, 1 green, 2 blue) of a bin number, 0..31.
inline int part(std::uint32_t key, int k) { return int(key >> (10 - 5 * k) & 31); }

// The centre of a bin as 0x00RRGGBB.
inline std::uint32_t centre(std::uint32_t key) {
    return std::uint32_t(part(key, 0) << 3 | 4) << 16 | std::uint32_t(part(key, 1) << 3 | 4) << 8 |
           std::uint32_t(part(key, 2) << 3 | 4);
}

using Histogram = std::vector<std::uint32_t>;  // pixels in each bin

struct Box {
    std::size_t begin, end;  // a slice of the occupied bins
    std::uint64_t count = 0;
    int lo[3], hi[3];
};

void measure(Box& box, const std::vector<std::uint32_t>& keys, const Histogram& hist) {
    box.count = 0;
    for (int k = 0; k < 3; ++k) box.lo[k] = 31, box.hi[k] = 0;
    for (std::size_t i = box.begin; i < box.end; ++i) {
        box.count += hist[keys[i]];
        for (int k = 0; k < 3; ++k) {
            box.lo[k] = std::min(box.lo[k], part(keys[i], k));
            box.hi[k] = std::max(box.hi[k], part(keys[i], k));
        }
    }
}

int longest_side(const Box& box) {
    int best = 0;
    for (int k = 1; k < 3; ++k)
        if (box.hi[k] - box.lo[k] > box.hi[best] - box.lo[best]) best = k;
    return best;
}

// Splits box at the weighted median of its longest side (a counting sort on 32 values);
// false when it holds a single bin.
bool split(Box& box, Box& upper, std::vector<std::uint32_t>& keys, const Histogram& hist) {
    const int k = longest_side(box);
    if (box.hi[k] == box.lo[k]) return false;
    std::array<std::uint64_t, 32> weight{};
    std::array<std::size_t, 33> start{};
    for (std::size_t i = box.begin; i < box.end; ++i) {
        weight[part(keys[i], k)] += hist[keys[i]];
        ++start[part(keys[i], k) + 1];
    }
    for (int v = 0; v < 32; ++v) start[v + 1] += start[v];
    std::vector<std::uint32_t> sorted(box.end - box.begin);
    std::array<std::size_t, 33> fill = start;
    for (std::size_t i = box.begin; i < box.end; ++i) sorted[fill[part(keys[i], k)]++] = keys[i];
    std::copy(sorted.begin(), sorted.end(), keys.begin() + std::ptrdiff_t(box.begin));
    // The first value whose cumulative weight reaches half, kept inside (lo, hi].
    std::uint64_t cumulative = 0;
    int cut = box.lo[k] + 1;
    for (int v = box.lo[k]; v < box.hi[k]; ++v) {
        cumulative += weight[v];
        cut = v + 1;
        if (2 * cumulative >= box.count) break;
    }
    upper = Box{box.begin + start[cut], box.end, 0, {}, {}};
    box.end = box.begin + start[cut];
    measure(box, keys, hist);
    measure(upper, keys, hist);
    return true;
}

std::uint32_t mean_colour(const Sums& s) {
    auto mean = [n = s.count](std::uint64_t v) { return std::uint32_t((v + n / 2) / n); };
    return mean(s.r) << 16 | mean(s.g) << 8 | mean(s.b);
}

// Nearest palette entry (squared RGB distance) by a scan outwards from the colour's red
// value through the entries sorted by red, stopping once the red difference alone is too
// large: ~20 entries a lookup instead of 256 (a busy 960x540 frame has ~30000 bins).
class NearestEntry {
public:
    explicit NearestEntry(const std::vector<std::uint32_t>& palette) {
        for (std::size_t i = 0; i < palette.size(); ++i)
            by_red_.push_back({int(palette[i] >> 16), int(palette[i] >> 8 & 0xff),
                               int(palette[i] & 0xff), std::uint8_t(i)});
        std::sort(by_red_.begin(), by_red_.end(), [](const Entry& a, const Entry& b) {
            return a.r != b.r ? a.r < b.r : a.index < b.index;
        });
    }

    std::uint8_t operator()(std::uint32_t c) const {
        const int r = int(c >> 16), g = int(c >> 8 & 0xff), b = int(c & 0xff);
        const auto start = std::lower_bound(by_red_.begin(), by_red_.end(), r,
                                            [](const Entry& e, int v) { return e.r < v; });
        int best_d = std::numeric_limits<int>::max();
        std::uint8_t best = 0;
        auto consider = [&](const Entry& e) {
            const int d = (r - e.r) * (r - e.r) + (g - e.g) * (g - e.g) + (b - e.b) * (b - e.b);
            // Ties go to the lower index, so the result does not depend on the scan order.
            if (d < best_d || (d == best_d && e.index < best)) best_d = d, best = e.index;
        };
        for (auto it = start; it != by_red_.end() && (it->r - r) * (it->r - r) <= best_d; ++it)
            consider(*it);
        for (auto it = start; it != by_red_.begin();) {
            --it;
            if ((r - it->r) * (r - it->r) > best_d) break;
            consider(*it);
        }
        return best;
    }

private:
    struct Entry {
        int r, g, b;
        std::uint8_t index;
    };
    std::vector<Entry> by_red_;
};

// The pixels of rect in each bin (counts only, 128 KiB, cache-resident: the exact means
// come from the last pass, exact_means).
Histogram histogram(const std::vector<std::uint32_t>& rgb, int width, PixelRect rect) {
    Histogram hist(bins, 0);
    for (int y = rect.y; y < rect.y + rect.height; ++y) {
        const std::uint32_t* row = rgb.data() + std::size_t(y) * width + rect.x;
        for (int x = 0, n; x < rect.width; x += n) {  // a run of one colour at a time
            n = 1;
            while (x + n < rect.width && row[x + n] == row[x]) ++n;
            hist[bin_of(row[x])] += std::uint32_t(n);
        }
    }
    return hist;
}

// Heckbert's median cut over the occupied bins `keys` (reordered into the boxes' slices):
// up to 256 boxes, each step splitting the box with the most pixels times its longest
// side (single bins cannot split).
std::vector<Box> median_cut(std::vector<std::uint32_t>& keys, const Histogram& hist) {
    std::vector<Box> boxes(1, Box{0, keys.size(), 0, {}, {}});
    measure(boxes[0], keys, hist);
    while (boxes.size() < 256) {
        std::size_t pick = boxes.size();
        std::uint64_t best = 0;
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            const int k = longest_side(boxes[i]);
            const std::uint64_t score =
                boxes[i].count * std::uint64_t(boxes[i].hi[k] - boxes[i].lo[k]);
            if (score > best) best = score, pick = i;
        }
        if (pick == boxes.size()) break;
        Box upper{};
        split(boxes[pick], upper, keys, hist);
        boxes.push_back(upper);
    }
    return boxes;
}

// The weighted mean of a box's bin centres.
std::uint32_t box_mean(const Box& box, const std::vector<std::uint32_t>& keys,
                       const Histogram& hist) {
    Sums sums;
    for (std::size_t i = box.begin; i < box.end; ++i) {
        const std::uint32_t c = centre(keys[i]), n = hist[keys[i]];
        sums.count += n;
        sums.r += std::uint64_t(n) * (c >> 16);
        sums.g += std::uint64_t(n) * (c >> 8 & 0xff);
        sums.b += std::uint64_t(n) * (c & 0xff);
    }
    return mean_colour(sums);
}

// The palette of the occupied bins `keys` and, in lut, each bin's entry: one entry a bin
// when there are at most 256, else the median cut's box means, each bin going to the
// entry nearest its centre.
void palette_of(std::vector<std::uint32_t>& keys, const Histogram& hist, FramePalette& out) {
    out.palette.clear();
    out.lut.assign(bins, 0);
    if (keys.size() <= 256) {
        for (std::size_t i = 0; i < keys.size(); ++i) {
            out.lut[keys[i]] = std::uint8_t(i);
            out.palette.push_back(centre(keys[i]));
        }
        return;
    }
    for (const Box& box : median_cut(keys, hist)) out.palette.push_back(box_mean(box, keys, hist));
    const NearestEntry nearest(out.palette);
    for (std::uint32_t key : keys) out.lut[key] = nearest(centre(key));
}

}  // namespace

void make_palette(const std::vector<std::uint32_t>& rgb, int width, PixelRect rect,
                  FramePalette& out) {
    const Histogram hist = histogram(rgb, width, rect);
    std::vector<std::uint32_t> keys;
    for (std::uint32_t key = 0; key < bins; ++key)
        if (hist[key] > 0) keys.push_back(key);
    palette_of(keys, hist, out);
}

// Every entry the exact mean of the pixels given to it, in one pass with the indices.
void index_pixels(const FramePalette& palette, const std::vector<std::uint32_t>& rgb, int width,
                  PixelRect rect, IndexedImage& out) {
    out.palette = palette.palette;
    out.indices.resize(std::size_t(rect.width) * rect.height);
    std::vector<Sums> used(out.palette.size());
    std::size_t i = 0;
    for (int y = rect.y; y < rect.y + rect.height; ++y) {
        const std::uint32_t* row = rgb.data() + std::size_t(y) * width + rect.x;
        // A run of one colour at a time: plots are mostly flat.
        for (int x = 0, n; x < rect.width; x += n, i += std::size_t(n)) {
            const std::uint32_t c = row[x];
            n = 1;
            while (x + n < rect.width && row[x + n] == c) ++n;
            const std::uint8_t index = palette.lut[bin_of(c)];
            std::fill_n(out.indices.begin() + std::ptrdiff_t(i), n, index);
            Sums& u = used[index];
            u.count += std::uint64_t(n);
            u.r += std::uint64_t(n) * (c >> 16);
            u.g += std::uint64_t(n) * (c >> 8 & 0xff);
            u.b += std::uint64_t(n) * (c & 0xff);
        }
    }
    for (std::size_t c = 0; c < out.palette.size(); ++c)
        if (used[c].count > 0) out.palette[c] = mean_colour(used[c]);
}

void crop(const IndexedImage& image, int width, PixelRect rect, IndexedImage& out) {
    out.palette = image.palette;
    out.indices.resize(std::size_t(rect.width) * rect.height);
    for (int y = 0; y < rect.height; ++y)
        std::copy_n(image.indices.begin() + std::ptrdiff_t(rect.y + y) * width + rect.x, rect.width,
                    out.indices.begin() + std::ptrdiff_t(y) * rect.width);
}

}  // namespace quartic::video::detail
