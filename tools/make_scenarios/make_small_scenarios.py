#!/usr/bin/env python3
"""Generate the small scenarios of shared/spec/scenarios.md into scenarios/<name>/ (python3
standard library only, reproducible):

    python3 tools/make_scenarios/make_small_scenarios.py [--out scenarios]

Each scenario is tiny and fast; its README.md says what it exercises. Geometry of the built-in
robot (robot.md): arm mount at (0.50, -0.15, 0.55) in B, shoulder 0.36 m above it; TCP poses
below have the tool pointing straight down (quat_wxyz [0, 0, 1, 0]) unless said otherwise.
"""
import argparse
import math
import os

from scenario_json import dumps

DOWN = [0.0, 0.0, 1.0, 0.0]                          # tool axis (TCP z) = -z_W
FORWARD_45_DOWN = [0.382683432365, 0.0, 0.923879532511, 0.0]  # TCP z = (+x, -z)/sqrt(2)
TINY_LATTICE = {"xy_step": 0.2, "heading_step": 0.8}  # N_h = round(2 pi / 0.8) = 8


def r(v, digits=9):
    return round(v, digits) + 0.0


def wp(t, p, quat=DOWN, q3=0.0):
    return {"t": r(t), "p": [r(c) for c in p], "quat_wxyz": quat, "q3": q3}


def yaw_quat_down(yaw):
    # Rz(yaw) * Ry(pi): tool down, TCP x axis turned by yaw about the vertical.
    c, s = math.cos(yaw / 2), math.sin(yaw / 2)
    # q = (c, 0, 0, s) * (0, 0, 1, 0) = (0, -s, c, 0)
    return [0.0, r(-s, 12), r(c, 12), 0.0]


def base(name, readme, waypoints, **sections):
    doc = {"format": "optiwb-scenario/1", "name": name}
    if "robot" in sections:
        doc["robot"] = {"model": "analog1_iiwa14", "overrides": sections.pop("robot")}
    doc["task"] = {"waypoints": waypoints}
    if "start_base" in sections:
        doc["task"]["start_base"] = sections.pop("start_base")
    if "environment" in sections:
        doc["environment"] = sections.pop("environment")
    doc["planner"] = sections.pop("planner", {})
    assert not sections, sections
    return name, readme, doc


