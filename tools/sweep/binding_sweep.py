#!/usr/bin/env python3
"""Variants of analog1_paper's geometry: does every scenarios.md constraint still bind, and does
the plan with every constraint on smooth?

Usage: tools/sweep/binding_sweep.py OPTIWB SCENARIO SUNS ROCKS [--forbidden X0,Y0,X1,Y1]
                                     [--workdir DIR]
  OPTIWB       the optiwb binary (e.g. build/release/tools/cli/optiwb)
  SCENARIO     a scenario with a sun, a target, one forbidden polygon and an obstacle "rock"
  SUNS         semicolon-separated azimuth,elevation pairs in degrees, e.g. "200,27;210,27"
  ROCKS        semicolon-separated x,y of the rock's centre in m ("-" keeps the scenario's)
  --forbidden  replaces the forbidden polygon by the rectangle [X0, X1] x [Y0, Y1] (m)

For every variant (each sun with each rock): the DDP plan with every constraint on, and with
each of forbidden_areas, environment_collision and shadow off (smoothing disabled); a
constraint "binds" (B) when `optiwb check` of the plan without it against the full variant
reports that constraint's row FAIL. The number after B or - is the DDP's discrete cost without
it. When all three bind, the variant is also planned with smoothing on: its status, smoothed
continuous cost, Ipopt iterations (all rounds) and smoothing time (s) follow the bar.
"""
import argparse
import itertools
import json
import os
import tempfile

from sweep_run import check, copy_assets, plan

ROWS = {"forbidden_areas": "forbidden_area", "environment_collision": "environment_collision",
        "shadow": "shadow"}


def plan_variant(optiwb, scenario, path, smoothing):
    s = json.loads(json.dumps(scenario))
    s.setdefault("planner", {}).setdefault("smoothing", {})["enabled"] = smoothing
    return plan(optiwb, s, path)


def binds(optiwb, full_path, result_path, row):
    return any(line.strip().startswith(row + " ") and " FAIL " in line
               for line in check(optiwb, full_path, result_path).splitlines())


def pairs(text):
    if text == "-":
        return [None]
    return [tuple(float(v) for v in p.split(",")) for p in text.split(";")]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("optiwb")
    ap.add_argument("scenario")
    ap.add_argument("suns")
    ap.add_argument("rocks")
    ap.add_argument("--forbidden", default=None)
    ap.add_argument("--workdir", default=None)
    a = ap.parse_args()
    work = a.workdir or tempfile.mkdtemp(prefix="owb_bind_")
    copy_assets(a.scenario, work)
    with open(a.scenario) as f:
        base = json.load(f)
    for sun, rock in itertools.product(pairs(a.suns), pairs(a.rocks)):
        s = json.loads(json.dumps(base))
        env = s["environment"]
        env["sun"]["azimuth_deg"], env["sun"]["elevation_deg"] = sun
        if a.forbidden:
            x0, y0, x1, y1 = (float(v) for v in a.forbidden.split(","))
            env["forbidden_areas"]["polygons"] = [[[x0, y0], [x1, y0], [x1, y1], [x0, y1]]]
        if rock is not None:
            for o in env["obstacles"]:
                if o["id"] == "rock":
                    o["p"] = [rock[0], rock[1], o["p"][2]]
        tag = f"sun{sun[0]:g}_{sun[1]:g}" + (f"_rock{rock[0]:g}_{rock[1]:g}" if rock else "")
        full = os.path.join(work, "on_" + tag)
        on = plan_variant(a.optiwb, s, full, False)
        if "cost" not in on.get("ddp", {}):
            print(f"{tag:28s} no DDP plan: {on.get('message', '')[:120]}", flush=True)
            continue
        line = [f"{tag:28s} ddp {on['ddp']['cost']['total']:8.4f}"]
        every = True
        for c, row in ROWS.items():
            v = json.loads(json.dumps(s))
            v["planner"].setdefault("constraints", {})[c] = False
            path = os.path.join(work, f"off_{c}_{tag}")
            r = plan_variant(a.optiwb, v, path, False)
            b = binds(a.optiwb, full + ".json", path + ".result.json", row)
            every = every and b
            line.append(f"{c.split('_')[0][:6]} {'B' if b else '-'}{r['ddp']['cost']['total']:.3f}")
        if every:
            r = plan_variant(a.optiwb, s, os.path.join(work, "smooth_" + tag), True)
            sm = r.get("smoothed", {})
            cost = sm.get("cost_continuous", {}).get("total", float("nan"))
            line.append(f"| {r['status']:8s} {cost:.3f}"
                        f" it {sm.get('solver', {}).get('iterations')}"
                        f" t {r['stats']['time_s']['smoothing']:.2f}")
        print("  ".join(line), flush=True)


if __name__ == "__main__":
    main()
