#!/usr/bin/env python3
"""Generate tests/data/broken/: deliberately broken scenarios, each with the exact message that
`optiwb check-scenario scenario.json` (run inside the folder) must print on stderr, exit code 2.

    python3 tools/make_scenarios/make_broken_corpus.py [--out tests/data/broken]

Every case is one mutation of a small valid scenario (BASE) or a raw text, plus the files it
needs; its expected message is written here by hand, never produced by the program under test.
"""
import argparse
import copy
import json
import os
import shutil
import struct

BASE = {
    "format": "optiwb-scenario/1",
    "name": "broken",
    "task": {"waypoints": [
        {"t": 0.0, "p": [1.0, 0.0, 0.8], "quat_wxyz": [0.0, 0.0, 1.0, 0.0], "q3": 0.0},
        {"t": 1.0, "p": [1.1, 0.0, 0.8], "quat_wxyz": [0.0, 0.0, 1.0, 0.0], "q3": 0.0},
        {"t": 2.0, "p": [1.2, 0.0, 0.8], "quat_wxyz": [0.0, 0.0, 1.0, 0.0], "q3": 0.0},
        {"t": 3.0, "p": [1.3, 0.0, 0.8], "quat_wxyz": [0.0, 0.0, 1.0, 0.0], "q3": 0.0}]},
    "planner": {"lattice": {"xy_step": 0.1, "heading_step": 0.2,
                            "region": {"x": [-0.5, 1.5], "y": [-0.8, 0.8]}}},
}

GOOD_YAML = "image: map.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n" \
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n"
GOOD_PGM = b"P5\n4 3\n255\n" + bytes([255] * 12)

CASES = []


def with_obstacle(obstacle):
    def mutate(d):
        d["environment"] = {"obstacles": [obstacle]}
    return mutate


def with_forbidden(forbidden):
    def mutate(d):
        d["environment"] = {"forbidden_areas": forbidden}
    return mutate


def add(name, expected, mutate, files=None):
    CASES.append((name, mutate, expected, files or {}))


W = "task.waypoints"
add("syntax_error", "parse error at line 2, column 14: syntax error while parsing value - "
    "unexpected ','; expected '[', '{', or a literal",
    '{ "format": "optiwb-scenario/1",\n  "task": [1,, 2] }\n')
add("number_overflow", "line 1, column 57: number overflow parsing '1e400'",
    '{ "format": "optiwb-scenario/1", "task": { "waypoints": 1e400 } }\n')
add("duplicate_key", W + "[1].t: duplicate key",
    '{ "format": "optiwb-scenario/1",\n  "task": { "waypoints": [\n'
    '    { "t": 0, "p": [1, 0, 0.8], "quat_wxyz": [0, 0, 1, 0] },\n'
    '    { "t": 1, "t": 2, "p": [1.1, 0, 0.8], "quat_wxyz": [0, 0, 1, 0] } ] } }\n')
add("root_not_object", "must be an object, not array", "[1, 2, 3]\n")
add("wrong_format", 'format: must be "optiwb-scenario/1" (got "optiwb-scenario/2")',
    lambda d: d.update(format="optiwb-scenario/2"))
add("missing_format", "format: missing required key", lambda d: d.pop("format"))
add("missing_task", "task: missing required key", lambda d: d.pop("task"))
add("unknown_top_key", "planer: unknown key (allowed: $schema, format, name, description, robot, "
    "task, environment, planner)", lambda d: d.update(planer={}))
add("one_waypoint", W + ": needs at least 2 waypoints (got 1)",
    lambda d: d["task"].update(waypoints=d["task"]["waypoints"][:1]))
add("waypoints_not_array", W + ": must be an array, not object",
    lambda d: d["task"].update(waypoints={"t": 0}))
add("times_not_increasing", W + "[2].t: times must be strictly increasing (0.5 after 1)",
    lambda d: d["task"]["waypoints"][2].update(t=0.5))
add("times_equal", W + "[1].t: times must be strictly increasing (0 after 0)",
    lambda d: d["task"]["waypoints"][1].update(t=0.0))
add("non_unit_quaternion", W + "[3].quat_wxyz: not a unit quaternion (norm 0.70710678, "
    "tolerance 1e-06)", lambda d: d["task"]["waypoints"][3].update(quat_wxyz=[0.5, 0.5, 0, 0]))
add("quaternion_three_values", W + "[0].quat_wxyz: must have exactly 4 elements (got 3)",
    lambda d: d["task"]["waypoints"][0].update(quat_wxyz=[0, 1, 0]))