def scenarios():
    out = []
    out.append(base(
        "straight_line",
        "A straight TCP line along x at 0.25 m/s, tool down, from a fixed start pose: the base "
        "translates, the arm barely moves.",
        [wp(t, (1.0 + 0.25 * t, 0.0, 0.8)) for t in range(5)],
        start_base=[0.0, 0.0, 0.0],
        planner={"lattice": {"xy_step": 0.1, "heading_step": 0.2,
                             "region": {"x": [-0.5, 2.0], "y": [-0.8, 0.8]}}}))
    # TCP on the circle that the mount-relative point (1.0, -0.15) sweeps when the base turns
    # in place at the origin: the task is met by rotation alone.
    circle = []
    for i in range(6):
        a = 0.3 * i
        x, y = 1.0 * math.cos(a) + 0.15 * math.sin(a), 1.0 * math.sin(a) - 0.15 * math.cos(a)
        circle.append(wp(1.0 * i, (x, y, 0.8), quat=yaw_quat_down(a)))
    out.append(base(
        "rotate_in_place",
        "The TCP sweeps a 1.5 rad arc around the base origin, tool down and turning with it: "
        "solvable by turning in place (0.3 rad/s), no translation needed.",
        circle, start_base=[0.0, 0.0, 0.0],
        planner={"lattice": {"xy_step": 0.1, "heading_step": 0.1,
                             "region": {"x": [-0.5, 0.5], "y": [-0.5, 0.5]}}}))
    walls = [{"id": "wall_left", "shape": "box", "size": [3.0, 0.2, 0.6], "p": [2.0, 0.95, 0.3]},
             {"id": "wall_right", "shape": "box", "size": [3.0, 0.2, 0.6], "p": [2.0, -0.75, 0.3]}]
    out.append(base(
        "corridor",
        "A straight task through a corridor between two box walls 1.5 m apart: the rover "
        "(envelope 1.1 m wide) must keep near the centre line (environment collision binding).",
        [wp(t, (1.2 + 0.25 * t, 0.1, 0.8)) for t in range(7)],
        start_base=[0.0, 0.25, 0.0],
        environment={"obstacles": walls},
        planner={"lattice": {"xy_step": 0.1, "heading_step": 0.2,
                             "region": {"x": [-0.5, 2.5], "y": [-0.5, 0.8]}}}))
    out.append(base(
        "unreachable_waypoint",
        "Waypoint 2 is 2.5 m high, above the arm's reach: the plan must be infeasible and the "
        "diagnostics must name waypoint 2 (no candidate: no lattice pose has it in its reach "
        "annulus, problem.md section 3).",
        [wp(0, (1.0, 0.0, 0.8)), wp(1, (1.1, 0.0, 0.8)), wp(2, (1.2, 0.0, 2.5)),
         wp(3, (1.3, 0.0, 0.8))],
        planner={"lattice": {"xy_step": 0.1, "heading_step": 0.2,
                             "region": {"x": [-0.5, 1.5], "y": [-0.8, 0.8]}}}))
    out.append(base(
        "reverse_drive",
        "The TCP, pointing forward and 45 deg down, backs away along -x at 0.25 m/s: the rover "
        "must reverse (turning round takes too long); with allow_reverse false it is infeasible.",
        [wp(t, (1.5 - 0.25 * t, 0.0, 0.7), quat=FORWARD_45_DOWN) for t in range(5)],
        start_base=[0.3, 0.1, 0.0],
        planner={"lattice": {"xy_step": 0.1, "heading_step": 0.2,
                             "region": {"x": [-1.0, 1.0], "y": [-0.6, 0.8]}}}))
    tiny_region = {"x": [-0.4, 0.8], "y": [-0.6, 0.6]}
    out.append(base(
        "tiny_lattice_line",
        "3 waypoints on a coarse 0.2 m / 8-heading lattice in a 1.2 x 1.2 m region: small enough "
        "for an exhaustive search to prove the DP optimal.",
        [wp(0, (1.0, 0.0, 0.8)), wp(1, (1.1, 0.0, 0.8)), wp(2, (1.2, 0.05, 0.8))],
        planner={"lattice": dict(TINY_LATTICE, region=tiny_region), "smoothing": {"enabled": False}}))
    out.append(base(
        "tiny_lattice_turn",
        "4 waypoints whose TCP turns by 1.2 rad on the coarse lattice: heading changes and "
        "turn-in-place moves in an exhaustively checkable DP.",
        [wp(2.0 * i, (1.0 * math.cos(0.4 * i) + 0.15 * math.sin(0.4 * i),
                      1.0 * math.sin(0.4 * i) - 0.15 * math.cos(0.4 * i), 0.8),
            quat=yaw_quat_down(0.4 * i)) for i in range(4)],
        planner={"lattice": dict(TINY_LATTICE, region=tiny_region), "smoothing": {"enabled": False}}))
    out.append(base(
        "tiny_lattice_constrained",
        "3 waypoints on the coarse lattice with a rock, a forbidden polygon, a target and a low "
        "sun, sigma 0.5: every node constraint active in an exhaustively checkable DP.",
        [wp(0, (1.0, 0.0, 0.8)), wp(1, (1.1, 0.1, 0.7)), wp(2, (1.2, 0.2, 0.6))],
        environment={
            "obstacles": [{"id": "rock", "shape": "sphere", "radius": 0.15, "p": [0.9, 0.55, 0.1]}],
            "forbidden_areas": {"polygons": [[[-0.5, -0.7], [0.1, -0.7], [0.1, -0.3], [-0.5, -0.3]]]},
            "sun": {"azimuth_deg": 250.0, "elevation_deg": 30.0},
            "target": {"p": [1.3, 0.2, 0.0]}},
        planner={"lattice": dict(TINY_LATTICE, region=tiny_region), "sigma": 0.5,
                 "smoothing": {"enabled": False}}))
    out.append(base(
        "tiny_lattice_two",
        "The smallest task: 2 waypoints on the coarse lattice with a start pose.",
        [wp(0, (1.0, 0.0, 0.8)), wp(1.5, (1.2, 0.0, 0.8))],
        start_base=[0.0, 0.0, 0.0],
        planner={"lattice": dict(TINY_LATTICE, region=tiny_region), "smoothing": {"enabled": False}}))
    out.extend(binding_scenarios())
    return out


