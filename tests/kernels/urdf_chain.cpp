#include "kernels/urdf_chain.hpp"

#include <algorithm>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace owb::test {
namespace {

// Evaluates the few xacro expressions the file uses: numbers, ${PI}, ${PI / 2}, ${- PI / 2},
// ${-PI / 2}, ${k * PI / 180}.
double EvalTerm(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), ' '), s.end());
  if (s.rfind("${", 0) == 0) s = s.substr(2, s.size() - 3);
  double sign = 1.0;
  if (!s.empty() && s[0] == '-') {
    sign = -1.0;
    s = s.substr(1);
  }
  double value = 1.0;
  std::size_t pos = 0;
  char op = '*';
  while (pos <= s.size()) {
    std::size_t next = s.find_first_of("*/", pos);
    const std::string tok =
        s.substr(pos, next == std::string::npos ? std::string::npos : next - pos);
    const double v = tok == "PI" ? std::numbers::pi : std::stod(tok);
    value = op == '*' ? value * v : value / v;
    if (next == std::string::npos) break;
    op = s[next];
    pos = next + 1;
  }
  return sign * value;
}

Eigen::Vector3d ParseTriple(const std::string& text) {
  // Split on spaces outside ${...}.
  std::vector<std::string> parts;
  std::string cur;
  int depth = 0;
  for (char c : text) {
    if (c == '{') ++depth;
    if (c == '}') --depth;
    if (c == ' ' && depth == 0) {
      if (!cur.empty()) parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) parts.push_back(cur);
  if (parts.size() != 3) throw std::runtime_error("urdf: bad triple '" + text + "'");
  return {EvalTerm(parts[0]), EvalTerm(parts[1]), EvalTerm(parts[2])};
}

Eigen::Isometry3d JointOrigin(const UrdfJoint& j) {
  // URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(j.rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(j.rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(j.rpy.x(), Eigen::Vector3d::UnitX()))
                   .matrix();
  X.translation() = j.xyz;
  return X;
}

}  // namespace

void UrdfChain::Frames(const std::array<double, 7>& q, std::array<Eigen::Isometry3d, 8>* links,
                       Eigen::Isometry3d* ee_frame) const {
  (*links)[0] = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) {
    Eigen::Isometry3d rot = Eigen::Isometry3d::Identity();
    rot.linear() = Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()).matrix();
    (*links)[i + 1] = (*links)[i] * JointOrigin(joints[i]) * rot;
  }
  *ee_frame = (*links)[7] * JointOrigin(ee);
}

UrdfChain LoadUrdfChain(const std::string& xacro_path) {
  std::ifstream in(xacro_path);
  if (!in) throw std::runtime_error("cannot open " + xacro_path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  UrdfChain chain;
  const std::regex joint_re(
      R"re(<joint name="\$\{robot_name\}_joint_(\w+)"[\s\S]*?<origin xyz="([^"]*)" rpy="([^"]*)"/>)re");
  int found = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), joint_re);
       it != std::sregex_iterator(); ++it) {
    const std::string id = (*it)[1];
    UrdfJoint j{ParseTriple((*it)[2]), ParseTriple((*it)[3])};
    if (id == "ee") {
      chain.ee = j;
      ++found;
    } else {
      const int k = std::stoi(id);
      if (k < 1 || k > 7) throw std::runtime_error("urdf: unexpected joint " + id);
      chain.joints[k - 1] = j;
      ++found;
    }
  }
  if (found != 8)
    throw std::runtime_error("urdf: expected 8 joints, found " + std::to_string(found));
  return chain;
}

}  // namespace owb::test
