#include "control/touch_centroid_skill.h"

#include "link_capsule_shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include "control/ur10_link_capsules.h"

namespace control {
namespace {

using common::PrimitiveShape;
using common::PrimitiveType;
using detail::FormatMm;
using detail::ToBt;

void Require(bool ok, const char* field, const std::string& what) {
  if (!ok) throw std::invalid_argument(std::string("TouchCentroidConfig.") + field + ": " + what);
}

// Bullet's default collision margin (4 cm) would round the boxes' corners inward; margins are set to 0 so each
// shape is exactly the primitive (a capsule's and a sphere's margin is their radius, as Bullet defines them).
std::unique_ptr<btConvexShape> MakeBtShape(const PrimitiveShape& s) {
  std::unique_ptr<btConvexShape> shape;
  switch (s.type) {
    case PrimitiveType::kBox:
      shape = std::make_unique<btBoxShape>(btVector3(s.half_size.x(), s.half_size.y(), s.half_size.z()));
      shape->setMargin(0.0);
      break;
    case PrimitiveType::kCylinder:
      shape = std::make_unique<btCylinderShapeZ>(btVector3(s.radius_m, s.radius_m, s.half_length_m));
      shape->setMargin(0.0);
      break;
    case PrimitiveType::kSphere: shape = std::make_unique<btSphereShape>(s.radius_m); break;
    case PrimitiveType::kCapsule: shape = std::make_unique<btCapsuleShapeZ>(s.radius_m, 2.0 * s.half_length_m); break;
  }
  return shape;
}

void RequireValidShape(const PrimitiveShape& s, const std::string& owner) {
  bool ok = true;
  switch (s.type) {
    case PrimitiveType::kBox: ok = (s.half_size.array() > 0.0).all() && s.half_size.allFinite(); break;
    case PrimitiveType::kSphere: ok = s.radius_m > 0.0 && std::isfinite(s.radius_m); break;
    case PrimitiveType::kCylinder:
    case PrimitiveType::kCapsule:
      ok = s.radius_m > 0.0 && s.half_length_m >= 0.0 && std::isfinite(s.radius_m) && std::isfinite(s.half_length_m);
      break;
  }
  if (!ok) throw std::invalid_argument("PlanTouchCentroid: " + owner + " shape '" + s.name + "' has a non-positive size");
}

// Support function h(u) = max_{p in shape} p.u of a primitive posed at X (in the frame u is given in).
double Support(const PrimitiveShape& s, const Eigen::Isometry3d& X, const Eigen::Vector3d& u) {
  const Eigen::Vector3d c = X * s.pose.translation();
  const Eigen::Matrix3d R = X.linear() * s.pose.linear();
  const Eigen::Vector3d ul = R.transpose() * u;  // u in the shape frame
  switch (s.type) {
    case PrimitiveType::kBox: return c.dot(u) + s.half_size.dot(ul.cwiseAbs());
    case PrimitiveType::kSphere: return c.dot(u) + s.radius_m * u.norm();
    case PrimitiveType::kCylinder:
      return c.dot(u) + s.half_length_m * std::abs(ul.z()) + s.radius_m * std::hypot(ul.x(), ul.y());
    case PrimitiveType::kCapsule: return c.dot(u) + s.half_length_m * std::abs(ul.z()) + s.radius_m * ul.norm();
  }
  return 0.0;
}

// Distance from p to the box centre +- half (posed at X), 0 inside: a lower bound on the distance to anything in it.
double PointBoxDistance(const Eigen::Vector3d& p, const Eigen::Isometry3d& X, const Eigen::Vector3d& half) {
  const Eigen::Vector3d local = X.inverse() * p;
  return (local.cwiseAbs() - half).cwiseMax(0.0).norm();
}

// What an obstacle is, for the rules of which robot pieces it is checked against.
enum class ObstacleKind { kTable, kRobot, kPart };

struct Obstacle {
  std::string name;
  ObstacleKind kind;
  std::unique_ptr<btConvexShape> shape;
  Eigen::Isometry3d X_armbase_shape;
  Eigen::Vector3d bound_half;  // the shape's local bounding box, for the broad phase
};

enum class PieceKind { kLink, kGripperBody, kFinger };

// One convex piece of the arm or gripper, fixed to a DH frame.
struct Piece {
  std::string name;
  PieceKind kind;
  int frame;
  std::unique_ptr<btConvexShape> shape;
  Eigen::Isometry3d X_frame_shape;
  Eigen::Vector3d sphere_centre;  // bounding sphere in the frame
  double sphere_radius;
  std::array<double, 6> lever{};  // upper bound on the distance of any point of the piece from joint j's axis
};

struct Violation {
  std::string pair;
  std::string where;
  double distance_m;
};

// The clearance check: robot pieces (capsules and the gripper at an opening) against the obstacles.
class ClearanceScene {
 public:
  ClearanceScene(const Ur5Kinematics& kin, const TouchCentroidConfig& config, std::vector<Obstacle> obstacles)
      : kin_(kin), config_(config), obstacles_(std::move(obstacles)) {
    for (const LinkCapsule& c : Ur10LinkCapsules(config.capsule_margin_m)) {
      Piece p;
      p.name = c.name;
      p.kind = PieceKind::kLink;
      p.frame = c.frame;
      const Eigen::Vector3d axis = c.b - c.a;
      p.X_frame_shape = Eigen::Isometry3d::Identity();
      p.X_frame_shape.translation() = 0.5 * (c.a + c.b);
      if (axis.norm() > 1e-9) {
        p.X_frame_shape.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
        p.shape = std::make_unique<btCapsuleShapeZ>(c.radius_m, axis.norm());
      } else {
        p.shape = std::make_unique<btSphereShape>(c.radius_m);
      }
      p.sphere_centre = 0.5 * (c.a + c.b);
      p.sphere_radius = 0.5 * axis.norm() + c.radius_m;
      links_.push_back(std::move(p));
    }
    for (Piece& p : links_) SetLevers(&p);
  }

