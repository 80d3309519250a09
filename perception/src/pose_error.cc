#include "perception/pose_error.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <stdexcept>

namespace perception {
namespace {

void RequirePoints(const std::vector<Eigen::Vector3d>& model_points, const char* function) {
  if (model_points.empty()) throw std::invalid_argument(std::string(function) + ": model_points is empty");
}

}  // namespace

double AddError(const std::vector<Eigen::Vector3d>& model_points, const Eigen::Isometry3d& X_est,
                const Eigen::Isometry3d& X_true) {
  RequirePoints(model_points, "AddError");
  double sum = 0.0;
  for (const Eigen::Vector3d& m : model_points) sum += (X_est * m - X_true * m).norm();
  return sum / static_cast<double>(model_points.size());
}

double AddSError(const std::vector<Eigen::Vector3d>& model_points, const Eigen::Isometry3d& X_est,
                 const Eigen::Isometry3d& X_true) {
  RequirePoints(model_points, "AddSError");
  // The tree holds the true placement in a frame centred on it, so float storage loses nothing at arm-base
  // distances; the query is expressed in the same frame.
  const Eigen::Isometry3d X_true_est = X_true.inverse() * X_est;
  pcl::PointCloud<pcl::PointXYZ>::Ptr truth(new pcl::PointCloud<pcl::PointXYZ>);
  truth->reserve(model_points.size());
  for (const Eigen::Vector3d& m : model_points) {
    truth->push_back(pcl::PointXYZ(static_cast<float>(m.x()), static_cast<float>(m.y()), static_cast<float>(m.z())));
  }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(truth);
  pcl::Indices index(1);
  std::vector<float> squared(1);
  double sum = 0.0;
  for (const Eigen::Vector3d& m : model_points) {
    const Eigen::Vector3d q = X_true_est * m;
    const pcl::PointXYZ query(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()));
    tree.nearestKSearch(query, 1, index, squared);
    // The distance in double from the found neighbour, not the tree's float one.
    sum += (q - model_points[static_cast<size_t>(index[0])]).norm();
  }
  return sum / static_cast<double>(model_points.size());
}

double AddOrAddSError(const std::vector<Eigen::Vector3d>& model_points, bool symmetric,
                      const Eigen::Isometry3d& X_est, const Eigen::Isometry3d& X_true) {
  return symmetric ? AddSError(model_points, X_est, X_true) : AddError(model_points, X_est, X_true);
}

bool AddSAccepted(double error_m, double diameter_m, double fraction) {
  if (!(diameter_m > 0.0)) throw std::invalid_argument("AddSAccepted: diameter_m must be > 0");
  if (!(fraction > 0.0)) throw std::invalid_argument("AddSAccepted: fraction must be > 0");
  return error_m < fraction * diameter_m;
}

}  // namespace perception
