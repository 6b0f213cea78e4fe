// Benchmark of the tongue simulation: one second of movement between two vowel-like
// commands, /a/-like (HG, GGA) → /i/-like (GGP, STY off). Run: build/tests/bench_biomech
#include <benchmark/benchmark.h>

#include "glossa/biomech/TongueSimulation.h"

using namespace glossa;
using namespace glossa::biomech;

namespace {

void BM_OneSecondBetweenTwoVowels(benchmark::State& state) {
    const TongueModel model = readTongueModel(defaultTongueModelPath());
    MotorCommands c;
    c.muscles = {"HG", "GGA", "GGP"};
    c.time_s = {0.0, 0.1, 0.45, 0.55, 1.0};
    c.offset_m = {{0, 0, 0}, {-0.010, -0.005, 0}, {-0.010, -0.005, 0}, {0, 0, -0.015}, {0, 0, -0.015}};
    long steps = 0, newton = 0, setups = 0;
    for (auto _ : state) {
        TongueSimulation sim(model, SimulationSettings{});
        benchmark::DoNotOptimize(sim.run(c, 0.0, 1.0));
        steps = sim.stats().steps;
        newton = sim.stats().nonlinear_iterations;
        setups = sim.stats().linear_setups;
    }
    state.counters["steps"] = static_cast<double>(steps);
    state.counters["newton"] = static_cast<double>(newton);
    state.counters["setups"] = static_cast<double>(setups);
}
BENCHMARK(BM_OneSecondBetweenTwoVowels)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
