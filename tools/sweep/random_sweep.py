#!/usr/bin/env python3
"""Plans random small scenarios and runs `optiwb check` on every result.

Usage: tools/sweep/random_sweep.py [--wide] OPTIWB COUNT [SEED] [WORKDIR]
  OPTIWB   the optiwb binary (e.g. build/release/tools/cli/optiwb)
  COUNT    how many scenarios
  SEED     first seed (default 1); scenario i uses seed SEED + i, so a line can be re-run alone
  WORKDIR  where the scenarios and results go (default: a new temporary folder)

Each scenario (python3 standard library only, reproducible from its seed): a base path (a line
or an arc) with the TCP at a random offset in the base frame, tool down or tilted, 3–7
waypoints (uneven times sometimes), obstacles of every shape near the path (sphere, box,
cylinder, capsule, mesh from vertices), a forbidden polygon or an inline occupancy map, a sun
and a target sometimes, and random planner options (base motion, reverse, footprint, base
acceleration, sigma, rest-to-rest, output rate). One line per scenario: the status, the
verdict written in the result and `optiwb check`'s exit code. A line is flagged `MISMATCH`
when the two disagree, `UNCHECKED-SOLVED` when an `optimal` plan fails the check, `INDEPENDENT`
when independent_check.py (kinematics and limits from robot.md alone, no optiwb code) finds a
problem, `CRASH` on an internal error (exit 3) or a signal; the script exits 1 if any line is
flagged.

--wide varies what the plain sweep keeps at its defaults, on top of the same scenario (so a
seed's task is the same with and without it): up to 12 waypoints, a goal base pose, robot
overrides (base speed and turn rate), collision and joint-limit margins,
`shadow_ignore_tool`, the rolling tolerance, the lattice steps, the default base region, the
smoothing's samples per interval and TCP tolerance, and one constraint switched off.
"""
import json
import math
import os
import random
import subprocess
import sys
import tempfile

import independent_check

DOWN = [0.0, 0.0, 1.0, 0.0]


def quat_mul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return [w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2]


def tool_quat(yaw, tilt):
    """Tool down (Ry(pi)) tilted by `tilt` about y, then turned by `yaw` about z."""
    qz = [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]
    qy = [math.cos((math.pi - tilt) / 2), 0.0, math.sin((math.pi - tilt) / 2), 0.0]
    return [round(c, 12) + 0.0 for c in quat_mul(qz, qy)]


