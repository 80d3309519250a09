#include "sim/instance_geometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace sim {

InstanceGeometry::InstanceGeometry(const World& world, const std::string& instance) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const Eigen::Isometry3d X_body_world = world.BodyPose(world.BodyId(instance)).inverse();
  for (int g : world.GeomsOf(instance)) {
    Eigen::Isometry3d X_world_geom = Eigen::Isometry3d::Identity();
    const mjtNum* p = d->geom_xpos + 3 * g;
    const mjtNum* R = d->geom_xmat + 9 * g;
    X_world_geom.translation() << p[0], p[1], p[2];
    X_world_geom.linear() << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
    const char* geom_name = mj_id2name(m, mjOBJ_GEOM, g);
    const std::string name = geom_name != nullptr && geom_name[0] != '\0'
                                 ? std::string(geom_name)
                                 : "geom_" + std::to_string(primitives_.size());
    Primitive q{m->geom_type[g], name, X_body_world * X_world_geom,
                Eigen::Vector3d(m->geom_size[3 * g], m->geom_size[3 * g + 1], m->geom_size[3 * g + 2])};
    Eigen::Vector3d half;
    switch (q.type) {
      case mjGEOM_BOX: half = q.size; break;
      case mjGEOM_ELLIPSOID: q.type = mjGEOM_BOX; half = q.size; break;
      case mjGEOM_SPHERE: half = Eigen::Vector3d::Constant(q.size[0]); break;
      case mjGEOM_CYLINDER: half = Eigen::Vector3d(q.size[0], q.size[0], q.size[1]); break;
      case mjGEOM_CAPSULE: half = Eigen::Vector3d(q.size[0], q.size[0], q.size[1] + q.size[0]); break;
      default:
        throw SceneError(instance, "geom", "type " + std::to_string(q.type) + " has no ground-truth geometry");
    }
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d c((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(), (i & 4 ? 1 : -1) * half.z());
      bounds_.extend(q.X_body_geom * c);
    }
    primitives_.push_back(q);
  }
  if (primitives_.empty()) throw SceneError(instance, "geom", "instance has no geoms");
}

double InstanceGeometry::PrimitiveDistance(const Primitive& q, const Eigen::Vector3d& p_body) {
  const Eigen::Vector3d p = q.X_body_geom.inverse() * p_body;
  switch (q.type) {
    case mjGEOM_BOX: {
      const Eigen::Vector3d e = p.cwiseAbs() - q.size;
      return e.cwiseMax(0.0).norm() + std::min(e.maxCoeff(), 0.0);
    }
    case mjGEOM_SPHERE:
      return p.norm() - q.size[0];
    case mjGEOM_CYLINDER: {
      const Eigen::Vector2d e(std::hypot(p.x(), p.y()) - q.size[0], std::abs(p.z()) - q.size[1]);
      return e.cwiseMax(0.0).norm() + std::min(e.maxCoeff(), 0.0);
    }
    default: {  // capsule
      const double z = std::clamp(p.z(), -q.size[1], q.size[1]);
      return (p - Eigen::Vector3d(0, 0, z)).norm() - q.size[0];
    }
  }
}

double InstanceGeometry::SignedDistance(const Eigen::Vector3d& p_body) const {
  double best = 1e9;
  for (const auto& q : primitives_) best = std::min(best, PrimitiveDistance(q, p_body));
  return best;
}

