// The environment part of the scenario reader (files.md: shapes, forbidden areas, sun, target).
#include "io/environment_reader.hpp"

#include <cmath>
#include <numbers>
#include <set>

#include "io/json_input.hpp"
#include "io/mesh_file.hpp"
#include "io/occupancy_map.hpp"

namespace owb::io {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Rotation whose z axis is `axis` (unit): the frame of a cylinder or capsule.
Eigen::Matrix3d AxisFrame(const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
}

Eigen::Isometry3d PoseOf(const Object& o, bool p_required) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (p_required || o.Has("p")) X.translation() = AsVec3(o.Required("p"), o.PathOf("p"));
  if (o.Has("quat_wxyz")) {
    X.linear() = AsQuatWxyz(o.json().at("quat_wxyz"), o.PathOf("quat_wxyz")).toRotationMatrix();
  }
  return X;
}

// Cylinder and capsule: radius and either p0/p1 or p + length + orientation (z = axis).
void ReadSegmentShape(const Object& o, bool cylinder, Obstacle* ob) {
  (void)o.Required("radius");
  ob->radius = o.Positive("radius", 0.0);
  const bool ends = o.Has("p0") || o.Has("p1");
  const bool centred = o.Has("p") || o.Has("length") || o.Has("quat_wxyz");
  if (ends && centred) Fail(o.path(), "give either p0/p1 or p/length/quat_wxyz, not both");
  if (ends) {
    ob->p0 = AsVec3(o.Required("p0"), o.PathOf("p0"));
    ob->p1 = AsVec3(o.Required("p1"), o.PathOf("p1"));
  } else {
    if (!centred) Fail(o.path(), "needs p0/p1 or p/length");
    const Eigen::Isometry3d X = PoseOf(o, true);
    (void)o.Required("length");
    const double length = cylinder ? o.Positive("length", 0.0) : o.NonNegative("length", 0.0);
    const Eigen::Vector3d half = 0.5 * length * X.linear().col(2);
    ob->p0 = X.translation() - half;
    ob->p1 = X.translation() + half;
  }
  const Eigen::Vector3d axis = ob->p1 - ob->p0;
  if (cylinder && !(axis.norm() > 1e-9)) Fail(o.path(), "cylinder axis has zero length (p0 = p1)");
  ob->X_WO = Eigen::Isometry3d::Identity();
  ob->X_WO.translation() = 0.5 * (ob->p0 + ob->p1);
  if (axis.norm() > 1e-12) ob->X_WO.linear() = AxisFrame(axis.normalized());
}

// A convex hull needs volume: four vertices that are not coplanar.
void CheckNotFlat(const std::vector<Eigen::Vector3d>& v, const std::string& path) {
  if (v.size() < 4) {
    Fail(path, "a mesh needs at least 4 vertices (got " + std::to_string(v.size()) + ")");
  }
  std::size_t a = 0;
  std::size_t b = 0;
  for (std::size_t i = 1; i < v.size(); ++i) {
    if ((v[i] - v[a]).norm() > (v[b] - v[a]).norm()) b = i;
  }
  const Eigen::Vector3d ab = v[b] - v[a];
  std::size_t c = a;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (ab.cross(v[i] - v[a]).norm() > ab.cross(v[c] - v[a]).norm()) c = i;
  }
  const Eigen::Vector3d n = ab.cross(v[c] - v[a]);
  double height = 0.0;
  for (const Eigen::Vector3d& p : v) {
    height = std::max(height, n.norm() > 0 ? std::abs(n.normalized().dot(p - v[a])) : 0.0);
  }
  if (!(ab.norm() > 1e-9) || !(n.norm() > 1e-12) || !(height > 1e-9)) {
    Fail(path, "degenerate mesh: all vertices are coplanar (no volume)");
  }
}

