// Trajectories in the TUM RGB-D benchmark format (Sturm et al., IROS 2012, "file formats"), which evo and the
// TUM tools read unchanged: one line per pose, `t x y z qx qy qz qw`.
#pragma once

#include <string>
#include <vector>

#include "common/planar_pose.h"

namespace scenarios {

// Planar poses with z = 0 and the quaternion of the yaw about +z (qw >= 0), six decimals, after a
// `# t x y z qx qy qz qw` comment line. Rows whose valid[i] is false, or whose numbers are not finite, are
// skipped: TUM has no notion of a missing pose. Throws std::invalid_argument when the lengths differ and
// std::runtime_error naming the path when it cannot be written; the file is written atomically.
void WriteTumTrajectory(const std::string& path, const std::vector<double>& t,
                        const std::vector<common::PlanarPose>& poses, const std::vector<bool>* valid = nullptr);

}  // namespace scenarios
