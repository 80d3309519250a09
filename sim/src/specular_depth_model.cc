#include "sim/specular_depth_model.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sim {

int SpecularSurfaceTable::CountReflective() const {
  return static_cast<int>(std::count_if(per_geom.begin(), per_geom.end(),
                                        [](const SpecularMaterialParams& p) { return p.reflectance > 0.0; }));
}

namespace {

void CheckUnitRange(double v, const std::string& what) {
  if (!(v >= 0.0 && v <= 1.0)) {
    std::ostringstream s;
    s << what << " = " << v << " (expected a value in [0, 1])";
    throw std::invalid_argument(s.str());
  }
}

void Check(bool ok, const std::string& field, double v, const char* expected) {
  if (!ok) {
    std::ostringstream s;
    s << "specular depth config: " << field << " = " << v << " (expected " << expected << ")";
    throw std::invalid_argument(s.str());
  }
}

// MuJoCo sets the OpenGL Phong exponent to 128 * shininess; at least 1, so that a lobe exists.
double PhongExponent(double shininess) { return std::max(1.0, 128.0 * shininess); }

}  // namespace

SpecularSurfaceTable SpecularSurfacesFromModel(const mjModel* model,
                                               const std::map<std::string, SpecularMaterialParams>& overrides) {
  if (model == nullptr) throw std::invalid_argument("SpecularSurfacesFromModel: no model");
  std::vector<SpecularMaterialParams> per_material(model->nmat);
  for (int i = 0; i < model->nmat; ++i) {
    per_material[i] = {model->mat_reflectance[i], model->mat_specular[i], model->mat_shininess[i]};
  }
  for (const auto& [name, params] : overrides) {
    const int id = mj_name2id(model, mjOBJ_MATERIAL, name.c_str());
    if (id < 0) throw std::invalid_argument("specular override: no material named '" + name + "' in the model");
    CheckUnitRange(params.reflectance, "specular override '" + name + "': reflectance");
    CheckUnitRange(params.specular, "specular override '" + name + "': specular");
    CheckUnitRange(params.shininess, "specular override '" + name + "': shininess");
    per_material[id] = params;
  }
  SpecularSurfaceTable table;
  table.per_geom.resize(model->ngeom);
  for (int g = 0; g < model->ngeom; ++g) {
    const int mat = model->geom_matid[g];
    if (mat >= 0 && per_material[mat].reflectance > 0.0) table.per_geom[g] = per_material[mat];
  }
  return table;
}

void ValidateSpecularDepthConfig(const SpecularDepthConfig& c) {
  Check(c.saturation_level > 0.0, "saturation_level", c.saturation_level, "> 0");
  Check(c.weak_return_a50 >= 0.0, "weak_return_a50", c.weak_return_a50, ">= 0 (0: no weak-return dropouts)");
  Check(c.weak_return_steepness > 0.0, "weak_return_steepness", c.weak_return_steepness, "> 0");
  Check(c.sigma_amplitude_exponent >= 0.0, "sigma_amplitude_exponent", c.sigma_amplitude_exponent, ">= 0");
  Check(c.max_sigma_factor >= 1.0, "max_sigma_factor", c.max_sigma_factor, ">= 1");
  Check(c.sigma_base_m >= 0.0, "sigma_base_m", c.sigma_base_m, ">= 0");
  Check(c.sigma_per_m >= 0.0, "sigma_per_m", c.sigma_per_m, ">= 0");
  Check(c.multipath_bias_m >= 0.0, "multipath_bias_m", c.multipath_bias_m, ">= 0 (multipath lengthens the path)");
  Check(c.multipath_cell_px >= 1, "multipath_cell_px", c.multipath_cell_px, ">= 1");
  Check(c.normal_max_step_rel > 0.0, "normal_max_step_rel", c.normal_max_step_rel, "> 0");
}

