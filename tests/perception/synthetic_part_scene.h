// Synthetic wrist-camera depth images of a part on a table, for the part pose tests: parts built from boxes and
// cylinders (shaped like models/parts/part_1, part_3 and part_4), their surface sampled into a PartModel, and a
// depth image ray-cast analytically (table, floor, part) with Gaussian depth noise and dropouts.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <vector>

#include "perception/part_pose_estimator.h"
#include "perception/types.h"

namespace perception::testing {

constexpr double kPi = 3.14159265358979323846;

// A box (half sizes) or a cylinder (radius, half height, axis along its z) placed in the part frame.
struct Primitive {
  enum class Kind { kBox, kCylinder } kind = Kind::kBox;
  Eigen::Isometry3d X_part_primitive = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();  // box: half sizes; cylinder: (radius, radius, half height)
};

inline Primitive Box(const Eigen::Vector3d& half, const Eigen::Vector3d& pos, double pitch_rad = 0.0) {
  Primitive p;
  p.kind = Primitive::Kind::kBox;
  p.half = half;
  p.X_part_primitive.translation() = pos;
  p.X_part_primitive.linear() = Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return p;
}

inline Primitive Cylinder(double radius, double half_height, const Eigen::Vector3d& pos) {
  Primitive p;
  p.kind = Primitive::Kind::kCylinder;
  p.half = Eigen::Vector3d(radius, radius, half_height);
  p.X_part_primitive.translation() = pos;
  return p;
}

inline double Deg(double deg) { return deg * kPi / 180.0; }

// part_1: 100 x 60 x 8 mm base leg, 60 x 8 x 72 mm upright at its -x end, a 45 deg brace on the +y side.
inline std::vector<Primitive> LBracket() {
  return {Box({0.05, 0.03, 0.004}, {0, 0, 0.004}), Box({0.004, 0.03, 0.036}, {-0.046, 0, 0.044}),
          Box({0.028, 0.002, 0.004}, {-0.022, 0.026, 0.030}, Deg(45))};
}

// part_3: flange r 35 mm x 8 mm, sleeve r 22 mm x 45 mm, chamfer ring r 20 mm x 3 mm; symmetric about z.
inline std::vector<Primitive> FlangedBushing() {
  return {Cylinder(0.035, 0.004, {0, 0, 0.004}), Cylinder(0.022, 0.0225, {0, 0, 0.0305}),
          Cylinder(0.020, 0.0015, {0, 0, 0.0545})};
}

// part_4: 100 x 50 x 5 mm base plate, 90 x 50 x 5 mm plate rising at 45 deg from its +x end, two ribs.
inline std::vector<Primitive> AngledBracket() {
  return {Box({0.05, 0.025, 0.0025}, {-0.0327, 0, 0.0025}), Box({0.045, 0.025, 0.0025}, {0.0491, 0, 0.0343}, Deg(-45)),
          Box({0.010, 0.0025, 0.004}, {0.0302, 0.0175, 0.0104}, Deg(-22.5)),
          Box({0.010, 0.0025, 0.004}, {0.0302, -0.0175, 0.0104}, Deg(-22.5))};
}

// Inside (or on, within tol) the primitive; p in the part frame.
inline bool Inside(const Primitive& prim, const Eigen::Vector3d& p_part, double tol) {
  const Eigen::Vector3d p = prim.X_part_primitive.inverse() * p_part;
  if (prim.kind == Primitive::Kind::kBox) return (p.cwiseAbs() - prim.half).maxCoeff() <= tol;
  return std::hypot(p.x(), p.y()) <= prim.half.x() + tol && std::abs(p.z()) <= prim.half.z() + tol;
}

// Surface samples about `spacing` apart with outward normals; points inside (or on) another primitive are
// interior faces and are dropped. The centroid is the volume-weighted one of the primitives (their overlaps are
// negligible in these parts).
inline PartModel SampleModel(const std::string& name, const std::vector<Primitive>& prims, bool symmetric,
                             double spacing = 0.002) {
  PartModel model;
  model.name = name;
  model.symmetric = symmetric;
  auto add = [&](size_t self, const Eigen::Vector3d& p_local, const Eigen::Vector3d& n_local) {
    const Eigen::Vector3d p = prims[self].X_part_primitive * p_local;
    for (size_t k = 0; k < prims.size(); ++k) {
      if (k != self && Inside(prims[k], p, 1e-5)) return;
    }
    model.points.push_back(p);
    model.normals.push_back(prims[self].X_part_primitive.linear() * n_local);
  };
  double volume = 0.0;
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < prims.size(); ++i) {
    const Primitive& prim = prims[i];
    const Eigen::Vector3d& h = prim.half;
    if (prim.kind == Primitive::Kind::kBox) {
      for (int axis = 0; axis < 3; ++axis) {
        const int a = (axis + 1) % 3, b = (axis + 2) % 3;
        const int na = std::max(1, static_cast<int>(std::ceil(2 * h[a] / spacing)));
        const int nb = std::max(1, static_cast<int>(std::ceil(2 * h[b] / spacing)));
        for (int sign = -1; sign <= 1; sign += 2) {
          for (int ia = 0; ia <= na; ++ia) {
            for (int ib = 0; ib <= nb; ++ib) {
              Eigen::Vector3d p, n = Eigen::Vector3d::Zero();
              p[axis] = sign * h[axis];
              p[a] = -h[a] + 2 * h[a] * ia / na;
              p[b] = -h[b] + 2 * h[b] * ib / nb;
              n[axis] = sign;
              add(i, p, n);
            }
          }
        }
      }
      const double v = 8 * h.x() * h.y() * h.z();
      volume += v;
      weighted += v * prim.X_part_primitive.translation();
    } else {
      const double r = h.x(), hz = h.z();
      const int n_around = std::max(8, static_cast<int>(std::ceil(2 * kPi * r / spacing)));
      const int n_up = std::max(1, static_cast<int>(std::ceil(2 * hz / spacing)));
      for (int k = 0; k < n_around; ++k) {
        const double a = 2 * kPi * k / n_around;
        const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0);
        for (int j = 0; j <= n_up; ++j) add(i, r * radial + Eigen::Vector3d(0, 0, -hz + 2 * hz * j / n_up), radial);
      }
      const int n_rings = std::max(1, static_cast<int>(std::ceil(r / spacing)));
      for (int sign = -1; sign <= 1; sign += 2) {
        add(i, Eigen::Vector3d(0, 0, sign * hz), Eigen::Vector3d(0, 0, sign));
        for (int ring = 1; ring <= n_rings; ++ring) {
          const double rr = r * ring / n_rings;
          const int n = std::max(6, static_cast<int>(std::ceil(2 * kPi * rr / spacing)));
          for (int k = 0; k < n; ++k) {
            const double a = 2 * kPi * k / n;
            add(i, Eigen::Vector3d(rr * std::cos(a), rr * std::sin(a), sign * hz), Eigen::Vector3d(0, 0, sign));
          }
        }
      }
      const double v = kPi * r * r * 2 * hz;
      volume += v;
      weighted += v * prim.X_part_primitive.translation();
    }
  }
  model.centroid = weighted / volume;
  model.diameter_m = ModelDiameter(model.points);
  return model;
}

