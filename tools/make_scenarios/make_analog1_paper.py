#!/usr/bin/env python3
"""Generate scenarios/analog1_paper (shared/spec/scenarios.md): the paper's use case, rebuilt.

Reproducible (python3 standard library only); every geometric choice is a parameter below, so
the scenario can be tuned and regenerated:

    python3 tools/make_scenarios/make_analog1_paper.py [--out scenarios/analog1_paper]

What it builds:
- 40 waypoints at t = 0..39 s; TCP on a cubic Bezier curve from START to END (control points
  CTRL1, CTRL2), travelled with a minimum-jerk time law s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5;
- TCP orientation: a rotation about world y by an angle from PITCH_START_DEG (tool axis = TCP z
  pointing forward (+x) and 45 deg down) to PITCH_END_DEG (pointing straight down), same law;
  q3 = 0;
- the target on the ground below the last waypoint;
- a low sun (SUN_ELEVATION_DEG) whose azimuth makes d_sun point from the target back toward the
  start of the path (problem.md section 1: d_sun = (cos e sin a, cos e cos a, sin e), a clockwise
  from north), so a rover that arrives from the start shades the target;
- one forbidden polygon across the straight base path near the start (FORBIDDEN);
- a sphere rock and a convex mesh boulder (an STL file written beside the scenario) near the path.
"""
import argparse
import math
import os

from scenario_json import dumps

N_WAYPOINTS = 40
DT = 1.0                        # s between waypoints
START = (1.0, 0.0, 1.0)         # TCP at t = 0, m
CTRL1 = (2.2, 0.0, 1.0)         # Bezier control points, m
CTRL2 = (3.5, 1.1, 0.5)
END = (4.0, 1.5, 0.1)           # TCP at t = 39 s, m
PITCH_START_DEG = 135.0         # rotation about y: TCP z = (sin p, 0, cos p): forward, 45 deg down
PITCH_END_DEG = 180.0           # straight down
SUN_ELEVATION_DEG = 27.0
SUN_RAY_LENGTH = 50.0           # m
FORBIDDEN = [[0.8, -0.6], [1.4, -0.6], [1.4, -0.15], [0.8, -0.15]]  # x, y in m, counter-clockwise
ROCK = {"id": "rock", "shape": "sphere", "radius": 0.25, "p": [2.6, -0.6, 0.05]}
BOULDER_CENTRE = (3.0, 2.35, 0.0)  # m, base of the boulder on the ground
BOULDER_HALF = (0.35, 0.3, 0.45)   # half extents of the stretched octahedron, m
LATTICE = {"xy_step": 0.1, "heading_step": 0.2}
SIGMA = 0.95


def min_jerk(tau):
    return tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau)


def bezier(s):
    u = 1.0 - s
    return tuple(u ** 3 * a + 3 * u * u * s * b + 3 * u * s * s * c + s ** 3 * d
                 for a, b, c, d in zip(START, CTRL1, CTRL2, END))


def quat_about_y(angle_deg):
    h = math.radians(angle_deg) / 2.0
    return [math.cos(h), 0.0, math.sin(h), 0.0]


def r(v, digits=9):
    return round(v, digits) + 0.0  # + 0.0 turns -0.0 into 0.0


def sun_azimuth_deg():
    # Horizontal direction from the target (below END) back to START.
    dx, dy = START[0] - END[0], START[1] - END[1]
    return math.degrees(math.atan2(dx, dy)) % 360.0  # clockwise from north: atan2(east, north)


def boulder_stl():
    cx, cy, cz = 0.0, 0.0, BOULDER_HALF[2]  # mesh frame: origin on the ground under the centre
    hx, hy, hz = BOULDER_HALF
    v = {"+x": (cx + hx, cy, cz), "-x": (cx - hx, cy, cz), "+y": (cx, cy + hy, cz),
         "-y": (cx, cy - hy, cz), "+z": (cx, cy, cz + hz), "-z": (cx, cy, cz - hz)}
    faces = []
    for zs in ("+z", "-z"):
        for a, b in (("+x", "+y"), ("+y", "-x"), ("-x", "-y"), ("-y", "+x")):
            faces.append((v[a], v[b], v[zs]) if zs == "+z" else (v[b], v[a], v[zs]))
    lines = ["solid boulder"]
    for f in faces:
        e1 = [f[1][i] - f[0][i] for i in range(3)]
        e2 = [f[2][i] - f[0][i] for i in range(3)]
        n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
             e1[0] * e2[1] - e1[1] * e2[0]]
        ln = math.sqrt(sum(c * c for c in n))
        lines.append("  facet normal %.6f %.6f %.6f" % tuple(c / ln for c in n))
        lines.append("    outer loop")
        for p in f:
            lines.append("      vertex %.6f %.6f %.6f" % p)
        lines.append("    endloop")
        lines.append("  endfacet")
    lines.append("endsolid boulder")
    return "\n".join(lines) + "\n"


def scenario():
    waypoints = []
    for i in range(N_WAYPOINTS):
        tau = i / (N_WAYPOINTS - 1)
        s = min_jerk(tau)
        p = bezier(s)
        pitch = PITCH_START_DEG + (PITCH_END_DEG - PITCH_START_DEG) * s
        waypoints.append({"t": r(i * DT), "p": [r(c) for c in p],
                          "quat_wxyz": [r(c, 12) for c in quat_about_y(pitch)], "q3": 0.0})
    return {
        "format": "optiwb-scenario/1",
        "name": "analog1_paper",
        "description": "The paper's use case rebuilt by tools/make_scenarios/make_analog1_paper.py",
        "robot": {"model": "analog1_iiwa14"},
        "task": {"waypoints": waypoints},
        "environment": {
            "obstacles": [ROCK, {"id": "boulder", "shape": "mesh", "file": "boulder.stl",
                                 "p": list(BOULDER_CENTRE)}],
            "forbidden_areas": {"polygons": [FORBIDDEN]},
            "sun": {"azimuth_deg": r(sun_azimuth_deg(), 6), "elevation_deg": SUN_ELEVATION_DEG,
                    "ray_length": SUN_RAY_LENGTH},
            "target": {"p": [END[0], END[1], 0.0]},
        },
        "planner": {"lattice": LATTICE, "sigma": SIGMA},
    }


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    default_out = os.path.join(here, "..", "..", "scenarios", "analog1_paper")
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=default_out, help="output folder")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "scenario.json"), "w") as f:
        f.write(dumps(scenario()))
    with open(os.path.join(args.out, "boulder.stl"), "w") as f:
        f.write(boulder_stl())


if __name__ == "__main__":
    main()
