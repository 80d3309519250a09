// Pose errors of an estimated 6D object pose against the true one: ADD (mean distance of corresponding model
// points) and ADD-S (mean distance to the closest placed model point, for symmetric objects), the ADD(S) metric
// paper 002 reports per object in Table 1 (after Hinterstoisser et al. and PVN3D), accepted below 0.1 diameter.
#pragma once

#include <Eigen/Geometry>
#include <vector>

namespace perception {

// Mean over the model points m of |X_est m - X_true m|. Throws std::invalid_argument on an empty model.
double AddError(const std::vector<Eigen::Vector3d>& model_points, const Eigen::Isometry3d& X_est,
                const Eigen::Isometry3d& X_true);

// Mean over the model points m of min_n |X_est m - X_true n| (a kd-tree over the true placement). Never above
// AddError for the same inputs. Throws std::invalid_argument on an empty model.
double AddSError(const std::vector<Eigen::Vector3d>& model_points, const Eigen::Isometry3d& X_est,
                 const Eigen::Isometry3d& X_true);

// ADD-S for a symmetric model, ADD otherwise: the ADD(S) of paper 002's Table 1.
double AddOrAddSError(const std::vector<Eigen::Vector3d>& model_points, bool symmetric,
                      const Eigen::Isometry3d& X_est, const Eigen::Isometry3d& X_true);

// The usual acceptance: error below `fraction` of the model's diameter. Throws std::invalid_argument if
// diameter_m <= 0 or fraction <= 0.
bool AddSAccepted(double error_m, double diameter_m, double fraction = 0.1);

}  // namespace perception
