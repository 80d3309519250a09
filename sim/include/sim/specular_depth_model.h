// What a time-of-flight depth camera (Azure-Kinect-like, the AIMM's wrist camera) does on polished metal, applied to a
// depth image per pixel of a reflective material: saturated holes near the mirror direction, weak noisy returns and
// dropouts at oblique incidence, and multipath returns biased long. Paper 002, Sec. 4: object 4, "its metallic surface
// has many reflections that create lots of noise in the camera", and the pose network failed on it.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "perception/types.h"

namespace sim {

// One surface's optics, read from its MuJoCo material (all in [0, 1]):
//  - reflectance (mjModel::mat_reflectance): the mirror-like share of the reflected light. > 0 marks a polished metal;
//    0 leaves the surface to the ordinary depth noise model (depth_sensor_model.h). At the ToF's 850 nm a surface is a
//    mirror only when its roughness is well below the wavelength (Rayleigh: the coherent share is
//    exp(-(4 pi Ra / lambda)^2), 0.6 at Ra = 0.05 um, nothing left at the Ra >= 0.4 um of a turned or milled face).
//  - specular, shininess (mat_specular, mat_shininess): the Phong lobe MuJoCo renders, exponent n = 128 * shininess
//    (the OpenGL exponent MuJoCo sets) and strength `specular`; here they shape the lobe that saturates the pixel.
struct SpecularMaterialParams {
  double reflectance = 0.0;
  double specular = 0.0;
  double shininess = 0.0;
};

// Per geom id (as RenderSegmentation writes them); all-zero entries for geoms without a material or with reflectance 0.
struct SpecularSurfaceTable {
  std::vector<SpecularMaterialParams> per_geom;
  bool IsReflective(int geom) const {
    return geom >= 0 && geom < static_cast<int>(per_geom.size()) && per_geom[geom].reflectance > 0.0;
  }
  int CountReflective() const;
};

// The table of a compiled model. `overrides` (material name -> params) replace a material's values, e.g. a scenario
// that makes a part matte or polished without editing its MJCF. Throws std::invalid_argument for a name that is not a
// material of the model or a value outside [0, 1].
SpecularSurfaceTable SpecularSurfacesFromModel(const mjModel* model,
                                               const std::map<std::string, SpecularMaterialParams>& overrides = {});

struct SpecularDepthConfig {
  // (a) Saturation. The specular lobe's strength toward the camera, relative to a perfect polished mirror
  // (reflectance = specular = 1, n = 128) seen exactly head-on, is
  //   L = reflectance * specular * (n + 2) / 130 * cos^n(2 theta)       (energy-normalised Phong; camera and emitter
  // coincide, so the mirror direction misses the lens by twice the incidence angle theta). The pixel saturates (the
  // Azure Kinect reports it invalid) where L exceeds this level. A polished mirror's return at the lens is some
  // hundreds of times a matte return, the sensor's headroom above a matte return a few times: 0.02 puts the edge of the
  // hole of part_4 (reflectance 0.6, n = 128) at theta = 6.6 deg, i.e. a hole ~100 px wide on a plate seen face-on from
  // 0.45 m with f = 452 px, and keeps a weak mirror (reflectance 0.05, specular 0.6, n = 77: peak 0.018) from
  // saturating at all.
  double saturation_level = 0.02;

  // (b) Weak diffuse return. The light that is not mirrored comes back diffusely: its amplitude, relative to a matte
  // surface seen head-on, is a = (1 - reflectance) * cos(theta). Below a threshold the camera drops the pixel; the
  // share dropped is 1 / (1 + (a / weak_return_a50)^weak_return_steepness) (a logistic in log amplitude: half of the
  // pixels at a = a50). 0.15 drops half of part_4's pixels at theta = 68 deg and ~7 % at 45 deg.
  double weak_return_a50 = 0.15;
  double weak_return_steepness = 4.0;
  // The kept weak returns are noisier: the ToF phase noise grows as a^-sigma_amplitude_exponent (0.5 when shot noise
  // dominates, 1 when the pixel's noise floor, ambient and read noise, does, which is the case for weak returns), up
  // to max_sigma_factor times the reference sigma(z) = sigma_base_m + sigma_per_m * z (TimeOfFlightDepthConfig's
  // defaults). Extra noise of sigma(z) * sqrt(factor^2 - 1) is added, so that an input that already carries sigma(z)
  // ends with factor * sigma(z).
  double sigma_amplitude_exponent = 1.0;
  double max_sigma_factor = 10.0;
  double sigma_base_m = 0.0015;
  double sigma_per_m = 0.0015;

  // (c) Multipath. Light mirrored by the metal onto the table (or the table's light onto the metal) and back adds a
  // longer path to the pixel's return: a positive bias, a few centimetres where a part stands on a table 0.5 m from
  // the camera (the detour is a few cm to 10 cm, mixed with the direct return at about half weight, halved by the
  // round trip). It changes smoothly over a face: a random field on a grid of multipath_cell_px cells, values uniform
  // in [0, 2] (mean 1), bilinearly interpolated, times reflectance * multipath_bias_m. Mean bias of part_4's kept
  // pixels: 0.6 * 0.03 = 1.8 cm.
  double multipath_bias_m = 0.03;
  int multipath_cell_px = 16;

  // Normals come from the exact depth (one-sided differences in the camera frame toward the neighbour of smaller depth
  // step, only between pixels of the same geom whose depth differs by less than this share of the depth, so that
  // depth edges and ridges do not tilt them; exact on planes). A pixel without
  // a neighbour on one axis (a sliver: a face seen edge-on) is taken as seen at cos(theta) = 0.1.
  double normal_max_step_rel = 0.05;
};

// Throws std::invalid_argument naming the field when a value is out of its range.
void ValidateSpecularDepthConfig(const SpecularDepthConfig& config);

// What the model did to one frame, for a scenario's metrics. Pixels counted: of a reflective geom and valid (> 0) in
// the input depth and in the exact depth.
struct SpecularDepthStats {
  int reflective_pixels = 0;
  int saturated_pixels = 0;    // dropped by (a)
  int weak_return_pixels = 0;  // dropped by (b)
  int kept_pixels = 0;
  double dropped_share = 0.0;  // (saturated + weak) / reflective; 0 when there are none
  double mean_bias_m = 0.0;    // mean of (output - exact depth) over the kept pixels
  double rms_error_m = 0.0;    // root mean square of the same
};

// Returns `depth` (CV_32FC1, 0 or NaN invalid; the exact depth or the output of ApplyDepthNoise) with the pixels of
// reflective geoms corrupted as above; every other pixel is bit-identical to `depth`. `depth_exact` (CV_32FC1) gives
// the normals, `segmentation_geom_ids` (CV_32SC1, -1 background) the geom of each pixel, both from the same camera and
// resolution. Deterministic for a seed. Throws std::invalid_argument on mismatched images or ids beyond the table.
cv::Mat ApplySpecularDepth(const cv::Mat& depth, const cv::Mat& depth_exact, const cv::Mat& segmentation_geom_ids,
                           const SpecularSurfaceTable& surfaces, const perception::CameraIntrinsics& intrinsics,
                           const SpecularDepthConfig& config, uint64_t seed, SpecularDepthStats* stats = nullptr);

}  // namespace sim
