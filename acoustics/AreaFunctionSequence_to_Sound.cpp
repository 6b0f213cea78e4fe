#include "glossa/acoustics/AreaFunctionSequence_to_Sound.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "glossa/InputError.h"
#include "glossa/PiecewiseLinear.h"
#include "glossa/acoustics/Constriction.h"
#include "glossa/acoustics/Frication.h"
#include "glossa/acoustics/GlottalSource.h"
#include "glossa/acoustics/KellyLochbaumTract.h"
#include "glossa/acoustics/ReleaseBurst.h"
#include "glossa/acoustics/Resampler.h"

namespace glossa::acoustics {

SourceControls SourceControls::constant(double f0_hz, double voicing, double aspiration) {
    return {{0.0}, {f0_hz}, {voicing}, {aspiration}};
}

void SourceControls::at(double t, double& f0, double& voicing_out, double& aspiration_out) const {
    const PiecewiseLinear p = PiecewiseLinear::at(time_s, t);
    f0 = p.of(f0_hz);
    voicing_out = p.of(voicing);
    aspiration_out = p.of(aspiration);
}

void RenderSettings::validate() const {
    if (!(sample_rate_hz >= 8000 && sample_rate_hz <= 384000))
        throw std::invalid_argument("sample rate must be within 8000..384000 Hz");
    if (!(control_period_s > 0 && control_period_s <= 0.01))
        throw std::invalid_argument("control period must be within 0..10 ms");
    if (!(oversampling >= 1 && oversampling <= 8)) throw std::invalid_argument("oversampling must be within 1..8");
    acoustics.validate();
    voice.closed_tract.validate();
    if (!(voice.peak_flow_m3_s >= 0 && voice.jitter >= 0 && voice.shimmer >= 0))
        throw std::invalid_argument("voice flow, jitter and shimmer must be >= 0");
}

namespace {

constexpr double kPi = std::numbers::pi;

// Voicing behind an occlusion needs yielding walls (and a voice, not an impulse).
ClosedTractSettings closedTractSettings(const RenderSettings& s) {
    ClosedTractSettings c = s.voice.closed_tract;
    c.enabled = c.enabled && s.acoustics.yielding_walls && !s.voice.impulse;
    return c;
}

// N sections for the whole render, from the longest frame: N = ⌈2·L_max·K·fs/c⌉ (header).
int sectionCount(const AreaFunctionSequence& seq, const RenderSettings& s) {
    const double n = 2 * seq.maxLength_m() * s.oversampling * s.sample_rate_hz / s.acoustics.sound_speed_m_s;
    return std::max(2, static_cast<int>(std::ceil(n - 1e-6)));
}

// The nasal branch of a render: its section count M at the waveguide's Δz and the oral junction
// it joins, both fixed for the render and taken from the frame whose port is widest (where the
// nose matters most): M = round(L_nose/Δz) and the junction nearest that frame's port. (0, 0):
// no frame opens its port, and the render is that of the unbranched tract.
struct NasalBranch {
    int sections = 0, port_junction = 0;
};

NasalBranch nasalBranch(const AreaFunctionSequence& seq, int n, const TractAcoustics& ac) {
    const AreaFunction* widest = nullptr;
    for (const AreaFunction& f : seq.frames) {
        if (f.nasalPortOpen() && !(f.nasal_port_position_m > 0 && f.nasal_port_position_m < f.totalLength_m()))
            throw std::invalid_argument("renderSound: the nasal port must lie inside the tract");
        if (f.nasalPortOpen() && (!widest || f.nasal_port_area_m2 > widest->nasal_port_area_m2)) widest = &f;
    }
    if (!widest) return {};
    const double L = widest->totalLength_m(), dz = L / n;
    const int m = std::max(2, static_cast<int>(std::lround(ac.nasal.length_m() / dz)));
    return {m, std::clamp(static_cast<int>(std::lround(n * widest->nasal_port_position_m / L)), 1, n - 1)};
}

// The nose of one frame on the branch's M sections: the cavity with the frame's port, resampled
// (volume-preserving), and the first section exactly the port's area, so that a closed port
// disconnects the branch exactly.
std::vector<double> nasalAreas(const AreaFunction& frame, int m, const TractAcoustics& ac) {
    std::vector<double> a(m);
    resampleUniform(ac.nasal.withPort(frame.nasal_port_area_m2), m, a.data());
    a[0] = frame.nasal_port_area_m2;
    return a;
}

// One render: the parts of the sound (each with its own state) wired in signal-flow order, and
// the radiated pressure on the waveguide's own, slowly varying, time grid.
class Renderer {
public:
    Renderer(const AreaFunctionSequence& seq, const SourceControls& src, const RenderSettings& s)
        : seq_(seq),
          src_(src),
          s_(s),
          n_(sectionCount(seq, s)),
          nose_(nasalBranch(seq, n_, s.acoustics)),
          tract_(n_, s.acoustics, nose_.sections, nose_.port_junction),
          glottis_(s.voice, s.noise, tract_.sampleRate_hz(), s.noise.seed, s.noise.seed + 1),
          // An impulse response is the tract's alone: no limitation by a constriction.
          constriction_(s.voice.impulse ? 0.0 : s.voice.glottal_area_m2),
          frication_(s.noise, s.acoustics, tract_.sampleRate_hz(), s.noise.seed + 2),
          burst_(s.noise, tract_.sampleRate_hz(), s.control_period_s, s.noise.seed + 3),
          closed_(closedTractSettings(s), s.acoustics.wall_resistance_pa_s_m / (2 * kPi * s.acoustics.wall_mass_kg_m2)),
          frication_on_(s.noise.frication && s.voice.peak_flow_m3_s > 0) {
        frames_.resize(seq.frames.size(), std::vector<double>(n_));
        for (size_t f = 0; f < seq.frames.size(); ++f) resampleUniform(seq.frames[f], n_, frames_[f].data());
        shape_.resize(n_);
        if (nose_.sections > 0)
            for (const AreaFunction& f : seq.frames)
                nasal_frames_.push_back(nasalAreas(f, nose_.sections, s.acoustics));
        nasal_shape_.resize(nose_.sections);
    }

