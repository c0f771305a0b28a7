#!/usr/bin/python3
"""Plots the figures of docs/algorithm.md from answers of the `softmotion` CLI.

Run by make_figures.sh (which writes the problems and runs the CLI):

    plot_figures.py plot DATA_DIR OUT_DIR
    plot_figures.py replan POSE_ANSWERS T TARGET_POSE_JSON LIMITS_JSON   (prints a problem)

Nothing here solves a trajectory: the script reads the CLI's samples and profiles
(lists of [duration, jerk] phases), integrates those phases only to find the states
at the phase borders, and draws. Needs matplotlib (Debian: /usr/bin/python3).
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

DPI = 100
C_POS, C_ZERO, C_NEG = "#c0392b", "#7f8c8d", "#2471a3"  # jerk +J, 0, -J
AXIS_COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c"]
plt.rcParams.update({"font.size": 8, "axes.titlesize": 9, "axes.labelsize": 8, "legend.fontsize": 7,
                     "lines.linewidth": 1.3, "axes.grid": True, "grid.alpha": 0.3})


# ----------------------------------------------------------------------------- input

def load(path):
    """Answers of one JSON-lines file, keyed by id (ids that are lists become tuples)."""
    out = {}
    with open(path) as f:
        for line in f:
            if not line.strip():
                continue
            a = json.loads(line)
            key = tuple(a["id"]) if isinstance(a["id"], list) else a["id"]
            if isinstance(key, dict):
                key = key.get("name")
            if a.get("result") != "ok":
                raise SystemExit("CLI answer %r failed: %s" % (key, a.get("message")))
            out[key] = a
    return out


def samples(a, axis=None):
    s = a["samples"]
    t = np.array(s["t"])
    arrs = {k: np.array(s[k]) for k in ("p", "v", "a", "j")}
    if axis is not None:
        arrs = {k: v[:, axis] for k, v in arrs.items()}
    return t, arrs


def borders(profile):
    """Times and states (p, v, a) at the phase borders of one CLI profile, and the jerks."""
    p, v, acc = profile["p"], profile["v"], profile["a"]
    t = 0.0
    out = [(t, p, v, acc)]
    for dt, j in profile["phases"]:
        p += dt * (v + dt * (acc / 2 + dt * j / 6))
        v += dt * (acc + dt * j / 2)
        acc += dt * j
        t += dt
        out.append((t, p, v, acc))
    return np.array(out), [ph[1] for ph in profile["phases"]]


def jerk_pattern(profile, jmax):
    sym = []
    for dt, j in profile["phases"]:
        if dt <= 1e-12:
            continue
        sym.append("+J" if j > 0.5 * jmax else ("−J" if j < -0.5 * jmax else ("0" if j == 0 else "%.2g" % j)))
    return " ".join(sym)


# ----------------------------------------------------------------------------- drawing helpers

def jerk_colored(ax, x, y, jerk, lw=2.0, jmax=None, **kw):
    """A curve whose colour says the jerk sign of each piece (direction of travel in (v, a))."""
    pts = np.column_stack([x, y])
    seg = np.stack([pts[:-1], pts[1:]], axis=1)
    jm = np.asarray(jerk[:-1])
    tol = 1e-9 if jmax is None else 1e-6 * jmax
    cols = [C_POS if j > tol else (C_NEG if j < -tol else C_ZERO) for j in jm]
    ax.add_collection(LineCollection(seg, colors=cols, linewidths=lw, **kw))


def arrows_along(ax, x, y, count=6, color="k"):
    n = len(x)
    for k in np.linspace(0.06 * n, 0.94 * n, count).astype(int):
        k2 = min(k + 2, n - 1)
        if abs(x[k2] - x[k]) + abs(y[k2] - y[k]) < 1e-12:
            continue
        ax.annotate("", xy=(x[k2], y[k2]), xytext=(x[k], y[k]),
                    arrowprops=dict(arrowstyle="-|>", color=color, lw=0.8, mutation_scale=9))


def limit_box(ax, vmin, vmax, amin, amax):
    ax.add_patch(Rectangle((vmin, amin), vmax - vmin, amax - amin, fill=False, ec="k", lw=1.0, ls="-"))
    ax.axhline(0, color="k", lw=0.5)
    ax.axvline(0, color="k", lw=0.5)


def jerk_legend(ax, loc="upper left"):
    from matplotlib.lines import Line2D
    h = [Line2D([], [], color=C_POS, lw=2), Line2D([], [], color=C_ZERO, lw=2), Line2D([], [], color=C_NEG, lw=2)]
    ax.legend(h, ["jerk +J", "jerk 0", "jerk −J"], loc=loc)


def save(fig, out_dir, name, dpi=DPI):
    path = os.path.join(out_dir, name)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    print("wrote %s (%.0f kB)" % (path, os.path.getsize(path) / 1024))


# ----------------------------------------------------------------------------- figures

def fig_av_frame(d, out):
    ans = load(os.path.join(d, "p2p.answers.jsonl"))
    V, A, J = 0.15, 0.3, 0.9
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    limit_box(ax, -V, V, -A, A)
    aa = np.linspace(-A, A, 200)
    for c, s, lab in ((V, -1, "v = V − a²/2J  (−J through D)"), (-V, 1, "v = −V + a²/2J  (+J through I)"),
                      (0, 1, None), (0, -1, None)):
        ax.plot(c + s * aa ** 2 / (2 * J), aa, ls=":", color="0.55", lw=0.9, label=lab)
    letters = {"type1-long": ["A", "B", "C", "D", "D", "E", "F", "A"],
               "type2-long": ["A", "G", "H", "I", "I", "J", "K", "A"]}
    for key in ("type1-long", "type2-long"):
        a = ans[key]
        t, s = samples(a, 0)
        jerk_colored(ax, s["v"], s["a"], s["j"], jmax=J)
        arrows_along(ax, s["v"], s["a"], count=8)
        b, _ = borders(a["profiles"][0])
        seen = set()
        for (tt, p, v, acc), L in zip(b, letters[key]):
            if L == "A" or L in seen:
                continue
            seen.add(L)
            ax.plot(v, acc, "ko", ms=3)
            ax.annotate(L, (v, acc), textcoords="offset points", xytext=(5 if v >= 0 else -10, 4 if acc >= 0 else -10))
    ax.plot(0, 0, "ko", ms=4)
    ax.annotate("A (rest)", (0, 0), textcoords="offset points", xytext=(4, -10))
    ax.set_xlim(-0.19, 0.19)
    ax.set_ylim(-0.36, 0.36)
    ax.set_xlabel("velocity v (m/s)")
    ax.set_ylabel("acceleration a (m/s²)")
    ax.set_title("Acceleration–velocity frame: rest-to-rest ±0.6 m, J=0.9, A=0.3, V=0.15 (paper Fig. 1)")
    ax.text(0.0, 0.325, "a = A (hold)", ha="center", fontsize=7)
    ax.text(0.0, -0.345, "a = −A (hold)", ha="center", fontsize=7)
    ax.text(0.153, -0.06, "v = V\n(cruise)", fontsize=7)
    ax.text(-0.186, -0.06, "v = −V\n(cruise)", fontsize=7)
    ax.text(-0.185, 0.2, "above a = 0 the state moves right (dv/dt = a > 0),\nbelow it moves left; "
            "the jerk moves it up (+J)\nor down (−J); j = 0 keeps a (a horizontal\nrun); "
            "only states on a = 0 can be held", fontsize=6.5, va="top",
            bbox=dict(fc="white", ec="0.8", alpha=0.9))
    jerk_legend(ax, loc="lower right")
    fig.tight_layout()
    save(fig, out, "algorithm_av_frame.png")


def fig_seven_phases(d, out):
    a = load(os.path.join(d, "p2p.answers.jsonl"))["paper-p2p"]
    t, s = samples(a, 0)
    b, jerks = borders(a["profiles"][0])
    J, A, V = 0.9, 0.3, 0.15
    fig = plt.figure(figsize=(8.6, 5.4))
    gs = fig.add_gridspec(4, 2, width_ratios=[1.6, 1.0], hspace=0.12, wspace=0.25)
    names = ["Tjpa", "Taca", "Tjna", "Tvc", "Tjnb", "Tacb", "Tjpb"]
    rows = [("j", "jerk (m/s³)", J), ("a", "acc. (m/s²)", A), ("v", "vel. (m/s)", V), ("p", "pos. (m)", None)]
    axes = []
    for r, (k, lab, lim) in enumerate(rows):
        ax = fig.add_subplot(gs[r, 0], sharex=axes[0] if axes else None)
        axes.append(ax)
        if k == "j":
            ax.step(t, s["j"], where="post", color="k")
        else:
            ax.plot(t, s[k], color="k")
        if lim:
            for sgn in (1, -1):
                ax.axhline(sgn * lim, color="0.5", ls="--", lw=0.7)
        for tb in b[1:-1, 0]:
            ax.axvline(tb, color="0.6", lw=0.6, ls=":")
        ax.set_ylabel(lab)
        if r < 3:
            plt.setp(ax.get_xticklabels(), visible=False)
    axes[-1].axhline(0.15, color="0.5", ls="--", lw=0.7)
    for i, nm in enumerate(names):
        axes[0].text(0.5 * (b[i, 0] + b[i + 1, 0]), 1.12, nm, ha="center", fontsize=7)
    axes[0].set_ylim(-1.05, 1.35)
    axes[-1].set_xlabel("time t (s)")
    axes[0].set_title("Point to point 0.15 m, J=0.9 m/s³, A=0.3 m/s², V=0.15 m/s: T = %.4f s" % a["duration"],
                      loc="left")
    axv = fig.add_subplot(gs[:, 1])
    limit_box(axv, -V, V, -A, A)
    jerk_colored(axv, s["v"], s["a"], s["j"], jmax=J)
    arrows_along(axv, s["v"], s["a"], count=7)
    for i, (tt, p, v, acc) in enumerate(b):
        axv.plot(v, acc, "ko", ms=3)
        lab = "T0" if i == 0 else ("Tf" if i == len(b) - 1 else "T%d" % i)
        if i in (0, len(b) - 1):
            if i == 0:
                axv.annotate("T0 = Tf", (v, acc), textcoords="offset points", xytext=(-30, 4))
            continue
        if i == 4:
            continue
        if i == 3:
            lab = "T3 = T4 (cruise)"
        axv.annotate(lab, (v, acc), textcoords="offset points", xytext=(-62 if i == 3 else 4, 4 if acc >= 0 else -10))
    axv.set_xlim(-0.03, 0.18)
    axv.set_ylim(-0.35, 0.35)
    axv.set_xlabel("velocity v (m/s)")
    axv.set_ylabel("acceleration a (m/s²)")
    axv.set_title("the same motion in (v, a)")
    jerk_legend(axv, loc="lower left")
    fig.subplots_adjust(left=0.08, right=0.98, top=0.88, bottom=0.09)
    save(fig, out, "algorithm_seven_phases.png")


def fig_types(d, out):
    ans = load(os.path.join(d, "types.answers.jsonl"))
    sweep = load(os.path.join(d, "types_sweep.answers.jsonl"))
    J, A, V = 0.9, 0.3, 0.15
    crit = ans["critical"]
    _, sc = samples(crit, 0)
    dc = sc["p"][-1] - sc["p"][0]
    fig, axs = plt.subplots(1, 3, figsize=(10.0, 3.5))
    ax = axs[0]
    limit_box(ax, -V, V, -A, A)
    styles = {"type1": ("-", "type 1, D = 0.1 m > d_c"), "critical": ("--", "critical, D = d_c = %.4f m" % dc),
              "type2": ("-.", "type 2, D = 0 < d_c")}
    for key, (ls, lab) in styles.items():
        t, s = samples(ans[key], 0)
        jerk_colored(ax, s["v"], s["a"], s["j"], jmax=J, linestyles=ls)
        arrows_along(ax, s["v"], s["a"], count=5)
        axs[1].plot(t, s["p"], ls=ls, color="k", label=lab)
    ax.plot(0.08, 0, "ks", ms=4)
    ax.annotate("start v0 = 0.08", (0.08, 0), textcoords="offset points", xytext=(-20, 8), fontsize=7)
    ax.set_xlim(-0.17, 0.17)
    ax.set_ylim(-0.34, 0.34)
    ax.set_xlabel("v (m/s)")
    ax.set_ylabel("a (m/s²)")
    ax.set_title("(v, a): type 1 starts +J, type 2 starts −J")
    jerk_legend(ax, loc="lower left")
    axs[1].set_xlabel("t (s)")
    axs[1].set_ylabel("position (m)")
    axs[1].set_title("position: stop at D from v0 = 0.08 m/s")
    axs[1].legend(loc="upper left")
    ds, ts, typ = [], [], []
    for key, a in sweep.items():
        ds.append(float(key))
        ts.append(a["duration"])
        first = next(j for dt, j in a["profiles"][0]["phases"] if dt > 1e-12 and j != 0)
        typ.append(1 if first > 0 else 2)
    ds, ts, typ = np.array(ds), np.array(ts), np.array(typ)
    o = np.argsort(ds)
    ds, ts, typ = ds[o], ts[o], typ[o]
    ax = axs[2]
    ax.plot(ds, ts, color="0.7", lw=0.8)
    ax.plot(ds[typ == 1], ts[typ == 1], ".", color=C_POS, ms=4, label="type 1 (first jerk +J)")
    ax.plot(ds[typ == 2], ts[typ == 2], ".", color=C_NEG, ms=4, label="type 2 (first jerk −J)")
    ax.axvline(dc, color="k", ls="--", lw=0.8)
    ax.text(dc + 0.003, max(ts) * 0.95, "d_c = %.4f m\nT = %.4f s" % (dc, crit["duration"]), fontsize=7, va="top")
    ax.set_xlabel("displacement D (m)")
    ax.set_ylabel("time-optimal duration (s)")
    ax.set_title("T_opt(D) is smallest at the critical length")
    ax.legend(loc="lower right")
    fig.tight_layout()
    save(fig, out, "algorithm_types.png")


def fig_general(d, out):
    ans = load(os.path.join(d, "general.answers.jsonl"))
    V, Vmin, A, J = 1.0, -0.8, 1.5, 3.0
    keys = [("general-state", "general state (examples/problems)"), ("brake", "start outside the limits: brake first"),
            ("udu-none", "no limit reached: +J −J +J (UDU, a quartic)")]
    fig, axs = plt.subplots(2, 3, figsize=(10.5, 5.6), gridspec_kw=dict(height_ratios=[1.25, 1.0]))
    for c, (key, title) in enumerate(keys):
        a = ans[key]
        prof = a["profiles"][0]
        t, s = samples(a, 0)
        b, _ = borders(prof)
        nb = prof["brake_phases"]
        tb = b[nb, 0]
        ax = axs[0, c]
        limit_box(ax, Vmin, V, -A, A)
        aa = np.linspace(0, A, 100)
        ax.plot(V - aa ** 2 / (2 * J), aa, color="0.5", ls=":", lw=0.9)
        ax.plot(Vmin + aa ** 2 / (2 * J), -aa, color="0.5", ls=":", lw=0.9)
        jerk_colored(ax, s["v"], s["a"], s["j"], jmax=J)
        if nb:
            m = t <= tb + 1e-12
            ax.plot(s["v"][m], s["a"][m], color="#8e44ad", lw=4, alpha=0.35, label="brake (%d phases)" % nb)
            ax.legend(loc="lower left")
        arrows_along(ax, s["v"], s["a"], count=7)
        ax.plot(s["v"][0], s["a"][0], "ks", ms=4)
        ax.plot(s["v"][-1], s["a"][-1], "k*", ms=7)
        ax.annotate("start", (s["v"][0], s["a"][0]), textcoords="offset points", xytext=(4, 4), fontsize=7)
        ax.annotate("target", (s["v"][-1], s["a"][-1]), textcoords="offset points", xytext=(4, -10), fontsize=7)
        ax.set_xlim(-1.0, 1.45)
        ax.set_ylim(-1.75, 1.75)
        ax.set_xlabel("v (m/s)")
        if c == 0:
            ax.set_ylabel("a (m/s²)")
        ax.set_title(title)
        ax2 = axs[1, c]
        ax2.step(t, s["j"] / J, where="post", color="0.4", lw=0.9, label="j / J")
        ax2.plot(t, s["a"] / A, color=C_NEG, label="a / A")
        ax2.plot(t, s["v"], color=C_POS, label="v (m/s)")
        if nb:
            ax2.axvspan(0, tb, color="#8e44ad", alpha=0.12)
        for tt in b[1:-1, 0]:
            ax2.axvline(tt, color="0.7", lw=0.5, ls=":")
        ax2.set_xlabel("t (s)")
        ax2.set_title("%s   T = %.4f s" % (jerk_pattern(prof, J), a["duration"]), fontsize=8)
        ax2.set_ylim(-1.15, 1.45)
        if c == 0:
            ax2.legend(loc="lower right", ncol=3)
    jerk_legend(axs[0, 0], loc="upper left")
    fig.suptitle("General case: J = 3 m/s³, A = 1.5 m/s², v ∈ [−0.8, 1] m/s; dotted: the states that "
                 "will cross a velocity limit whatever the jerk (v ± a²/2J)", fontsize=8)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    save(fig, out, "algorithm_general_case.png")


def probe_sets(d):
    """The duration set of each axis, read from answers at minimum_duration = m on a grid."""
    raw = load(os.path.join(d, "dset.answers.jsonl"))
    sets = {}
    for (axis, k), a in raw.items():
        m = round(0.4 + 0.001 * k, 4)
        sets.setdefault(axis, []).append((m, a["duration"], a["independent_min_durations"][0]))
    result = {}
    for axis, rows in sets.items():
        rows.sort()
        tmin = rows[0][2]
        blocked = []  # (last feasible grid point, first feasible duration after the run)
        rows = [r for r in rows if r[0] >= tmin]
        for (m0, t0, _), (m1, t1, _) in zip(rows, rows[1:]):
            if t0 == m0 and t1 > m1:
                blocked.append([m0, t1])
        result[axis] = (tmin, blocked)
    return result


def fig_duration_sets(d, out):
    sets = probe_sets(d)
    ans = load(os.path.join(d, "sync3.answers.jsonl"))
    a, an = ans["sync3"], ans["sync3-none"]
    tstar = a["duration"]
    fig, axs = plt.subplots(2, 1, figsize=(7.6, 5.6), gridspec_kw=dict(height_ratios=[1.0, 1.5]))
    ax = axs[0]
    names = ["X: v 0.15→0.15, D 0.125", "Y: v 0.12→0.14, D 0.10", "Z: rest→rest, D 0.06"]
    tmax = 2.2
    for i in range(3):
        tmin, blocked = sets[i]
        y = 2 - i
        ax.plot([tmin, tmax], [y, y], color=AXIS_COLORS[i], lw=6, solid_capstyle="butt")
        for lo, hi in blocked:
            ax.add_patch(Rectangle((lo, y - 0.22), hi - lo, 0.44, fc="white", ec="#c0392b", hatch="////", lw=0.8))
            ax.text(0.5 * (lo + hi), y + 0.3, "blocked (%.3f, %.4f)" % (lo, hi), ha="center", fontsize=7,
                    color="#c0392b")
        ax.plot(tmin, y, "kv", ms=6)
        ax.text(tmin - 0.02, y - 0.42, "T_opt %.4f" % tmin, fontsize=7, ha="left")
    ax.axvline(tstar, color="k", ls="--", lw=1)
    ax.text(tstar + 0.01, 2.55, "T* = %.4f s" % tstar, fontsize=8)
    ax.set_yticks([2, 1, 0])
    ax.set_yticklabels(names)
    ax.set_ylim(-0.65, 2.8)
    ax.set_xlim(0.4, tmax)
    ax.set_xlabel("duration T (s)")
    ax.set_title("Duration sets (feasible T, probed with minimum_duration every 1 ms) and the common T*",
                 loc="left")
    ax = axs[1]
    t, s = samples(a)
    tn, sn = samples(an)
    for i in range(3):
        ax.plot(t, s["v"][:, i], color=AXIS_COLORS[i], label="axis %s, synchronised" % "XYZ"[i])
        ax.plot(tn, sn["v"][:, i], color=AXIS_COLORS[i], ls=":", lw=1.0, label="axis %s, time-optimal alone" % "XYZ"[i])
    ax.axvline(tstar, color="k", ls="--", lw=1)
    ax.axhline(0.15, color="0.5", ls="--", lw=0.7)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("velocity (m/s)")
    ax.set_title("Velocity of each axis: synchronised at T* (solid) and each alone (dotted)", loc="left")
    ax.legend(ncol=3, loc="lower center", fontsize=6.5)
    ax.set_ylim(-0.07, 0.17)
    fig.tight_layout()
    save(fig, out, "algorithm_duration_sets.png")


def fig_phase_sync(d, out):
    ans = load(os.path.join(d, "phase.answers.jsonl"))
    fig, axs = plt.subplots(1, 2, figsize=(9.0, 3.6))
    ax = axs[0]
    ax.plot([0, 0.3], [0, 0.2], color="0.8", lw=5, label="straight line")
    style = {"none": ("#7f8c8d", ":"), "time": ("#2471a3", "--"), "phase": ("#c0392b", "-")}
    for key, (col, ls) in style.items():
        a = ans[key]
        t, s = samples(a)
        ax.plot(s["p"][:, 0], s["p"][:, 1], color=col, ls=ls, label="%s: T = %.4f s" % (key, a["duration"]))
        k = np.searchsorted(t, 1.0)
        ax.plot(s["p"][k, 0], s["p"][k, 1], "o", color=col, ms=4)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal")
    ax.set_title("(0, 0) → (0.3, 0.2), per-axis limits; dots at t = 1 s")
    ax.legend(loc="upper left")
    ax = axs[1]
    for key, col, lab in (("phase", "#c0392b", "phase, per-axis limits"), ("phase-norm", "#27ae60", "phase, norm limits")):
        a = ans[key]
        t, s = samples(a)
        ax.plot(t, np.linalg.norm(s["v"], axis=1), color=col, label="|v|, %s: T = %.4f s" % (lab, a["duration"]))
        ax.plot(t, np.linalg.norm(s["a"], axis=1), color=col, ls="--", lw=0.9, label="|a|, " + lab)
    ax.axhline(0.15, color="k", ls=":", lw=0.8)
    ax.axhline(0.3, color="k", ls=":", lw=0.8)
    ax.text(0.02, 0.155, "0.15 m/s", fontsize=7)
    ax.text(0.02, 0.305, "0.3 m/s²", fontsize=7)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("|v| (m/s), |a| (m/s²)")
    ax.set_title("tool speed along the line")
    ax.set_ylim(0, 0.42)
    ax.legend(loc="upper right", fontsize=6.5)
    fig.tight_layout()
    save(fig, out, "algorithm_phase_sync.png")


def on_segments(p, pts, eps=1e-7):
    """True for samples lying on one of the straight segments pts[k] -> pts[k+1]."""
    on = np.zeros(len(p), bool)
    for a, b in zip(pts[:-1], pts[1:]):
        u = b - a
        L = np.linalg.norm(u)
        u = u / L
        w = p - a
        s = w @ u
        dist = np.linalg.norm(w - np.outer(s, u), axis=1)
        on |= (dist < eps) & (s > -eps) & (s < L + eps)
    return on


def fig_path(d, out):
    ans = load(os.path.join(d, "path.answers.jsonl"))
    pts2 = np.array([[0, 0], [0.3, 0.0], [0.38, 0.25], [0.1, 0.32], [0.0, 0.12]])
    pts3 = np.array([[0, 0, 0], [0.15, 0.15, 0], [0.3, 0.3, 0.15]])
    fig = plt.figure(figsize=(11.0, 4.0))
    ax = fig.add_subplot(1, 3, 1)
    ax.plot(pts2[:, 0], pts2[:, 1], "k--", lw=0.6)
    ax.plot(pts2[:, 0], pts2[:, 1], "ks", ms=4)
    for i, p in enumerate(pts2):
        ax.annotate("P%d" % i, p, textcoords="offset points", xytext=(4, -10 if i in (0, 1) else 4), fontsize=7)
    a = ans["path2d"]
    t, s = samples(a)
    on = on_segments(s["p"], pts2)
    pp = s["p"]
    col = np.where(on[:-1] & on[1:], "#2471a3", "#c0392b")
    seg = np.stack([pp[:-1], pp[1:]], axis=1)
    ax.add_collection(LineCollection(seg, colors=col, linewidths=2.2))
    _, st = samples(ans["path2d-tol"])
    ax.plot(st["p"][:, 0], st["p"][:, 1], color="#27ae60", lw=0.9, ls="--", zorder=1)
    from matplotlib.lines import Line2D
    ax.legend([Line2D([], [], color="#2471a3", lw=2), Line2D([], [], color="#c0392b", lw=2),
               Line2D([], [], color="#27ae60", lw=0.9, ls="--")],
              ["segment (accelerate / cruise / decelerate)", "transition", "corner_tolerance 5 mm"],
              loc="center", fontsize=6.5)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title("2-D path, 3 via points (paper limits per axis)")
    ax = fig.add_subplot(1, 3, 2)
    for key, colr, lab in (("path2d", "k", "through the via points"), ("path2d-tol", "#27ae60", "5 mm corner tolerance"),
                           ("path2d-stop", "0.6", "stopping at each via point")):
        b = ans[key]
        tb, sb = samples(b)
        ax.plot(tb, np.linalg.norm(sb["v"], axis=1), color=colr, label="%s: %.3f s" % (lab, b["duration"]))
    # shade the transitions of the default path
    trans = ~on
    edges = np.flatnonzero(np.diff(trans.astype(int)))
    starts = list(t[edges[::2] + 1]) if trans[0] == 0 else []
    ends = list(t[edges[1::2]])
    for t0, t1 in zip(starts, ends):
        ax.axvspan(t0, t1, color="#c0392b", alpha=0.12)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("|v| (m/s)")
    ax.set_title("tool speed (shaded: transitions)")
    ax.legend(loc="lower center", fontsize=6.5)
    ax.set_ylim(0, 0.23)
    ax = fig.add_subplot(1, 3, 3, projection="3d")
    a = ans["paper-path"]
    _, s = samples(a)
    ax.plot(pts3[:, 0], pts3[:, 1], pts3[:, 2], "k--", lw=0.6)
    ax.scatter(pts3[:, 0], pts3[:, 1], pts3[:, 2], c="k", s=8)
    on3 = on_segments(s["p"], pts3)
    for mask, colr in ((on3, "#2471a3"), (~on3, "#c0392b")):
        q = np.where(mask[:, None], s["p"], np.nan)
        ax.plot(q[:, 0], q[:, 1], q[:, 2], color=colr, lw=2)
    tr = a["transitions"][0]
    ax.set_title("paper §IV-C path: %.4f s (stop at P1: %.4f s)\ncorner deviation %.1f mm, T_imp = %.4f s"
                 % (a["duration"], ans["paper-path-stop"]["duration"], 1000 * tr["corner_deviation"], tr["t_imp"]),
                 fontsize=8)
    for i, p in enumerate(pts3):
        ax.text(p[0], p[1], p[2] + 0.01, ["P0", "P1", "Pf"][i], fontsize=7)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    ax.tick_params(labelsize=6)
    ax.view_init(elev=22, azim=-60)
    fig.tight_layout()
    save(fig, out, "algorithm_path.png", dpi=90)


def qmul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def qlog_angle(q):
    """|rotation vector| of a unit quaternion (w, x, y, z), short arc."""
    return 2 * math.atan2(np.linalg.norm(q[1:]), abs(q[0]))


def fig_pose(d, out):
    a1 = load(os.path.join(d, "pose1.answers.jsonl"))["pose1"]
    raw2 = json.loads(open(os.path.join(d, "pose2.answers.jsonl")).readline())
    t_re = raw2["id"]["replan_at"]
    a2 = raw2
    s1, s2 = a1["samples"], a2["samples"]
    t1 = np.array(s1["t"])
    t2 = np.array(s2["t"]) + t_re
    keep = t1 <= t_re + 1e-9
    q0 = np.array(s1["orientation"][0])
    qref = np.array(a2["chart"]["reference_orientation"])

    def inv(q):
        return np.array([q[0], -q[1], -q[2], -q[3]])

    fig, axs = plt.subplots(1, 3, figsize=(10.5, 3.4))
    ax = axs[0]
    for s, t, m, lab in ((s1, t1, keep, "plan 1 (fixed axis)"), (s2, t2, slice(None), "plan 2 (rotation vector)")):
        w = np.linalg.norm(np.array(s["angular_velocity"]), axis=1)[m]
        al = np.linalg.norm(np.array(s["angular_acceleration"]), axis=1)[m]
        ls = "-" if "1" in lab else "--"
        ax.plot(t[m], w, color="#2471a3", ls=ls, label="|ω| " + lab)
        ax.plot(t[m], al, color="#c0392b", ls=ls, label="|α| " + lab)
    ax.axhline(0.1, color="#2471a3", ls=":", lw=0.8)
    ax.axhline(0.2, color="#c0392b", ls=":", lw=0.8)
    ax.axvline(t_re, color="k", lw=0.8)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("rad/s, rad/s²")
    ax.set_title("angular speed and acceleration (limits dotted)")
    ax.legend(loc="upper right", fontsize=6)
    ax.set_ylim(0, 0.3)
    ax = axs[1]
    for s, t, m, ls in ((s1, t1, keep, "-"), (s2, t2, slice(None), "--")):
        q = np.array(s["orientation"])[m]
        for c in range(4):
            ax.plot(t[m], q[:, c], color=["k", "#c0392b", "#27ae60", "#2471a3"][c], ls=ls,
                    label=("w", "x", "y", "z")[c] if ls == "-" else None)
    ax.axvline(t_re, color="k", lw=0.8)
    ax.set_xlabel("t (s)")
    ax.set_title("orientation quaternion (plan 2 dashed)")
    ax.legend(loc="center left", ncol=4, fontsize=6.5)
    ax = axs[2]
    q1 = np.array(s1["orientation"])[keep]
    q2 = np.array(s2["orientation"])
    ax.plot(t1[keep], [qlog_angle(qmul(inv(q0), q)) for q in q1], color="k", label="|r| in chart 1 (anchor Q0)")
    ax.plot(t2, [qlog_angle(qmul(inv(q0), q)) for q in q2], color="k", ls=":", label="plan 2 seen from chart 1")
    ax.plot(t2, [qlog_angle(qmul(inv(qref), q)) for q in q2], color="#8e44ad", ls="--",
            label="|r| in chart 2 (anchor Q(%.0f s))" % t_re)
    ax.axvline(t_re, color="k", lw=0.8)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("rotation angle from the anchor (rad)")
    ax.set_title("re-anchoring: r = log(Q_ref⁻¹ Q) restarts at 0")
    ax.legend(loc="upper left", fontsize=6.5)
    fig.tight_layout()
    save(fig, out, "algorithm_pose.png")


# ----------------------------------------------------------------------------- commands

def replan(answers, t_re, target, limits):
    """Prints a pose problem that starts from the state of a pose answer's sample at t_re."""
    a = json.loads(open(answers).readline())
    s = a["samples"]
    k = int(np.argmin(np.abs(np.array(s["t"]) - t_re)))
    prob = {"id": {"name": "pose2", "replan_at": s["t"][k]},
            "current_pose": {"position": s["position"][k], "orientation": s["orientation"][k]},
            "current_twist": {"linear": s["linear_velocity"][k], "angular": s["angular_velocity"][k]},
            "current_twist_rate": {"linear": s["linear_acceleration"][k], "angular": s["angular_acceleration"][k]},
            "target_pose": json.loads(target)}
    prob.update(json.loads(limits))
    print(json.dumps(prob))


def main(argv):
    if len(argv) >= 2 and argv[1] == "replan" and len(argv) == 6:
        replan(argv[2], float(argv[3]), argv[4], argv[5])
    elif len(argv) == 4 and argv[1] == "plot":
        d, out = argv[2], argv[3]
        os.makedirs(out, exist_ok=True)
        for f in (fig_av_frame, fig_seven_phases, fig_types, fig_general, fig_duration_sets, fig_phase_sync,
                  fig_path, fig_pose):
            f(d, out)
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv)
