// Exact geometry of a scene instance in its own body frame, read from its MJCF primitives: bounding box,
// distance of a point to the surface, surface samples and a triangle mesh. Ground truth for scoring automatic
// labels (3D boxes, fused point clouds) of the dataset cell (paper 003, Sec. 5.4 and 4.3 step 5) and the exact
// object models of its BOP export; sim/ only.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "common/primitive_shape.h"
#include "sim/world.h"

namespace sim {

struct SurfaceSample {
  Eigen::Vector3d point;   // body frame
  Eigen::Vector3d normal;  // outward
};

// Triangles wound counter-clockwise seen from outside (right-hand normal points out), as PLY and OpenGL expect.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;      // body frame
  std::vector<Eigen::Vector3d> normals;       // one per vertex, unit: angle-weighted mean of its faces' normals
  std::vector<std::array<int, 3>> triangles;  // indices into vertices
};

class InstanceGeometry {
 public:
  // Boxes, cylinders, capsules, spheres (ellipsoids as their bounding box). Throws SceneError for other types.
  InstanceGeometry(const World& world, const std::string& instance);

  // Axis-aligned bounds of the instance in its body frame.
  const Eigen::AlignedBox3d& bounds() const { return bounds_; }
  // Signed distance of the union of primitives (negative inside); exact outside, a bound inside.
  double SignedDistance(const Eigen::Vector3d& p_body) const;
  // Samples on each primitive's surface at about `spacing_m`, without those buried in another primitive.
  std::vector<SurfaceSample> SampleSurface(double spacing_m) const;
  // Every primitive as a closed mesh of its own, all in one (overlaps are not cut away: a renderer draws the
  // union, and the farthest pair of vertices is the union's). A box is 8 vertices and 12 triangles (ellipsoids
  // are their box, as above); cylinders, capsules and spheres are revolved with `segments` vertices per ring,
  // all on the true surface. An inscribed mesh, yet with `segments` a multiple of 4 it reaches the exact bounds
  // of a primitive whose axis is along a body axis, and opposite ring vertices give its exact diameter.
  // Throws std::invalid_argument unless `segments` is a multiple of 4 and >= 8.
  TriangleMesh Mesh(int segments = 64) const;
  // The primitives in the body frame, named after their geoms (unnamed ones "geom_<index within the instance>"),
  // for planners that check clearance against the part's CAD model (control/touch_centroid_skill.h). Ellipsoids
  // come out as their bounding box, as everywhere here.
  std::vector<common::PrimitiveShape> Primitives() const;

 private:
  struct Primitive {
    int type;
    std::string name;
    Eigen::Isometry3d X_body_geom;
    Eigen::Vector3d size;
  };
  static double PrimitiveDistance(const Primitive& q, const Eigen::Vector3d& p_body);
  std::vector<Primitive> primitives_;
  Eigen::AlignedBox3d bounds_;
};

}  // namespace sim