  // Gripper pieces at a finger opening (tool0 = frame 6).
  std::vector<Piece> Gripper(double opening) const {
    const GripperShapes g = AimmGripperShapes(opening);
    std::vector<Piece> out;
    auto add = [&](const PrimitiveShape& s, PieceKind kind) {
      Piece p;
      p.name = s.name;
      p.kind = kind;
      p.frame = 6;
      p.shape = MakeBtShape(s);
      p.X_frame_shape = s.pose;
      p.sphere_centre = s.pose.translation();
      p.sphere_radius = s.LocalHalfExtents().norm();
      SetLevers(&p);
      out.push_back(std::move(p));
    };
    for (const auto& s : g.body) add(s, PieceKind::kGripperBody);
    for (const auto& s : g.fingers) add(s, PieceKind::kFinger);
    return out;
  }

  // Checks one configuration; a violation is the deepest pair at it. Pairs whose broad-phase lower bound exceeds
  // both the clearance and the smallest distance found so far cannot change the outcome or the reported minimum
  // and are skipped.
  std::optional<Violation> CheckState(const JointVector& q, const std::vector<Piece>& gripper, bool fingers_may_touch_part,
                                      const std::string& where) {
    const auto frames = kin_.LinkFrames(q);
    std::optional<Violation> worst;
    const std::array<const std::vector<Piece>*, 2> sets = {&links_, &gripper};
    for (const std::vector<Piece>* set : sets) {
      for (const Piece& p : *set) {
        const Eigen::Isometry3d X_armbase_frame = frames[static_cast<size_t>(p.frame)];
        const Eigen::Vector3d centre = X_armbase_frame * p.sphere_centre;
        for (const Obstacle& o : obstacles_) {
          if (o.kind == ObstacleKind::kRobot && p.frame < 2) continue;
          if (o.kind == ObstacleKind::kPart && p.kind == PieceKind::kFinger && fingers_may_touch_part) continue;
          const double lower = PointBoxDistance(centre, o.X_armbase_shape, o.bound_half) - p.sphere_radius;
          if (lower >= config_.clearance_m && lower >= min_distance_) continue;
          const double d = SignedDistance(p, X_armbase_frame, o);
          if (d < min_distance_) {
            min_distance_ = d;
            min_pair_ = p.name + " vs " + o.name;
          }
          if (d < config_.clearance_m && (!worst || d < worst->distance_m))
            worst = Violation{p.name + " vs " + o.name, where, d};
        }
      }
    }
    return worst;
  }