    // progress(fraction) every kReportBlocks control periods (10 ms of sound by default).
    void run(double start_s, double end_s, const std::function<void(double)>& progress) {
        constexpr long kReportBlocks = 20;
        double t = start_s;
        setShapeAt(t, 0);
        for (long blocks = 0; t < end_s + 4 * dt(); ++blocks) {  // a little past the end, for the output interpolation
            if (progress && blocks % kReportBlocks == 0) progress(std::min(1.0, (t - start_s) / (end_s - start_s)));
            const int block = std::max(1, static_cast<int>(std::lround(s_.control_period_s / dt())));
            src_.at(t, f0_hz_, voicing_, aspiration_);
            burst_.control(constriction_.occluded(), t, constriction_.section(), n_);
            if (frames_.size() > 1) setShapeAt(t + block * dt(), block);
            for (int i = 0; i < block; ++i) {
                const double T = dt();
                radiate(tick(t, T), T, t);
                t += T;
            }
            if (!std::isfinite(out_.back()))
                throw SimulationError(
                    "acoustics: the waveguide produced a non-finite value at t = " + std::to_string(t) + " s");
        }
    }

    Waveform resampleTo(double start_s, double end_s) const;

private:
    double dt() const { return 1.0 / tract_.sampleRate_hz(); }

    // One sample at time t, of length T, in signal-flow order; returns the radiating volume
    // velocity: the lips' (and nostrils') flow and, behind an occlusion, the yielding walls' (the
    // voice bar).
    double tick(double t, double T) {
        // 1. The glottis, against the back pressure of the cavity (the previous sample's).
        const GlottalFlow g = glottis_.tick(f0_hz_, voicing_, aspiration_, closed_.drive(), T);
        // 2. The constriction in series: what passes into the tract, what fills the cavity.
        const ConstrictedFlow c = constriction_.tick(g.total_m3_s, g.voiced_m3_s);
        // 3. The cavity behind the constriction: its pressure and the walls' flow.
        const double walls = closed_.tick(c.dammed_m3_s, c.open_fraction, T);
        // 4. The waveguide (with its nasal branch, when a frame opens the port).
        const double lips = tract_.tick(c.passed_m3_s);
        // 5. Noise sources at the constriction, for the next sample.
        const int k = constriction_.section();
        if (frication_on_) {
            const double p = frication_.tick(tract_.flow(k), constriction_.sectionArea_m2(), constriction_.occluded());
            if (p != 0) tract_.addPressureSource(std::min(k + 1, n_ - 1), p);
        }
        if (const double p = burst_.tick(t); p != 0) tract_.addPressureSource(burst_.junction(), p);
        return lips + walls;
    }

