#include "perception/robust_keypoint_registration.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <bitset>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace perception {
namespace {

using Mask = std::uint64_t;
constexpr int kMaxPairs = 64;

int Count(Mask m) { return static_cast<int>(std::bitset<kMaxPairs>(m).count()); }
Mask Bit(int i) { return Mask{1} << i; }

// Exact maximum cliques by Bron-Kerbosch with Tomita pivoting; n <= 64 keypoints keeps this cheap.
// Every clique of the maximum size is kept (up to kMaxTies): with few inliers, outliers can tie.
class MaxCliqueSearch {
 public:
  explicit MaxCliqueSearch(std::vector<Mask> neighbours) : nbr_(std::move(neighbours)) {}

  std::vector<Mask> Solve() {
    const int n = static_cast<int>(nbr_.size());
    Expand(0, n == kMaxPairs ? ~Mask{0} : Bit(n) - 1, 0);
    return best_;
  }

 private:
  static constexpr size_t kMaxTies = 32;

  void Expand(Mask r, Mask p, Mask x) {
    if (p == 0 && x == 0) {
      if (Count(r) > best_size_) {
        best_size_ = Count(r);
        best_.assign(1, r);
      } else if (Count(r) == best_size_ && best_.size() < kMaxTies) {
        best_.push_back(r);
      }
      return;
    }
    if (Count(r) + Count(p) < best_size_) return;  // cannot reach the best size found
    int pivot = -1, pivot_degree = -1;
    for (int u = 0; u < static_cast<int>(nbr_.size()); ++u) {
      if (((p | x) & Bit(u)) && Count(p & nbr_[u]) > pivot_degree) {
        pivot = u;
        pivot_degree = Count(p & nbr_[u]);
      }
    }
    const Mask candidates = p & ~nbr_[pivot];
    for (int v = 0; v < static_cast<int>(nbr_.size()); ++v) {
      if (!(candidates & Bit(v))) continue;
      Expand(r | Bit(v), p & nbr_[v], x & nbr_[v]);
      p &= ~Bit(v);
      x |= Bit(v);
    }
  }

  std::vector<Mask> nbr_;
  std::vector<Mask> best_;
  int best_size_ = 0;
};

// Weighted Umeyama/Kabsch without scale: argmin sum w_i |t_i - (R s_i + p)|^2 with det(R) = +1.
Eigen::Isometry3d WeightedRigidFit(const std::vector<Eigen::Vector3d>& s, const std::vector<Eigen::Vector3d>& t,
                                   const std::vector<int>& idx, const std::vector<double>& w) {
  double w_sum = 0.0;
  Eigen::Vector3d s_mean = Eigen::Vector3d::Zero(), t_mean = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < idx.size(); ++k) {
    w_sum += w[k];
    s_mean += w[k] * s[idx[k]];
    t_mean += w[k] * t[idx[k]];
  }
  s_mean /= w_sum;
  t_mean /= w_sum;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (size_t k = 0; k < idx.size(); ++k) cov += w[k] * (s[idx[k]] - s_mean) * (t[idx[k]] - t_mean).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  // Flipping the weakest axis turns the best reflection into the best rotation.
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = svd.matrixV() * d * svd.matrixU().transpose();
  X.translation() = t_mean - X.linear() * s_mean;
  return X;
}

std::vector<double> SquaredResiduals(const Eigen::Isometry3d& X, const std::vector<Eigen::Vector3d>& s,
                                     const std::vector<Eigen::Vector3d>& t, const std::vector<int>& idx) {
  std::vector<double> r2(idx.size());
  for (size_t k = 0; k < idx.size(); ++k) r2[k] = (t[idx[k]] - X * s[idx[k]]).squaredNorm();
  return r2;
}

// A point set fixes a rotation only if it spans a plane: its second principal spread must not vanish.
bool IsCollinear(const std::vector<Eigen::Vector3d>& pts, const std::vector<int>& idx) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i : idx) mean += pts[i];
  mean /= static_cast<double>(idx.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i : idx) cov += (pts[i] - mean) * (pts[i] - mean).transpose();
  cov /= static_cast<double>(idx.size());
  const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvalues();  // ascending
  const double spread_max = std::sqrt(std::max(eig(2), 0.0)), spread_mid = std::sqrt(std::max(eig(1), 0.0));
  return spread_mid <= std::max(1e-3 * spread_max, 1e-6);
}

