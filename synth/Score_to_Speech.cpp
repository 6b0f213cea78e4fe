#include "glossa/synth/Score_to_Speech.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>

#include "glossa/PiecewiseLinear.h"
#include "glossa/synth/Speech_to_StopClosures.h"
#include "glossa/synth/VocalTract.h"

namespace glossa::synth {

namespace {

// Mean square of the sound within ±12.5 ms of t, dB re (20 µPa)²; −∞ when silent.
double intensityDb(const acoustics::Waveform& w, double t) {
    const long c = std::lround(t * w.sample_rate_hz), h = std::lround(0.0125 * w.sample_rate_hz);
    double sum = 0;
    long n = 0;
    for (long i = std::max(0L, c - h); i < std::min<long>(static_cast<long>(w.samples.size()), c + h); ++i, ++n)
        sum += w.samples[i] * w.samples[i];
    return (n == 0 || sum == 0) ? -std::numeric_limits<double>::infinity() : 10 * std::log10(sum / n / 4e-10);
}

}  // namespace

void SpeechSettings::validate() const {
    articulation.validate();
    simulation.validate();
    render.validate();
}

acoustics::SourceControls sourceControls(const scores::Articulation& a) {
    std::set<double> times;
    for (const auto& g : a.glottis) times.insert(g.time_s);
    for (const auto& p : a.pitch) times.insert(p.time_s);
    acoustics::SourceControls c;
    for (double t : times) {
        const PiecewiseLinear f = PiecewiseLinear::at(a.pitch, t, &scores::PitchPoint::time_s);
        const PiecewiseLinear g = PiecewiseLinear::at(a.glottis, t, &scores::GlottalPoint::time_s);
        c.time_s.push_back(t);
        c.f0_hz.push_back(f.mix(a.pitch[f.lo].f0_hz, a.pitch[f.hi].f0_hz));
        c.voicing.push_back(g.mix(a.glottis[g.lo].voicing, a.glottis[g.hi].voicing));
        c.aspiration.push_back(g.mix(a.glottis[g.lo].aspiration, a.glottis[g.hi].aspiration));
    }
    return c;
}

Speech scoreToSpeech(const scores::Score& score, const scores::TargetTable& targets, const biomech::TongueModel& model,
                     const SpeechSettings& settings, const std::function<void(const char*, double)>& progress) {
    settings.validate();
    auto report = [&](const char* stage, double f) {
        if (progress) progress(stage, f);
    };
    Speech sp;
    auto clock = std::chrono::steady_clock::now();
    auto lap = [&clock]() {
        const auto now = std::chrono::steady_clock::now();
        const double s = std::chrono::duration<double>(now - clock).count();
        clock = now;
        return s;
    };
    // 1. Score → articulation.
    sp.articulation = scores::scoreToArticulation(score, targets, settings.articulation);
    const scores::Articulation& a = sp.articulation;
    // 2. λ commands → tongue motion.
    biomech::TongueSimulation sim(model, settings.simulation);
    for (const auto& m : a.lambda.muscles)
        if (sim.forces().muscleIndex(m) < 0)
            throw std::invalid_argument("the target table names muscle '" + m + "', which the tongue model lacks");
    sp.frames = sim.run(a.lambda, a.start_s, a.end_s, [&](double f) { report("tongue", f); });
    sp.tongue_stats = sim.stats();
    sp.tongue_s = lap();
    // 3. Frames → area functions.
    const VocalTract tract(model);
    for (size_t k = 0; k < sp.frames.size(); ++k) {
        const auto& f = sp.frames[k];
        sp.areas.time_s.push_back(f.time_s);
        sp.areas.frames.push_back(tract.areaFunction(f.x, a.lipsAt(f.time_s)));
        report("areas", double(k + 1) / sp.frames.size());
    }
    // 3b. The voice after a voiceless stop returns `aspiration` after the release the tongue made
    //     (voice onset time is counted from the burst; the laryngeal gesture is timed to the oral
    //     release, Löfqvist & Yoshioka 1981), not after the segment's nominal end.
    std::vector<double> release_s(a.segments.size(), std::numeric_limits<double>::quiet_NaN());
    for (const StopClosure& c : stopClosures(sp, targets, model))
        if (c.occluded) release_s[static_cast<size_t>(c.segment)] = c.release_s;
    sp.articulation.glottis = scores::glottalPlan(a.segments, targets, 1.0 / settings.articulation.rate, release_s);
    sp.areas_s = lap();
    // 4. Sound.
    if (settings.sound) {
        sp.sound = acoustics::renderSound(sp.areas, sourceControls(a), a.start_s, a.end_s, settings.render,
                                          [&](double f) { report("sound", f); });
        report("sound", 1);
    }
    sp.sound_s = lap();
    // 5. Exact formants per frame.
    if (settings.formants)
        for (size_t k = 0; k < sp.areas.frames.size(); ++k) {
            sp.formants.push_back(acoustics::areaFunctionFormants(sp.areas.frames[k], settings.render.acoustics,
                                                                  settings.formant_search));
            report("formants", double(k + 1) / sp.areas.frames.size());
        }
    sp.formants_s = lap();
    return sp;
}

std::vector<std::vector<acoustics::Formant>> openTractFormants(const Speech& sp) {
    std::vector<std::vector<acoustics::Formant>> out(sp.formants.size());
    for (size_t k = 0; k < out.size(); ++k)
        if (sp.areas.frames[k].minArea_m2() >= acoustics::kOcclusionArea_m2) out[k] = sp.formants[k];
    return out;
}

acoustics::FormantTrack exactFormantTrack(const Speech& sp, const SpeechSettings& s) {
    acoustics::FormantTrack tr;
    tr.max_formants = s.formant_search.max_formants;
    tr.xmin_s = 0;
    tr.xmax_s = sp.sound.duration_s();
    tr.dx_s = s.simulation.frame_s;
    tr.x1_s = sp.areas.time_s.front();
    std::vector<std::vector<acoustics::Formant>> open = openTractFormants(sp);
    for (size_t k = 0; k < sp.areas.frames.size(); ++k) {
        acoustics::FormantFrame f;
        f.time_s = sp.areas.time_s[k];
        f.intensity_db = intensityDb(sp.sound, f.time_s);
        if (k < open.size()) f.formants = std::move(open[k]);
        tr.frames.push_back(f);
    }
    return tr;
}

}  // namespace glossa::synth