// Ray (origin o, direction d, both in the primitive's frame) against the primitive: smallest t > 0, or inf.
inline double IntersectLocal(const Primitive& prim, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d& h = prim.half;
  if (prim.kind == Primitive::Kind::kBox) {
    double t0 = -kInf, t1 = kInf;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(d[a]) < 1e-12) {
        if (std::abs(o[a]) > h[a]) return kInf;
        continue;
      }
      double ta = (-h[a] - o[a]) / d[a], tb = (h[a] - o[a]) / d[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (t0 > t1 || t1 <= 0) return kInf;
    return t0 > 0 ? t0 : kInf;
  }
  double best = kInf;
  const double r = h.x(), hz = h.z();
  const double A = d.x() * d.x() + d.y() * d.y();
  if (A > 1e-12) {
    const double B = 2 * (o.x() * d.x() + o.y() * d.y());
    const double C = o.x() * o.x() + o.y() * o.y() - r * r;
    const double disc = B * B - 4 * A * C;
    if (disc >= 0) {
      const double t = (-B - std::sqrt(disc)) / (2 * A);
      if (t > 0 && std::abs(o.z() + t * d.z()) <= hz) best = t;
    }
  }
  if (std::abs(d.z()) > 1e-12) {
    for (int sign = -1; sign <= 1; sign += 2) {
      const double t = (sign * hz - o.z()) / d.z();
      if (t > 0 && t < best && std::hypot(o.x() + t * d.x(), o.y() + t * d.y()) <= r) best = t;
    }
  }
  return best;
}

struct PlacedPart {
  std::vector<Primitive> primitives;
  Eigen::Isometry3d X_world_part = Eigen::Isometry3d::Identity();
};

