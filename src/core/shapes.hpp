// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Bodies from shapes: the principal moments of inertia about the centre of mass of a
// solid box, a T-handle (Dzhanibekov's wing nut) and a spacecraft bus with two solar
// panels, with the placement of each uniform solid in the body frame, so that another
// layer can draw the body at the proportions its moments come from.
//
//   const ShapeBody b = t_handle({0.1, 0.01, 0.1}, {0.1, 0.01, 0.06});
//   // b.inertia = (1.175e-4, 1.983e-4, 9.08e-5): the handle (x) is the intermediate axis
//   TorqueFreeBody body(b.inertia, {5, 0.01, 0.01});   // the wing nut's flip
//   for (const Solid& s : b.solids) draw(s.kind, s.centre, s.size);
//
// Moments of the uniform solids about their centres (Landau & Lifshitz, Mechanics §32,
// problem 2): box a×b×c, m(b² + c²)/12 about the edge a, and cyclically; cylinder of
// radius r and length ℓ, m r²/2 about its axis and m(3r² + ℓ²)/12 about a diameter
// through its centre. An assembly adds m d² - m d_k² per solid (parallel axes, L&L
// §32) about its centre of mass. Every solid sits on a body axis through the centre
// of mass, so the body axes are principal (products of inertia vanish by symmetry).
//
// Equal moments (a square box, a symmetric assembly) give a symmetric top; symmetric_top()
// reports it. TorqueFreeBody solves it as such; nothing here treats it specially.
#include <string>
#include <string_view>
#include <vector>

#include <quartic/core/rigid_body.hpp>
#include <quartic/export.hpp>

namespace quartic::core {

enum class SolidKind { box, cylinder };
QUARTIC_API std::string_view to_string(SolidKind k);  // "box", "cylinder"

// A uniform solid placed in the body frame (axes x, y, z = 0, 1, 2; origin at the body's
// centre of mass), aligned with the body axes.
struct Solid {
    std::string name;  // "box", "handle", "shaft", "bus", "panel -y", ...
    SolidKind kind = SolidKind::box;
    double mass = 0;
    Vec3 centre{};                  // the solid's own centre of mass
    Vec3 size{};                    // extent along x, y, z (a cylinder: 2r, 2r and ℓ)
    int axis = -1;                  // cylinder: the body axis along its length; box: -1
    double radius = 0, length = 0;  // cylinder
};

struct QUARTIC_API ShapeBody {
    Vec3 inertia{};              // principal moments about the centre of mass, along x, y, z
    double mass = 0;             // total
    std::vector<Solid> solids;   // placements, origin at the centre of mass
    bool symmetric_top() const;  // two or three moments equal (exactly)
};

// The moments of one solid about its own centre, along x, y, z.
QUARTIC_API Vec3 solid_moments(const Solid& s);

// A solid box of mass m with edges a, b, c along x, y, z, centred at the origin. Throws
// DomainError naming the parameter unless each is positive and finite.
QUARTIC_API ShapeBody box_body(double mass, double a, double b, double c);

struct CylinderSpec {
    double mass = 0, radius = 0, length = 0;
};

// Dzhanibekov's T-handle: the handle along x, the shaft along +z, its end face on the
// handle's side at the handle's middle (touching the handle along the line y = 0; the two
// do not overlap), each a uniform cylinder of its own mass. Origin at the combined centre
// of mass, on the z axis. Throws DomainError naming the parameter for a mass or dimension
// that is not positive and finite, or a shaft wider than the handle is long.
QUARTIC_API ShapeBody t_handle(const CylinderSpec& handle, const CylinderSpec& shaft);

struct BoxSpec {
    double mass = 0;
    Vec3 size{};  // edges along x, y, z
};

// Each of the two panels: a thin rectangular plate (a box) of mass `mass`, `length` along
// the offset axis, `width` along the next axis but one ((axis + 2) mod 3), `thickness`
// along the remaining one ((axis + 1) mod 3): for axis = 1 (y) the panels span y, are
// wide along x and thin along z. Their centres sit at ±offset along `axis`; offset must
// keep them clear of the bus, offset >= (bus edge along axis + length)/2.
struct PanelSpec {
    double mass = 0, width = 0, length = 0, thickness = 0, offset = 0;
    int axis = 1;
};

// A spacecraft: a box bus centred at the origin (also the centre of mass, by symmetry)
// and two panels at ±offset along one axis. Throws DomainError naming the parameter for a
// mass or dimension that is not positive and finite, an axis other than 0, 1, 2, or an
// offset that puts the panels inside the bus.
QUARTIC_API ShapeBody spacecraft_body(const BoxSpec& bus, const PanelSpec& panels);

}  // namespace quartic::core
