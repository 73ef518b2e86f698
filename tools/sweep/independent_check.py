#!/usr/bin/env python3
"""A second opinion on a result file, from robot.md and problem.md alone (no optiwb code).

Usage: tools/sweep/independent_check.py SCENARIO RESULT

Checks what needs no collision geometry, with its own forward kinematics (robot.md's DH table,
mount, tool and camera, standard library only):
- both trajectories: the TCP pose and q3 at every waypoint time (1e-6 m / 1e-6 rad), the arm's
  joint position limits (robot.md, shrunk by `joint_limit_margin`);
- the DDP trajectory: its discrete cost (rectangle rule) and its continuous cost (linear
  interpolation, 5-point Gauss-Legendre) against the written ones (1e-9 relative);
- an `optimal` plan's smoothed samples: the sample times (the output grid and every waypoint
  time), the arm's velocity limits and the base's speed and turn rate from `qd`, pure rolling
  (lateral velocity) and, for `turn_in_place`, never translating and turning at once.
Limits follow problem.md's rule v <= L (1 + 1e-9) + 1e-12. Constraints switched off in the
scenario and what `robot.overrides` changes (arm, tool: the TCP and joint checks; camera: the
costs; base: its limits are read from the override) are not checked against robot.md. Prints one line per
problem and exits 1 if there is any.
"""
import json
import math
import sys

DH = [(-math.pi / 2, 0.36), (math.pi / 2, 0.0), (math.pi / 2, 0.42), (-math.pi / 2, 0.0),
      (-math.pi / 2, 0.40), (math.pi / 2, 0.0), (0.0, 0.126)]
LIMIT_DEG = [170, 120, 170, 120, 170, 120, 175]
VEL_DEG = [85, 85, 100, 75, 130, 135, 135]
MOUNT = (0.50, -0.15, 0.55)
TOOL = 0.15
CAMERA = (0.40, 0.25, 1.20)
CAMERA_PITCH = math.radians(30.0)
V_MAX, OMEGA_MAX = 0.3, 0.6
GL_NODES = [-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
            0.9061798459386640]
GL_WEIGHTS = [0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
              0.2369268850561891]


def mm(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def pose(rot, p):
    return [rot[0] + [p[0]], rot[1] + [p[1]], rot[2] + [p[2]], [0.0, 0.0, 0.0, 1.0]]


def rz(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]


def ry(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]


IDENTITY = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]


def tcp(q):
    x = mm(pose(rz(q[2]), [q[0], q[1], 0.0]), pose(IDENTITY, MOUNT))
    for i, (alpha, d) in enumerate(DH):
        ct, st = math.cos(q[3 + i]), math.sin(q[3 + i])
        ca, sa = math.cos(alpha), math.sin(alpha)
        x = mm(x, [[ct, -st * ca, st * sa, 0.0], [st, ct * ca, -ct * sa, 0.0], [0.0, sa, ca, d],
                   [0.0, 0.0, 0.0, 1.0]])
    return mm(x, pose(IDENTITY, [0.0, 0.0, TOOL]))


