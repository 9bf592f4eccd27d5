# SPDX-License-Identifier: BSD-3-Clause
"""The attitude-flip animation as a matplotlib user would make it (a peer for the
benchmarks, not a test): the T-handle of figures/attitude-flip.yaml as two flat boxes drawn
by mplot3d's Poly3DCollection beside an omega(t) panel, 120 frames at 960 x 540, saved by
FuncAnimation through Pillow (GIF) and ffmpeg (MP4). The motion is what such a script
integrates: Euler's equations and the attitude quaternion by scipy's solve_ivp over one
period of omega, the span of the program's clip.

    /usr/bin/python3 bench/peers/mplot3d_flip.py OUTPUT_DIR

bench/peers/README.md says how it is timed against `quartic-report run`."""
import os
import sys

os.environ.setdefault("MPLBACKEND", "Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.animation import FFMpegWriter, FuncAnimation, PillowWriter  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402
from scipy.spatial.transform import Rotation  # noqa: E402

FRAMES, FPS = 120, 30
HANDLE = dict(mass=0.1, radius=0.01, length=0.1)  # along x
SHAFT = dict(mass=0.1, radius=0.01, length=0.06)  # along z, standing on the handle's middle
OMEGA0 = np.array([5.0, 0.01, 0.01])
PERIOD = 15.55  # s: one period of omega, the clip's length (T in attitude-flip.json)


def moments():
    """Principal moments about the centre of mass: two solid cylinders."""
    h, s = HANDLE, SHAFT
    z_shaft = h["radius"] + s["length"] / 2  # the shaft's centre above the handle's axis
    z_cm = s["mass"] * z_shaft / (h["mass"] + s["mass"])
    i_h_axis = h["mass"] * h["radius"] ** 2 / 2
    i_h_across = h["mass"] * (3 * h["radius"] ** 2 + h["length"] ** 2) / 12
    i_s_axis = s["mass"] * s["radius"] ** 2 / 2
    i_s_across = s["mass"] * (3 * s["radius"] ** 2 + s["length"] ** 2) / 12
    d_h, d_s = z_cm, z_shaft - z_cm
    ix = i_h_axis + h["mass"] * d_h**2 + i_s_across + s["mass"] * d_s**2
    iy = i_h_across + h["mass"] * d_h**2 + i_s_across + s["mass"] * d_s**2
    iz = i_h_across + i_s_axis
    return np.array([ix, iy, iz]), z_cm


def motion(inertia, t_end):
    def rhs(_, y):
        w, q = y[:3], y[3:]
        dw = np.cross(inertia * w, w) / inertia
        x, y_, z, s = q  # scalar-last
        wx, wy, wz = w
        dq = 0.5 * np.array([s * wx + y_ * wz - z * wy, s * wy + z * wx - x * wz,
                             s * wz + x * wy - y_ * wx, -x * wx - y_ * wy - z * wz])
        return np.concatenate([dw, dq])

    t = np.linspace(0, t_end, FRAMES)
    sol = solve_ivp(rhs, (0, t_end), np.concatenate([OMEGA0, [0, 0, 0, 1]]), t_eval=t,
                    rtol=1e-10, atol=1e-12)
    return t, sol.y[:3].T, sol.y[3:].T


def box(centre, half):
    c, (a, b, d) = np.asarray(centre), half
    corners = np.array([[x, y, z] for x in (-a, a) for y in (-b, b) for z in (-d, d)]) + c
    faces = [[0, 1, 3, 2], [4, 5, 7, 6], [0, 1, 5, 4], [2, 3, 7, 6], [0, 2, 6, 4], [1, 3, 7, 5]]
    return corners, faces


def main(out):
    os.makedirs(out, exist_ok=True)
    inertia, z_cm = moments()
    t, w, q = motion(inertia, PERIOD)
    h, s = HANDLE, SHAFT
    solids = [box([0, 0, -z_cm], (h["length"] / 2, h["radius"], h["radius"])),
              box([0, 0, h["radius"] + s["length"] / 2 - z_cm],
                  (s["radius"], s["radius"], s["length"] / 2))]

    fig = plt.figure(figsize=(9.6, 5.4), dpi=100)
    ax3 = fig.add_subplot(1, 2, 1, projection="3d")
    ax2 = fig.add_subplot(1, 2, 2)
    for i, name in enumerate("xyz"):
        ax2.plot(t, w[:, i], label=f"ω_{name}")
    cursor = ax2.axvline(0, color="k")
    ax2.set_xlabel("t (s)")
    ax2.set_ylabel("ω (rad/s)")
    ax2.legend(loc="upper right")
    collections = [Poly3DCollection([], facecolor=c, edgecolor="k") for c in ("tab:green", "tab:orange")]
    for c in collections:
        ax3.add_collection3d(c)
    for set_lim in (ax3.set_xlim, ax3.set_ylim, ax3.set_zlim):
        set_lim(-0.06, 0.06)

    def draw(k):
        r = Rotation.from_quat(q[k]).as_matrix()
        for c, (corners, faces) in zip(collections, solids):
            turned = corners @ r.T
            c.set_verts([turned[f] for f in faces])
        cursor.set_xdata([t[k], t[k]])
        ax3.set_title(f"t = {t[k]:.2f} s")
        return collections + [cursor]

    animation = FuncAnimation(fig, draw, frames=FRAMES)
    animation.save(os.path.join(out, "attitude-flip.gif"), writer=PillowWriter(fps=FPS))
    animation.save(os.path.join(out, "attitude-flip.mp4"), writer=FFMpegWriter(fps=FPS))
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