def make(seed):
    rnd = random.Random(seed)
    n = rnd.randint(3, 7)
    dts = [1.0] * (n - 1) if rnd.random() < 0.6 else [rnd.choice([0.8, 1.0, 1.5]) for _ in
                                                       range(n - 1)]
    times = [0.0]
    for dt in dts:
        times.append(times[-1] + dt)
    h0 = rnd.uniform(-math.pi, math.pi)
    x0, y0 = rnd.uniform(-0.5, 0.5), rnd.uniform(-0.5, 0.5)
    speed = rnd.uniform(0.0, 0.22)
    turn = rnd.uniform(-0.25, 0.25) if rnd.random() < 0.5 else 0.0
    direction = -1.0 if rnd.random() < 0.2 else 1.0
    off = (rnd.uniform(0.7, 0.95), rnd.uniform(-0.35, 0.15), rnd.uniform(0.35, 0.9))
    tilt = rnd.choice([0.0, 0.0, 0.0, 0.3])
    yaw_rel = rnd.uniform(-0.5, 0.5)
    wps = []
    bases = []
    x, y, h = x0, y0, h0
    for i, t in enumerate(times):
        if i > 0:
            dt = times[i] - times[i - 1]
            x += direction * speed * dt * math.cos(h)
            y += direction * speed * dt * math.sin(h)
            h += turn * dt
        bases.append((x, y, h))
        px = x + off[0] * math.cos(h) - off[1] * math.sin(h)
        py = y + off[0] * math.sin(h) + off[1] * math.cos(h)
        wps.append({"t": round(t, 9), "p": [round(px, 9), round(py, 9), round(off[2], 9)],
                    "quat_wxyz": tool_quat(h + yaw_rel, tilt), "q3": 0.0})
    xs = [b[0] for b in bases]
    ys = [b[1] for b in bases]
    region = {"x": [round(min(xs) - 0.8, 3), round(max(xs) + 0.8, 3)],
              "y": [round(min(ys) - 0.8, 3), round(max(ys) + 0.8, 3)]}
    env = {}
    obstacles = []
    for k in range(rnd.randint(0, 3)):
        bx, by, bh = bases[rnd.randrange(n)]
        side = rnd.choice([-1.0, 1.0])
        dist = rnd.uniform(0.8, 1.6)
        cx = bx - side * dist * math.sin(bh) + rnd.uniform(-0.3, 0.3)
        cy = by + side * dist * math.cos(bh) + rnd.uniform(-0.3, 0.3)
        shape = rnd.choice(["sphere", "box", "cylinder", "capsule", "mesh"])
        o = {"id": f"o{k}", "shape": shape}
        if shape == "sphere":
            r = rnd.uniform(0.1, 0.35)
            o.update(radius=round(r, 3), p=[round(cx, 3), round(cy, 3), round(r * 0.5, 3)])
        elif shape == "box":
            sz = [rnd.uniform(0.2, 0.8), rnd.uniform(0.2, 0.8), rnd.uniform(0.2, 1.0)]
            a = rnd.uniform(-math.pi, math.pi)
            o.update(size=[round(s, 3) for s in sz], p=[round(cx, 3), round(cy, 3),
                                                        round(sz[2] / 2, 3)],
                     quat_wxyz=[round(math.cos(a / 2), 9), 0.0, 0.0, round(math.sin(a / 2), 9)])
        elif shape == "cylinder":
            ln = rnd.uniform(0.3, 1.2)
            o.update(radius=round(rnd.uniform(0.05, 0.25), 3), length=round(ln, 3),
                     p=[round(cx, 3), round(cy, 3), round(ln / 2, 3)])
        elif shape == "capsule":
            a = rnd.uniform(-math.pi, math.pi)
            ln = rnd.uniform(0.3, 1.0)
            z = rnd.uniform(0.05, 0.6)
            o.update(radius=round(rnd.uniform(0.04, 0.15), 3),
                     p0=[round(cx - ln / 2 * math.cos(a), 3), round(cy - ln / 2 * math.sin(a), 3),
                         round(z, 3)],
                     p1=[round(cx + ln / 2 * math.cos(a), 3), round(cy + ln / 2 * math.sin(a), 3),
                         round(z, 3)])
        else:
            s = rnd.uniform(0.15, 0.4)
            o.update(vertices=[[0, 0, 0], [s, 0, 0], [0, s, 0], [0, 0, s], [s, s, 0.5 * s]],
                     p=[round(cx, 3), round(cy, 3), 0.0])
        obstacles.append(o)
    if obstacles:
        env["obstacles"] = obstacles
    fa = rnd.random()
    if fa < 0.35:
        bx, by, bh = bases[rnd.randrange(n)]
        side = rnd.choice([-1.0, 1.0])
        cx = bx - side * 0.9 * math.sin(bh)
        cy = by + side * 0.9 * math.cos(bh)
        w, d = rnd.uniform(0.2, 0.6), rnd.uniform(0.2, 0.6)
        env["forbidden_areas"] = {"polygons": [[[round(cx - w, 3), round(cy - d, 3)],
                                                [round(cx + w, 3), round(cy - d, 3)],
                                                [round(cx + w * 0.5, 3), round(cy + d, 3)],
                                                [round(cx - w, 3), round(cy + d, 3)]]]}
    elif fa < 0.5:
        res = 0.1
        w, hgt = 30, 30
        ox, oy = round(region["x"][0], 1), round(region["y"][0], 1)
        data = []
        bx, by, _ = bases[rnd.randrange(n)]
        for row in range(hgt):
            for col in range(w):
                cxm, cym = ox + (col + 0.5) * res, oy + (row + 0.5) * res
                v = 0
                if abs(cxm - bx) > 0.9 and rnd.random() < 0.08:
                    v = rnd.choice([100, 100, -1])
                data.append(v)
        env["forbidden_areas"] = {"occupancy_map": {"resolution": res, "origin": [ox, oy, 0.0],
                                                    "width": w, "height": hgt, "data": data}}
    if rnd.random() < 0.4:
        last = wps[-1]["p"]
        env["sun"] = {"azimuth_deg": round(rnd.uniform(0, 360), 2),
                      "elevation_deg": round(rnd.uniform(15, 50), 2)}
        env["target"] = {"p": [round(last[0] + rnd.uniform(-0.3, 0.3), 3),
                               round(last[1] + rnd.uniform(-0.3, 0.3), 3), 0.0]}
    planner = {"lattice": {"xy_step": 0.1, "heading_step": rnd.choice([0.2, 0.2, 0.3]),
                           "region": region},
               "sigma": rnd.choice([0.95, 0.95, 0.5, 0.8]),
               "base_motion": rnd.choice(["turn_in_place", "turn_in_place", "arc"]),
               "allow_reverse": rnd.random() < 0.8,
               "footprint": rnd.choice(["point", "point", "rectangle"]),
               "base_acceleration": rnd.random() < 0.2,
               "smoothing": {"rest_to_rest": rnd.random() < 0.8},
               "output_rate_hz": rnd.choice([10.0, 10.0, 4.0, 25.0]),
               "time_limit_s": 60}
    doc = {"format": "optiwb-scenario/1", "name": f"random_{seed}",
           "task": {"waypoints": wps}, "planner": planner}
    if rnd.random() < 0.4:
        doc["task"]["start_base"] = [round(x0, 3), round(y0, 3), round(h0, 6)]
    if env:
        doc["environment"] = env
    return doc


