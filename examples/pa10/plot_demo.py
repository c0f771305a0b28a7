#!/usr/bin/python3
"""Plots of a softmotion PA10 demo run, in the manner of the paper's figures
(Broquere et al., "Soft Motion Trajectory Planner for Service Manipulator
Robot", IROS 2008).

usage: /usr/bin/python3 plot_demo.py OUT_DIR [--dpi N]

Reads OUT_DIR/trajectory.csv and OUT_DIR/summary.json, as written by every PA10
demo (examples/pa10/demo_output.hpp lists the columns), and writes into OUT_DIR,
with <example> the "example" field of summary.json:

  <example>_motion.png    jerk, acceleration, velocity and position of each
                          planned axis against time, with the limits (Fig. 2);
                          a commanded velocity (cmd_v_*) and a target position
                          (target_p_*) are drawn as thin steps
  <example>_av_frame.png  each axis's motion in the acceleration-velocity frame,
                          inside its limit box (Fig. 1)
  <example>_path3d.png    planned and simulated 3-D tool path with the markers
                          (via points, targets); when the planned orientation
                          ends more than 0.5 rad from where it started, the
                          tool's z and x axes at a few instants
  <example>_tracking.png  planned-minus-simulated tool position and orientation
                          error against time, with the targets
  <example>_joints.png    joint velocities against their limits, and the
                          controller's scale

The figures are sized to stay under 150 kB each (docs/images takes them as
they are). Needs Debian's python3-matplotlib (and its numpy).
Exit status: 0 written, 2 bad arguments or input, 3 matplotlib missing.
"""

import json
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as exc:  # the C++ demos read exit status 3 as "no plots available"
    sys.stderr.write("plot_demo.py: %s (Debian: apt install python3-matplotlib)\n" % exc)
    sys.exit(3)

COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"]
# Line styles cycle too, so that curves lying on each other (x and y of the
# three-point path, J1 and J6 when J6 undoes J1's turn) both stay visible.
STYLES = ["-", (0, (5, 2)), (0, (3, 1, 1, 1)), "-", (0, (5, 2)), (0, (3, 1, 1, 1))]
ROWS = [("j", "jerk", "/s$^3$"), ("a", "acceleration", "/s$^2$"), ("v", "velocity", "/s"), ("p", "position", "")]


def save(fig, path, dpi):
    """Writes the figure as a 256-colour PNG when Pillow is there (a
    dependency of Debian's matplotlib): a third of the size of the RGBA file,
    with no visible difference for line plots."""
    try:
        import io

        from PIL import Image
    except ImportError:
        fig.savefig(path, dpi=dpi)
        return
    buf = io.BytesIO()
    fig.savefig(buf, dpi=dpi, format="png")
    buf.seek(0)
    with Image.open(buf) as im:
        im.convert("RGB").quantize(colors=256, method=Image.Quantize.MEDIANCUT).save(path, optimize=True)


def load(out_dir):
    with open(os.path.join(out_dir, "summary.json"), encoding="utf-8") as f:
        summary = json.load(f)
    data = np.genfromtxt(os.path.join(out_dir, summary.get("csv", "trajectory.csv")), delimiter=",", names=True)
    if data.size < 2:
        raise ValueError("trajectory.csv has fewer than two rows")
    return summary, data


def unit_groups(axes):
    groups = []
    for i, a in enumerate(axes):
        for g in groups:
            if g[0] == a["unit"]:
                g[1].append(i)
                break
        else:
            groups.append((a["unit"], [i]))
    return groups


def end_line(ax, summary):
    ax.axvline(summary["duration_s"], color="0.6", lw=0.8, ls=":")