void ReadMesh(const Object& o, const std::string& base_dir, Obstacle* ob) {
  const bool file = o.Has("file");
  const bool vertices = o.Has("vertices");
  if (file == vertices) Fail(o.path(), "a mesh needs exactly one of file or vertices");
  ob->X_WO = PoseOf(o, false);
  std::vector<Eigen::Vector3d> local;
  std::string vpath = o.PathOf("vertices");
  if (file) {
    vpath = o.PathOf("file");
    local = LoadMeshVertices(ResolvePath(base_dir, AsFileName(o.json().at("file"), vpath)), vpath);
  } else {
    const nlohmann::json& arr = AsArray(o.json().at("vertices"), vpath);
    for (std::size_t i = 0; i < arr.size(); ++i) local.push_back(AsVec3(arr[i], Index(vpath, i)));
  }
  CheckNotFlat(local, vpath);
  ob->vertices.clear();
  for (const Eigen::Vector3d& v : local) ob->vertices.push_back(ob->X_WO * v);
}

Obstacle ReadObstacle(const nlohmann::json& j, const std::string& path, std::size_t index,
                      const std::string& base_dir) {
  if (!j.is_object()) Fail(path, "must be an object, not " + TypeName(j));
  if (!j.contains("shape")) Fail(Key(path, "shape"), "missing required key");
  const int shape =
      AsEnum(j.at("shape"), Key(path, "shape"), {"box", "sphere", "cylinder", "capsule", "mesh"});
  Obstacle ob;
  switch (shape) {
    case 0: {
      const Object o(j, path, {"id", "shape", "size", "p", "quat_wxyz"});
      ob.shape = ObstacleShape::kBox;
      ob.size = AsVec3(o.Required("size"), o.PathOf("size"));
      if (!(ob.size.minCoeff() > 0.0)) Fail(o.PathOf("size"), "every extent must be > 0");
      ob.X_WO = PoseOf(o, true);
      break;
    }
    case 1: {
      const Object o(j, path, {"id", "shape", "radius", "p"});
      ob.shape = ObstacleShape::kSphere;
      (void)o.Required("radius");
      ob.radius = o.Positive("radius", 0.0);
      ob.X_WO = PoseOf(o, true);
      ob.p0 = ob.p1 = ob.X_WO.translation();
      break;
    }
    case 2:
    case 3: {
      const Object o(j, path, {"id", "shape", "radius", "p0", "p1", "p", "length", "quat_wxyz"});
      ob.shape = shape == 2 ? ObstacleShape::kCylinder : ObstacleShape::kCapsule;
      ReadSegmentShape(o, shape == 2, &ob);
      break;
    }
    default: {
      const Object o(j, path, {"id", "shape", "file", "vertices", "p", "quat_wxyz"});
      ob.shape = ObstacleShape::kMesh;
      ReadMesh(o, base_dir, &ob);
      break;
    }
  }
  ob.id =
      j.contains("id") ? AsString(j.at("id"), Key(path, "id")) : "obstacle" + std::to_string(index);
  if (ob.id.empty()) Fail(Key(path, "id"), "must not be empty");
  return ob;
}

// Orientation of the triangle (a, b, c): > 0 counter-clockwise.
double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

bool SegmentsMeet(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                  const Eigen::Vector2d& d) {
  const double d1 = Cross(c, d, a);
  const double d2 = Cross(c, d, b);
  const double d3 = Cross(a, b, c);
  const double d4 = Cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  auto on = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r,
               double cr) {  // r on segment pq, given collinearity
    return cr == 0.0 && std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
           std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
  };
  return on(c, d, a, d1) || on(c, d, b, d2) || on(a, b, c, d3) || on(a, b, d, d4);
}

std::vector<Eigen::Vector2d> ReadPolygon(const nlohmann::json& j, const std::string& path) {
  const nlohmann::json& arr = AsArray(j, path, 3);
  std::vector<Eigen::Vector2d> poly;
  for (std::size_t i = 0; i < arr.size(); ++i) poly.push_back(AsVec2(arr[i], Index(path, i)));
  const std::size_t n = poly.size();
  double area2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    area2 += poly[i].x() * poly[(i + 1) % n].y() - poly[(i + 1) % n].x() * poly[i].y();
  }
  if (!(std::abs(area2) > 1e-12)) Fail(path, "degenerate polygon (zero area)");
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = i + 1; k < n; ++k) {
      if (k == i + 1 || (i == 0 && k == n - 1)) continue;  // adjacent edges share a vertex
      if (SegmentsMeet(poly[i], poly[(i + 1) % n], poly[k], poly[(k + 1) % n])) {
        Fail(path, "not a simple polygon (edges " + std::to_string(i) + " and " +
                       std::to_string(k) + " intersect)");
      }
    }
  }
  return poly;
}