cv::Mat ApplySpecularDepth(const cv::Mat& depth, const cv::Mat& depth_exact, const cv::Mat& segmentation_geom_ids,
                           const SpecularSurfaceTable& surfaces, const perception::CameraIntrinsics& K,
                           const SpecularDepthConfig& config, uint64_t seed, SpecularDepthStats* stats) {
  if (depth.type() != CV_32FC1 || depth_exact.type() != CV_32FC1 || segmentation_geom_ids.type() != CV_32SC1) {
    throw std::invalid_argument("ApplySpecularDepth: expected CV_32FC1 depth images and CV_32SC1 segmentation");
  }
  if (depth.size() != depth_exact.size() || depth.size() != segmentation_geom_ids.size()) {
    throw std::invalid_argument("ApplySpecularDepth: depth, exact depth and segmentation differ in size");
  }
  if (!(K.fx > 0.0 && K.fy > 0.0)) throw std::invalid_argument("ApplySpecularDepth: intrinsics need fx, fy > 0");
  ValidateSpecularDepthConfig(config);

  SpecularDepthStats st;
  cv::Mat out = depth.clone();  // every pixel not written below stays bit-identical
  if (surfaces.CountReflective() == 0) {
    if (stats) *stats = st;
    return out;
  }

  const int rows = depth.rows, cols = depth.cols;
  const int table_size = static_cast<int>(surfaces.per_geom.size());
  cv::RNG rng(seed);
  // The multipath field first, so that its values do not depend on how many reflective pixels the frame has.
  const int cell = config.multipath_cell_px;
  cv::Mat field(rows / cell + 2, cols / cell + 2, CV_32FC1);
  rng.fill(field, cv::RNG::UNIFORM, 0.0f, 2.0f);

  auto point = [&](int r, int c) {
    const double z = depth_exact.at<float>(r, c);
    return Eigen::Vector3d((c - K.cx) / K.fx * z, (r - K.cy) / K.fy * z, z);
  };
  double sum_err = 0.0, sum_err2 = 0.0;

  for (int r = 0; r < rows; ++r) {
    const int* seg = segmentation_geom_ids.ptr<int>(r);
    const float* z_in_row = depth.ptr<float>(r);
    const float* z_row = depth_exact.ptr<float>(r);
    float* out_row = out.ptr<float>(r);
    for (int c = 0; c < cols; ++c) {
      const int id = seg[c];
      if (id >= table_size) {
        throw std::invalid_argument("ApplySpecularDepth: segmentation id " + std::to_string(id) +
                                    " beyond the table's " +
                                    std::to_string(table_size) + " geoms");
      }
      if (!surfaces.IsReflective(id)) continue;
      const float z_in = z_in_row[c];
      const double z = z_row[c];
      if (!(z_in > 0.0f) || !(z > 0.0)) continue;  // NaN fails both: already invalid
      ++st.reflective_pixels;
      const SpecularMaterialParams& m = surfaces.per_geom[id];

      // Incidence angle from the exact depth: differences only toward neighbours on the same geom and surface.
      const double max_step = config.normal_max_step_rel * z;
      auto same_surface = [&](int r2, int c2) {
        if (r2 < 0 || r2 >= rows || c2 < 0 || c2 >= cols) return false;
        if (segmentation_geom_ids.at<int>(r2, c2) != id) return false;
        const double z2 = depth_exact.at<float>(r2, c2);
        return z2 > 0.0 && std::abs(z2 - z) < max_step;
      };
      // One-sided, toward the neighbour of smaller depth step: exact on a plane (back-projected points of a plane lie
      // in it), and a ridge pixel takes the normal of one of its two faces instead of their mean, which could face
      // the camera and saturate a line along every edge.
      auto tangent = [&](int dr, int dc, Eigen::Vector3d* t) {
        const bool fwd = same_surface(r + dr, c + dc), back = same_surface(r - dr, c - dc);
        if (!fwd && !back) return false;
        const bool use_fwd =
            fwd && (!back || std::abs(depth_exact.at<float>(r + dr, c + dc) - z) <=
                                 std::abs(depth_exact.at<float>(r - dr, c - dc) - z));
        *t = use_fwd ? Eigen::Vector3d(point(r + dr, c + dc) - point(r, c))
                     : Eigen::Vector3d(point(r, c) - point(r - dr, c - dc));
        return true;
      };
      const Eigen::Vector3d p = point(r, c);
      Eigen::Vector3d tu, tv;
      double cos_theta = 0.1;  // a sliver: a face seen edge-on
      if (tangent(0, 1, &tu) && tangent(1, 0, &tv)) {
        const Eigen::Vector3d n = tu.cross(tv);
        const double nn = n.norm();
        if (nn > 0.0) cos_theta = std::min(1.0, std::abs(n.dot(p)) / (nn * p.norm()));
      }

      // (a) The specular lobe toward the lens (it misses the lens by 2 theta) saturates the pixel.
      const double exponent = PhongExponent(m.shininess);
      const double cos_2theta = 2.0 * cos_theta * cos_theta - 1.0;
      const double lobe = cos_2theta > 0.0 ? m.reflectance * m.specular * (exponent + 2.0) / 130.0 *
                                                 std::pow(cos_2theta, exponent)
                                           : 0.0;
      // Both draws are made for every counted pixel, so that a pixel's fate does not change the next one's numbers.
      const double u = rng.uniform(0.0, 1.0);
      const double g = rng.gaussian(1.0);
      if (lobe > config.saturation_level) {
        out_row[c] = 0.0f;
        ++st.saturated_pixels;
        continue;
      }
      // (b) The weak diffuse rest: dropped below the camera's amplitude threshold, noisier where kept.
      const double a = (1.0 - m.reflectance) * cos_theta;
      const double p_drop =
          config.weak_return_a50 <= 0.0
              ? 0.0
              : (a <= 0.0 ? 1.0 : 1.0 / (1.0 + std::pow(a / config.weak_return_a50, config.weak_return_steepness)));
      if (u < p_drop) {
        out_row[c] = 0.0f;
        ++st.weak_return_pixels;
        continue;
      }
      const double factor =
          std::min(config.max_sigma_factor, std::pow(std::max(a, 1e-9), -config.sigma_amplitude_exponent));
      const double sigma =
          (config.sigma_base_m + config.sigma_per_m * z_in) * std::sqrt(std::max(0.0, factor * factor - 1.0));
      // (c) Multipath: a smooth positive bias (bilinear in the coarse field).
      const double fx = (c + 0.5) / cell, fy = (r + 0.5) / cell;
      const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
      const double wx = fx - x0, wy = fy - y0;
      const double f = (1 - wy) * ((1 - wx) * field.at<float>(y0, x0) + wx * field.at<float>(y0, x0 + 1)) +
                       wy * ((1 - wx) * field.at<float>(y0 + 1, x0) + wx * field.at<float>(y0 + 1, x0 + 1));
      const double bias = m.reflectance * config.multipath_bias_m * f;
      const float z_out = static_cast<float>(z_in + sigma * g + bias);
      out_row[c] = z_out;
      ++st.kept_pixels;
      const double err = z_out - z;
      sum_err += err;
      sum_err2 += err * err;
    }
  }
  if (st.reflective_pixels > 0) {
    st.dropped_share = static_cast<double>(st.saturated_pixels + st.weak_return_pixels) / st.reflective_pixels;
  }
  if (st.kept_pixels > 0) {
    st.mean_bias_m = sum_err / st.kept_pixels;
    st.rms_error_m = std::sqrt(sum_err2 / st.kept_pixels);
  }
  if (stats) *stats = st;
  return out;
}

}  // namespace sim