def plot_motion(summary, d, path, dpi):
    axes = summary["axes"]
    groups = unit_groups(axes)
    names = d.dtype.names
    width = 5.6 if len(groups) == 1 else 4.1 * len(groups) + 0.8
    fig, grid = plt.subplots(4, len(groups), figsize=(width, 7.2), sharex=True, squeeze=False)
    t = d["t"]
    for col, (unit, members) in enumerate(groups):
        for row, (key, label, suffix) in enumerate(ROWS):
            ax = grid[row][col]
            for i in members:
                a = axes[i]
                c = COLORS[i % len(COLORS)]
                ax.plot(t, d["%s_%s" % (key, a["name"])], color=c, ls=STYLES[i % len(STYLES)], lw=1.2,
                        label=a["name"])
                limit = {"j": a["max_jerk"], "a": a["max_acceleration"], "v": a["max_velocity"]}.get(key)
                if limit is not None:
                    for sign in (1, -1):
                        ax.axhline(sign * limit, color="0.5", lw=0.7, ls="--")
                overlay = {"v": "cmd_v_", "p": "target_p_"}.get(key)
                if overlay and overlay + a["name"] in names:
                    ax.step(t, d[overlay + a["name"]], where="post", color=c, lw=0.7, ls=":", alpha=0.9)
            end_line(ax, summary)
            ax.set_ylabel("%s [%s%s]" % (label, unit, suffix), fontsize=8)
            ax.tick_params(labelsize=7)
            ax.grid(alpha=0.25)
            if row == 0:
                ax.legend(fontsize=7, ncol=len(members), loc="upper right")
        grid[3][col].set_xlabel("t [s]", fontsize=8)
    notes = []
    if any(n.startswith("cmd_v_") for n in names):
        notes.append("dotted steps: commanded velocity")
    if any(n.startswith("target_p_") for n in names):
        notes.append("dotted steps: target position")
    notes.append("dashed: limits")
    fig.suptitle("%s\nplanned axes against time (%s)" % (summary["title"], "; ".join(notes)), fontsize=9)
    fig.tight_layout()
    save(fig, path, dpi)
    plt.close(fig)


def plot_av_frame(summary, d, path, dpi):
    axes = summary["axes"]
    n = len(axes)
    ncols = min(3, n)
    nrows = (n + ncols - 1) // ncols
    fig, grid = plt.subplots(nrows, ncols, figsize=(3.3 * ncols + 0.6, 3.0 * nrows + 0.6), squeeze=False)
    t = d["t"]
    scatter = None
    for i, a in enumerate(axes):
        ax = grid[i // ncols][i % ncols]
        acc = d["a_" + a["name"]]
        vel = d["v_" + a["name"]]
        am, vm = a["max_acceleration"], a["max_velocity"]
        ax.plot([-am, am, am, -am, -am], [-vm, -vm, vm, vm, -vm], color="0.5", lw=0.7, ls="--")
        ax.plot(acc, vel, color=COLORS[i % len(COLORS)], lw=0.8)
        scatter = ax.scatter(acc, vel, c=t, s=3, cmap="viridis", zorder=3)
        ax.plot(acc[0], vel[0], "ko", ms=4)
        ax.plot(acc[-1], vel[-1], "ks", ms=4, mfc="none")
        ax.axhline(0, color="0.8", lw=0.5)
        ax.axvline(0, color="0.8", lw=0.5)
        ax.set_xlim(-1.15 * am, 1.15 * am)
        ax.set_ylim(-1.15 * vm, 1.15 * vm)
        ax.set_title(a["name"], fontsize=9)
        ax.set_xlabel("acceleration [%s/s$^2$]" % a["unit"], fontsize=8)
        ax.set_ylabel("velocity [%s/s]" % a["unit"], fontsize=8)
        ax.tick_params(labelsize=7)
    for j in range(n, nrows * ncols):
        grid[j // ncols][j % ncols].axis("off")
    fig.suptitle("%s\nacceleration-velocity frame (dashed: limits; dot: start, square: end; colour: time)"
                 % summary["title"], fontsize=9)
    fig.tight_layout()
    if scatter is not None:
        bar = fig.colorbar(scatter, ax=grid.ravel().tolist(), shrink=0.8, pad=0.02)
        bar.set_label("t [s]", fontsize=8)
        bar.ax.tick_params(labelsize=7)
    save(fig, path, dpi)
    plt.close(fig)


def tool_frames(ax, summary, d, xyz):
    """When the planned orientation at the end is more than TURN_SHOWN rad from
    the one at the start (the pose move), draws the planned tool z axis (flange normal) and x
    axis at a few instants of the motion; returns the arrow tips (3 x n) so the
    plot's box takes them in. Otherwise draws nothing."""
    w, x, y, z = (d["ref_q" + c] for c in "wxyz")
    turn = 2.0 * np.arccos(min(1.0, abs(w[0] * w[-1] + x[0] * x[-1] + y[0] * y[-1] + z[0] * z[-1])))
    if turn <= TURN_SHOWN:
        return np.zeros((3, 0))
    t = d["t"]
    rows = [int(np.argmin(np.abs(t - s))) for s in np.linspace(0.0, summary["duration_s"], 9)]
    w, x, y, z = w[rows], x[rows], y[rows], z[rows]
    # Columns 3 and 1 of the rotation matrix of (w, x, y, z).
    z_axis = np.stack([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)])
    x_axis = np.stack([1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)])
    base = np.stack([d["ref_x"][rows], d["ref_y"][rows], d["ref_z"][rows]])
    length = 0.3 * max(float((xyz.max(axis=1) - xyz.min(axis=1)).max()), 0.05)
    tips = []
    for axis, color, label, scale in ((z_axis, "k", "tool z (flange normal)", 1.0),
                                      (x_axis, COLORS[4], "tool x", 0.6)):
        ax.quiver(base[0], base[1], base[2], axis[0], axis[1], axis[2], length=scale * length, color=color,
                  lw=1.0, arrow_length_ratio=0.2, label="%s, %d instants" % (label, len(rows)))
        tips.append(base + scale * length * axis)
    return np.hstack(tips)


