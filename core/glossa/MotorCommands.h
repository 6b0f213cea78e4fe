// MotorCommands: the central commands of the tongue muscles, the value type between scores/
// (which makes them from a phoneme score) and biomech/ (which obeys them). For each muscle, λ
// as an offset from its rest value (metres; negative = activation), piecewise-linear in time
// and held outside the given times (Feldman's λ-model; Perrier et al. 2003).
#pragma once
#include <algorithm>
#include <string>
#include <vector>

namespace glossa {

// Rows of values at strictly increasing times, linear between them and held outside: the value
// at time t (rows non-empty).
inline std::vector<double> interpolateRows(const std::vector<double>& time_s, const std::vector<std::vector<double>>& rows, double t) {
    if (t <= time_s.front()) return rows.front();
    if (t >= time_s.back()) return rows.back();
    const size_t i = static_cast<size_t>(std::upper_bound(time_s.begin(), time_s.end(), t) - time_s.begin()) - 1;
    const double w = (t - time_s[i]) / (time_s[i + 1] - time_s[i]);
    std::vector<double> out(rows[i].size());
    for (size_t k = 0; k < out.size(); ++k) out[k] = (1 - w) * rows[i][k] + w * rows[i + 1][k];
    return out;
}

struct MotorCommands {
    std::vector<std::string> muscles;               // names, e.g. "GGP"
    std::vector<double> time_s;                     // strictly increasing
    std::vector<std::vector<double>> offset_m;      // offset_m[row][muscle]

    // The offsets at time t, in the order of `muscles`.
    std::vector<double> at(double t) const {
        return time_s.empty() ? std::vector<double>(muscles.size(), 0.0) : interpolateRows(time_s, offset_m, t);
    }
};

}  // namespace glossa
