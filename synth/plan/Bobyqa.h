// Bobyqa: NLopt's derivative-free BOBYQA (Powell 2009) over box bounds, wrapped once for the
// target fits (Formants_to_Targets, Closure_to_Targets). Private to synth/.
#pragma once
#include <functional>
#include <vector>

#include <nlopt.hpp>

namespace glossa::synth {

// Minimises `cost` from p within [lo, hi] with the given initial step and evaluation budget;
// stops quietly when rounding limits progress (the best point seen is the caller's to keep).
inline void minimiseBobyqa(std::vector<double> p, const std::vector<double>& lo, const std::vector<double>& hi,
                           double initial_step, int max_evaluations,
                           std::function<double(const std::vector<double>&)> cost) {
    nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(p.size()));
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_initial_step(std::vector<double>(p.size(), initial_step));
    opt.set_maxeval(max_evaluations);
    opt.set_xtol_abs(1e-4);
    opt.set_min_objective(
        [](const std::vector<double>& q, std::vector<double>&, void* data) {
            return (*static_cast<std::function<double(const std::vector<double>&)>*>(data))(q);
        },
        &cost);
    double value = 0;
    try {
        opt.optimize(p, value);
    } catch (const nlopt::roundoff_limited&) {  // the best point so far stands
    }
}

}  // namespace glossa::synth
