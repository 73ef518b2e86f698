#!/usr/bin/env python3
"""Generate engine/schema/optiwb-scenario-1.schema.json (JSON Schema draft 2020-12 of
optiwb-scenario/1): edit the keys, descriptions, defaults and units here, then run
    python3 tools/make_scenarios/make_schema.py
The schema is checked against every scenario in scenarios/ by tests/io/schema_test.cpp.
"""
import os
import json
def num(desc, unit=None, default=None, **kw):
    d = {"type": "number", "description": desc + (" Unit: %s." % unit if unit else "")}
    if default is not None: d["default"] = default
    d.update(kw); return d
def integer(desc, default=None, **kw):
    d = {"type": "integer", "description": desc}
    if default is not None: d["default"] = default
    d.update(kw); return d
def boolean(desc, default):
    return {"type": "boolean", "description": desc, "default": default}
def ref(name, desc=None, **kw):
    d = {"$ref": "#/$defs/" + name}
    if desc: d["description"] = desc
    d.update(kw); return d
def obj(props, desc, required=None):
    d = {"type": "object", "description": desc, "properties": props, "additionalProperties": False}
    if required: d["required"] = required
    return d

defs = {
  "vec3": {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3,
           "description": "[x, y, z]. Unit: m."},
  "vec2": {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2,
           "description": "[x, y] in W. Unit: m."},
  "quat_wxyz": {"type": "array", "items": {"type": "number"}, "minItems": 4, "maxItems": 4,
                "description": "Unit quaternion [w, x, y, z]; |norm - 1| <= 1e-6 is normalised, beyond that an error.",
                "default": [1, 0, 0, 0]},
  "base_pose": {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3,
                "description": "Base pose [x (m), y (m), heading (rad)] in W."},
  "interval": {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2,
               "description": "[min, max], min <= max. Unit: m."},
  "pose_override": obj({"p": ref("vec3", "Position in the parent frame. Unit: m."),
                        "quat_wxyz": ref("quat_wxyz", "Orientation in the parent frame.")},
                       "A pose: any part given replaces the built-in one."),
  "joint_limits": obj({"q_min": num("Lower position limit.", "rad"),
                       "q_max": num("Upper position limit (> q_min).", "rad"),
                       "v_max": num("Velocity limit.", "rad/s", exclusiveMinimum=0),
                       "a_max": num("Acceleration limit.", "rad/s^2", exclusiveMinimum=0)},
                      "Limits of one arm joint; defaults: robot.md."),
  "body_override": obj({"radius": num("Radius (spheres, capsules, cylinders).", "m", exclusiveMinimum=0),
                        "vs_ground": boolean("Arm bodies: checked against the ground plane.", None),
                        "p0": ref("vec3", "Base bodies: first axis end point (box: centre) in B."),
                        "p1": ref("vec3", "Base cylinders/capsules: second axis end point in B."),
                        "size": ref("vec3", "Base boxes: full extents. Unit: m."),
                        "quat_wxyz": ref("quat_wxyz", "Base boxes: orientation in B.")},
                       "Replaces values of one built-in collision body (arm bodies: radius, vs_ground; base boxes: p0, size, quat_wxyz; other base bodies: p0, p1, radius)."),
  "waypoint": obj({"t": num("Time of the waypoint; strictly increasing.", "s"),
                   "p": ref("vec3", "TCP position in W. Unit: m."),
                   "quat_wxyz": ref("quat_wxyz", "TCP orientation in W (w x y z)."),
                   "q3": num("Value of joint a3 (the task fixes it).", "rad", 0.0)},
                  "A TCP pose at time t.", ["t", "p", "quat_wxyz"]),
  "obstacle": {
    "description": "A static obstacle in W.",
    "oneOf": [
      obj({"id": {"type": "string", "description": "Name (default obstacle<index>), unique."},
           "shape": {"const": "box"}, "size": ref("vec3", "Full extents, each > 0. Unit: m."),
           "p": ref("vec3", "Centre in W. Unit: m."), "quat_wxyz": ref("quat_wxyz", "Orientation.")},
          "Box.", ["shape", "size", "p"]),
      obj({"id": {"type": "string", "description": "Name, unique."}, "shape": {"const": "sphere"},
           "radius": num("Radius.", "m", exclusiveMinimum=0), "p": ref("vec3", "Centre in W. Unit: m.")},
          "Sphere.", ["shape", "radius", "p"]),
      obj({"id": {"type": "string", "description": "Name, unique."},
           "shape": {"enum": ["cylinder", "capsule"]},
           "radius": num("Radius.", "m", exclusiveMinimum=0),
           "p0": ref("vec3", "First axis end point (capsule: centre of an end sphere). Unit: m."),
           "p1": ref("vec3", "Second axis end point. Unit: m."),
           "p": ref("vec3", "Centre of the axis (with length and quat_wxyz). Unit: m."),
           "length": num("Axis (segment) length; > 0 for a cylinder.", "m", minimum=0),
           "quat_wxyz": ref("quat_wxyz", "Orientation whose z axis is the axis.")},
          "Cylinder or capsule: radius and either p0/p1 or p/length(/quat_wxyz).", ["shape", "radius"]),
      obj({"id": {"type": "string", "description": "Name, unique."}, "shape": {"const": "mesh"},
           "file": {"type": "string", "description": "STL file (binary or ASCII), relative to the scenario file."},
           "vertices": {"type": "array", "items": ref("vec3"), "minItems": 4,
                        "description": "Vertices in the mesh frame (at least 4, not coplanar). Unit: m."},
           "p": ref("vec3", "Position of the mesh frame in W (default origin). Unit: m."),
           "quat_wxyz": ref("quat_wxyz", "Orientation of the mesh frame in W.")},
          "Convex mesh: the convex hull of an STL file's or a list's vertices (exactly one of file, vertices).", ["shape"]),
    ]},
  "occupancy_map": {
    "description": "An occupancy map of forbidden cells.",
    "oneOf": [
      obj({"yaml": {"type": "string", "description": "ROS map_server YAML file (image: PGM P5/P2, resolution, origin [x, y, 0], negate, occupied_thresh, free_thresh, mode trinary|scale), relative to the scenario file."}},
          "A map_server map file.", ["yaml"]),
      obj({"resolution": num("Cell size.", "m", exclusiveMinimum=0),
           "origin": {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3,
                      "description": "[x, y, yaw] of the lower-left corner of cell (0, 0); yaw must be 0. Unit: m, rad."},
           "width": integer("Cells along x.", minimum=1), "height": integer("Cells along y.", minimum=1),
           "data": {"type": "array", "items": {"type": "integer", "minimum": -1, "maximum": 100},
                    "description": "width*height values, row-major from the bottom row: 0 free .. 100 occupied, -1 unknown."},
           "occupied_thresh": num("Occupancy above which a cell is occupied.", None, 0.65, minimum=0, maximum=1),
           "free_thresh": num("Occupancy below which a cell is free (cells in between are unknown, hence forbidden).", None, 0.196, minimum=0, maximum=1)},
          "Inline grid (ROS OccupancyGrid layout).", ["resolution", "origin", "width", "height", "data"]),
    ]},
}

