// MotorCommands: the central commands of the tongue muscles, the value type between scores/
// (which makes them from a phoneme score) and biomech/ (which obeys them). For each muscle, λ
// as an offset from its rest value (metres; negative = activation), piecewise-linear in time
// and held outside the given times (Feldman's λ-model; Perrier et al. 2003).
#pragma once
#include <algorithm>
#include <string>
#include <vector>

namespace glossa {

struct MotorCommands {
    std::vector<std::string> muscles;               // names, e.g. "GGP"
    std::vector<double> time_s;                     // strictly increasing
    std::vector<std::vector<double>> offset_m;      // offset_m[row][muscle]

    // The offsets at time t, in the order of `muscles`.
    std::vector<double> at(double t) const {
        std::vector<double> out(muscles.size(), 0.0);
        if (time_s.empty()) return out;
        if (t <= time_s.front()) return offset_m.front();
        if (t >= time_s.back()) return offset_m.back();
        const size_t i = static_cast<size_t>(std::upper_bound(time_s.begin(), time_s.end(), t) - time_s.begin()) - 1;
        const double w = (t - time_s[i]) / (time_s[i + 1] - time_s[i]);
        for (size_t m = 0; m < out.size(); ++m) out[m] = (1 - w) * offset_m[i][m] + w * offset_m[i + 1][m];
        return out;
    }
};

}  // namespace glossa