# Smallest turn of the planned orientation, start to end [rad], for which the
# 3-D plot draws the tool axes (the joystick session ends where it started and
# turns by 0.23 rad at most, the pose move by 3).
TURN_SHOWN = 0.5


def plot_path3d(summary, d, path, dpi):
    fig = plt.figure(figsize=(6.4, 5.6))
    ax = fig.add_subplot(projection="3d")
    ax.plot(d["ref_x"], d["ref_y"], d["ref_z"], color=COLORS[0], lw=1.6, label="planned")
    ax.plot(d["sim_x"], d["sim_y"], d["sim_z"], color=COLORS[1], lw=0.9, ls="--", label="simulated")
    markers = summary.get("markers", [])
    if markers:
        pts = np.array([m["position"] for m in markers])
        if summary.get("markers_form_path"):
            ax.plot(pts[:, 0], pts[:, 1], pts[:, 2], color="0.55", lw=0.8, ls=":", label="via-point polygon")
        ax.scatter(pts[:, 0], pts[:, 1], pts[:, 2], color="k", s=18, depthshade=False)
        for m in markers:
            x, y, z = m["position"]
            ax.text(x, y, z, "  " + m["label"], fontsize=8)
    xyz = np.vstack([np.concatenate([d["ref_x"], d["sim_x"]]), np.concatenate([d["ref_y"], d["sim_y"]]),
                     np.concatenate([d["ref_z"], d["sim_z"]])])
    xyz = np.hstack([xyz, tool_frames(ax, summary, d, xyz)])
    lo, hi = xyz.min(axis=1), xyz.max(axis=1)
    span = max(float((hi - lo).max()), 1e-3)
    mid = 0.5 * (lo + hi)
    ax.set_xlim(mid[0] - span / 2, mid[0] + span / 2)
    ax.set_ylim(mid[1] - span / 2, mid[1] + span / 2)
    ax.set_zlim(mid[2] - span / 2, mid[2] + span / 2)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x [m]", fontsize=8)
    ax.set_ylabel("y [m]", fontsize=8)
    ax.set_zlabel("z [m]", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.legend(fontsize=8, loc="upper left")
    extra = ""
    scen = summary.get("scenario", {})
    if "corner_deviation_m" in scen:
        extra = "; path passes %.1f mm from P1" % (1e3 * scen["corner_deviation_m"])
    ax.set_title("%s\ntool path, world frame (max tracking error %.3f mm%s)"
                 % (summary["title"], 1e3 * summary["max_position_error_m"], extra), fontsize=9)
    fig.tight_layout()
    save(fig, path, dpi)
    plt.close(fig)


def plot_tracking(summary, d, path, dpi):
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7.2, 5.0), sharex=True)
    t = d["t"]
    targets = summary["targets"]
    floor = 1e-6
    a1.semilogy(t, np.maximum(1e3 * d["err_position"], floor), color=COLORS[0], lw=1.0, label="|p planned - p simulated|")
    a1.axhline(1e3 * targets["max_position_error_m"], color=COLORS[1], ls="--", lw=0.9, label="target")
    a1.set_ylabel("position error [mm]", fontsize=8)
    a2.semilogy(t, np.maximum(1e3 * d["err_orientation"], floor), color=COLORS[2], lw=1.0, label="angle of q planned q simulated$^{-1}$")
    a2.axhline(1e3 * targets["max_orientation_error_rad"], color=COLORS[1], ls="--", lw=0.9, label="target")
    a2.set_ylabel("orientation error [mrad]", fontsize=8)
    a2.set_xlabel("t [s]", fontsize=8)
    for ax, top in ((a1, 1e3 * targets["max_position_error_m"]), (a2, 1e3 * targets["max_orientation_error_rad"])):
        ax.set_ylim(1e-4, 3.0 * top)
        ax.grid(alpha=0.25, which="both")
        ax.legend(fontsize=7, loc="lower right")
        ax.tick_params(labelsize=7)
        end_line(ax, summary)
    fig.suptitle("%s\ntracking: max %.3f mm, %.2f mrad (every 10 ms cycle)"
                 % (summary["title"], 1e3 * summary["max_position_error_m"],
                    1e3 * summary["max_orientation_error_rad"]), fontsize=9)
    fig.tight_layout()
    save(fig, path, dpi)
    plt.close(fig)