robot = obj({
  "model": {"type": "string", "enum": ["analog1_iiwa14"], "default": "analog1_iiwa14",
            "description": "Built-in robot model (robot.md)."},
  "overrides": obj({
    "base": obj({"v_max": num("Path speed limit.", "m/s", 0.3, exclusiveMinimum=0),
                 "omega_max": num("Heading rate limit.", "rad/s", 0.6, exclusiveMinimum=0),
                 "a_max": num("Path acceleration limit (with base_acceleration).", "m/s^2", 0.3, exclusiveMinimum=0),
                 "alpha_max": num("Heading acceleration limit (with base_acceleration).", "rad/s^2", 0.6, exclusiveMinimum=0),
                 "envelope": obj({k: num("Rover envelope bound in B (footprint rectangle).", "m") for k in ["x_min", "x_max", "y_min", "y_max"]},
                                 "Axis-aligned rover envelope in B; default x [-0.65, 0.65], y [-0.55, 0.55].")},
                "Base limits."),
    "arm": obj({"joints": obj({"a%d" % i: ref("joint_limits") for i in range(1, 8)},
                              "Per-joint limits, by joint name."),
                "d": obj({"a%d" % i: num("DH link offset d of joint a%d." % i, "m", exclusiveMinimum=0) for i in (1, 3, 5, 7)},
                         "DH offsets of the odd joints (0.36, 0.42, 0.40, 0.126 by default); the others are fixed by the closed-form IK."),
                "mount": ref("pose_override", "Arm mount M (link_0) in B; default p (0.50, -0.15, 0.55), identity.")},
               "Arm data."),
    "tool": obj({"length": num("TCP offset from the flange along flange z.", "m", 0.15, minimum=0),
                 "radius": num("Radius of the tool body (capsule flange to TCP).", "m", 0.05, exclusiveMinimum=0)},
                "The sampling tool."),
    "camera": obj({"p": ref("vec3", "Camera origin in B; default (0.40, 0.25, 1.20). Unit: m."),
                   "quat_wxyz": ref("quat_wxyz", "Camera orientation in B (x = optical axis); default Ry(30 deg)."),
                   "focal_length": num("Pinhole focal length.", "m", 0.008, exclusiveMinimum=0),
                   "sensor_width": num("Sensor width.", "m", 0.0064, exclusiveMinimum=0),
                   "sensor_height": num("Sensor height.", "m", 0.0048, exclusiveMinimum=0)},
                  "Navigation camera."),
    "bodies": {"type": "object", "description": "Collision bodies by name (link01, upper_arm, elbow, forearm, wrist_centre, wrist, tool, chassis, wheel_fl, wheel_fr, wheel_rl, wheel_rr, mast, camera_head).",
               "additionalProperties": ref("body_override")},
  }, "Values replacing the built-in model's (robot.md); unknown keys are errors."),
}, "The robot.")

