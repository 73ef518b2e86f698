#!/usr/bin/env python3
"""Figures of an optiwb plan, drawn from the viz data file (`optiwb-viz/1`) that `optiwb plot`
writes: every pose, image-plane point and cost value comes from the C++ side (our kinematics);
this script only draws (docs/viz.md).

    optiwb_plot.py PLOT_DATA.json -o DIR [--formats png,svg]

Writes DIR/<figure>.<format> for the figures joints, joint_velocities, base_path, task_3d,
image_plane, cost, and DIR/figures.json: what each figure holds, read back from the matplotlib
artists (series lengths, axis ranges, marker counts) so tests check content, not pixels.
"""
import argparse
import json
import math
import os
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "optiwb"  # reproducible SVG ids
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
from matplotlib.patches import Circle, Polygon, Rectangle  # noqa: E402

COLOUR = {"ddp": "#1f77b4", "smoothed": "#ff7f0e", "task": "#333333", "forbidden": "#d62728",
          "obstacle": "#8c6d4f", "target": "#2ca02c", "sun": "#e6b800", "limit": "#d62728"}
DEG = 180.0 / math.pi


def trajectories(data):
    """The drawn trajectories, DDP first."""
    return [(name, data["trajectories"][name]) for name in ("ddp", "smoothed")
            if name in data["trajectories"]]


def subtitle(data):
    note = data.get("smoothed_note") or ""
    text = f"{data['scenario']} — status {data['status']}" + (f"; {note}" if note else "")
    return "\n".join(textwrap.wrap(text, 110))


def hull2d(points):
    """Convex hull (Andrew's monotone chain) of 2D points, counter-clockwise."""
    pts = sorted(set((float(x), float(y)) for x, y in points))
    if len(pts) <= 2:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def obstacle_footprint(o):
    """The obstacle's projection on the ground as a polygon (a circle for spheres)."""
    if o["shape"] == "sphere":
        return ("circle", o["p"][:2], o["radius"])
    if o["shape"] == "box":
        R = o["R"]
        hx, hy, hz = (s / 2 for s in o["size"])
        pts = []
        for sx in (-hx, hx):
            for sy in (-hy, hy):
                for sz in (-hz, hz):
                    pts.append((o["p"][0] + R[0] * sx + R[1] * sy + R[2] * sz,
                                o["p"][1] + R[3] * sx + R[4] * sy + R[5] * sz))
        return ("polygon", hull2d(pts), None)
    if o["shape"] in ("cylinder", "capsule"):
        pts = []
        for c in (o["p0"], o["p1"]):
            for k in range(32):
                a = 2 * math.pi * k / 32
                pts.append((c[0] + o["radius"] * math.cos(a), c[1] + o["radius"] * math.sin(a)))
        return ("polygon", hull2d(pts), None)
    return ("polygon", hull2d([v[:2] for v in o["vertices"]]), None)


def describe(fig, files):
    """figures.json entry: per axes, limits and every artist with a gid, with its point count."""
    axes = []
    for ax in fig.axes:
        if ax.get_label() == "<colorbar>":
            continue
        entry = {"title": ax.get_title(), "xlabel": ax.get_xlabel(), "ylabel": ax.get_ylabel(),
                 "xlim": list(map(float, ax.get_xlim())), "ylim": list(map(float, ax.get_ylim())),
                 "artists": {}}
        if hasattr(ax, "get_zlim"):
            entry["zlim"] = list(map(float, ax.get_zlim()))
            entry["zlabel"] = ax.get_zlabel()
        for artist in ax.get_children():
            gid = artist.get_gid()
            if not gid:
                continue
            if hasattr(artist, "get_xdata"):
                n = len(artist.get_xdata())
            elif hasattr(artist, "get_segments"):  # 3D quiver: shaft + two head strokes each
                n = len(artist.get_segments())
            elif hasattr(artist, "N"):  # Quiver
                n = int(artist.N)
            elif hasattr(artist, "get_offsets") and len(artist.get_offsets()) > 0 and \
                    not isinstance(artist, PolyCollection):
                n = len(artist.get_offsets())
            elif hasattr(artist, "get_paths") and not hasattr(artist, "get_xy"):
                n = len(artist.get_paths())
            else:
                n = 1
            rec = entry["artists"].setdefault(gid, {"artists": 0, "points": 0})
            rec["artists"] += 1
            rec["points"] += n
        axes.append(entry)
    return {"files": files, "axes": axes}