def binding_scenarios():
    """One scenario per constraint that analog1_paper cannot show binding (tests/ddp/
    constraint_binding_test.cpp): planned with that constraint switched off, the DDP plan breaks
    it; with it on, the plan meets it at a higher optimum. No target (the cost is the squared
    joint velocities alone) unless said otherwise; smoothing off."""
    out = []
    start = [0.0, 0.0, 0.0]
    small = {"xy_step": 0.1, "heading_step": 0.2}
    # TCP fixed 0.5 m ahead of the arm mount, tool down, turning about the vertical: with the
    # base still only a7 moves, the cheapest way.
    def yaw_sweep(yaws):
        return [wp(float(i), (1.0, -0.15, 0.6), quat=yaw_quat_down(a)) for i, a in enumerate(yaws)]
    region = {"x": [-0.5, 0.5], "y": [-0.5, 0.5]}
    out.append(base(
        "bind_joint_limits",
        "The TCP stays put and turns 1.2 rad about the vertical; a7 is limited to +-0.5 rad "
        "(override). Turning the wrist alone is cheapest and leaves a7's range; with joint limits "
        "on, the base and the other joints must share the turn.",
        yaw_sweep([0.3 * i for i in range(5)]), start_base=start,
        robot={"arm": {"joints": {"a7": {"q_min": -0.5, "q_max": 0.5}}}},
        planner={"lattice": dict(small, region=region), "smoothing": {"enabled": False}}))
    out.append(base(
        "bind_velocity",
        "The TCP stays put and turns about the vertical at 0.4 rad/s; a7 may turn at 0.3 rad/s "
        "(override). Turning the wrist alone is cheapest and too fast; with velocity limits on, "
        "the base and the other joints must share the turn.",
        yaw_sweep([0.4 * i for i in range(5)]), start_base=start,
        robot={"arm": {"joints": {"a7": {"v_max": 0.3}}}},
        planner={"lattice": dict(small, region=region), "smoothing": {"enabled": False}}))
    out.append(base(
        "bind_acceleration",
        "The TCP stays put and turns about the vertical in jerks (0, 0.6, 0, 0.6 rad per "
        "second); a7 may accelerate at 0.3 rad/s^2 (override). Turning the wrist alone is "
        "cheapest and accelerates at 0.6 rad/s^2.",
        yaw_sweep([0.0, 0.0, 0.6, 0.6, 1.2, 1.2]), start_base=start,
        robot={"arm": {"joints": {"a7": {"a_max": 0.3}}}},
        planner={"lattice": dict(small, region=region), "smoothing": {"enabled": False}}))
    # The camera (0.40, 0.25, 1.20 in B, pitched 30 deg down) sees the target dead ahead on its
    # optical axis from the base pose (0, 0, 0): 1.2/tan 30 deg = 2.078 m ahead of it. From
    # there the TCP, kept at (0, -0.15, 0.6), is above the rover's deck, the tool 0.05 m from it.
    out.append(base(
        "bind_self_collision",
        "The TCP stays at (0, -0.15, 0.6), tool down; the base pose with the perfect view of the "
        "target (sigma 0.95) puts it above the rover's own deck, the tool within the collision "
        "margin of the chassis. With self collision on, the base must stand elsewhere.",
        [wp(float(i), (0.0, -0.15, 0.6)) for i in range(3)],
        environment={"target": {"p": [r(0.4 + 1.2 / math.tan(math.radians(30.0))), 0.25, 0.0]}},
        planner={"lattice": dict(small, region={"x": [-1.2, 1.2], "y": [-1.2, 1.2]}),
                 "smoothing": {"enabled": False}}))
    out.append(base(
        "bind_base_speed",
        "A straight TCP line along x at 0.4 m/s, faster than the base (0.3 m/s): without base "
        "limits the base follows the TCP; with them the arm must stretch. Base limits off make "
        "the relaxation dense, hence the small region.",
        [wp(t, (0.9 + 0.4 * t, -0.15, 0.8)) for t in range(4)], start_base=start,
        planner={"lattice": {"xy_step": 0.1, "heading_step": 0.4,
                             "region": {"x": [-0.1, 1.6], "y": [-0.3, 0.3]}},
                 "smoothing": {"enabled": False}}))
    turn = []
    for i in range(4):
        a = 3 * (2 * math.pi / 25) * i  # three heading steps of the 25-heading lattice
        x, y = 1.0 * math.cos(a) + 0.15 * math.sin(a), 1.0 * math.sin(a) - 0.15 * math.cos(a)
        turn.append(wp(float(i), (x, y, 0.8), quat=yaw_quat_down(a)))
    out.append(base(
        "bind_turn_rate",
        "The TCP sweeps around the base origin at 0.754 rad/s (three heading steps per second), faster than the base may turn "
        "(0.6 rad/s): without base limits the base turns with it; with them the arm takes the "
        "rest.",
        turn, start_base=start,
        planner={"lattice": {"xy_step": 0.1, "heading_step": 0.25,
                             "region": {"x": [-0.3, 0.3], "y": [-0.3, 0.3]}},
                 "smoothing": {"enabled": False}}))
    # The rotate_in_place task about a centre 0.6 m behind the base: a holonomic base would
    # turn about that centre (translating sideways and turning at once).
    orbit = []
    for i in range(5):
        a = 0.2 * i
        c, s = math.cos(a), math.sin(a)
        px, py = -0.6 + 1.6 * c + 0.15 * s, 1.6 * s - 0.15 * c
        orbit.append(wp(float(i), (px, py, 0.8), quat=yaw_quat_down(a)))
    out.append(base(
        "bind_rolling",
        "The TCP orbits a point 0.6 m behind the base, turning with it (0.2 rad/s): a holonomic "
        "base would orbit too, sliding sideways while it turns; with pure rolling on it must "
        "not.",
        orbit, start_base=start,
        planner={"lattice": dict(small, region={"x": [-0.7, 0.7], "y": [-0.4, 0.8]}),
                 "smoothing": {"enabled": False}}))
    return out


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(here, "..", "..", "scenarios"))
    args = ap.parse_args()
    for name, readme, doc in scenarios():
        folder = os.path.join(args.out, name)
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, "scenario.json"), "w") as f:
            f.write(dumps(doc))
        with open(os.path.join(folder, "README.md"), "w") as f:
            f.write(readme + "\n")


if __name__ == "__main__":
    main()