def widen(doc, seed):
    """The --wide variations of `doc` (see the module's docstring), from their own generator."""
    rnd = random.Random(seed * 7919 + 1)
    planner = doc["planner"]
    wps = doc["task"]["waypoints"]
    if rnd.random() < 0.3 and len(wps) >= 2:
        # Longer task: the same motion continued (positions extrapolated, the last orientation).
        n_more = rnd.randint(2, 5)
        a, b = wps[-2], wps[-1]
        dt = b["t"] - a["t"]
        for k in range(1, n_more + 1):
            wps.append({"t": round(b["t"] + k * dt, 9),
                        "p": [round(b["p"][j] + k * (b["p"][j] - a["p"][j]), 9) for j in range(3)],
                        "quat_wxyz": b["quat_wxyz"], "q3": b.get("q3", 0.0)})
        planner["lattice"].pop("region", None)  # the default region covers the longer task
    if rnd.random() < 0.25:
        # The goal: the rover pose under the last waypoint that the task's offset implies, roughly.
        last = wps[-1]["p"]
        h = rnd.uniform(-math.pi, math.pi)
        doc["task"]["goal_base"] = [round(last[0] - 0.8 * math.cos(h), 3),
                                    round(last[1] - 0.8 * math.sin(h), 3), round(h, 6)]
    overrides = {}
    if rnd.random() < 0.2:
        overrides["base"] = {"v_max": rnd.choice([0.15, 0.2, 0.5]),
                             "omega_max": rnd.choice([0.3, 0.45, 1.0])}
    if overrides:
        doc.setdefault("robot", {"model": "analog1_iiwa14"})["overrides"] = overrides
    if rnd.random() < 0.2:
        planner["collision_margin"] = rnd.choice([0.0, 0.05, 0.1])
    if rnd.random() < 0.2:
        planner["joint_limit_margin"] = rnd.choice([0.05, 0.2])
    if rnd.random() < 0.2:
        planner["shadow_ignore_tool"] = True
    if rnd.random() < 0.2:
        planner["rolling_tolerance"] = rnd.choice([0.02, 0.03, 0.08])
    if rnd.random() < 0.2:
        planner["lattice"]["xy_step"] = rnd.choice([0.05, 0.15, 0.2])
        planner["lattice"]["heading_step"] = rnd.choice([0.1, 0.25, 0.4])
    if rnd.random() < 0.2:
        planner["lattice"].pop("region", None)
    smoothing = planner.setdefault("smoothing", {})
    if rnd.random() < 0.2:
        smoothing["samples_per_interval"] = rnd.choice([10, 16, 24])
    if rnd.random() < 0.2:
        smoothing["tcp_tolerance"] = rnd.choice([0.005, 0.01, 0.05])
    if rnd.random() < 0.15:
        off = rnd.choice(["joint_limits", "velocity", "acceleration", "base_limits", "rolling",
                          "self_collision", "environment_collision", "forbidden_areas", "shadow"])
        planner["constraints"] = {off: False}
    return doc


