// Benchmark of glossa's main job: `glossa render` of the shipped scores through the
// whole pipeline (articulation, FEM tongue, area functions, waveguide), reported as compute time
// over audio time (counter `rtf`), with and without the per-frame exact formants.
// Run: build/tests/bench_synth --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "glossa/biomech/TongueModel.h"
#include "glossa/scores/PhonemeTargets.h"
#include "glossa/scores/Score.h"
#include "glossa/synth/Score_to_Speech.h"

using namespace glossa;

namespace {

void render(benchmark::State& state, const char* name, bool formants) {
    const biomech::TongueModel model = biomech::readTongueModel(biomech::defaultTongueModelPath());
    const scores::TargetTable targets = scores::readTargetTable(scores::defaultTargetTablePath());
    const scores::Score score =
        scores::readScore(std::string(GLOSSA_SOURCE_DIR) + "/scores/examples/" + name + ".score");
    synth::SpeechSettings s;
    s.formants = formants;
    double audio_s = 0, tongue_s = 0;
    for (auto _ : state) {
        const synth::Speech sp = synth::scoreToSpeech(score, targets, model, s);
        audio_s = sp.sound.duration_s();
        tongue_s = sp.tongue_s;
        benchmark::DoNotOptimize(sp.sound.samples.data());
    }
    state.counters["rtf"] =
        benchmark::Counter(audio_s * state.iterations(), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["tongue_s"] = tongue_s;  // of the last iteration
}

void BM_RenderKak(benchmark::State& state) { render(state, "kak", false); }
void BM_RenderLonger(benchmark::State& state) { render(state, "longer", false); }
void BM_RenderLongerWithFormants(benchmark::State& state) { render(state, "longer", true); }
BENCHMARK(BM_RenderKak)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_RenderLonger)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_RenderLongerWithFormants)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
