// MotorCommands: the central commands of the tongue muscles, the value type between scores/
// (which makes them from a phoneme score) and biomech/ (which obeys them). For each muscle, λ
// as an offset from its rest value (metres; negative = activation), piecewise-linear in time
// and held outside the given times (Feldman's λ-model; Perrier et al. 2003).
#pragma once
#include <string>
#include <vector>

#include "glossa/PiecewiseLinear.h"

namespace glossa {

struct MotorCommands {
    std::vector<std::string> muscles;           // names, e.g. "GGP"
    std::vector<double> time_s;                 // strictly increasing
    std::vector<std::vector<double>> offset_m;  // offset_m[row][muscle]

    // The offsets at time t, in the order of `muscles`.
    std::vector<double> at(double t) const {
        return time_s.empty() ? std::vector<double>(muscles.size(), 0.0) : interpolateRows(time_s, offset_m, t);
    }
};

}  // namespace glossa
