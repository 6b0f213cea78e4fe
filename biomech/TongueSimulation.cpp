#include "glossa/biomech/TongueSimulation.h"

#include <Eigen/LU>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <stdexcept>

#include "glossa/InputError.h"

namespace glossa::biomech {
namespace {
constexpr double kBeta = 0.25, kGamma = 0.5;
// Rank-one fibre terms kept in Newton's matrix: ≥ this fraction of the stiffest one. 2 % was
// faster on vowel movements but dropped the only stiffness of the floppy blade under strong
// styloglossus commands (Newton diverged; a /k/ closure took 25 s instead of 0.5 s).
constexpr double kRankOneKeep = 0.002;

}  // namespace

void SimulationSettings::validate() const {
    if (!(frame_s > 0 && frame_s <= 1)) throw std::invalid_argument("frame step must be within 0..1 s");
    if (jacobian_refresh < 1) throw std::invalid_argument("jacobian_refresh must be >= 1");
    if (!(tolerance_m > 0 && min_step_s > 0 && min_step_s <= initial_step_s && initial_step_s <= max_step_s))
        throw std::invalid_argument("inconsistent step settings");
}

TongueSimulation::TongueSimulation(const TongueModel& model, const SimulationSettings& settings)
    : model_(model), s_(settings), body_(model.mesh, model.material), forces_(model, settings.forces) {
    s_.validate();
    mass_ = body_.lumpedMass();
    std::vector<Eigen::Triplet<double>> entries;
    for (int c = 0; c < body_.pattern().outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(body_.pattern(), c); it; ++it) entries.emplace_back(it.row(), it.col(), 0.0);
    forces_.patternEntries(entries);
    pattern_.resize(body_.dofs(), body_.dofs());
    pattern_.setFromTriplets(entries.begin(), entries.end());
    pattern_.makeCompressed();
    forces_.bindPattern(pattern_);
    fixed_.assign(body_.dofs(), false);
    for (int n : model.fixed_nodes) fixed_[2 * n] = fixed_[2 * n + 1] = true;
    stiffening_.assign(model.mesh.elementCount(), 1.0);
    // Index maps into the joint pattern, computed once.
    const SparseMatrix& fp = body_.pattern();
    for (int c = 0; c < fp.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(fp, c); it; ++it) fem_slot_.push_back(sparseSlot(pattern_, it.row(), it.col()));
    for (int d = 0; d < body_.dofs(); ++d) diag_slot_.push_back(sparseSlot(pattern_, d, d));
    for (int c = 0; c < pattern_.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(pattern_, c); it; ++it)
            if ((fixed_[it.row()] || fixed_[it.col()]) && it.row() != it.col())
                dirichlet_off_.push_back(sparseSlot(pattern_, it.row(), it.col()));
    // K₀ for stiffness-proportional damping, in the joint pattern.
    Vector f;
    body_.internalForces(body_.referencePositions(), f, &kint_);
    damping_k_ = pattern_;
    for (size_t k = 0; k < fem_slot_.size(); ++k) damping_k_.valuePtr()[fem_slot_[k]] += kint_.valuePtr()[k];
    kx_ = kv_ = jac_ = pattern_;
    lu_.analyzePattern(pattern_);
}

std::vector<double> TongueSimulation::offsets(const MotorCommands& c, double t) const {
    std::vector<double> lambda(forces_.muscleNames().size(), 0.0);
    const std::vector<double> v = c.at(t);
    for (size_t k = 0; k < c.muscles.size(); ++k) {
        const int m = forces_.muscleIndex(c.muscles[k]);
        if (m < 0) throw std::invalid_argument("unknown muscle '" + c.muscles[k] + "'");
        lambda[m] = v[k];
    }
    return lambda;
}

// r = f_ext(x, v) − f_int(x) − C·v (without the inertia), Kx = ∂r/∂x, Kv = ∂r/∂v.
void TongueSimulation::evaluate(const Vector& x, const Vector& v, const std::vector<double>& lambda, Vector& r,
                                SparseMatrix* Kx, SparseMatrix* Kv, std::vector<TongueForces::RankOne>* low_rank,
                                bool& ok, int& bad) {
    Vector fint;
    body_.setStiffening(stiffening_);
    ok = body_.internalForces(x, fint, Kx ? &kint_ : nullptr, &bad);
    if (!ok) return;
    r = -fint;
    const Material& mat = model_.material;
    r -= mat.rayleigh_mass_per_s * mass_.cwiseProduct(v) + mat.rayleigh_stiffness_s * (damping_k_ * v);
    if (s_.forces.gravity)
        for (int n = 0; n < model_.mesh.nodeCount(); ++n) r[2 * n + 1] -= 9.81 * mass_[2 * n + 1];
    if (Kx) {
        double* kx = Kx->valuePtr();
        std::fill(kx, kx + Kx->nonZeros(), 0.0);
        for (size_t k = 0; k < fem_slot_.size(); ++k) kx[fem_slot_[k]] -= kint_.valuePtr()[k];
    }
    if (Kv) {
        double* kv = Kv->valuePtr();
        const double* k0 = damping_k_.valuePtr();
        for (int k = 0; k < Kv->nonZeros(); ++k) kv[k] = -mat.rayleigh_stiffness_s * k0[k];
        for (int d = 0; d < body_.dofs(); ++d) kv[diag_slot_[d]] -= mat.rayleigh_mass_per_s * mass_[d];
    }
    forces_.add(x, v, lambda, r, Kx, Kv, low_rank, nullptr, nullptr);
}

// The Newton matrix S + Σ g_f·q_fᵀ with S sparse (factorised in lu_) and q_f = ∂F/∂x + cv·∂F/∂v:
// Woodbury's identity gives dx = y − Z·(I + QᵀZ)⁻¹·Qᵀy with y = S⁻¹res, Z = S⁻¹U.
void TongueSimulation::prepareNewton(const std::vector<TongueForces::RankOne>& all_terms, double cv, NewtonMatrix& nm) {
    // Only the stiff rank-one terms enter the matrix (≥ kRankOneKeep of the stiffest fibre's
    // |g|·|q|): barely stretched fibres add a column each but almost no stiffness, and the
    // modified Newton iteration absorbs what is left out.
    double top = 0;
    std::vector<double> weight;
    for (const auto& r1 : all_terms) {
        weight.push_back(r1.g.cwiseAbs().maxCoeff() * (r1.dFdx + cv * r1.dFdv).cwiseAbs().maxCoeff());
        top = std::max(top, weight.back());
    }
    std::vector<char> keep;
    for (double w : weight) keep.push_back(w >= kRankOneKeep * top);
    std::vector<const TongueForces::RankOne*> low_rank;
    for (size_t j = 0; j < all_terms.size(); ++j)
        if (keep[j]) low_rank.push_back(&all_terms[j]);
    const int k = static_cast<int>(low_rank.size()), n = body_.dofs();
    nm.has_low_rank = k > 0;
    if (!nm.has_low_rank) return;
    Eigen::MatrixXd U = Eigen::MatrixXd::Zero(n, k);
    nm.Q = Eigen::MatrixXd::Zero(n, k);
    for (int j = 0; j < k; ++j) {
        const auto& r1 = *low_rank[j];
        for (size_t a = 0; a < r1.dofs.size(); ++a) {
            const int d = r1.dofs[a];
            if (fixed_[d]) continue;  // the fixed rows and columns stay the identity's
            U(d, j) = r1.g[a];
            nm.Q(d, j) = r1.dFdx[a] + cv * r1.dFdv[a];
        }
    }
    nm.Z = lu_.solve(U);
    nm.small.compute(Eigen::MatrixXd::Identity(k, k) + nm.Q.transpose() * nm.Z);
}

Vector TongueSimulation::solveNewton(const NewtonMatrix& nm, const Vector& res) {
    const Vector y = lu_.solve(res);
    if (!nm.has_low_rank) return y;
    return y - nm.Z * nm.small.solve(nm.Q.transpose() * y);
}

bool TongueSimulation::step(double t, double h, const std::vector<double>& lambda, Vector& x, Vector& v, Vector& a,
                            int& bad) {
    const Vector x0 = x, v0 = v, a0 = a;
    {   // Tissue stiffening follows the muscle forces with the step's start state (explicit in
        // this one coupling), so that within the step Newton solves one fixed residual.
        Vector scratch = Vector::Zero(body_.dofs());
        forces_.add(x0, v0, lambda, scratch, nullptr, nullptr, nullptr, &stiffening_, nullptr);
    }
    Vector xn = x0 + h * v0 + h * h * (0.5 - kBeta) * a0 + h * h * kBeta * a0;  // predictor: a_{n+1} = a_n
    for (int d = 0; d < body_.dofs(); ++d)
        if (fixed_[d]) xn[d] = x0[d];
    Vector r;
    std::vector<TongueForces::RankOne> low_rank;
    bool force_refresh = false;
    double last_dx = 0;
    for (int it = 0; it < s_.max_newton_iterations; ++it) {
        ++stats_.newton_iterations;
        const Vector an = (xn - x0 - h * v0) / (kBeta * h * h) - (0.5 / kBeta - 1) * a0;
        const Vector vn = v0 + h * ((1 - kGamma) * a0 + kGamma * an);
        bool ok;
        // A new factorisation when the step size moved by more than the reuse ratio, when the
        // previous step converged slowly, when the corrections stop shrinking fast (the kept
        // matrix has gone stale: IDA's convergence-rate test), and every few iterations.
        const bool stale = newton_h_ <= 0 || h > newton_h_ * s_.jacobian_reuse_ratio || h * s_.jacobian_reuse_ratio < newton_h_;
        const bool refresh = (it == 0 && (stale || slow_step_)) || force_refresh ||
                             (it > 0 && it % s_.jacobian_refresh == 0);
        force_refresh = false;
        evaluate(xn, vn, lambda, r, refresh ? &kx_ : nullptr, refresh ? &kv_ : nullptr, refresh ? &low_rank : nullptr, ok, bad);
        if (!ok) return false;
        Vector res = r - mass_.cwiseProduct(an);  // = 0 at the solution
        for (int d = 0; d < body_.dofs(); ++d)
            if (fixed_[d]) res[d] = 0;
        const double cv = kGamma / (kBeta * h);
        if (refresh) {
            // J = M/(βh²) − ∂r/∂x − ∂r/∂v·γ/(βh), fixed dofs as identity rows and columns.
            double* J = jac_.valuePtr();
            const double* kx = kx_.valuePtr();
            const double* kv = kv_.valuePtr();
            for (int k = 0; k < jac_.nonZeros(); ++k) J[k] = -kx[k] - cv * kv[k];
            for (int d = 0; d < body_.dofs(); ++d) J[diag_slot_[d]] += mass_[d] / (kBeta * h * h);
            for (int k : dirichlet_off_) J[k] = 0;
            for (int d = 0; d < body_.dofs(); ++d)
                if (fixed_[d]) J[diag_slot_[d]] = 1;
            lu_.factorize(jac_);
            newton_h_ = -1;
            if (lu_.info() != Eigen::Success) return false;
            prepareNewton(low_rank, cv, newton_);
            newton_h_ = h;
        }
        const Vector dx = solveNewton(newton_, res);
        xn += dx;
        if (!xn.allFinite()) return false;
        int worst_dof = 0;
        const double dx_norm = dx.cwiseAbs().maxCoeff(&worst_dof);
        stuck_node_ = worst_dof / 2;
        if (it > 0 && !refresh && dx_norm > 0.3 * last_dx) force_refresh = true;
        last_dx = dx_norm;
        if (dx_norm < s_.newton_tolerance_m) {
            slow_step_ = it >= 4;
            x = xn;
            a = (xn - x0 - h * v0) / (kBeta * h * h) - (0.5 / kBeta - 1) * a0;
            v = v0 + h * ((1 - kGamma) * a0 + kGamma * a);
            return true;
        }
    }
    (void)t;
    return false;
}

std::string TongueSimulation::failureMessage(double t, int inverted, const Vector& x) const {
    char buf[200];
    if (inverted >= 0) {
        Eigen::Vector2d c = Eigen::Vector2d::Zero();
        for (int a = 0; a < 4; ++a) c += 0.25 * x.segment<2>(2 * model_.mesh.quads[inverted][a]);
        std::snprintf(buf, sizeof buf, "the tongue simulation failed at t = %.6f s: element %d inverted (at x = %.1f mm, y = %.1f mm)",
                      t, inverted, c.x() * 1e3, c.y() * 1e3);
    } else {
        std::snprintf(buf, sizeof buf, "the tongue simulation failed at t = %.6f s: Newton did not converge "
                      "(largest correction at node %d, x = %.1f mm, y = %.1f mm)",
                      t, stuck_node_, x[2 * stuck_node_] * 1e3, x[2 * stuck_node_ + 1] * 1e3);
    }
    return buf;
}

TongueFrame TongueSimulation::frame(double t, const Vector& x, const std::vector<double>& lambda) {
    TongueFrame f;
    f.time_s = t;
    for (int n = 0; n < model_.mesh.nodeCount(); ++n) f.x.push_back(x.segment<2>(2 * n));
    Vector r(body_.dofs()), v = Vector::Zero(body_.dofs());
    r.setZero();
    TongueForces::Report rep;
    forces_.add(x, v, lambda, r, nullptr, nullptr, nullptr, nullptr, &rep);
    f.penetration_m = rep.penetration_m;
    f.contact_force_n = rep.contact_force_n;
    f.muscle_force_n = rep.muscle_force_n;
    return f;
}

std::vector<TongueFrame> TongueSimulation::run(const MotorCommands& commands, double t0, double t1,
                                               const std::function<void(double)>& progress) {
    stats_ = {};
    newton_h_ = -1;
    slow_step_ = false;
    Vector x = body_.referencePositions(), v = Vector::Zero(body_.dofs()), a = Vector::Zero(body_.dofs());
    std::vector<double> breaks;  // command breakpoints and frame times: steps land on them
    const long nframes = std::lround((t1 - t0) / s_.frame_s);
    for (long k = 0; k <= nframes; ++k) breaks.push_back(t0 + k * s_.frame_s);
    for (double tc : commands.time_s)
        if (tc > t0 && tc < t1) breaks.push_back(tc);
    std::sort(breaks.begin(), breaks.end());
    std::vector<TongueFrame> frames{frame(t0, x, offsets(commands, t0))};
    double t = t0, h = s_.initial_step_s;
    size_t next_frame = 1;
    for (size_t b = 1; b < breaks.size(); ++b) {
        while (t < breaks[b] - 1e-12) {
            const double hs = std::min(h, breaks[b] - t);
            const std::vector<double> lambda = offsets(commands, t + hs);
            Vector xs = x, vs = v, as = a;
            int bad = -1;
            if (!step(t, hs, lambda, xs, vs, as, bad)) {
                ++stats_.rejected;
                newton_h_ = -1;  // a stale matrix may be why it failed
                h = 0.5 * hs;
                if (h < s_.min_step_s)
                    throw SimulationError(failureMessage(t, bad, x));
                continue;
            }
            // Zienkiewicz–Xie local error estimate; accept or retry with a smaller step.
            double err = 0;
            for (int d = 0; d < body_.dofs(); ++d) err = std::max(err, std::abs((kBeta - 1.0 / 6) * hs * hs * (as[d] - a[d])));
            const double factor = std::clamp(0.9 * std::cbrt(s_.tolerance_m / std::max(err, 1e-30)), 0.3, 2.0);
            if (err > s_.tolerance_m && hs > s_.min_step_s * 4) {
                ++stats_.rejected;
                h = hs * factor;
                continue;
            }
            x = xs; v = vs; a = as;
            t += hs;
            ++stats_.steps;
            // Change the step only for a clear gain or need, so the factorised Newton matrix of
            // this step size can serve the next steps too.
            if (factor < 0.8 || factor > 1.5) h = std::min(s_.max_step_s, std::max(hs, h) * factor);
        }
        if (next_frame <= static_cast<size_t>(nframes) && std::abs(breaks[b] - (t0 + next_frame * s_.frame_s)) < 1e-12) {
            frames.push_back(frame(t, x, offsets(commands, t)));
            ++next_frame;
            if (progress) progress((t - t0) / (t1 - t0));
        }
    }
    return frames;
}

}  // namespace glossa::biomech
