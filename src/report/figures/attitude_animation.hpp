// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The animations of an attitude experiment (issue 8, item 5): `animation_frames` frames
// over `animation_periods` periods of each body, t_k = k span / (frames - 1). Each frame
// is a plot::Figure of `animation_width` x `animation_height` pixels: per body, the 3D
// view on the left (attitude_view.hpp: the body at R(t_k), its axes, L fixed, the trail
// of one axis tip from 0 to t_k) and ω1, ω2, ω3(t) traced from 0 up to t_k on the right,
// over the whole span's axis so that the curve grows from frame to frame. Frames are made
// one at a time (frame(k) renders the figure(k) model with plot::render_raster), so an
// encoder can stream them without holding the clip in memory.
//
//   const AttitudeAnimation clip(e, spec, style);
//   for (int k = 0; k < clip.frame_count(); ++k) encoder.add(clip.frame(k));
//
// The files NAME.gif and NAME.mp4 are encoded by animation_outputs below.
#include <memory>
#include <string>
#include <vector>

#include "plot/figure.hpp"
#include "plot/raster.hpp"
#include "report/experiment.hpp"
#include "report/kinds/attitude.hpp"
#include "report/pipeline.hpp"

namespace quartic::report::detail {

struct AttitudeSolution;

// Whether this build writes NAME.gif and NAME.mp4 (the GIF and MP4 encoders are linked);
// the JSON's animation.written says so.
bool animation_encoders_available();

class AttitudeAnimation {
public:
    AttitudeAnimation(const Experiment& e, const AttitudeSpec& spec, const plot::Style& style);
    ~AttitudeAnimation();
    AttitudeAnimation(const AttitudeAnimation&) = delete;
    AttitudeAnimation& operator=(const AttitudeAnimation&) = delete;

    int frame_count() const { return spec_->animation_frames; }
    int fps() const { return spec_->animation_fps; }
    int width() const { return spec_->animation_width; }    // pixels
    int height() const { return spec_->animation_height; }  // pixels
    // The time of frame k for body b.
    double time(int body, int k) const;

    // The model of frame k (tests inspect it), and its pixels: exactly width() x height().
    plot::Figure figure(int k) const;
    plot::Raster frame(int k) const;

private:
    struct Body;
    const Experiment* e_;
    const AttitudeSpec* spec_;
    plot::Style style_;
    std::vector<std::unique_ptr<Body>> bodies_;
};

}  // namespace quartic::report::detail

namespace quartic::report {

// NAME.gif and NAME.mp4 of an attitude experiment that asks for them (`animation`), in
// the order asked; empty for every other experiment. Each frame is rendered once and fed
// to each writer (video::AnimationWriter: video::GifEncoder, video::Mp4Encoder with H.264
// yuv420p, its libav* module loaded on first use), so the clip is never held whole; frame_done is called after each.
// Frames are drawn on `workers` threads (0: one per core, at most 4), the bytes the same
// for any count. The pipeline appends them to the outputs of render_outputs. Throws what
// the encoders throw.
std::vector<OutputFile> animation_outputs(const Rendered& r, const FrameDone& frame_done = {},
                                          int workers = 0);

// The names animation_outputs will give e: NAME.gif, NAME.mp4 as asked; none for a kind
// that does not animate.
std::vector<std::string> animation_names(const Experiment& e);

// Replaces the animation formats of an attitude experiment (--format); other kinds are
// left as they are. Throws std::invalid_argument for mp4 with an odd side.
void set_animation(Experiment& e, const std::vector<AnimationFormat>& formats);

}  // namespace quartic::report