def plot_joints(summary, d, path, dpi):
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7.2, 5.4), sharex=True, gridspec_kw={"height_ratios": [3, 1.3]})
    t = d["t"]
    limits = summary["joint_velocity_limits"]
    ratio = np.zeros_like(t)
    for i, lim in enumerate(limits):
        qd = d["qd%d" % (i + 1)]
        a1.plot(t, qd, color=COLORS[i % len(COLORS)], ls=STYLES[i % len(STYLES)], lw=1.0, label="J%d" % (i + 1))
        ratio = np.maximum(ratio, np.abs(qd) / lim)
    for lim in sorted(set(limits)):
        for sign in (1, -1):
            a1.axhline(sign * lim, color="0.4", lw=0.8, ls="--")
    a1.set_ylabel("joint velocity [rad/s]", fontsize=8)
    a1.legend(fontsize=7, ncol=6, loc="upper right")
    a2.plot(t, ratio, color="k", lw=1.0, label="max |q$_i$'|/limit$_i$")
    a2.plot(t, d["scale"], color=COLORS[1], lw=0.9, ls="--", label="controller scale")
    a2.set_ylim(0, 1.1)
    a2.set_xlabel("t [s]", fontsize=8)
    a2.legend(fontsize=7, loc="lower right")
    for ax in (a1, a2):
        ax.grid(alpha=0.25)
        ax.tick_params(labelsize=7)
        end_line(ax, summary)
    fig.suptitle("%s\nmeasured joint velocities (dashed: limit %s rad/s), largest ratio %.3f"
                 % (summary["title"], "/".join("%g" % v for v in sorted(set(limits))),
                    summary["max_joint_velocity_ratio"]), fontsize=9)
    fig.tight_layout()
    save(fig, path, dpi)
    plt.close(fig)


def main(argv):
    args = [a for a in argv[1:]]
    dpi = 110
    if "--dpi" in args:
        k = args.index("--dpi")
        try:
            dpi = int(args[k + 1])
        except (IndexError, ValueError):
            sys.stderr.write("plot_demo.py: --dpi needs an integer\n")
            return 2
        del args[k:k + 2]
    if len(args) != 1:
        sys.stderr.write(__doc__.split("\n\n")[1] + "\n")
        return 2
    out_dir = args[0]
    try:
        summary, data = load(out_dir)
    except (OSError, ValueError, KeyError) as exc:
        sys.stderr.write("plot_demo.py: cannot read %s: %s\n" % (out_dir, exc))
        return 2
    name = summary["example"]
    for kind, fn in (("motion", plot_motion), ("av_frame", plot_av_frame), ("path3d", plot_path3d),
                     ("tracking", plot_tracking), ("joints", plot_joints)):
        fn(summary, data, os.path.join(out_dir, "%s_%s.png" % (name, kind)), dpi)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
