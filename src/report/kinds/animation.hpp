// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The first optional capability of a kind: an animation (kind.hpp; docs/design.md §1,
// "Optional capabilities"). A kind that animates declares, beside its required functions,
//
//     std::optional<AnimationPlan> animation(const KindSpec&);  // nullopt: none asked for
//     void set_animation(KindSpec&, const std::vector<AnimationFormat>&);  // --format
//     plot::Figure animation_frame(const Experiment&, const KindSpec&, const KindResult&,
//                                  const plot::Style&, int k);
//
// and Animates<KindSpec> finds the first two (figures/builders.cpp checks the third
// against the kind's result). A kind without them says nothing.
#include <algorithm>
#include <concepts>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

namespace quartic::report {

enum class AnimationFormat { gif, mp4 };
inline std::string_view to_string(AnimationFormat f) {  // "gif", "mp4": the files' extensions
    return f == AnimationFormat::gif ? "gif" : "mp4";
}

// What an experiment's animation asks for: frames k = 0 .. frames - 1 of width x height
// pixels at fps, written in each format (NAME.gif, NAME.mp4) in the order given.
struct AnimationPlan {
    int width = 0, height = 0;  // pixels
    int frames = 0, fps = 0;
    std::vector<AnimationFormat> formats;
    bool writes(AnimationFormat f) const {
        return std::find(formats.begin(), formats.end(), f) != formats.end();
    }
};

// What any plan needs of the writers: H.264 in yuv420p halves the chroma planes, so an
// MP4's sides must be even. The sides of a plan with MP4 that are odd; none without MP4.
// The registry refuses such a plan from --format (registry.cpp), a kind's reader at the
// YAML key of the side.
struct OddSides {
    bool width = false, height = false;
    bool any() const { return width || height; }
};
inline OddSides odd_mp4_sides(const AnimationPlan& plan) {
    if (!plan.writes(AnimationFormat::mp4)) return {};
    return {plan.width % 2 != 0, plan.height % 2 != 0};
}

template <class Spec>
concept Animates = requires(Spec& spec, const std::vector<AnimationFormat>& formats) {
    { animation(std::as_const(spec)) } -> std::same_as<std::optional<AnimationPlan>>;
    set_animation(spec, formats);
};

}  // namespace quartic::report
