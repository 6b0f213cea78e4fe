#include "glossa/acoustics/AreaFunction_to_Formants.h"

#include <cmath>
#include <numbers>
#include <optional>

#include "glossa/acoustics/AreaFunction_to_TransferFunction.h"

namespace glossa::acoustics {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// Complex secant iteration for a zero of the transfer denominator near s0.
std::optional<cplx> refinePole(const TransferDenominator& den, cplx s0, double step) {
    cplx x0 = s0, x1 = s0 + cplx(0, step);
    cplx f0 = den(x0), f1 = den(x1);
    for (int it = 0; it < 60; ++it) {
        const cplx df = f1 - f0;
        if (std::abs(df) == 0) break;
        const cplx x2 = x1 - f1 * (x1 - x0) / df;
        if (!std::isfinite(x2.real()) || !std::isfinite(x2.imag())) return std::nullopt;
        x0 = x1;
        f0 = f1;
        x1 = x2;
        f1 = den(x1);
        if (std::abs(x1 - x0) < 1e-9 * std::abs(x1)) return x1;
    }
    return std::nullopt;
}

// Fallback when the iteration fails: parabolic peak of the dB curve, −3 dB half-width.
Formant peakFromGrid(const std::vector<double>& db, size_t i, double f0, double df) {
    const double a = db[i - 1], b = db[i], c = db[i + 1];
    const double denom = a - 2 * b + c;
    const double p = (denom < 0) ? 0.5 * (a - c) / denom : 0.0;
    const double curvature = denom / (df * df);  // d²(dB)/df²
    // Near a resonance |H|² ∝ 1/((f−F)² + (B/2)²): −3 dB at ±B/2 ⇒ B = 2·√(−3/(½·curvature)).
    const double bw = (curvature < 0) ? 2 * std::sqrt(-6.0 / curvature) : 0.0;
    return {f0 + (static_cast<double>(i) + p) * df, bw};
}

}  // namespace

std::vector<Formant> areaFunctionFormants(const AreaFunction& af, const TractAcoustics& ac,
                                          const FormantSearch& search) {
    std::vector<double> grid;
    for (double f = search.min_hz; f <= search.max_hz; f += search.grid_step_hz) grid.push_back(f);
    // The magnitude is computed block by block, as far as the peaks require: the formants are
    // the same as from the whole grid (each frequency's value is independent of the others), and
    // a 17-cm tract's fifth formant lies near 4.5 kHz, so ≈ 30 % of the 7-kHz scan is skipped.
    constexpr size_t kBlock = 64;
    std::vector<double> db;
    auto extend = [&](size_t upto) {  // db covers grid[0 .. upto)
        upto = std::min(upto, grid.size());
        if (upto <= db.size()) return;
        const std::vector<double> part(grid.begin() + static_cast<long>(db.size()),
                                       grid.begin() + static_cast<long>(upto));
        const std::vector<double> more = transferMagnitude_db(af, ac, part);
        db.insert(db.end(), more.begin(), more.end());
    };
    std::vector<Formant> out;
    const TransferDenominator den(af, ac);
    const double tol = 2.0 * search.grid_step_hz;
    for (size_t i = 1; i + 1 < grid.size() && static_cast<int>(out.size()) < search.max_formants; ++i) {
        if (i + 1 >= db.size()) extend(i + 1 + kBlock);
        if (!(db[i] > db[i - 1] && db[i] >= db[i + 1])) continue;
        Formant fm = peakFromGrid(db, i, grid[0], search.grid_step_hz);
        const cplx s0(-std::numbers::pi * std::max(fm.bandwidth_hz, 1.0), kTwoPi * fm.frequency_hz);
        if (auto pole = refinePole(den, s0, kTwoPi * 0.5)) {
            const Formant p{pole->imag() / kTwoPi, std::max(0.0, -pole->real() / std::numbers::pi)};
            if (std::abs(p.frequency_hz - fm.frequency_hz) < tol && pole->real() <= 1e-6 * std::abs(*pole)) fm = p;
        }
        if (fm.frequency_hz < search.min_hz) continue;
        if (!out.empty() && std::abs(fm.frequency_hz - out.back().frequency_hz) < 1e-3) continue;
        out.push_back(fm);
    }
    return out;
}

}  // namespace glossa::acoustics