std::vector<SurfaceSample> InstanceGeometry::SampleSurface(double spacing_m) const {
  std::vector<SurfaceSample> out;
  auto keep = [&](size_t self, const Eigen::Vector3d& p_geom, const Eigen::Vector3d& n_geom) {
    const Primitive& q = primitives_[self];
    const Eigen::Vector3d p = q.X_body_geom * p_geom;
    for (size_t j = 0; j < primitives_.size(); ++j) {
      if (j != self && PrimitiveDistance(primitives_[j], p) < -1e-4) return;  // buried in another primitive
    }
    out.push_back({p, q.X_body_geom.linear() * n_geom});
  };
  for (size_t i = 0; i < primitives_.size(); ++i) {
    const Primitive& q = primitives_[i];
    if (q.type == mjGEOM_BOX) {
      for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        const int nu = std::max(1, static_cast<int>(std::ceil(2 * q.size[u] / spacing_m)));
        const int nv = std::max(1, static_cast<int>(std::ceil(2 * q.size[v] / spacing_m)));
        for (int side = -1; side <= 1; side += 2) {
          for (int a = 0; a < nu; ++a) {
            for (int b = 0; b < nv; ++b) {
              Eigen::Vector3d p, n = Eigen::Vector3d::Zero();
              p[axis] = side * q.size[axis];
              p[u] = -q.size[u] + (a + 0.5) * 2 * q.size[u] / nu;
              p[v] = -q.size[v] + (b + 0.5) * 2 * q.size[v] / nv;
              n[axis] = side;
              keep(i, p, n);
            }
          }
        }
      }
    } else {  // round primitives: rings of samples (sphere: latitude rings; cylinder/capsule: mantle + caps)
      const double r = q.size[0];
      const double h = q.type == mjGEOM_SPHERE ? 0.0 : q.size[1];
      const int nphi = std::max(8, static_cast<int>(std::ceil(2 * M_PI * r / spacing_m)));
      const int nz = std::max(1, static_cast<int>(std::ceil(2 * h / spacing_m)));
      for (int k = 0; k < nphi; ++k) {
        const double phi = 2 * M_PI * (k + 0.5) / nphi;
        const Eigen::Vector3d radial(std::cos(phi), std::sin(phi), 0.0);
        if (h > 0) {
          for (int z = 0; z < nz; ++z) keep(i, r * radial + Eigen::Vector3d(0, 0, -h + (z + 0.5) * 2 * h / nz), radial);
        }
        const int nr = std::max(1, static_cast<int>(std::ceil(r / spacing_m)));
        for (int s = 0; s < nr; ++s) {
          const double t = (s + 0.5) / nr;
          if (q.type == mjGEOM_CYLINDER) {
            keep(i, t * r * radial + Eigen::Vector3d(0, 0, h), Eigen::Vector3d::UnitZ());
            keep(i, t * r * radial - Eigen::Vector3d(0, 0, h), -Eigen::Vector3d::UnitZ());
          } else {  // hemispherical ends (sphere: both halves)
            const double el = t * M_PI / 2;
            const Eigen::Vector3d dir_up = std::cos(el) * radial + std::sin(el) * Eigen::Vector3d::UnitZ();
            const Eigen::Vector3d dir_dn = std::cos(el) * radial - std::sin(el) * Eigen::Vector3d::UnitZ();
            keep(i, r * dir_up + Eigen::Vector3d(0, 0, h), dir_up);
            keep(i, r * dir_dn - Eigen::Vector3d(0, 0, h), dir_dn);
          }
        }
      }
    }
  }
  return out;
}

namespace {

// A surface of revolution about the geom's z axis: `profile` is (radius, z) from the bottom pole to the top
// pole (radius 0 at both ends, > 0 between), each inner point a ring of `segments` vertices.
void AppendRevolved(const std::vector<std::pair<double, double>>& profile, int segments,
                    const Eigen::Isometry3d& X_body_geom, TriangleMesh* mesh) {
  const int first = static_cast<int>(mesh->vertices.size());
  const int rings = static_cast<int>(profile.size()) - 2;
  mesh->vertices.push_back(X_body_geom * Eigen::Vector3d(0, 0, profile.front().second));
  for (int i = 0; i < rings; ++i) {
    const auto [rho, z] = profile[i + 1];
    for (int k = 0; k < segments; ++k) {
      const double phi = 2 * M_PI * k / segments;
      mesh->vertices.push_back(X_body_geom * Eigen::Vector3d(rho * std::cos(phi), rho * std::sin(phi), z));
    }
  }
  mesh->vertices.push_back(X_body_geom * Eigen::Vector3d(0, 0, profile.back().second));
  const int bottom = first, top = first + 1 + rings * segments;
  auto ring = [&](int i, int k) { return first + 1 + i * segments + (k % segments); };
  for (int k = 0; k < segments; ++k) {
    mesh->triangles.push_back({bottom, ring(0, k + 1), ring(0, k)});  // seen from below: clockwise in phi
    for (int i = 0; i + 1 < rings; ++i) {
      mesh->triangles.push_back({ring(i, k), ring(i, k + 1), ring(i + 1, k + 1)});
      mesh->triangles.push_back({ring(i, k), ring(i + 1, k + 1), ring(i + 1, k)});
    }
    mesh->triangles.push_back({top, ring(rings - 1, k), ring(rings - 1, k + 1)});
  }
}

}  // namespace