task = obj({
  "waypoints": {"type": "array", "items": ref("waypoint"), "minItems": 2,
                "description": "N >= 2 TCP poses at strictly increasing times."},
  "start_base": ref("base_pose", "Rover pose at t_0 (layer 0 is this exact pose); default free."),
  "goal_base": ref("base_pose", "Rover pose at the last waypoint; default free."),
}, "The task: TCP trajectory and optional base end poses.", ["waypoints"])

environment = obj({
  "obstacles": {"type": "array", "items": ref("obstacle"), "description": "Static obstacles; default none."},
  "forbidden_areas": obj({
     "polygons": {"type": "array", "description": "Simple polygons in W (boundary forbidden); default none.",
                  "items": {"type": "array", "items": ref("vec2"), "minItems": 3}},
     "occupancy_map": {"description": "One map or a list of maps.",
                       "anyOf": [ref("occupancy_map"), {"type": "array", "items": ref("occupancy_map")}]}},
     "Areas the base point (or footprint) must stay out of."),
  "sun": obj({"azimuth_deg": num("Sun azimuth, clockwise from north (+y) toward east (+x).", "deg"),
              "elevation_deg": num("Sun elevation above the horizon; <= 0: target unlit, no shadow check.", "deg", minimum=-90, maximum=90),
              "ray_length": num("Length of the target-to-sun segment checked for shadow.", "m", 50.0, exclusiveMinimum=0)},
             "The sun; default none (no shadow constraint).", ["azimuth_deg", "elevation_deg"]),
  "target": obj({"p": ref("vec3", "Target position in W. Unit: m.")},
                "The target the camera watches and the robot must not shade; default none.", ["p"]),
}, "The environment; default empty.")

constraints = obj({k: boolean("Switch constraint %s of problem.md section 4 on or off." % k, True)
                   for k in ["joint_limits", "velocity", "acceleration", "base_limits", "rolling",
                             "self_collision", "environment_collision", "forbidden_areas", "shadow"]},
                  "Constraint switches (false switches one off, for studies and tests).")