def main():
    args = [a for a in sys.argv[1:] if a != '--wide']
    wide = len(args) != len(sys.argv) - 1
    if len(args) < 2:
        print(__doc__)
        return 2
    optiwb, count = args[0], int(args[1])
    seed0 = int(args[2]) if len(args) > 2 else 1
    work = args[3] if len(args) > 3 else tempfile.mkdtemp(prefix='owb_random_')
    os.makedirs(work, exist_ok=True)
    flagged = 0
    tally = {}
    for i in range(count):
        seed = seed0 + i
        doc = widen(make(seed), seed) if wide else make(seed)
        name = os.path.join(work, f'random_{seed}')
        with open(name + '.json', 'w') as f:
            json.dump(doc, f, indent=1)
        plan = subprocess.run([optiwb, 'plan', name + '.json', '-o', name + '.result.json'],
                              capture_output=True, text=True, check=False)
        flags = []
        status, verdict, check_rc = '-', '-', None
        if plan.returncode < 0 or plan.returncode == 3:
            flags.append('CRASH')
        if os.path.exists(name + '.result.json'):
            res = json.load(open(name + '.result.json'))
            status = res.get('status', '-')
            verdict = res.get('check', {}).get('verdict', '-')
            if res.get('ddp'):
                check = subprocess.run([optiwb, 'check', name + '.json', name + '.result.json'],
                                       capture_output=True, text=True, check=False)
                check_rc = check.returncode
                if check_rc < 0 or check_rc > 1:
                    flags.append('CRASH')
                elif (check_rc == 0) != (verdict == 'pass'):
                    flags.append('MISMATCH')
                if status == 'optimal' and check_rc != 0:
                    flags.append('UNCHECKED-SOLVED')
                second = independent_check.check(doc, res)
                if second:
                    flags.append(f'INDEPENDENT ({len(second)}: {second[0]})')
        tally[status] = tally.get(status, 0) + 1
        line = (f'seed {seed:5d}  exit {plan.returncode}  {status:11s} verdict {verdict:5s} '
                f'check {check_rc}  {" ".join(flags)}')
        if status not in ('optimal',):
            msg = ''
            if os.path.exists(name + '.result.json'):
                msg = json.load(open(name + '.result.json')).get('message', '')
            line += '  | ' + msg[:160]
        print(line, flush=True)
        flagged += 1 if flags else 0
    print('statuses:', ' '.join(f'{k} {v}' for k, v in sorted(tally.items())),
          f'| flagged {flagged} | {work}')
    return 1 if flagged else 0


if __name__ == '__main__':
    sys.exit(main())