std::vector<common::PrimitiveShape> InstanceGeometry::Primitives() const {
  std::vector<common::PrimitiveShape> out;
  for (const Primitive& q : primitives_) {
    switch (q.type) {
      case mjGEOM_BOX: out.push_back(common::PrimitiveShape::Box(q.name, q.X_body_geom, q.size)); break;
      case mjGEOM_SPHERE: out.push_back(common::PrimitiveShape::Sphere(q.name, q.X_body_geom, q.size[0])); break;
      case mjGEOM_CYLINDER:
        out.push_back(common::PrimitiveShape::Cylinder(q.name, q.X_body_geom, q.size[0], q.size[1]));
        break;
      default:  // capsule: the constructor admits nothing else
        out.push_back(common::PrimitiveShape::Capsule(q.name, q.X_body_geom, q.size[0], q.size[1]));
        break;
    }
  }
  return out;
}

TriangleMesh InstanceGeometry::Mesh(int segments) const {
  if (segments < 8 || segments % 4 != 0)
    throw std::invalid_argument("InstanceGeometry::Mesh: segments must be a multiple of 4 and >= 8, got " +
                                std::to_string(segments));
  TriangleMesh mesh;
  for (const Primitive& q : primitives_) {
    const int first = static_cast<int>(mesh.vertices.size());
    switch (q.type) {
      case mjGEOM_BOX: {
        // Corner i has x, y, z at the + side where bit 0, 1, 2 is set; two triangles per face.
        for (int i = 0; i < 8; ++i) {
          const Eigen::Vector3d c((i & 1 ? 1 : -1) * q.size.x(), (i & 2 ? 1 : -1) * q.size.y(),
                                  (i & 4 ? 1 : -1) * q.size.z());
          mesh.vertices.push_back(q.X_body_geom * c);
        }
        static constexpr int kFaces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                             {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};  // -x +x -y +y -z +z
        for (const auto& f : kFaces) {
          mesh.triangles.push_back({first + f[0], first + f[1], first + f[2]});
          mesh.triangles.push_back({first + f[0], first + f[2], first + f[3]});
        }
        break;
      }
      case mjGEOM_CYLINDER: {
        const double r = q.size[0], h = q.size[1];
        AppendRevolved({{0, -h}, {r, -h}, {r, h}, {0, h}}, segments, q.X_body_geom, &mesh);
        break;
      }
      default: {  // sphere, capsule: hemispheres at z = -h and +h (h = 0: a sphere)
        const double r = q.size[0], h = q.type == mjGEOM_SPHERE ? 0.0 : q.size[1];
        // Latitudes from the south pole to the north pole in segments / 2 equal steps; the equator (j = steps / 2)
        // is one ring per hemisphere, joined by the cylinder between them.
        const int steps = segments / 2;
        std::vector<std::pair<double, double>> profile{{0.0, -h - r}};
        for (int j = 1; j < steps; ++j) {
          const double lat = M_PI * (j - steps / 2) / steps;
          const double rho = r * std::cos(lat), z = r * std::sin(lat);
          if (j <= steps / 2) profile.emplace_back(rho, z - h);
          if (j >= steps / 2 && (j > steps / 2 || h > 0)) profile.emplace_back(rho, z + h);
        }
        profile.emplace_back(0.0, h + r);
        AppendRevolved(profile, segments, q.X_body_geom, &mesh);
        break;
      }
    }
  }
  // Angle-weighted vertex normals (Thuermer and Wuethrich 1998): a box corner gets the diagonal, whatever the
  // split of its faces into triangles.
  mesh.normals.assign(mesh.vertices.size(), Eigen::Vector3d::Zero());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d& b = mesh.vertices[t[1]];
    const Eigen::Vector3d& c = mesh.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    const Eigen::Vector3d* p[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d u = (*p[(k + 1) % 3] - *p[k]).normalized(), v = (*p[(k + 2) % 3] - *p[k]).normalized();
      mesh.normals[t[k]] += std::acos(std::clamp(u.dot(v), -1.0, 1.0)) * n;
    }
  }
  for (auto& n : mesh.normals) n.normalize();
  return mesh;
}

}  // namespace sim
