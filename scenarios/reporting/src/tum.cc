#include "scenarios/reporting/tum.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "scenarios/core/text_format.h"

namespace scenarios {
namespace {

bool Finite(const common::PlanarPose& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw); }

}  // namespace

void WriteTumTrajectory(const std::string& path, const std::vector<double>& t,
                        const std::vector<common::PlanarPose>& poses, const std::vector<bool>* valid) {
  if (t.size() != poses.size())
    throw std::invalid_argument("WriteTumTrajectory('" + path + "'): " + std::to_string(t.size()) +
                                " timestamps but " + std::to_string(poses.size()) + " poses");
  if (valid != nullptr && valid->size() != t.size())
    throw std::invalid_argument("WriteTumTrajectory('" + path + "'): " + std::to_string(t.size()) +
                                " timestamps but " + std::to_string(valid->size()) + " valid flags");
  std::string out = "# t x y z qx qy qz qw\n";
  out.reserve(out.size() + t.size() * 72);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (valid != nullptr && !(*valid)[i]) continue;
    if (!std::isfinite(t[i]) || !Finite(poses[i])) continue;
    // Wrapping first keeps yaw/2 in (-pi/2, pi/2], hence qw >= 0: one quaternion per yaw.
    const double half = 0.5 * common::WrapAngle(poses[i].yaw);
    out += FormatFixed(t[i], 6);
    out += ' ';
    out += FormatFixed(poses[i].x, 6);
    out += ' ';
    out += FormatFixed(poses[i].y, 6);
    out += " 0.000000 0.000000 0.000000 ";
    out += FormatFixed(std::sin(half), 6);
    out += ' ';
    out += FormatFixed(std::cos(half), 6);
    out += '\n';
  }
  WriteFileAtomically(path, out);
}

}  // namespace scenarios