ForbiddenGrid ReadMap(const nlohmann::json& j, const std::string& path,
                      const std::string& base_dir) {
  if (j.is_object() && j.contains("yaml")) {
    const Object o(j, path, {"yaml"});
    const std::string file = ResolvePath(base_dir, AsFileName(j.at("yaml"), o.PathOf("yaml")));
    try {
      return LoadOccupancyMapYaml(file);
    } catch (const InputError& e) {
      // File errors carry the file and line/byte; prefix the JSON path that named the file.
      Fail(path, e.what());
    }
  }
  return ReadInlineGrid(j, path);
}

ForbiddenAreas ReadForbidden(const Object& o, const std::string& base_dir) {
  ForbiddenAreas f;
  if (o.Has("polygons")) {
    const nlohmann::json& polys = AsArray(o.json().at("polygons"), o.PathOf("polygons"));
    for (std::size_t i = 0; i < polys.size(); ++i) {
      f.polygons.push_back(ReadPolygon(polys[i], Index(o.PathOf("polygons"), i)));
    }
  }
  if (o.Has("occupancy_map")) {
    const nlohmann::json& m = o.json().at("occupancy_map");
    const std::string mpath = o.PathOf("occupancy_map");
    if (m.is_array()) {
      for (std::size_t i = 0; i < m.size(); ++i) {
        f.grids.push_back(ReadMap(m[i], Index(mpath, i), base_dir));
      }
    } else {
      f.grids.push_back(ReadMap(m, mpath, base_dir));
    }
  }
  return f;
}

}  // namespace

std::string ResolvePath(const std::string& base_dir, const std::string& file) {
  if (base_dir.empty() || (!file.empty() && file[0] == '/')) return file;
  return base_dir.back() == '/' ? base_dir + file : base_dir + "/" + file;
}

Environment ReadEnvironment(const nlohmann::json& j, const std::string& path,
                            const std::string& base_dir) {
  const Object o(j, path, {"obstacles", "forbidden_areas", "sun", "target"});
  Environment env;
  if (o.Has("obstacles")) {
    const nlohmann::json& arr = AsArray(j.at("obstacles"), o.PathOf("obstacles"));
    std::set<std::string> ids;
    for (std::size_t i = 0; i < arr.size(); ++i) {
      const std::string opath = Index(o.PathOf("obstacles"), i);
      env.obstacles.push_back(ReadObstacle(arr[i], opath, i, base_dir));
      if (!ids.insert(env.obstacles.back().id).second) {
        Fail(Key(opath, "id"), "duplicate obstacle id \"" + env.obstacles.back().id + "\"");
      }
    }
  }
  if (o.Has("forbidden_areas")) {
    env.forbidden = ReadForbidden(
        Object(j.at("forbidden_areas"), o.PathOf("forbidden_areas"), {"polygons", "occupancy_map"}),
        base_dir);
  }
  if (o.Has("sun")) {
    const Object s(j.at("sun"), o.PathOf("sun"), {"azimuth_deg", "elevation_deg", "ray_length"});
    Sun sun;
    sun.azimuth = s.RequiredNumber("azimuth_deg") * kDeg;
    (void)s.Required("elevation_deg");
    sun.elevation = s.InRange("elevation_deg", 0.0, -90.0, 90.0) * kDeg;
    sun.ray_length = s.Positive("ray_length", sun.ray_length);
    env.sun = sun;
  }
  if (o.Has("target")) {
    const Object t(j.at("target"), o.PathOf("target"), {"p"});
    env.target = AsVec3(t.Required("p"), t.PathOf("p"));
  }
  return env;
}

const char* ObstacleShapeName(ObstacleShape shape) {
  switch (shape) {
    case ObstacleShape::kBox:
      return "box";
    case ObstacleShape::kSphere:
      return "sphere";
    case ObstacleShape::kCylinder:
      return "cylinder";
    case ObstacleShape::kCapsule:
      return "capsule";
    case ObstacleShape::kMesh:
      return "mesh";
  }
  return "?";
}

}  // namespace owb::io