add("position_not_number", W + "[0].p[1]: must be a number, not string",
    lambda d: d["task"]["waypoints"][0].update(p=[1.0, "0", 0.8]))
add("waypoint_missing_t", W + "[2].t: missing required key",
    lambda d: d["task"]["waypoints"][2].pop("t"))
add("waypoint_unknown_key", W + "[0].q4: unknown key (allowed: t, p, quat_wxyz, q3)",
    lambda d: d["task"]["waypoints"][0].update(q4=0.0))
add("huge_number", W + "[1].p[0]: number out of range (|x| > 1e+09)",
    lambda d: d["task"]["waypoints"][1].update(p=[1e20, 0.0, 0.8]))
add("start_base_short", "task.start_base: must have exactly 3 elements (got 2)",
    lambda d: d["task"].update(start_base=[0.0, 0.0]))
add("sigma_out_of_range", "planner.sigma: must be in [0, 1] (got 1.5)",
    lambda d: d["planner"].update(sigma=1.5))
add("negative_xy_step", "planner.lattice.xy_step: must be > 0 (got -0.1)",
    lambda d: d["planner"]["lattice"].update(xy_step=-0.1))
add("zero_heading_step", "planner.lattice.heading_step: must be > 0 (got 0)",
    lambda d: d["planner"]["lattice"].update(heading_step=0))
add("region_min_above_max", "planner.lattice.region.x: needs min <= max (got [2, 1])",
    lambda d: d["planner"]["lattice"]["region"].update(x=[2.0, 1.0]))
add("lattice_absurd_step", "planner.lattice: lattice too large: up to 3.2e+12 candidate poses "
    "per waypoint (xy_step 1e-06 m, 1 headings), more than 2e+08; use a coarser xy_step or "
    "heading_step", lambda d: d["planner"]["lattice"].update(xy_step=1e-6, heading_step=6.0))
add("region_far_from_origin", "planner.lattice: region too far from the origin for this "
    "xy_step (|x| / xy_step = 5e+09 > 1e+09)",
    lambda d: d["planner"]["lattice"]["region"].update(x=[5e8, 5e8 + 2.0]))
add("base_motion_unknown", 'planner.base_motion: must be one of "turn_in_place", "arc" '
    '(got "spline")', lambda d: d["planner"].update(base_motion="spline"))
add("threads_negative", "planner.threads: must be >= 0 (got -2)",
    lambda d: d["planner"].update(threads=-2))
add("samples_not_integer", "planner.smoothing.samples_per_interval: must be an integer, not a "
    "fractional number", lambda d: d["planner"].update(smoothing={"samples_per_interval": 2.5}))
add("bool_as_string", "planner.allow_reverse: must be a boolean, not string",
    lambda d: d["planner"].update(allow_reverse="yes"))
add("constraint_unknown", "planner.constraints.shade: unknown key (allowed: joint_limits, "
    "velocity, acceleration, base_limits, rolling, self_collision, environment_collision, "
    "forbidden_areas, shadow)", lambda d: d["planner"].update(constraints={"shade": False}))
add("unknown_robot_model", 'robot.model: unknown robot model "ur5" (built in: analog1_iiwa14)',
    lambda d: d.update(robot={"model": "ur5"}))
add("override_unknown_key", "robot.overrides.base.vmax: unknown key (allowed: v_max, omega_max, "
    "a_max, alpha_max, envelope)", lambda d: d.update(robot={"overrides": {"base": {"vmax": 1}}}))
add("override_joint_limits_swapped", "robot.overrides.arm.joints.a2: needs q_min < q_max "
    "(got 1, -1)", lambda d: d.update(robot={"overrides": {"arm": {"joints": {
        "a2": {"q_min": 1.0, "q_max": -1.0}}}}}))
add("override_unknown_body", "robot.overrides.bodies.antenna: unknown body of model "
    "analog1_iiwa14", lambda d: d.update(robot={"overrides": {"bodies": {"antenna": {}}}}))
def binary_stl(count, facets_bytes):
    return b"binary stl".ljust(80, b" ") + struct.pack("<I", count) + facets_bytes


ONE_FACET = struct.pack("<12fH", 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0)


O = "environment.obstacles[0]"
add("obstacle_unknown_shape", O + '.shape: must be one of "box", "sphere", "cylinder", '
    '"capsule", "mesh" (got "cube")', with_obstacle({"shape": "cube", "p": [0, 0, 0]}))