def quat_rot(w, x, y, z):
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def angle_between(r1, x):
    """Rotation angle of r1^T R(x) (robust near 0 and pi)."""
    e = [[sum(r1[k][i] * x[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    c = (e[0][0] + e[1][1] + e[2][2] - 1.0) / 2.0
    v = [(e[2][1] - e[1][2]) / 2, (e[0][2] - e[2][0]) / 2, (e[1][0] - e[0][1]) / 2]
    return math.atan2(math.sqrt(sum(a * a for a in v)), c)


def zeta_tv(q, target):
    if target is None:
        return 0.0
    xc = mm(pose(rz(q[2]), [q[0], q[1], 0.0]), pose(ry(CAMERA_PITCH), CAMERA))
    eta = [target[i] - xc[i][3] for i in range(3)]
    n = math.sqrt(sum(v * v for v in eta))
    return 1.0 - sum(xc[i][0] * eta[i] / n for i in range(3))


def wrap(a):
    """To (-pi, pi]."""
    a = math.fmod(a + math.pi, 2 * math.pi)
    if a <= 0:
        a += 2 * math.pi
    return a - math.pi


def meets(v, limit):
    return v <= limit * (1 + 1e-9) + 1e-12


def rel(a, b):
    return abs(a - b) / max(abs(b), 1e-300) if b != 0 else abs(a)


def check(scenario, result):
    problems = []
    planner = scenario.get("planner", {})
    on = {k: True for k in ["joint_limits", "velocity", "rolling", "base_limits"]}
    on.update(planner.get("constraints", {}))
    overrides = scenario.get("robot", {}).get("overrides", {})
    base_over = overrides.get("base", {})
    v_max = base_over.get("v_max", V_MAX)
    omega_max = base_over.get("omega_max", OMEGA_MAX)
    arm_overridden = "arm" in overrides or "tool" in overrides
    camera_overridden = "camera" in overrides
    margin = planner.get("joint_limit_margin", 0.0)
    wps = scenario["task"]["waypoints"]
    env = scenario.get("environment", {})
    target = env.get("target", {}).get("p")
    sigma = planner.get("sigma", 0.95)
    status = result.get("status")
    stages = [s for s in ("ddp", "smoothed") if result.get(s)]
    for st in stages:
        tr = result[st]["trajectory"]
        ts, qs = tr["t"], tr["q"]
        if not arm_overridden:
            for w_i, w in enumerate(wps):
                k = min(range(len(ts)), key=lambda j: abs(ts[j] - w["t"]))
                if abs(ts[k] - w["t"]) > 1e-9:
                    problems.append(f"{st}: no sample at waypoint {w_i} (t = {w['t']})")
                    continue
                x = tcp(qs[k])
                e = math.sqrt(sum((x[i][3] - w["p"][i]) ** 2 for i in range(3)))
                rot = [row[:3] for row in x[:3]]
                eo = angle_between(quat_rot(*w["quat_wxyz"]), rot)
                if e > 1e-6 or eo > 1e-6:
                    problems.append(f"{st}: TCP at waypoint {w_i} off by {e:.3g} m, {eo:.3g} rad")
                if abs(qs[k][5] - w.get("q3", 0.0)) > 1e-6:
                    problems.append(f"{st}: q3 at waypoint {w_i} is {qs[k][5]}")
        if on["joint_limits"] and "arm" not in overrides:
            for k, q in enumerate(qs):
                for j in range(7):
                    lim = math.radians(LIMIT_DEG[j]) - margin
                    if not meets(abs(q[3 + j]), lim):
                        problems.append(f"{st}: a{j + 1} = {q[3 + j]:.9f} beyond {lim:.9f} "
                                        f"at t = {ts[k]}")
                        break
    if "ddp" in stages and not camera_overridden:
        tr = result["ddp"]["trajectory"]
        ts, qs = tr["t"], tr["q"]
        tv = snv = 0.0
        for i in range(len(ts)):
            tv += zeta_tv(qs[i], target) * (ts[1] - ts[0] if i == 0 else ts[i] - ts[i - 1])
            if i > 0:
                dt = ts[i] - ts[i - 1]
                d = [qs[i][j] - qs[i - 1][j] for j in range(10)]
                d[2] = wrap(d[2])
                snv += sum((v / dt) ** 2 for v in d) * dt
        c = result["ddp"]["cost"]
        for name, mine in (("tv", tv), ("snv", snv), ("total", sigma * tv + (1 - sigma) * snv)):
            if rel(mine, c[name]) > 1e-9:
                problems.append(f"ddp.cost.{name} {c[name]!r} recomputed {mine!r}")
        ctv = csnv = 0.0
        for i in range(1, len(ts)):
            dt = ts[i] - ts[i - 1]
            d = [qs[i][j] - qs[i - 1][j] for j in range(10)]
            d[2] = wrap(d[2])
            for node, weight in zip(GL_NODES, GL_WEIGHTS):
                s = (node + 1) / 2
                q = [qs[i - 1][j] + s * d[j] for j in range(10)]
                ctv += weight * dt / 2 * zeta_tv(q, target)
                csnv += weight * dt / 2 * sum((v / dt) ** 2 for v in d)
        c = result["ddp"].get("cost_continuous")
        if c:
            for name, mine in (("tv", ctv), ("snv", csnv),
                               ("total", sigma * ctv + (1 - sigma) * csnv)):
                if rel(mine, c[name]) > 1e-9:
                    problems.append(f"ddp.cost_continuous.{name} {c[name]!r} recomputed {mine!r}")
    if status == "optimal" and "smoothed" in stages:
        tr = result["smoothed"]["trajectory"]
        ts, qs, qds = tr["t"], tr["q"], tr.get("qd")
        rate = planner.get("output_rate_hz", 10.0)
        want = sorted(set([round(w["t"], 9) for w in wps] +
                          [round(wps[0]["t"] + k / rate, 9) for k in
                           range(int(math.floor((wps[-1]["t"] - wps[0]["t"]) * rate + 1e-9)) + 1)]))
        have = [round(t, 9) for t in ts]
        missing = sorted(set(want) - set(have))
        if missing:
            problems.append(f"smoothed: {len(missing)} expected sample times missing "
                            f"(first {missing[0]})")
        model = planner.get("base_motion", "turn_in_place")
        min_dt = min(wps[i]["t"] - wps[i - 1]["t"] for i in range(1, len(wps)))
        for k in range(len(ts)):
            qd = qds[k] if qds else None
            if qd is None:
                break
            if on["velocity"] and "arm" not in overrides:
                for j in range(7):
                    lim = math.radians(VEL_DEG[j])
                    if not meets(abs(qd[3 + j]), lim):
                        problems.append(f"smoothed: a{j + 1} velocity {qd[3 + j]:.9f} beyond "
                                        f"{lim:.9f} at t = {ts[k]}")
            speed = math.hypot(qd[0], qd[1])
            if on["base_limits"]:
                if not meets(speed, v_max):
                    problems.append(f"smoothed: base speed {speed:.9f} > {v_max} at t = {ts[k]}")
                if not meets(abs(qd[2]), omega_max):
                    problems.append(f"smoothed: turn rate {qd[2]:.9f} > {omega_max} at t = {ts[k]}")
            if on["rolling"]:
                # The stage holds the lateral displacement of each interval within 1e-6 m:
                # over the shortest interval that is this lateral speed.
                h = qs[k][2]
                lateral = -math.sin(h) * qd[0] + math.cos(h) * qd[1]
                if abs(lateral) > 1e-6 / min_dt + 1e-12:
                    problems.append(f"smoothed: lateral velocity {lateral:.3g} m/s at t = {ts[k]}")
                if model == "turn_in_place" and speed > 1e-6 and abs(qd[2]) > 1e-6:
                    problems.append(f"smoothed: translating ({speed:.3g} m/s) and turning "
                                    f"({qd[2]:.3g} rad/s) at once at t = {ts[k]}")
    return problems


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    with open(sys.argv[1]) as f:
        scenario = json.load(f)
    with open(sys.argv[2]) as f:
        result = json.load(f)
    problems = check(scenario, result)
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
