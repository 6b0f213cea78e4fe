#include "glossa/acoustics/AreaFunction_to_Formants.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>

#include "glossa/acoustics/AreaFunction_to_TransferFunction.h"

namespace glossa::acoustics {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// Complex secant iteration for a root of f near s0.
std::optional<cplx> refineRoot(const std::function<cplx(cplx)>& f, cplx s0, double step) {
    cplx x0 = s0, x1 = s0 + cplx(0, step);
    cplx f0 = f(x0), f1 = f(x1);
    for (int it = 0; it < 60; ++it) {
        const cplx df = f1 - f0;
        if (std::abs(df) == 0) break;
        const cplx x2 = x1 - f1 * (x1 - x0) / df;
        if (!std::isfinite(x2.real()) || !std::isfinite(x2.imag())) return std::nullopt;
        x0 = x1;
        f0 = f1;
        x1 = x2;
        f1 = f(x1);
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

// Refines a grid peak to the root of f beside it: the root if the iteration converges within
// `near` of the peak (and, for poles, in the left half-plane), else nothing.
std::optional<Formant> refinedRoot(const std::function<cplx(cplx)>& f, const Formant& peak, double near, bool pole) {
    const cplx s0(-std::numbers::pi * std::max(peak.bandwidth_hz, 1.0), kTwoPi * peak.frequency_hz);
    const auto root = refineRoot(f, s0, kTwoPi * 0.5);
    if (!root) return std::nullopt;
    const double bw = -root->real() / std::numbers::pi;
    const Formant r{root->imag() / kTwoPi, pole ? std::max(0.0, bw) : bw};
    const bool half_plane_ok = !pole || root->real() <= 1e-6 * std::abs(*root);
    if (std::abs(r.frequency_hz - peak.frequency_hz) < near && half_plane_ok) return r;
    return std::nullopt;
}

std::vector<double> scanGrid(const FormantSearch& search) {
    std::vector<double> grid;
    for (double x = search.min_hz; x <= search.max_hz; x += search.grid_step_hz) grid.push_back(x);
    return grid;
}

// The unbranched tract's formants: the poles near the peaks of |H| = 1/|D| (computed block by block
// as far as the peaks require: each frequency's value is independent of the others, and a 17-cm
// tract's fifth formant lies near 4.5 kHz, so ≈ 30 % of the 7-kHz scan is skipped). Where the
// iteration fails, the grid's estimate of the peak stands.
std::vector<Formant> allPolePoles(const AreaFunction& af, const TractAcoustics& ac, const TransferFunction& h,
                                  const FormantSearch& search) {
    const std::vector<double> grid = scanGrid(search);
    constexpr size_t kBlock = 64;
    std::vector<double> db;
    auto extend = [&](size_t upto) {  // db covers grid[0 .. upto)
        upto = std::min(upto, grid.size());
        if (upto <= db.size()) return;
        const std::vector<double> part(grid.begin() + static_cast<long>(db.size()),
                                       grid.begin() + static_cast<long>(upto));
        for (double x : transferGrid_db(af, ac, part).denominator_db) db.push_back(-x);
    };
    std::vector<Formant> out;
    const double tol = 2.0 * search.grid_step_hz;
    for (size_t i = 1; i + 1 < grid.size() && static_cast<int>(out.size()) < search.max_formants; ++i) {
        if (i + 1 >= db.size()) extend(i + 1 + kBlock);
        if (!(db[i] > db[i - 1] && db[i] >= db[i + 1])) continue;
        Formant fm = peakFromGrid(db, i, grid[0], search.grid_step_hz);
        if (auto r = refinedRoot([&](cplx s) { return h.denominator(s); }, fm, tol, true)) fm = *r;
        if (fm.frequency_hz < search.min_hz) continue;
        if (!out.empty() && std::abs(fm.frequency_hz - out.back().frequency_hz) < 1e-3) continue;
        out.push_back(fm);
    }
    return out;
}

// Roots of f refined from the peaks of each of `levels` (dB on the grid), accepted within two grid
// steps or half the peak's bandwidth (a slope in the rest of the function moves a peak off its
// root by up to about that), in increasing frequency, each once; a peak without a root beside it
// is dropped.
std::vector<Formant> rootsNearPeaks(const std::vector<double>& grid, const std::vector<std::vector<double>>& levels,
                                    const std::function<cplx(cplx)>& f, bool pole, const FormantSearch& search) {
    std::vector<Formant> found;
    for (const std::vector<double>& db : levels)
        for (size_t i = 1; i + 1 < grid.size(); ++i) {
            if (!(db[i] > db[i - 1] && db[i] >= db[i + 1])) continue;
            const Formant peak = peakFromGrid(db, i, grid[0], search.grid_step_hz);
            const double near = std::max(2.0 * search.grid_step_hz, 0.5 * peak.bandwidth_hz);
            if (auto r = refinedRoot(f, peak, near, pole); r && r->frequency_hz >= search.min_hz) found.push_back(*r);
        }
    std::sort(found.begin(), found.end(),
              [](const Formant& a, const Formant& b) { return a.frequency_hz < b.frequency_hz; });
    std::vector<Formant> out;
    for (const Formant& r : found) {
        if (!out.empty() && std::abs(r.frequency_hz - out.back().frequency_hz) < 1e-3 * (1 + r.frequency_hz)) continue;
        if (static_cast<int>(out.size()) == search.max_formants) break;
        out.push_back(r);
    }
    return out;
}

}  // namespace

std::vector<Formant> areaFunctionFormants(const AreaFunction& af, const TractAcoustics& ac,
                                          const FormantSearch& search) {
    const TransferFunction h(af, ac);
    if (!h.branched()) return allPolePoles(af, ac, h, search);
    // With the nose: the starting points are the peaks of 1/|D| (every root of D, also a pole
    // beside a zero that hides it in |H|) and of |H| (every pole the spectrum shows, also where a
    // zero's slope hides its peak in 1/|D|). The secant runs on 1/H = D/N, so that a root of D that
    // N cancels — the nose's own resonance behind a closing port — is no pole.
    const std::vector<double> grid = scanGrid(search);
    const TransferGrid g = transferGrid_db(af, ac, grid);
    std::vector<double> inverse_d(grid.size()), magnitude(grid.size());
    for (size_t i = 0; i < grid.size(); ++i) {
        inverse_d[i] = -g.denominator_db[i];
        magnitude[i] = g.numerator_db[i] - g.denominator_db[i];
    }
    return rootsNearPeaks(
        grid, {inverse_d, magnitude}, [&](cplx s) { return h.denominator(s) / h.numerator(s); }, true, search);
}

std::vector<Formant> areaFunctionZeros(const AreaFunction& af, const TractAcoustics& ac, const FormantSearch& search) {
    if (!af.nasalPortOpen()) return {};
    const TransferFunction h(af, ac);
    const std::vector<double> grid = scanGrid(search);
    std::vector<double> inverse_n = transferGrid_db(af, ac, grid).numerator_db;  // peaks of 1/|N|: the zeros
    for (double& x : inverse_n) x = -x;
    return rootsNearPeaks(
        grid, {inverse_n}, [&](cplx s) { return h.numerator(s); }, false, search);
}

}  // namespace glossa::acoustics