// The world of these scenes: z up, a table top at table_z (a box of the given half extents about table_centre,
// so the camera can see past its edges), the floor at z = 0.
struct TableScene {
  double table_z = 0.72;
  Eigen::Vector2d table_centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d table_half = Eigen::Vector2d(0.6, 0.4);
  bool has_table = true;
  bool has_floor = true;
  std::vector<PlacedPart> parts;
  // Extra world-frame boxes (a wall for the no-table case).
  std::vector<Primitive> obstacles;
};

struct DepthNoise {
  double sigma_m = 0.0015;
  double dropout = 0.01;  // share of pixels with no return
};

inline CameraIntrinsics WristTofIntrinsics() {
  CameraIntrinsics k;
  k.width = 640;
  k.height = 576;
  k.fx = k.fy = 452.0;
  k.cx = 319.5;
  k.cy = 287.5;
  return k;
}

// An optical camera (z forward, y down in the image) at `eye` looking at `target`, world z up.
inline Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d y = -Eigen::Vector3d::UnitZ() + z.z() * z;  // world down, made perpendicular to z
  if (y.norm() < 1e-6) y = Eigen::Vector3d::UnitY();
  y.normalize();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = y.cross(z);
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = eye;
  return X;
}

// Depth image (CV_32FC1, metres along the optical axis, 0 = no return) ray-cast from the scene.
inline cv::Mat RenderDepth(const TableScene& scene, const CameraIntrinsics& k, const Eigen::Isometry3d& X_world_camera,
                           const DepthNoise& noise, std::mt19937_64* rng) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<std::pair<Primitive, bool>> world;  // in the world frame
  if (scene.has_table) {
    Primitive top = Box({scene.table_half.x(), scene.table_half.y(), scene.table_z / 2},
                        {scene.table_centre.x(), scene.table_centre.y(), scene.table_z / 2});
    world.push_back({top, false});
  }
  for (const PlacedPart& part : scene.parts) {
    for (Primitive p : part.primitives) {
      p.X_part_primitive = part.X_world_part * p.X_part_primitive;
      world.push_back({p, true});
    }
  }
  for (const Primitive& p : scene.obstacles) world.push_back({p, false});
  std::vector<Eigen::Isometry3d> inverse;
  for (const auto& [p, is_part] : world) inverse.push_back(p.X_part_primitive.inverse());
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  cv::Mat depth(k.height, k.width, CV_32FC1, cv::Scalar(0));
  const Eigen::Vector3d o = X_world_camera.translation();
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d d_camera((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);  // t is the optical depth
      const Eigen::Vector3d d = X_world_camera.linear() * d_camera;
      double t = kInf;
      for (size_t i = 0; i < world.size(); ++i) {
        t = std::min(t, IntersectLocal(world[i].first, inverse[i] * o, inverse[i].linear() * d));
      }
      if (scene.has_floor && d.z() < 0) t = std::min(t, -o.z() / d.z());
      const double n = gauss(*rng);
      const bool drop = uniform(*rng) < noise.dropout;
      if (!std::isfinite(t) || drop) continue;
      depth.at<float>(v, u) = static_cast<float>(t + noise.sigma_m * n);
    }
  }
  return depth;
}

// A random resting pose on the table (yaw anywhere, within +-offset of the table centre) and a camera looking
// at the part from `height` above the table, tilted 20-40 deg off vertical, aimed within 2 cm of the part.
struct ViewSample {
  Eigen::Isometry3d X_world_part;
  Eigen::Isometry3d X_world_camera;
};

inline ViewSample RandomView(const TableScene& scene, std::mt19937_64* rng, double height = 0.45,
                             double offset = 0.08) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> yaw(-kPi, kPi);
  std::uniform_real_distribution<double> tilt(Deg(20), Deg(40));
  ViewSample s;
  s.X_world_part = Eigen::Isometry3d::Identity();
  s.X_world_part.translation() = Eigen::Vector3d(scene.table_centre.x() + offset * unit(*rng),
                                                 scene.table_centre.y() + offset * unit(*rng), scene.table_z);
  s.X_world_part.linear() = Eigen::AngleAxisd(yaw(*rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d target =
      s.X_world_part.translation() + Eigen::Vector3d(0.02 * unit(*rng), 0.02 * unit(*rng), 0.02);
  const double theta = tilt(*rng), phi = yaw(*rng);
  const Eigen::Vector3d eye = target + height / std::cos(theta) *
                                           Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                                           std::sin(theta) * std::sin(phi), std::cos(theta));
  s.X_world_camera = LookAt(eye, target);
  return s;
}

}  // namespace perception::testing