add("sphere_negative_radius", O + ".radius: must be > 0 (got -0.2)",
    with_obstacle({"shape": "sphere", "radius": -0.2, "p": [2, 0, 0]}))
add("box_missing_size", O + ".size: missing required key",
    with_obstacle({"shape": "box", "p": [2, 0, 0]}))
add("box_zero_extent", O + ".size: every extent must be > 0",
    with_obstacle({"shape": "box", "size": [1, 0, 1], "p": [2, 0, 0]}))
add("cylinder_both_forms", O + ": give either p0/p1 or p/length/quat_wxyz, not both",
    with_obstacle({"shape": "cylinder", "radius": 0.1, "p0": [2, 0, 0], "p1": [2, 0, 1],
                   "length": 1.0}))
add("cylinder_zero_axis", O + ": cylinder axis has zero length (p0 = p1)",
    with_obstacle({"shape": "cylinder", "radius": 0.1, "p0": [2, 0, 0], "p1": [2, 0, 0]}))
add("capsule_non_unit_quaternion", O + ".quat_wxyz: not a unit quaternion (norm 2, "
    "tolerance 1e-06)", with_obstacle({"shape": "capsule", "radius": 0.1, "p": [2, 0, 0.5],
                                       "length": 1.0, "quat_wxyz": [2, 0, 0, 0]}))
add("mesh_file_and_vertices", O + ": a mesh needs exactly one of file or vertices",
    with_obstacle({"shape": "mesh", "file": "rock.stl", "vertices": [[0, 0, 0]]}))
add("mesh_flat_vertices", O + ".vertices: degenerate mesh: all vertices are coplanar (no volume)",
    with_obstacle({"shape": "mesh", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]}))
add("mesh_not_stl", O + ".file: ./rock.obj: only STL meshes (binary or ASCII) are supported",
    with_obstacle({"shape": "mesh", "file": "rock.obj"}), {"rock.obj": b"v 0 0 0\n"})
add("mesh_file_missing", O + ".file: ./nothere.stl: cannot open the file",
    with_obstacle({"shape": "mesh", "file": "nothere.stl"}))
add("mesh_stl_truncated", O + ".file: ./rock.stl: truncated binary STL: the header announces 2 "
    "facets (184 bytes) but the file has 144 bytes; facet 1 is cut at byte offset 134",
    with_obstacle({"shape": "mesh", "file": "rock.stl"}),
    {"rock.stl": binary_stl(2, ONE_FACET + bytes(10))})
add("mesh_stl_ascii_bad_number", O + ".file: ./rock.stl:4: bad number '0.x'",
    with_obstacle({"shape": "mesh", "file": "rock.stl", "p": [3, 0, 0]}),
    {"rock.stl": b"solid r\nfacet normal 0 0 1\nouter loop\nvertex 0.x 0 0\n"})
add("duplicate_obstacle_id", 'environment.obstacles[1].id: duplicate obstacle id "rock"',
    lambda d: d.update(environment={"obstacles": [
        {"id": "rock", "shape": "sphere", "radius": 0.2, "p": [2, 0, 0]},
        {"id": "rock", "shape": "sphere", "radius": 0.3, "p": [3, 0, 0]}]}))
F = "environment.forbidden_areas"
add("polygon_two_vertices", F + ".polygons[0]: must have at least 3 elements (got 2)",
    with_forbidden({"polygons": [[[0, 0], [1, 0]]]}))
add("polygon_bow_tie", F + ".polygons[0]: not a simple polygon (edges 0 and 2 intersect)",
    with_forbidden({"polygons": [[[0, 0], [2, 2], [2, 0], [0, 1]]]}))
add("polygon_vertex_3d", F + ".polygons[0][1]: must have exactly 2 elements (got 3)",
    with_forbidden({"polygons": [[[0, 0], [1, 0, 0], [1, 1]]]}))
M = F + ".occupancy_map"
add("map_yaml_missing", M + ": ./nomap.yaml: cannot read the file",
    with_forbidden({"occupancy_map": {"yaml": "nomap.yaml"}}))
add("map_yaml_malformed", M + ": ./map.yaml: line 3: expected 'key: value'",
    with_forbidden({"occupancy_map": {"yaml": "map.yaml"}}),
    {"map.yaml": b"image: map.pgm\nresolution: 0.1\norigin [0, 0, 0]\n", "map.pgm": GOOD_PGM})
