// Benchmarks of the acoustic engine, reported in the README as real-time factors
// (compute time / audio time). Run: build/tests/bench_acoustics
#include <benchmark/benchmark.h>

#include "glossa/acoustics/AreaFunctionSequence_to_Sound.h"
#include "glossa/acoustics/AreaFunction_to_Formants.h"
#include "glossa/acoustics/AreaFunction_to_TransferFunction.h"
#include "glossa/acoustics/KellyLochbaumTract.h"
#include "glossa/acoustics/LFSource.h"
#include "glossa/acoustics/Sound_to_Formant.h"

using namespace glossa::acoustics;

namespace {

AreaFunction schwa44() {  // 44 sections of Δz at 44.1 kHz, gently varying like a real tract
    AreaFunction af = AreaFunction::uniform(44, 0.35 / 882, 3e-4);
    for (int i = 0; i < 44; ++i) af.area_m2[i] = (2.0 + 1.5 * std::sin(0.2 * i)) * 1e-4;
    return af;
}

// The waveguide alone: 44 sections at 44.1 kHz, one second of samples per iteration.
void BM_Waveguide44(benchmark::State& state) {
    const AreaFunction af = schwa44();
    KellyLochbaumTract tract(44, TractAcoustics{});
    tract.setShape(af.area_m2.data(), af.length_m[0], 0);
    std::vector<double> in(44100), out(44100);
    LFPulse pulse(1.0);
    for (int i = 0; i < 44100; ++i) in[i] = 3e-4 * pulse.flow(std::fmod(i * 110.0 / 44100, 1.0));
    for (auto _ : state) {
        tract.tick(in.data(), out.data(), 44100);
        benchmark::DoNotOptimize(out.data());
    }
    state.counters["rtf"] =
        benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Waveguide44)->Unit(benchmark::kMillisecond);

// The whole render of a static vowel (source, noise, waveguide, output), one second of audio.
void BM_RenderStatic(benchmark::State& state) {
    const AreaFunctionSequence seq{{0.0}, {schwa44()}};
    RenderSettings rs;
    for (auto _ : state) benchmark::DoNotOptimize(renderSound(seq, SourceControls::constant(110), 0, 1, rs));
    state.counters["rtf"] =
        benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_RenderStatic)->Unit(benchmark::kMillisecond);

// A one-second glide between two shapes of different lengths (16.9 → 17.46 cm): variable rate.
void BM_RenderGlide(benchmark::State& state) {
    AreaFunction a = schwa44(), b = schwa44();
    for (auto& l : a.length_m) l *= 16.9 / 17.46;
    for (int i = 0; i < 44; ++i) b.area_m2[i] = (i < 22 ? 6.0 : 1.0) * 1e-4;
    const AreaFunctionSequence seq{{0.0, 1.0}, {a, b}};
    RenderSettings rs;
    for (auto _ : state) benchmark::DoNotOptimize(renderSound(seq, SourceControls::constant(110), 0, 1, rs));
    state.counters["rtf"] =
        benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_RenderGlide)->Unit(benchmark::kMillisecond);

// The transfer function of 44 sections at 1024 frequencies.
void BM_TransferFunction1024(benchmark::State& state) {
    const AreaFunction af = schwa44();
    std::vector<double> f(1024);
    for (int i = 0; i < 1024; ++i) f[i] = i * 5000.0 / 1024;
    const TractAcoustics ac;
    for (auto _ : state) benchmark::DoNotOptimize(transferMagnitude_db(af, ac, f));
}
BENCHMARK(BM_TransferFunction1024)->Unit(benchmark::kMicrosecond);

void BM_Formants(benchmark::State& state) {
    const AreaFunction af = schwa44();
    const TractAcoustics ac;
    for (auto _ : state) benchmark::DoNotOptimize(areaFunctionFormants(af, ac));
}
BENCHMARK(BM_Formants)->Unit(benchmark::kMicrosecond);

// Formant tracking of one minute of 44.1 kHz speech-like audio (a vowel glide rendered by the
// waveguide), Praat's default settings; the samples are in memory (no file I/O).
void BM_TrackOneMinute(benchmark::State& state) {
    AreaFunction a = schwa44(), b = schwa44();
    for (int i = 0; i < 44; ++i) b.area_m2[i] = (i < 22 ? 6.0 : 1.0) * 1e-4;
    const AreaFunctionSequence seq{{0.0, 30.0, 60.0}, {a, b, a}};
    const Waveform w = renderSound(seq, SourceControls::constant(110), 0, 60, RenderSettings{});
    for (auto _ : state) benchmark::DoNotOptimize(soundToFormants(w));
    state.counters["rtf"] =
        benchmark::Counter(60.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TrackOneMinute)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