// GNC-TLS (Yang et al. 2020, Sec. V): starts from the convex surrogate (plain least squares) and
// tightens it towards truncated least squares, re-solving a weighted Kabsch at each step.
Eigen::Isometry3d GncTls(const std::vector<Eigen::Vector3d>& s, const std::vector<Eigen::Vector3d>& t,
                         const std::vector<int>& idx, const RegistrationConfig& config) {
  const double c2 = config.noise_bound_m * config.noise_bound_m;
  std::vector<double> w(idx.size(), 1.0);
  Eigen::Isometry3d X = WeightedRigidFit(s, t, idx, w);
  std::vector<double> r2 = SquaredResiduals(X, s, t, idx);
  const double r2_max = *std::max_element(r2.begin(), r2.end());
  if (r2_max <= c2) return X;  // every residual within the bound: TLS equals least squares here

  double mu = 1.0 / (2.0 * r2_max / c2 - 1.0);
  for (int it = 0; it < config.max_gnc_iterations; ++it) {
    std::vector<double> w_new(idx.size());
    for (size_t k = 0; k < idx.size(); ++k) {
      if (r2[k] >= (mu + 1.0) / mu * c2) {
        w_new[k] = 0.0;
      } else if (r2[k] <= mu / (mu + 1.0) * c2) {
        w_new[k] = 1.0;
      } else {
        w_new[k] = std::sqrt(c2 * mu * (mu + 1.0) / r2[k]) - mu;
      }
    }
    if (std::count_if(w_new.begin(), w_new.end(), [](double wk) { return wk > 0.0; }) < 3) break;
    const bool binary = std::all_of(w_new.begin(), w_new.end(), [](double wk) { return wk == 0.0 || wk == 1.0; });
    const bool settled = binary && w_new == w;
    w = std::move(w_new);
    X = WeightedRigidFit(s, t, idx, w);
    r2 = SquaredResiduals(X, s, t, idx);
    if (settled) break;
    mu *= config.gnc_factor;
  }
  return X;
}

struct Hypothesis {
  RegistrationStatus status = RegistrationStatus::kTooFewInliers;
  std::string message;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  std::vector<int> inliers;
  double tls_cost = std::numeric_limits<double>::infinity();  // over all valid points
  bool gnc_kept_all = true;                                   // false when GNC-TLS rejected members of the consensus
};

// GNC-TLS on one consistent set, then inliers over all valid points (a point kept out of the clique by a
// tied outlier comes back) and a least-squares refit on them.
Hypothesis FitConsensus(const std::vector<Eigen::Vector3d>& s, const std::vector<Eigen::Vector3d>& t,
                        const std::vector<int>& valid, const std::vector<int>& consensus,
                        const RegistrationConfig& config) {
  Hypothesis h;
  if (IsCollinear(s, consensus) || IsCollinear(t, consensus)) {
    h.status = RegistrationStatus::kDegenerate;
    h.message = "consistent points are collinear";
    return h;
  }
  const double c2 = config.noise_bound_m * config.noise_bound_m;
  // A clique can still hold a point that agrees pairwise with all others but not with one motion.
  h.X = GncTls(s, t, consensus, config);
  const std::vector<double> r2 = SquaredResiduals(h.X, s, t, consensus);
  h.gnc_kept_all = std::all_of(r2.begin(), r2.end(), [&](double e) { return e <= c2; });
  for (int i : valid) {
    if ((t[i] - h.X * s[i]).squaredNorm() <= c2) h.inliers.push_back(i);
  }
  if (static_cast<int>(h.inliers.size()) < config.min_inliers) {
    h.message = std::to_string(h.inliers.size()) + " inliers after GNC-TLS, need " + std::to_string(config.min_inliers);
    return h;
  }
  if (IsCollinear(s, h.inliers) || IsCollinear(t, h.inliers)) {
    h.status = RegistrationStatus::kDegenerate;
    h.message = "inliers are collinear";
    return h;
  }
  h.X = WeightedRigidFit(s, t, h.inliers, std::vector<double>(h.inliers.size(), 1.0));
  h.tls_cost = 0.0;
  for (int i : valid) h.tls_cost += std::min((t[i] - h.X * s[i]).squaredNorm(), c2);
  h.status = RegistrationStatus::kOk;
  return h;
}

}  // namespace

const char* ToString(RegistrationStatus status) {
  switch (status) {
    case RegistrationStatus::kOk:
      return "ok";
    case RegistrationStatus::kTooFewPoints:
      return "too_few_points";
    case RegistrationStatus::kTooFewInliers:
      return "too_few_inliers";
    case RegistrationStatus::kDegenerate:
      return "degenerate";
  }
  return "unknown";
}

