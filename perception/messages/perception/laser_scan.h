// A planar laser scan, as a safety laser scanner (Sick S300, paper 002 Sec. 2.1) hands it over: ranges at equally
// spaced bearings in the scanner's own frame (x forward, y left, z up; bearings counter-clockwise from +x), like
// ROS sensor_msgs/LaserScan. A return beyond range_max or none at all is +infinity.
#pragma once

#include <vector>

namespace perception {

struct LaserScan {
  double angle_min = 0.0;        // rad, bearing of ranges[0]
  double angle_increment = 0.0;  // rad between consecutive beams
  double range_min = 0.0;        // m
  double range_max = 0.0;        // m
  double stamp_s = 0.0;          // s, time of the scan
  std::vector<double> ranges;    // m; +infinity: no return

  double Bearing(int i) const { return angle_min + i * angle_increment; }
};

}  // namespace perception