  std::optional<Violation> CheckMove(const JointVector& q0, const JointVector& q1, const std::vector<Piece>& gripper,
                                     const std::string& where) {
    const JointVector dq = q1 - q0;
    double travel = 0.0;
    const std::array<const std::vector<Piece>*, 2> sets = {&links_, &gripper};
    for (const std::vector<Piece>* set : sets) {
      for (const Piece& p : *set) {
        double t = 0.0;
        for (int j = 0; j < 6; ++j) t += p.lever[static_cast<size_t>(j)] * std::abs(dq(j));
        travel = std::max(travel, t);
      }
    }
    const int steps = std::max(1, static_cast<int>(std::ceil(travel / config_.motion_step_m)));
    for (int i = 0; i <= steps; ++i) {
      const JointVector q = i == steps ? q1 : JointVector(q0 + (static_cast<double>(i) / steps) * dq);
      if (auto v = CheckState(q, gripper, false, where)) {
        v->where = where + " (" + detail::WhereInMove(i, steps) + ")";
        return v;
      }
    }
    return std::nullopt;
  }

  void ResetMinimum() {
    min_distance_ = std::numeric_limits<double>::infinity();
    min_pair_.clear();
  }
  double min_distance() const { return min_distance_; }
  const std::string& min_pair() const { return min_pair_; }

 private:
  // A point at distance r from frame k's origin is within r + sum_{i=j..k} |A_i translation| of joint j's axis
  // (which passes through frame j-1's origin), whatever the configuration.
  void SetLevers(Piece* p) const {
    const DhParameters& dh = kin_.dh();
    for (int j = 1; j <= 6; ++j) {
      if (j > p->frame) continue;  // joint j does not move frames below j
      double reach = p->sphere_centre.norm() + p->sphere_radius;
      for (int i = j; i <= p->frame; ++i) reach += std::hypot(dh.a[i - 1], dh.d[i - 1]);
      p->lever[static_cast<size_t>(j - 1)] = reach;
    }
  }

  double SignedDistance(const Piece& p, const Eigen::Isometry3d& X_armbase_frame, const Obstacle& o) const {
    btVoronoiSimplexSolver simplex;
    btGjkEpaPenetrationDepthSolver epa;
    btGjkPairDetector gjk(p.shape.get(), o.shape.get(), &simplex, &epa);
    btDiscreteCollisionDetectorInterface::ClosestPointInput in;
    in.m_transformA = ToBt(X_armbase_frame * p.X_frame_shape);
    in.m_transformB = ToBt(o.X_armbase_shape);
    btPointCollector out;
    gjk.getClosestPoints(in, out, nullptr);
    if (!out.m_hasResult) return -p.sphere_radius;  // degenerate: read as deep contact, never as clear
    return out.m_distance;
  }