    // The radiated pressure at 1 m, p = ρ/(4π·r)·dU/dt (Flanagan 1972).
    void radiate(double u, double T, double t) {
        out_.push_back(s_.acoustics.air_density_kg_m3 / (4 * kPi) * (u - u_prev_) / T);
        out_t_.push_back(t);
        u_prev_ = u;
    }

    // The shape at time t (frames interpolated linearly), reached after `ramp` samples.
    void setShapeAt(double t, int ramp) {
        const PiecewiseLinear p = PiecewiseLinear::at(seq_.time_s, t);
        for (int k = 0; k < n_; ++k) shape_[k] = p.mix(frames_[p.lo][k], frames_[p.hi][k]);
        if (nose_.sections == 0) {
            tract_.setShape(shape_.data(), seq_.length_m(t) / n_, ramp);
            constriction_.setShape(shape_.data(), n_);
            return;
        }
        for (int k = 0; k < nose_.sections; ++k)
            nasal_shape_[k] = p.mix(nasal_frames_[p.lo][k], nasal_frames_[p.hi][k]);
        tract_.setShape(shape_.data(), seq_.length_m(t) / n_, ramp, nasal_shape_.data());
        constriction_.setShape(shape_.data(), n_, nose_.port_junction,
                               *std::min_element(nasal_shape_.begin(), nasal_shape_.end()));
    }

    const AreaFunctionSequence& seq_;
    const SourceControls& src_;
    const RenderSettings& s_;
    int n_;
    NasalBranch nose_;
    KellyLochbaumTract tract_;
    GlottalSource glottis_;
    Constriction constriction_;
    Frication frication_;
    ReleaseBurst burst_;
    ClosedTractVoicing closed_;
    bool frication_on_;
    std::vector<std::vector<double>> frames_;  // each resampled onto the n_ sections
    std::vector<double> shape_;
    std::vector<std::vector<double>> nasal_frames_;  // each frame's nose on the branch's sections
    std::vector<double> nasal_shape_;
    double f0_hz_ = 100, voicing_ = 1, aspiration_ = 0, u_prev_ = 0;
    std::vector<double> out_, out_t_;
};
Waveform Renderer::resampleTo(double start_s, double end_s) const {
    Waveform w;
    w.sample_rate_hz = s_.sample_rate_hz;
    const long n_out = std::lround((end_s - start_s) * s_.sample_rate_hz);
    w.samples.resize(std::max(0L, n_out));
    // A static tract whose rate equals the output rate to 10 ppm (e.g. 44 × 0.396825 cm at
    // 44.1 kHz, 1 ppm off) is copied sample for sample: the time scale is off by < 10 ppm.
    const bool same_grid =
        seq_.frames.size() == 1 && std::abs(tract_.sampleRate_hz() - s_.sample_rate_hz) < 1e-5 * s_.sample_rate_hz;
    if (same_grid) {
        std::copy_n(out_.begin(), w.samples.size(), w.samples.begin());
        return w;
    }
    const SincInterpolator interp(12);
    const long n_sim = static_cast<long>(out_.size());
    long k = 0;
    for (long i = 0; i < n_out; ++i) {
        const double tau = start_s + static_cast<double>(i) / s_.sample_rate_hz;
        while (k + 2 < n_sim && out_t_[k + 1] <= tau) ++k;
        const double step = out_t_[k + 1] - out_t_[k];
        const double u = static_cast<double>(k) + (tau - out_t_[k]) / step;
        w.samples[i] = interp.at(out_.data(), n_sim, u, s_.sample_rate_hz * step);
    }
    return w;
}

}  // namespace

Waveform renderSound(const AreaFunctionSequence& tract, const SourceControls& source, double start_s, double end_s,
                     const RenderSettings& settings, const std::function<void(double)>& progress) {
    settings.validate();
    if (tract.empty()) throw std::invalid_argument("renderSound: no area function");
    if (source.time_s.empty()) throw std::invalid_argument("renderSound: no source controls");
    if (!(end_s > start_s)) throw std::invalid_argument("renderSound: end must follow start");
    Renderer r(tract, source, settings);
    r.run(start_s, end_s, progress);
    return r.resampleTo(start_s, end_s);
}

}  // namespace glossa::acoustics
