// LandmarkTracks: flesh-point tracks (landmarks of the simulated tongue, or EMA coils) read
// back from a motion file — glossa's MOTION format (TongueFrames_csv.h) or any EMA data in it:
//   time_s,<NAME>_x_mm,<NAME>_y_mm,…   (other columns are ignored), uniformly sampled.
// What Trajectory_to_Movements analyses; SI units inside (m, s).
#pragma once
#include <string>
#include <vector>

namespace glossa::biomech {

// A landmark's track in m, sampled at t0_s + i·dt_s.
struct LandmarkTrack {
    std::string name;
    std::vector<double> x_m, y_m;
};

struct LandmarkTracks {
    double t0_s = 0, dt_s = 0;
    std::vector<LandmarkTrack> landmarks;
};

// Reads a motion file: every <NAME>_x_mm needs its <NAME>_y_mm, at least 5 samples, times
// increasing with every step within 1 % of the median (no silent resampling); else an
// InputError at FILE:LINE.
LandmarkTracks readLandmarkTracks(const std::string& path);
LandmarkTracks parseLandmarkTracks(const std::string& text, const std::string& name);

}  // namespace glossa::biomech