  const Ur5Kinematics& kin_;
  const TouchCentroidConfig& config_;
  std::vector<Obstacle> obstacles_;
  std::vector<Piece> links_;
  double min_distance_ = std::numeric_limits<double>::infinity();
  std::string min_pair_;
};

struct Candidate {
  double yaw;
  double width;        // part extent along the closing axis
  double close_opening;
  std::vector<TouchWaypoint> waypoints;
  double joint_cost;
};

std::string FormatDeg(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.0f deg", rad * 180.0 / common::kPi);
  return buf;
}

}  // namespace

void TouchCentroidConfig::Validate() const {
  auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  Require(positive(approach_height_m), "approach_height_m", "must be > 0");
  Require(positive(precontact_height_m), "precontact_height_m", "must be > 0");
  Require(approach_height_m > precontact_height_m, "approach_height_m", "must exceed precontact_height_m");
  Require(positive(retreat_height_m), "retreat_height_m", "must be > 0");
  Require(finger_open_m >= 0.0 && finger_open_m <= kAimmFingerTravelM, "finger_open_m", "must be in [0, 0.05]");
  Require(positive(tcp_offset_m), "tcp_offset_m", "must be > 0");
  Require(positive(yaw_step_rad) && yaw_step_rad <= 2.0 * common::kPi, "yaw_step_rad", "must be in (0, 2 pi]");
  Require(clearance_m >= 0.0 && std::isfinite(clearance_m), "clearance_m", "must be >= 0");
  Require(positive(motion_step_m), "motion_step_m", "must be > 0");
  Require(positive(max_waypoint_joint_change_rad), "max_waypoint_joint_change_rad", "must be > 0");
  Require(positive(table_thickness_m), "table_thickness_m", "must be > 0");
  Require(positive(table_half_extent_m), "table_half_extent_m", "must be > 0");
  Require(capsule_margin_m >= 0.0 && std::isfinite(capsule_margin_m), "capsule_margin_m", "must be >= 0");
  Require((limits.lower.array() <= limits.upper.array()).all(), "limits", "lower must not exceed upper");
}

const char* ToString(TouchPlanStatus s) {
  switch (s) {
    case TouchPlanStatus::kOk: return "ok";
    case TouchPlanStatus::kUnreachable: return "unreachable";
    case TouchPlanStatus::kInCollision: return "in_collision";
  }
  return "?";
}

TouchPlan PlanTouchCentroid(const TouchCentroidInput& input, const TouchCentroidConfig& config) {
  config.Validate();
  if (input.part_shapes.empty()) throw std::invalid_argument("PlanTouchCentroid: part_shapes is empty");
  for (const auto& s : input.part_shapes) RequireValidShape(s, "part");
  for (const auto& s : input.robot_shapes) RequireValidShape(s, "robot");
  const Eigen::Vector3d n_raw = input.table_plane_armbase.head<3>();
  if (!(n_raw.norm() > 1e-9) || !input.table_plane_armbase.allFinite())
    throw std::invalid_argument("PlanTouchCentroid: table_plane_armbase needs a non-zero finite normal");
  const Eigen::Vector3d n = n_raw.normalized();
  const double plane_d = input.table_plane_armbase.w() / n_raw.norm();

  const Ur5Kinematics kin(DhParameters::Ur10());
  const Eigen::Isometry3d& X_ap = input.X_armbase_part;
  const Eigen::Vector3d centroid = X_ap * input.centroid_part;

  // The table: a box whose top face is the estimated plane, centred under the centroid's foot point.
  std::vector<Obstacle> obstacles;
  {
    const Eigen::Vector3d foot = centroid - (n.dot(centroid) + plane_d) * n;
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n).toRotationMatrix();
    X.translation() = foot - 0.5 * config.table_thickness_m * n;
    const Eigen::Vector3d half(config.table_half_extent_m, config.table_half_extent_m, 0.5 * config.table_thickness_m);
    auto shape = std::make_unique<btBoxShape>(btVector3(half.x(), half.y(), half.z()));
    shape->setMargin(0.0);
    obstacles.push_back({"table", ObstacleKind::kTable, std::move(shape), X, half});
  }
  for (const auto& s : input.robot_shapes)
    obstacles.push_back({"robot:" + s.name, ObstacleKind::kRobot, MakeBtShape(s), s.pose, s.LocalHalfExtents()});
  for (const auto& s : input.part_shapes)
    obstacles.push_back({"part:" + s.name, ObstacleKind::kPart, MakeBtShape(s), X_ap * s.pose, s.LocalHalfExtents()});

  // The frame on the table: z up the normal, x the part's x projected on the plane (its y if x is near the
  // normal). Tool orientation at yaw psi: R_P Rz(psi) Rx(pi), so tool z = -n (the approach) and tool x is at
  // angle psi from the projected part x.
  Eigen::Matrix3d R_P;
  {
    Eigen::Vector3d x = X_ap.linear().col(0) - n.dot(X_ap.linear().col(0)) * n;
    if (x.norm() < 0.1) x = X_ap.linear().col(1) - n.dot(X_ap.linear().col(1)) * n;
    x.normalize();
    R_P.col(0) = x;
    R_P.col(1) = n.cross(x);
    R_P.col(2) = n;
  }
  auto tool_rotation = [&](double psi) {
    return Eigen::Matrix3d(R_P * Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(common::kPi, Eigen::Vector3d::UnitX()));
  };
  // The part's support from the centroid along +-u (over its whole height).
  auto half_widths = [&](const Eigen::Vector3d& u) {
    double plus = -std::numeric_limits<double>::infinity(), minus = plus;
    for (const auto& s : input.part_shapes) {
      plus = std::max(plus, Support(s, X_ap, u) - centroid.dot(u));
      minus = std::max(minus, Support(s, X_ap, -u) + centroid.dot(u));
    }
    return std::make_pair(plus, minus);
  };
  auto closing_width = [&](double psi) {
    const auto [plus, minus] = half_widths(tool_rotation(psi).col(1));
    return plus + minus;
  };