add("map_yaml_rotated", M + ": ./map.yaml: line 3: origin: yaw must be 0 (got 0.5); rotated "
    "maps are not supported", with_forbidden({"occupancy_map": {"yaml": "map.yaml"}}),
    {"map.yaml": GOOD_YAML.replace("[0.0, 0.0, 0.0]", "[0.0, 0.0, 0.5]").encode(),
     "map.pgm": GOOD_PGM})
add("map_yaml_bad_resolution", M + ": ./map.yaml: line 2: resolution: not a number ('fine')",
    with_forbidden({"occupancy_map": {"yaml": "map.yaml"}}),
    {"map.yaml": GOOD_YAML.replace("0.1", "fine").encode(), "map.pgm": GOOD_PGM})
add("map_png_image", M + ": ./map.yaml: line 1: image: only PGM images (P5, P2) are supported "
    "(got 'map.png')", with_forbidden({"occupancy_map": {"yaml": "map.yaml"}}),
    {"map.yaml": GOOD_YAML.replace("map.pgm", "map.png").encode()})
add("map_pgm_truncated", M + ": ./map.pgm: byte 16: image data truncated (expected 12 bytes of "
    "raster, got 5)", with_forbidden({"occupancy_map": {"yaml": "map.yaml"}}),
    {"map.yaml": GOOD_YAML.encode(), "map.pgm": GOOD_PGM[:16]})
add("map_pgm_bad_magic", M + ": ./map.pgm: byte 0: not a PGM image (expected magic P5 or P2)",
    with_forbidden({"occupancy_map": {"yaml": "map.yaml"}}),
    {"map.yaml": GOOD_YAML.encode(), "map.pgm": b"P6\n4 3\n255\n" + bytes(36)})
add("map_pgm_ascii_over_maxval", M + ": ./map.pgm: byte 17: pixel value 300 > maxval",
    with_forbidden({"occupancy_map": {"yaml": "map.yaml"}}),
    {"map.yaml": GOOD_YAML.encode(), "map.pgm": b"P2\n2 2\n255\n0 255 300 0\n"})
add("map_inline_wrong_count", M + ".data: must have exactly 6 elements (got 5)",
    with_forbidden({"occupancy_map": {"resolution": 0.1, "origin": [0, 0, 0], "width": 3,
                                      "height": 2, "data": [0, 0, 0, 100, 0]}}))
add("map_inline_bad_value", M + ".data[2]: must be -1 (unknown) or in [0, 100] (got 101)",
    with_forbidden({"occupancy_map": {"resolution": 0.1, "origin": [0, 0, 0], "width": 2,
                                      "height": 2, "data": [0, 100, 101, -1]}}))
add("map_thresholds_swapped", M + ": needs 0 <= free_thresh < occupied_thresh <= 1 (got "
    "free_thresh 0.7, occupied_thresh 0.3)",
    with_forbidden({"occupancy_map": {"resolution": 0.1, "origin": [0, 0, 0], "width": 1,
                                      "height": 1, "data": [0], "occupied_thresh": 0.3,
                                      "free_thresh": 0.7}}))
add("sun_elevation_out_of_range", "environment.sun.elevation_deg: must be in [-90, 90] (got 95)",
    lambda d: d.update(environment={"sun": {"azimuth_deg": 10, "elevation_deg": 95}}))
add("sun_missing_azimuth", "environment.sun.azimuth_deg: missing required key",
    lambda d: d.update(environment={"sun": {"elevation_deg": 30}}))
add("target_not_array", "environment.target.p: must be an array, not string",
    lambda d: d.update(environment={"target": {"p": "here"}}))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(here, "..", "..", "tests", "data", "broken"))
    args = ap.parse_args()
    if os.path.isdir(args.out):
        shutil.rmtree(args.out)
    for name, mutate, expected, files in CASES:
        folder = os.path.join(args.out, name)
        os.makedirs(folder)
        if isinstance(mutate, str):
            text = mutate
        else:
            doc = copy.deepcopy(BASE)
            mutate(doc)
            text = json.dumps(doc, indent=2) + "\n"
        with open(os.path.join(folder, "scenario.json"), "w") as f:
            f.write(text)
        with open(os.path.join(folder, "expected.txt"), "w") as f:
            f.write("scenario.json: " + expected + "\n")
        for fname, content in files.items():
            with open(os.path.join(folder, fname), "wb") as f:
                f.write(content)
    print("%d cases in %s" % (len(CASES), args.out))


if __name__ == "__main__":
    main()