planner = obj({
  "lattice": obj({"xy_step": num("Lattice step along x and y (anchored at the origin).", "m", 0.1, exclusiveMinimum=0),
                  "heading_step": num("Nominal heading step; N_h = round(2 pi / step).", "rad", 0.2, exclusiveMinimum=0, maximum=6.283185307179586),
                  "region": obj({"x": ref("interval", "[x_min, x_max]. Unit: m."), "y": ref("interval", "[y_min, y_max]. Unit: m.")},
                                "Base region clipping the lattice; default the task's ground projection grown by the arm's reach plus 0.5 m.", ["x", "y"])},
                 "The DP lattice; refused when its estimated memory exceeds the budget."),
  "sigma": num("Weight of the target-visibility cost (1 - sigma: squared joint velocities).", None, 0.95, minimum=0, maximum=1),
  "base_motion": {"type": "string", "enum": ["turn_in_place", "arc"], "default": "turn_in_place",
                  "description": "Base motion model between waypoints."},
  "allow_reverse": boolean("Allow driving backwards.", True),
  "rolling_tolerance": num("Admitted lateral displacement per interval; default xy_step / 2.", "m", minimum=0),
  "footprint": {"type": "string", "enum": ["point", "rectangle"], "default": "point",
                "description": "What must stay out of forbidden areas: the base point or the rover envelope."},
  "collision_margin": num("Minimum separation of checked bodies.", "m", 0.02, minimum=0),
  "joint_limit_margin": num("Arm position limits shrunk by this.", "rad", 0.0, minimum=0),
  "shadow_ignore_tool": boolean("The tool may shade the target.", False),
  "base_acceleration": boolean("Enforce base acceleration limits.", False),
  "constraints": constraints,
  "smoothing": obj({"enabled": boolean("Run the optimal interpolation stage.", True),
                    "samples_per_interval": integer("Constraint samples per waypoint interval.", 10, minimum=1),
                    "rest_to_rest": boolean("Arm velocity zero at both ends.", True),
                    "tcp_tolerance": num("TCP distance from the task between waypoints.", "m", 0.02, exclusiveMinimum=0),
                    "ipopt": obj({"max_iter": integer("Ipopt iteration limit.", 500, minimum=1),
                                  "tol": num("Ipopt tol.", None, 1e-8, exclusiveMinimum=0)}, "Ipopt options.")},
                   "Optimal interpolation (problem.md section 6)."),
  "output_rate_hz": num("Sample rate of the smoothed trajectory (plus every waypoint time).", "Hz", 10.0, exclusiveMinimum=0),
  "threads": integer("Worker threads; 0: all cores.", 0, minimum=0),
  "time_limit_s": num("Wall-clock limit of a plan.", "s", 60, exclusiveMinimum=0),
  "memory_budget_mb": num("Memory budget of the DP; 0: half the physical memory.", "MiB", 0, minimum=0),
}, "Planner settings.")

schema = {
  "$schema": "https://json-schema.org/draft/2020-12/schema",
  "$id": "optiwb-scenario-1.schema.json",
  "title": "optiwb-scenario/1",
  "description": "Scenario file of the optiwb planner (shared/spec/files.md, docs/files.md). SI units, radians unless a key ends in _deg. Every number must be finite with |x| <= 1e9.",
  "type": "object",
  "additionalProperties": False,
  "required": ["format", "task"],
  "properties": {
    "$schema": {"type": "string", "description": "Optional schema reference for editors; ignored."},
    "format": {"const": "optiwb-scenario/1", "description": "File format and version."},
    "name": {"type": "string", "description": "Scenario name, copied into the result; default the scenario file's folder name."},
    "description": {"type": "string", "description": "Free text; ignored by the planner."},
    "robot": robot, "task": task, "environment": environment, "planner": planner,
  },
  "$defs": defs,
}
def clean(o):
    if isinstance(o, dict):
        return {k: clean(v) for k, v in o.items() if not (k == "default" and v is None)}
    if isinstance(o, list): return [clean(v) for v in o]
    return o
OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "engine", "schema",
                   "optiwb-scenario-1.schema.json")
with open(OUT, "w") as f:
    json.dump(clean(schema), f, indent=2)
    f.write("\n")