  // The narrowest closing direction (0.5 deg scan over half a turn: the width has period pi), then the yaws tried
  // from it in steps of yaw_step_rad all round (psi and psi + pi differ in the wrist and the camera's side).
  double psi_narrow = 0.0, best_width = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 360; ++i) {
    const double psi = i * common::kPi / 360.0;
    const double w = closing_width(psi);
    if (w < best_width - 1e-12) {
      best_width = w;
      psi_narrow = psi;
    }
  }
  const int yaw_count = std::max(1, static_cast<int>(std::ceil(2.0 * common::kPi / config.yaw_step_rad - 1e-9)));

  const std::array<std::pair<const char*, double>, 3> descent = {{
      {"approach", config.approach_height_m},
      {"pre_contact", config.precontact_height_m},
      {"contact", 0.0},
  }};
  const Eigen::Isometry3d X_tcp_tool0 = Eigen::Isometry3d(Eigen::Translation3d(0, 0, -config.tcp_offset_m));

  std::vector<Candidate> candidates;
  std::string unreachable_reason;
  for (int k = 0; k < yaw_count; ++k) {
    const double psi = common::WrapAngle(psi_narrow + k * config.yaw_step_rad);
    const Eigen::Matrix3d R = tool_rotation(psi);
    auto tcp_at = [&](double height) {
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.linear() = R;
      X.translation() = centroid + height * n;
      return X;
    };
    const auto [plus, minus] = half_widths(R.col(1));
    const double close_opening =
        std::clamp(std::max(plus, minus) - kAimmPadClosedOffsetM, 0.0, config.finger_open_m);

    const Eigen::Isometry3d X_approach = tcp_at(config.approach_height_m);
    const std::vector<JointVector> approach_q =
        RankIkSolutions(kin.InverseAll(X_approach * X_tcp_tool0, input.q_current(5)), config.limits, input.q_current);
    if (approach_q.empty() && unreachable_reason.empty())
      unreachable_reason = "no IK solution within the joint limits for 'approach' at yaw " + FormatDeg(psi);
    for (const JointVector& q_app : approach_q) {
      Candidate c{psi, plus + minus, close_opening, {}, WeightedJointDistance(input.q_current, q_app)};
      c.waypoints.push_back({"approach", X_approach, q_app, config.finger_open_m});
      bool ok = true;
      auto follow = [&](const char* name, const Eigen::Isometry3d& X_tcp) {
        const JointVector& q_prev = c.waypoints.back().q;
        const std::vector<JointVector> sol =
            RankIkSolutions(kin.InverseAll(X_tcp * X_tcp_tool0, q_prev(5)), config.limits, q_prev);
        if (sol.empty()) {
          if (unreachable_reason.empty())
            unreachable_reason = std::string("no IK solution within the joint limits for '") + name + "' at yaw " +
                                 FormatDeg(psi);
          return false;
        }
        if ((sol.front() - q_prev).cwiseAbs().maxCoeff() > config.max_waypoint_joint_change_rad) {
          if (unreachable_reason.empty())
            unreachable_reason = std::string("the IK branch flips between '") + c.waypoints.back().name + "' and '" +
                                 name + "' at yaw " + FormatDeg(psi);
          return false;
        }
        c.joint_cost += WeightedJointDistance(q_prev, sol.front());
        c.waypoints.push_back({name, X_tcp, sol.front(), config.finger_open_m});
        return true;
      };
      for (size_t i = 1; i < descent.size() && ok; ++i) ok = follow(descent[i].first, tcp_at(descent[i].second));
      if (!ok) continue;
      TouchWaypoint close = c.waypoints.back();
      close.name = "close";
      close.finger_opening_m = close_opening;
      c.waypoints.push_back(close);
      c.waypoints.back().finger_opening_m = close_opening;
      // The fingers reopen at contact before the retreat (touching, not carrying: paper 002 Sec. 4).
      if (!follow("retreat", tcp_at(config.retreat_height_m))) continue;
      candidates.push_back(std::move(c));
    }
  }

  TouchPlan plan;
  if (candidates.empty()) {
    plan.status = TouchPlanStatus::kUnreachable;
    plan.reason = unreachable_reason + " (and every other yaw and IK branch tried)";
    return plan;
  }
  // Narrowest closing width first (to 0.5 mm), then the least joint motion.
  std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    const long wa = std::lround(a.width / 5e-4), wb = std::lround(b.width / 5e-4);
    if (wa != wb) return wa < wb;
    return a.joint_cost < b.joint_cost;
  });

  ClearanceScene scene(kin, config, std::move(obstacles));
  const std::vector<Piece> open = scene.Gripper(config.finger_open_m);
  std::optional<Violation> first_violation;
  for (const Candidate& c : candidates) {
    ++plan.candidates_tried;
    scene.ResetMinimum();
    const std::vector<Piece> closed = scene.Gripper(c.close_opening);
    std::optional<Violation> v;
    // Waypoints first (cheap, and the likeliest to fail), then the moves between them.
    for (const TouchWaypoint& w : c.waypoints) {
      const bool closing = w.name == "close";
      v = scene.CheckState(w.q, closing ? closed : open, closing, w.name);
      if (v) break;
    }
    if (!v && config.check_move_from_current)
      v = scene.CheckMove(input.q_current, c.waypoints[0].q, open, "current -> approach");
    for (size_t i = 0; !v && i + 1 < c.waypoints.size(); ++i) {
      const TouchWaypoint& a = c.waypoints[i];
      const TouchWaypoint& b = c.waypoints[i + 1];
      if (a.name == "close" || b.name == "close") continue;  // same joints as contact: the gripper alone moves
      v = scene.CheckMove(a.q, b.q, open, a.name + " -> " + b.name);
    }
    if (c.waypoints.size() >= 5 && !v)  // contact -> retreat, skipped above around `close`
      v = scene.CheckMove(c.waypoints[2].q, c.waypoints[4].q, open, "contact -> retreat");
    if (!v) {
      plan.status = TouchPlanStatus::kOk;
      plan.waypoints = c.waypoints;
      plan.yaw_rad = c.yaw;
      plan.closing_width_m = c.width;
      plan.min_clearance_m = scene.min_distance();
      plan.min_clearance_pair = scene.min_pair();
      return plan;
    }
    if (!first_violation) {
      first_violation = v;
      plan.yaw_rad = c.yaw;
      plan.closing_width_m = c.width;
    }
  }
  plan.status = TouchPlanStatus::kInCollision;
  plan.min_clearance_m = first_violation->distance_m;
  plan.min_clearance_pair = first_violation->pair;
  plan.failed_at = first_violation->where;
  plan.reason = first_violation->pair + " at " + first_violation->where + ": distance " +
                FormatMm(first_violation->distance_m) + " < clearance " + FormatMm(config.clearance_m) +
                " (preferred yaw " + FormatDeg(plan.yaw_rad) + "; all " + std::to_string(plan.candidates_tried) +
                " reachable yaw/IK-branch candidates collide)";
  return plan;
}

std::vector<JointMove> TouchPlanMoves(const TouchPlan& plan, const JointVector& q_current, const MotionLimits& limits,
                                      const DhParameters& dh) {
  if (plan.status != TouchPlanStatus::kOk || plan.waypoints.empty())
    throw std::invalid_argument("TouchPlanMoves: the plan is not kOk");
  const Ur5Kinematics kin(dh);
  std::vector<JointMove> moves;
  JointVector q = q_current;
  for (const TouchWaypoint& w : plan.waypoints) {
    moves.push_back(PlanJointMove(kin, q, w.q, limits));
    q = w.q;
  }
  return moves;
}

}  // namespace control