void Validate(const RegistrationConfig& config) {
  const auto fail = [](const std::string& field, const std::string& expected, double got) {
    throw std::invalid_argument("RegistrationConfig." + field + ": expected " + expected + ", got " +
                                std::to_string(got));
  };
  if (!(config.noise_bound_m > 0.0)) fail("noise_bound_m", "> 0", config.noise_bound_m);
  if (config.min_inliers < 3) fail("min_inliers", ">= 3 (a rigid transform needs 3 points)", config.min_inliers);
  if (config.max_gnc_iterations < 0) fail("max_gnc_iterations", ">= 0", config.max_gnc_iterations);
  if (!(config.gnc_factor > 1.0)) fail("gnc_factor", "> 1", config.gnc_factor);
}

RegistrationResult RegisterWithCorrespondences(const std::vector<Eigen::Vector3d>& source,
                                               const std::vector<Eigen::Vector3d>& target,
                                               const RegistrationConfig& config) {
  if (source.size() != target.size()) {
    throw std::invalid_argument("RegisterWithCorrespondences: " + std::to_string(source.size()) +
                                " source points but " + std::to_string(target.size()) + " target points");
  }
  if (source.size() > static_cast<size_t>(kMaxPairs)) {
    throw std::invalid_argument("RegisterWithCorrespondences: at most 64 correspondences, got " +
                                std::to_string(source.size()));
  }
  Validate(config);

  RegistrationResult result;
  std::vector<int> valid;
  for (size_t i = 0; i < source.size(); ++i) {
    if (source[i].allFinite() && target[i].allFinite()) valid.push_back(static_cast<int>(i));
  }
  if (static_cast<int>(valid.size()) < config.min_inliers) {
    result.status = RegistrationStatus::kTooFewPoints;
    result.message =
        std::to_string(valid.size()) + " valid correspondences, need " + std::to_string(config.min_inliers);
    return result;
  }

  // Rigid motions preserve distances, so two inliers must agree on their distance up to twice the
  // noise bound; the largest mutually consistent set is the consensus (TEASER++, Sec. IV).
  const int n = static_cast<int>(valid.size());
  std::vector<Mask> neighbours(n, 0);
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      const double ds = (source[valid[a]] - source[valid[b]]).norm();
      const double dt = (target[valid[a]] - target[valid[b]]).norm();
      if (std::abs(ds - dt) <= 2.0 * config.noise_bound_m) {
        neighbours[a] |= Bit(b);
        neighbours[b] |= Bit(a);
      }
    }
  }
  const std::vector<Mask> cliques = MaxCliqueSearch(neighbours).Solve();
  if (cliques.empty() || Count(cliques.front()) < config.min_inliers) {
    result.status = RegistrationStatus::kTooFewInliers;
    result.message = "largest consistent set has " + std::to_string(cliques.empty() ? 0 : Count(cliques.front())) +
                     " of " + std::to_string(n) + " points, need " + std::to_string(config.min_inliers);
    return result;
  }

  // Each consistent set is a hypothesis; the lowest truncated-least-squares cost wins. Without a success,
  // the last failure is reported.
  Hypothesis best;
  const auto consider = [&](const std::vector<int>& consensus) {
    Hypothesis h = FitConsensus(source, target, valid, consensus, config);
    const bool kept_all = h.gnc_kept_all;
    const bool better = h.status == RegistrationStatus::kOk
                            ? best.status != RegistrationStatus::kOk || h.tls_cost < best.tls_cost
                            : best.status != RegistrationStatus::kOk;
    if (better) best = std::move(h);
    return kept_all;
  };
  for (const Mask clique : cliques) {
    std::vector<int> consensus;
    for (int a = 0; a < n; ++a) {
      if (clique & Bit(a)) consensus.push_back(valid[a]);
    }
    if (consider(consensus) || static_cast<int>(consensus.size()) <= config.min_inliers) continue;
    // GNC starts from least squares, so one outlier with leverage can lead it to a wrong local minimum
    // with fewer inliers; leaving each member out in turn gives a start without that outlier.
    for (size_t k = 0; k < consensus.size(); ++k) {
      std::vector<int> subset = consensus;
      subset.erase(subset.begin() + static_cast<std::ptrdiff_t>(k));
      consider(subset);
    }
  }

  result.status = best.status;
  result.message = best.message;
  if (best.status != RegistrationStatus::kOk) return result;
  result.X_target_source = best.X;
  result.inliers = std::move(best.inliers);
  double sum = 0.0;
  for (double e : SquaredResiduals(result.X_target_source, source, target, result.inliers)) sum += e;
  result.rms_residual_m = std::sqrt(sum / static_cast<double>(result.inliers.size()));
  return result;
}

common::PlanarPose PlanarPoseFromIsometry(const Eigen::Isometry3d& X_world_object) {
  const Eigen::Matrix3d& R = X_world_object.linear();
  return {X_world_object.translation().x(), X_world_object.translation().y(),
          common::WrapAngle(std::atan2(R(1, 0), R(0, 0)))};
}

}  // namespace perception