def save(fig, name, out_dir, formats, manifest):
    files = []
    for fmt in formats:
        path = os.path.join(out_dir, f"{name}.{fmt}")
        meta = {"Date": None} if fmt == "svg" else ({"Software": None} if fmt == "png" else None)
        fig.savefig(path, dpi=110, metadata=meta)
        files.append(os.path.basename(path))
    manifest[name] = describe(fig, files)
    plt.close(fig)


def joint_axes(data, title, what):
    names = data["joint_names"]
    fig, axs = plt.subplots(5, 2, figsize=(12, 13), sharex=True)
    fig.suptitle(f"{title}\n{subtitle(data)}", fontsize=11)
    return names, fig, axs.T.flatten()


def fig_joints(data, out_dir, formats, manifest, velocity=False):
    title = "Joint velocities, DDP vs smoothed" if velocity else "Joint trajectories, DDP vs smoothed"
    names, fig, axs = joint_axes(data, title, "qd" if velocity else "q")
    arm = data["robot"]["arm_joints"]
    limits = data["robot"]["base_limits"]
    for j, ax in enumerate(axs):
        angular = j >= 2
        scale = DEG if angular else 1.0
        lo_all, hi_all = [], []
        for name, tr in trajectories(data):
            series = tr["qd"] if velocity else tr["q"]
            if not series:
                continue
            y = [s[j] * scale for s in series]
            ax.plot(tr["t"], y, color=COLOUR[name], lw=1.4, label=tr["label"], gid=f"{name}:{names[j]}",
                    drawstyle="steps-post" if (velocity and name == "ddp") else "default")
            lo_all.append(min(y))
            hi_all.append(max(y))
            if name == "ddp" and not velocity:
                wp = tr["waypoints"]
                ax.plot(wp["t"], [q[j] * scale for q in wp["q"]], "o", ms=3, color=COLOUR[name],
                        gid=f"ddp_waypoints:{names[j]}")
        lo, hi = min(lo_all), max(hi_all)
        # The limits that bind this coordinate, shaded where they forbid.
        if velocity:
            vmax = arm[j - 3]["v_max"] * DEG if j >= 3 else (limits["omega_max"] * DEG if j == 2 else
                                                              limits["v_max"])
            band = [(-1e9, -vmax), (vmax, 1e9)]
            margin = vmax - max(abs(lo), abs(hi))
        elif j >= 3:
            qmin, qmax = arm[j - 3]["q_min"] * DEG, arm[j - 3]["q_max"] * DEG
            band = [(-1e9, qmin), (qmax, 1e9)]
            margin = min(lo - qmin, qmax - hi)
        else:
            band, margin = [], None
        pad = max(0.15 * (hi - lo), 8.0 if angular else 0.1)
        for a, b in band:
            ax.axhspan(a, b, color=COLOUR["limit"], alpha=0.18, lw=0, gid="limit_band")
        ax.set_ylim(lo - pad, hi + pad)
        unit = ("°/s" if angular else "m/s") if velocity else ("°" if angular else "m")
        ax.set_ylabel(f"{names[j]} [{unit}]")
        ax.set_title(f"{names[j]}" + (f" — margin to limit {margin:.1f} {unit}" if margin is not None else ""),
                     fontsize=9)
        ax.grid(alpha=0.3)
    for ax in (axs[4], axs[9]):
        ax.set_xlabel("t [s]")
    axs[0].legend(fontsize=8, loc="best")
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    save(fig, "joint_velocities" if velocity else "joints", out_dir, formats, manifest)


