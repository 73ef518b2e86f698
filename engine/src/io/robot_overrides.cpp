#include "io/robot_overrides.hpp"

#include "io/json_input.hpp"

namespace owb::io {
namespace {

constexpr const char* kArmJoints[] = {"a1", "a2", "a3", "a4", "a5", "a6", "a7"};

// {"p": [x, y, z], "quat_wxyz": [w, x, y, z]}: each optional, replacing that part of X.
void ReadPose(const Object& o, Eigen::Isometry3d* X) {
  if (o.Has("p")) X->translation() = AsVec3(o.json().at("p"), o.PathOf("p"));
  if (o.Has("quat_wxyz")) {
    X->linear() = AsQuatWxyz(o.json().at("quat_wxyz"), o.PathOf("quat_wxyz")).toRotationMatrix();
  }
}

void ReadBase(const Object& o, RobotModel* robot) {
  BaseLimits& b = robot->base;
  b.v_max = o.Positive("v_max", b.v_max);
  b.omega_max = o.Positive("omega_max", b.omega_max);
  b.a_max = o.Positive("a_max", b.a_max);
  b.alpha_max = o.Positive("alpha_max", b.alpha_max);
  if (o.Has("envelope")) {
    const Object e(o.json().at("envelope"), o.PathOf("envelope"),
                   {"x_min", "x_max", "y_min", "y_max"});
    Envelope& env = robot->envelope;
    env.x_min = e.Number("x_min", env.x_min);
    env.x_max = e.Number("x_max", env.x_max);
    env.y_min = e.Number("y_min", env.y_min);
    env.y_max = e.Number("y_max", env.y_max);
    if (!(env.x_min < env.x_max && env.y_min < env.y_max)) {
      Fail(e.path(), "needs x_min < x_max and y_min < y_max");
    }
  }
}

void ReadArm(const Object& o, RobotModel* robot) {
  if (o.Has("joints")) {
    const Object joints(o.json().at("joints"), o.PathOf("joints"),
                        {"a1", "a2", "a3", "a4", "a5", "a6", "a7"});
    for (int j = 0; j < kern::kArmDof; ++j) {
      if (!joints.Has(kArmJoints[j])) continue;
      const Object lim(joints.json().at(kArmJoints[j]), joints.PathOf(kArmJoints[j]),
                       {"q_min", "q_max", "v_max", "a_max"});
      ArmJointLimits& l = robot->joints[j];
      l.q_min = lim.Number("q_min", l.q_min);
      l.q_max = lim.Number("q_max", l.q_max);
      l.v_max = lim.Positive("v_max", l.v_max);
      l.a_max = lim.Positive("a_max", l.a_max);
      if (!(l.q_min < l.q_max)) {
        Fail(lim.path(), "needs q_min < q_max (got " + Num(l.q_min) + ", " + Num(l.q_max) + ")");
      }
    }
  }
  if (o.Has("d")) {
    // Only the link offsets of the odd joints are free: the closed-form IK needs the rest.
    const Object d(o.json().at("d"), o.PathOf("d"), {"a1", "a3", "a5", "a7"});
    for (int j = 0; j < kern::kArmDof; j += 2) {
      robot->dh[j].d = d.Positive(kArmJoints[j], robot->dh[j].d);
    }
  }
  if (o.Has("mount")) {
    const Object m(o.json().at("mount"), o.PathOf("mount"), {"p", "quat_wxyz"});
    ReadPose(m, &robot->X_BM);
  }
}

void ReadTool(const Object& o, RobotModel* robot) {
  robot->tool_length = o.NonNegative("length", robot->tool_length);
  if (o.Has("radius")) {
    const int tool = robot->BodyIndex("tool");
    if (tool < 0) Fail(o.PathOf("radius"), "the model has no body \"tool\"");
    robot->bodies[tool].radius = o.Positive("radius", 0.0);
  }
}

void ReadCamera(const Object& o, RobotModel* robot) {
  CameraModel& c = robot->camera;
  ReadPose(o, &c.X_BC);
  c.focal_length = o.Positive("focal_length", c.focal_length);
  c.sensor_width = o.Positive("sensor_width", c.sensor_width);
  c.sensor_height = o.Positive("sensor_height", c.sensor_height);
}

void ReadBodies(const nlohmann::json& j, const std::string& path, RobotModel* robot) {
  if (!j.is_object()) Fail(path, "must be an object, not " + TypeName(j));
  for (const auto& [name, value] : j.items()) {
    const int index = robot->BodyIndex(name);
    if (index < 0) Fail(Key(path, name), "unknown body of model " + robot->id);
    Body& b = robot->bodies[index];
    const std::string bpath = Key(path, name);
    if (b.attachment == Attachment::kArm) {
      // Arm bodies are spanned between skeleton points: only their size is data.
      const Object o(value, bpath, {"radius", "vs_ground"});
      b.radius = o.Positive("radius", b.radius);
      b.vs_ground = o.Bool("vs_ground", b.vs_ground);
    } else if (b.shape == ShapeKind::kBox) {
      const Object o(value, bpath, {"p0", "size", "quat_wxyz"});
      if (o.Has("p0")) b.p0_B = b.p1_B = AsVec3(value.at("p0"), o.PathOf("p0"));
      if (o.Has("size")) {
        b.size = AsVec3(value.at("size"), o.PathOf("size"));
        if (!(b.size.minCoeff() > 0.0)) Fail(o.PathOf("size"), "every extent must be > 0");
      }
      if (o.Has("quat_wxyz")) {
        b.R_B = AsQuatWxyz(value.at("quat_wxyz"), o.PathOf("quat_wxyz")).toRotationMatrix();
      }
    } else {
      const Object o(value, bpath, {"p0", "p1", "radius"});
      if (o.Has("p0")) b.p0_B = AsVec3(value.at("p0"), o.PathOf("p0"));
      if (o.Has("p1")) b.p1_B = AsVec3(value.at("p1"), o.PathOf("p1"));
      if (b.shape == ShapeKind::kSphere) b.p1_B = b.p0_B;
      b.radius = o.Positive("radius", b.radius);
    }
  }
}

}  // namespace

void ApplyRobotOverrides(const nlohmann::json& j, const std::string& path, RobotModel* robot) {
  const Object o(j, path, {"base", "arm", "tool", "camera", "bodies"});
  if (o.Has("base")) {
    ReadBase(Object(j.at("base"), o.PathOf("base"),
                    {"v_max", "omega_max", "a_max", "alpha_max", "envelope"}),
             robot);
  }
  if (o.Has("arm")) ReadArm(Object(j.at("arm"), o.PathOf("arm"), {"joints", "d", "mount"}), robot);
  if (o.Has("tool")) ReadTool(Object(j.at("tool"), o.PathOf("tool"), {"length", "radius"}), robot);
  if (o.Has("camera")) {
    ReadCamera(Object(j.at("camera"), o.PathOf("camera"),
                      {"p", "quat_wxyz", "focal_length", "sensor_width", "sensor_height"}),
               robot);
  }
  if (o.Has("bodies")) ReadBodies(j.at("bodies"), o.PathOf("bodies"), robot);
  const std::string invalid = robot->Validate();
  if (!invalid.empty()) Fail(path, "the overridden model is invalid: " + invalid);
}

}  // namespace owb::io