def fig_base_path(data, out_dir, formats, manifest):
    env = data["environment"]
    fig, ax = plt.subplots(figsize=(10, 8.5))
    ax.set_title(f"Base path, heading arrows and turn-in-place\n{subtitle(data)}", fontsize=10)
    xs, ys = [], []
    for poly in env["forbidden_areas"]["polygons"]:
        ax.add_patch(Polygon(poly, closed=True, color=COLOUR["forbidden"], alpha=0.35, gid="forbidden",
                             label="forbidden area"))
        xs += [p[0] for p in poly]
        ys += [p[1] for p in poly]
    for g in env["forbidden_areas"]["grids"]:
        r, (ox, oy) = g["resolution"], g["origin"]
        cells = [[(ox + ix * r, oy + iy * r), (ox + (ix + 1) * r, oy + iy * r),
                  (ox + (ix + 1) * r, oy + (iy + 1) * r), (ox + ix * r, oy + (iy + 1) * r)]
                 for ix, iy in g["forbidden_cells"]]
        if cells:
            ax.add_collection(PolyCollection(cells, facecolor=COLOUR["forbidden"], alpha=0.35, lw=0,
                                             gid="forbidden_grid"))
    for o in env["obstacles"]:
        kind, geom, radius = obstacle_footprint(o)
        if kind == "circle":
            ax.add_patch(Circle(geom, radius, color=COLOUR["obstacle"], alpha=0.6, gid="obstacle"))
            xs += [geom[0] - radius, geom[0] + radius]
            ys += [geom[1] - radius, geom[1] + radius]
        else:
            ax.add_patch(Polygon(geom, closed=True, color=COLOUR["obstacle"], alpha=0.6, gid="obstacle"))
            xs += [p[0] for p in geom]
            ys += [p[1] for p in geom]
        cx = sum(p[0] for p in geom) / len(geom) if kind != "circle" else geom[0]
        cy = sum(p[1] for p in geom) / len(geom) if kind != "circle" else geom[1]
        ax.annotate(o["id"], (cx, cy), fontsize=8, ha="center", va="center")
    task = data["task"]["waypoints"]
    ax.plot([w["p"][0] for w in task], [w["p"][1] for w in task], "x--", color=COLOUR["task"], ms=4, lw=0.8,
            label="task (TCP waypoints, projected)", gid="task_xy")
    xs += [w["p"][0] for w in task]
    ys += [w["p"][1] for w in task]
    env_box = data["robot"]["envelope"]
    for name, tr in trajectories(data):
        q = tr["q"]
        ax.plot([s[0] for s in q], [s[1] for s in q], color=COLOUR[name], lw=1.8,
                label=f"{name} base path", gid=f"{name}_base_path")
        ax.plot([p[0] for p in tr["tcp"]["p"]], [p[1] for p in tr["tcp"]["p"]], ":", color=COLOUR[name],
                lw=1.2, label=f"{name} TCP path (projected)", gid=f"{name}_tcp_xy")
        xs += [s[0] for s in q]
        ys += [s[1] for s in q]
        if name == "ddp":
            wp = tr["waypoints"]
            wq = wp["q"]
            ax.quiver([s[0] for s in wq], [s[1] for s in wq], [math.cos(s[2]) for s in wq],
                      [math.sin(s[2]) for s in wq], color=COLOUR[name], angles="xy", scale_units="xy",
                      scale=6.0, width=0.003, gid="heading_arrows", label="heading at waypoints")
            turns = [i for i, m in enumerate(wp["base_motion"]) if m == "rotate"]
            if turns:
                ax.scatter([wq[i][0] for i in turns], [wq[i][1] for i in turns], s=160, facecolors="none",
                           edgecolors="k", lw=1.2, zorder=5, gid="turn_in_place",
                           label=f"turn in place ({len(turns)})")
            # Rover outline at the first and last waypoint.
            for s in (wq[0], wq[-1]):
                c, si = math.cos(s[2]), math.sin(s[2])
                corners = [(env_box["x"][a], env_box["y"][b]) for a, b in ((0, 0), (1, 0), (1, 1), (0, 1))]
                ax.add_patch(Polygon([(s[0] + c * x - si * y, s[1] + si * x + c * y) for x, y in corners],
                                     closed=True, fill=False, ls="--", ec="0.4", gid="rover_outline"))
    if env["target"]:
        t = env["target"]
        ax.plot([t[0]], [t[1]], "*", ms=16, color=COLOUR["target"], label="target", gid="target")
        xs.append(t[0])
        ys.append(t[1])
        if env["sun"] and env["sun"]["elevation"] > 0:
            d = env["sun"]["direction"]
            h = math.hypot(d[0], d[1])
            if h > 0:
                L = 0.6
                ax.annotate("", xy=(t[0] + L * d[0] / h, t[1] + L * d[1] / h), xytext=(t[0], t[1]),
                            arrowprops=dict(arrowstyle="->", color=COLOUR["sun"], lw=2.5), gid="sun")
                ax.plot([], [], color=COLOUR["sun"], lw=2.5,
                        label=f"to the sun (az {env['sun']['azimuth'] * DEG:.0f}°, "
                              f"el {env['sun']['elevation'] * DEG:.0f}°)")
    pad = 0.6
    ax.set_xlim(min(xs) - pad, max(xs) + pad)
    ax.set_ylim(min(ys) - pad, max(ys) + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    save(fig, "base_path", out_dir, formats, manifest)


def fig_task_3d(data, out_dir, formats, manifest):
    fig = plt.figure(figsize=(10, 8))
    ax = fig.add_subplot(projection="3d")
    ax.set_title(f"Task trajectory and TCP frames\n{subtitle(data)}", fontsize=10)
    task = data["task"]["waypoints"]
    px = [w["p"][0] for w in task]
    py = [w["p"][1] for w in task]
    pz = [w["p"][2] for w in task]
    ax.plot(px, py, pz, "x--", color=COLOUR["task"], ms=4, lw=0.8, label="task waypoints", gid="task")
    L = 0.08
    for axis, colour in enumerate(("#d62728", "#2ca02c", "#1f77b4")):
        u = [w["R"][axis] for w in task]
        v = [w["R"][3 + axis] for w in task]
        w_ = [w["R"][6 + axis] for w in task]
        ax.quiver(px, py, pz, u, v, w_, length=L, color=colour, lw=0.8, gid=f"tcp_frame_{'xyz'[axis]}")
    allx, ally, allz = list(px), list(py), list(pz)
    for name, tr in trajectories(data):
        p = tr["tcp"]["p"]
        ax.plot([a[0] for a in p], [a[1] for a in p], [a[2] for a in p], color=COLOUR[name], lw=1.5,
                label=f"{name} TCP path", gid=f"{name}_tcp")
        allx += [a[0] for a in p]
        ally += [a[1] for a in p]
        allz += [a[2] for a in p]
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    # One scale on the three axes (frames undistorted), the box shaped like the data.
    lims = [(min(a) - 1.5 * L, max(a) + 1.5 * L) for a in (allx, ally, allz)]
    ax.set_xlim(*lims[0])
    ax.set_ylim(*lims[1])
    ax.set_zlim(*lims[2])
    ax.set_box_aspect([max(hi - lo, 0.25) for lo, hi in lims])
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    save(fig, "task_3d", out_dir, formats, manifest)


def fig_image_plane(data, out_dir, formats, manifest):
    cam = data["robot"]["camera"]
    w, h = cam["sensor_width"], cam["sensor_height"]
    fig, ax = plt.subplots(figsize=(9, 7.2))
    ax.set_title(f"Target on the camera image plane (pinhole, f = {cam['focal_length'] * 1000:.0f} mm)\n"
                 f"{subtitle(data)}", fontsize=10)
    ax.add_patch(Rectangle((-w / 2, -h / 2), w, h, fill=False, lw=1.5, ec="k", gid="sensor",
                           label=f"sensor {w * 1000:.1f} × {h * 1000:.1f} mm"))
    ax.axhline(0, color="0.7", lw=0.6)
    ax.axvline(0, color="0.7", lw=0.6)
    us, vs = [0.0], [0.0]
    notes = []
    for name, tr in trajectories(data):
        pts = [(u, v) for u, v in zip(tr["image"]["u"], tr["image"]["v"]) if u is not None]
        if not pts:
            notes.append(f"{name}: target never in front of the camera")
            continue
        ax.plot([p[0] for p in pts], [p[1] for p in pts], ".-", color=COLOUR[name], ms=3, lw=1,
                label=f"{name} ({sum(tr['image']['in_view'])}/{len(tr['t'])} samples in view)", gid=f"{name}_uv")
        ax.plot([pts[0][0]], [pts[0][1]], "o", color=COLOUR[name], mfc="white", ms=8, gid=f"{name}_uv_start")
        ax.plot([pts[-1][0]], [pts[-1][1]], "s", color=COLOUR[name], ms=8, gid=f"{name}_uv_end")
        us += [p[0] for p in pts]
        vs += [p[1] for p in pts]
    # The sensor and the track, but not a track far outside: at most 3 sensor widths.
    lim_u = min(max(w / 2, max(abs(u) for u in us)) * 1.15, 3 * w)
    lim_v = min(max(h / 2, max(abs(v) for v in vs)) * 1.15, 3 * h)
    ax.set_xlim(-lim_u, lim_u)
    ax.set_ylim(-lim_v, lim_v)
    ax.set_aspect("equal")
    ax.set_xlabel("u [m] (right)")
    ax.set_ylabel("v [m] (up)")
    ax.plot([], [], "ko", mfc="white", label="start")
    ax.plot([], [], "ks", label="end")
    for i, n in enumerate(notes):
        ax.text(0.02, 0.02 + 0.04 * i, n, transform=ax.transAxes, fontsize=8)
    ax.legend(fontsize=8, loc="upper right")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    save(fig, "image_plane", out_dir, formats, manifest)


def fig_cost(data, out_dir, formats, manifest):
    sigma = data["sigma"]
    fig, axs = plt.subplots(3, 1, figsize=(10, 10), sharex=True)
    fig.suptitle(f"Cost terms along time, σ = {sigma:g}\n{subtitle(data)}", fontsize=11)
    for name, tr in trajectories(data):
        ig = tr["integrand"]
        steps = "steps-post" if name == "ddp" else "default"
        axs[0].plot(tr["t"], ig["tv"], color=COLOUR[name], lw=1.4, label=f"{name}", gid=f"{name}_tv")
        axs[1].plot(tr["t"], ig["snv"], color=COLOUR[name], lw=1.4, drawstyle=steps, label=f"{name}",
                    gid=f"{name}_snv")
        cum = tr["cumulative"]
        wc = tr["written_cost"]
        axs[2].plot(cum["t"], cum["total"], "o-" if name == "ddp" else "-", ms=3, color=COLOUR[name],
                    lw=1.4, gid=f"{name}_cumulative",
                    label=f"{name}: {cum['total'][-1]:.4f} ({cum['rule']}); result file {wc['total']:.4f}")
    axs[0].set_ylabel("ζ_TV = 1 − x̂_C·η̂")
    axs[1].set_ylabel("ζ_SNV = q̇ᵀq̇")
    axs[2].set_ylabel("∫ σ·ζ_TV + (1−σ)·ζ_SNV dt")
    axs[2].set_xlabel("t [s]")
    for ax in axs:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    save(fig, "cost", out_dir, formats, manifest)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("data", help="viz data file written by `optiwb plot` (optiwb-viz/1)")
    ap.add_argument("-o", "--out", required=True, help="output folder")
    ap.add_argument("--formats", default="png,svg", help="comma-separated formats (default png,svg)")
    args = ap.parse_args(argv)
    with open(args.data) as f:
        data = json.load(f)
    if data.get("format") != "optiwb-viz/1":
        sys.exit(f"{args.data}: not an optiwb-viz/1 file")
    if not data["trajectories"]:
        sys.exit(f"{args.data}: status {data['status']}: no trajectory to plot")
    formats = [f for f in args.formats.split(",") if f]
    os.makedirs(args.out, exist_ok=True)
    manifest = {"format": "optiwb-figures/1", "scenario": data["scenario"], "status": data["status"],
                "trajectories": [n for n, _ in trajectories(data)], "figures": {}}
    figs = manifest["figures"]
    fig_joints(data, args.out, formats, figs)
    fig_joints(data, args.out, formats, figs, velocity=True)
    fig_base_path(data, args.out, formats, figs)
    fig_task_3d(data, args.out, formats, figs)
    fig_image_plane(data, args.out, formats, figs)
    fig_cost(data, args.out, formats, figs)
    with open(os.path.join(args.out, "figures.json"), "w") as f:
        json.dump(manifest, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main(sys.argv[1:])
