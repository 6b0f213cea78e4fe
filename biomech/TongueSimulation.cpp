#include "glossa/biomech/TongueSimulation.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "glossa/InputError.h"

namespace glossa::biomech {
namespace {
// Modified Newton: a correction larger than this fraction of the previous one means the kept
// matrix has gone stale (IDA's convergence-rate test). 0.9 rather than a stricter 0.7: a
// factorisation costs as much as five iterations, and on the shipped scores 0.9 needs 20–30 %
// fewer of them for 3 % more iterations (kak: 139 → 115 factorisations).
constexpr double kConvergenceRatio = 0.9;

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
        for (SparseMatrix::InnerIterator it(body_.pattern(), c); it; ++it)
            entries.emplace_back(it.row(), it.col(), 0.0);
    forces_.patternEntries(entries);
    pattern_.resize(body_.dofs(), body_.dofs());
    pattern_.setFromTriplets(entries.begin(), entries.end());
    pattern_.makeCompressed();
    forces_.bindPattern(pattern_);
    fixed_.assign(body_.dofs(), false);
    for (int n : model.fixed_nodes) fixed_[2 * n] = fixed_[2 * n + 1] = true;
    free_index_.assign(body_.dofs(), -1);
    for (int d = 0; d < body_.dofs(); ++d)
        if (!fixed_[d]) {
            free_index_[d] = static_cast<int>(free_dofs_.size());
            free_dofs_.push_back(d);
        }
    stiffening_.assign(model.mesh.elementCount(), 1.0);
    // Index maps into the joint pattern, computed once.
    const SparseMatrix& fp = body_.pattern();
    for (int c = 0; c < fp.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(fp, c); it; ++it)
            fem_slot_.push_back(sparseSlot(pattern_, it.row(), it.col()));
    for (int d = 0; d < body_.dofs(); ++d) diag_slot_.push_back(sparseSlot(pattern_, d, d));
    damping_k_ = pattern_;
    updateDamping(body_.referencePositions());
    kx_ = kv_ = jac_ = pattern_;
}

// The stiffness part of the tissue's damping, β·K_mat(x, s): the material part of the tissue's
// tangent at x with the current activation stiffening s (without the initial-stress part, which
// is indefinite under compression and would give negative damping). Its product with v is the
// viscous force of a Kelvin–Voigt solid whose viscous stress is β times the elastic stress rate
// (S_v = β·ℂ:Ė, the tangent modulus ℂ at x), so an active, stiffened region is as well damped as
// at rest, and a deformed tongue is damped in proportion to the stiffness it has, not the one
// it had at rest: with the rest tangent K₀, β = 0.03 s made a held posture creep for 0.3 s
// (docs/tongue-model.md). Set at each step's start, as the stiffening is.
void TongueSimulation::updateDamping(const Vector& x) {
    body_.setStiffening(stiffening_);
    if (s_.tissue_damping == SimulationSettings::TissueDamping::material)
        body_.materialTangent(x, kint_);
    else
        body_.restTangent(kint_);
    double* d = damping_k_.valuePtr();
    std::fill(d, d + damping_k_.nonZeros(), 0.0);
    for (size_t k = 0; k < fem_slot_.size(); ++k) d[fem_slot_[k]] += kint_.valuePtr()[k];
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

// Newton's matrix on the free dofs: the sparse part (tissue, damping, springs, contact, the fibres' segment-local
// terms) scattered into a dense matrix, plus every active fibre's rank-one term g·qᵀ, added on
// the fibre's own dofs only (q = ∂F/∂x + cv·∂F/∂v); then one dense factorisation. At 240 dofs
// this is cheaper than a sparse LU with a Woodbury correction of ≈ 100 columns and needs no
// choice of which fibres to keep.
// J is symmetric but for the fibres' ∂F/∂l̇·H·v terms (‖J − Jᵀ‖ < 0.5 % of ‖J‖ on the shipped
// scores) and its symmetric part is positive definite there (α₀²M dominates the tissue's
// geometric softening): so modified Newton uses the Cholesky factor of (J + Jᵀ)/2, at 60 % of an
// LU's cost, and pays for the approximation with ≈ 5 % more iterations. Where the symmetric part
// is not positive definite (buckling tissue, a large step), J's own LU.
void TongueSimulation::factorise(const std::vector<TongueForces::RankOne>& terms, double cv) {
    const int n = static_cast<int>(free_dofs_.size());
    dense_.setZero(n, n);
    for (int c = 0; c < body_.dofs(); ++c) {
        const int fc = free_index_[c];
        if (fc < 0) continue;
        for (SparseMatrix::InnerIterator it(jac_, c); it; ++it)
            if (free_index_[it.row()] >= 0) dense_(free_index_[it.row()], fc) = static_cast<NewtonScalar>(it.value());
    }
    for (const auto& r1 : terms) {
        const int m = static_cast<int>(r1.dofs.size());
        for (int b = 0; b < m; ++b) {
            const int fb = free_index_[r1.dofs[b]];
            if (fb < 0) continue;  // fixed dofs are not unknowns
            const double qb = r1.dFdx[b] + cv * r1.dFdv[b];
            for (int i = 0; i < m; ++i) {
                const int fi = free_index_[r1.dofs[i]];
                if (fi >= 0) dense_(fi, fb) += static_cast<NewtonScalar>(r1.g[i] * qb);
            }
        }
    }
    use_llt_ = false;
    if (s_.symmetric_factorisation) {
        symmetric_ = dense_;
        for (int j = 0; j < n; ++j)  // the lower triangle, which is all LLT reads
            for (int i = j + 1; i < n; ++i) symmetric_(i, j) = 0.5f * (dense_(i, j) + dense_(j, i));
        llt_.compute(symmetric_);
        use_llt_ = llt_.info() == Eigen::Success;
    }
    if (!use_llt_) lu_.compute(dense_);
}

Vector TongueSimulation::solveNewton(const Vector& res) const {
    Eigen::Matrix<NewtonScalar, Eigen::Dynamic, 1> r(free_dofs_.size());
    for (size_t k = 0; k < free_dofs_.size(); ++k) r[k] = static_cast<NewtonScalar>(res[free_dofs_[k]]);
    if (use_llt_)
        llt_.solveInPlace(r);
    else
        r = lu_.solve(r).eval();
    Vector dx = Vector::Zero(res.size());
    for (size_t k = 0; k < free_dofs_.size(); ++k) dx[free_dofs_[k]] = r[k];
    return dx;
}

// BDF2 with variable steps (ω = h/h_prev; Hairer & Wanner II, §III.5), y' ≈ α₀y_{n+1} + α₁y_n + α₂y_{n−1}
// applied to x and to v, so that v_{n+1} and a_{n+1} are functions of x_{n+1} alone. The first
// step, and a step more than 2.4 times its predecessor (where variable-step BDF2 loses its
// zero-stability), use backward Euler.
TongueSimulation::Bdf TongueSimulation::bdfCoefficients(const State& s, double h) {
    const double w = s.h_prev > 0 ? h / s.h_prev : 0;
    if (s.h_prev <= 0 || w > 2.4) return {1 / h, -1 / h, 0};
    return {(1 + 2 * w) / ((1 + w) * h), -(1 + w) / h, w * w / ((1 + w) * h)};
}

// The residual M·a − r(x, v) at the iterate x_{n+1} (free dofs only); with `jacobian`, also
// Newton's matrix J = α₀²·M − ∂r/∂x − α₀·∂r/∂v, factorised.
bool TongueSimulation::bdfResidual(const State& s0, const Bdf& c, const std::vector<double>& lambda, const Vector& xn,
                                   bool jacobian, Vector& res, Vector& vn, Vector& an, int& bad) {
    vn = c.a0 * xn + c.a1 * s0.x + (c.a2 != 0 ? Vector(c.a2 * s0.x_prev) : Vector::Zero(xn.size()));
    an = c.a0 * vn + c.a1 * s0.v + (c.a2 != 0 ? Vector(c.a2 * s0.v_prev) : Vector::Zero(xn.size()));
    std::vector<TongueForces::RankOne> low_rank;
    Vector r;
    bool ok;
    evaluate(xn, vn, lambda, r, jacobian ? &kx_ : nullptr, jacobian ? &kv_ : nullptr, jacobian ? &low_rank : nullptr,
             ok, bad);
    if (!ok) return false;
    res = r - mass_.cwiseProduct(an);  // = 0 at the solution
    for (int d = 0; d < body_.dofs(); ++d)
        if (fixed_[d]) res[d] = 0;
    if (!jacobian) return res.allFinite();
    double* J = jac_.valuePtr();
    const double* kx = kx_.valuePtr();
    const double* kv = kv_.valuePtr();
    for (int k = 0; k < jac_.nonZeros(); ++k) J[k] = -kx[k] - c.a0 * kv[k];
    for (int d = 0; d < body_.dofs(); ++d) J[diag_slot_[d]] += mass_[d] * c.a0 * c.a0;
    // (rows and columns of fixed dofs are left as they are: factorise() keeps the free dofs only)
    ++stats_.factorizations;
    factorise(low_rank, c.a0);
    newton_a0_ = c.a0;
    return res.allFinite();
}

// One step by a damped, modified Newton method. The muscles' force–velocity law is sigmoid in
// the fibres' speed (Hill's hyperbola below rest, the eccentric branch above), and with α₀ ≈ 10³
// s⁻¹ a correction of 0.1 mm is a speed change far beyond its curved part: full Newton steps
// can overshoot from one branch to the other and cycle. So a correction is halved (up to 4
// times) until the residual's norm decreases (backtracking; Dennis & Schnabel 1996, §6.3).
bool TongueSimulation::step(double h, const std::vector<double>& lambda, State& s, int& bad) {
    const State& s0 = s;
    {  // Tissue stiffening follows the muscle forces with the step's start state (explicit in
        // this one coupling), so that within the step Newton solves one fixed residual.
        Vector scratch = Vector::Zero(body_.dofs());
        forces_.add(s0.x, s0.v, lambda, scratch, nullptr, nullptr, nullptr, &stiffening_, nullptr);
        updateDamping(s0.x);
    }
    const Bdf c = bdfCoefficients(s0, h);
    Vector xn = s0.x + h * s0.v + 0.5 * h * h * s0.a;  // predictor (Taylor; also the error reference)
    for (int d = 0; d < body_.dofs(); ++d)
        if (fixed_[d]) xn[d] = s0.x[d];
    const Vector predicted = xn;
    // A new factorisation when α₀ moved by more than the reuse ratio, when the previous step
    // converged slowly, when the corrections stop shrinking fast (the kept matrix has gone
    // stale: IDA's convergence-rate test), and every few iterations.
    const bool stale =
        newton_a0_ <= 0 || c.a0 > newton_a0_ * s_.jacobian_reuse_ratio || c.a0 * s_.jacobian_reuse_ratio < newton_a0_;
    bool refresh = stale || slow_step_;
    Vector res, vn, an;
    if (!bdfResidual(s0, c, lambda, xn, refresh, res, vn, an, bad)) return false;
    double norm = res.norm(), last_dx = 0;
    for (int it = 0; it < s_.max_newton_iterations; ++it) {
        ++stats_.newton_iterations;
        if (refresh && it > 0 && !bdfResidual(s0, c, lambda, xn, true, res, vn, an, bad)) return false;
        const Vector dx = solveNewton(res);
        if (!dx.allFinite()) return false;
        double alpha = 1;
        Vector xt, rt, vt, at;
        for (int ls = 0;; ++ls) {
            xt = xn + alpha * dx;
            if (bdfResidual(s0, c, lambda, xt, false, rt, vt, at, bad) && (rt.norm() < norm || ls == 4)) break;
            if (ls == 4) return false;
            alpha *= 0.5;
        }
        xn = xt;
        res = rt;
        vn = vt;
        an = at;
        norm = rt.norm();
        int worst_dof = 0;
        const double dx_norm = alpha * dx.cwiseAbs().maxCoeff(&worst_dof);
        stuck_node_ = worst_dof / 2;
        const bool slow = alpha < 1 || (it > 0 && dx_norm > kConvergenceRatio * last_dx);
        // The distance to the solution is ≈ θ/(1 − θ)·|Δx| with the observed contraction θ
        // (Hairer & Wanner II, §IV.8, eq. 8.10): a fast-contracting iteration stops before its
        // correction itself falls below the tolerance.
        const double theta = it > 0 && alpha == 1 ? dx_norm / last_dx : 1.0;
        const double remaining = theta < 1 ? std::min(1.0, theta / (1 - theta)) * dx_norm : dx_norm;
        last_dx = dx_norm;
        if (remaining < s_.newton_tolerance_m) {
            slow_step_ = it >= 4;
            s.error_m = 0.5 * (xn - predicted).cwiseAbs().maxCoeff();
            s.x_prev = s0.x;
            s.v_prev = s0.v;
            s.h_prev = h;
            s.x = xn;
            s.v = vn;
            s.a = an;
            return true;
        }
        refresh = slow || (it + 1) % s_.jacobian_refresh == 0;
    }
    return false;
}

TongueSimulation::Linearisation TongueSimulation::linearise(const Vector& x, const std::vector<double>& lambda) {
    const Vector v = Vector::Zero(body_.dofs());
    Vector scratch = Vector::Zero(body_.dofs()), r;
    forces_.add(x, v, lambda, scratch, nullptr, nullptr, nullptr, &stiffening_, nullptr);
    updateDamping(x);
    std::vector<TongueForces::RankOne> low_rank;
    bool ok = false;
    int bad = -1;
    evaluate(x, v, lambda, r, &kx_, &kv_, &low_rank, ok, bad);
    if (!ok) throw SimulationError("linearise: element " + std::to_string(bad) + " is inverted");
    const int n = static_cast<int>(free_dofs_.size());
    Linearisation lin;
    lin.mass.resize(n);
    lin.damping = Eigen::MatrixXd::Zero(n, n);
    lin.stiffness = Eigen::MatrixXd::Zero(n, n);
    for (int k = 0; k < n; ++k) lin.mass[k] = mass_[free_dofs_[k]];
    for (int c = 0; c < body_.dofs(); ++c) {
        if (free_index_[c] < 0) continue;
        for (SparseMatrix::InnerIterator it(kx_, c); it; ++it)
            if (free_index_[it.row()] >= 0) lin.stiffness(free_index_[it.row()], free_index_[c]) -= it.value();
        for (SparseMatrix::InnerIterator it(kv_, c); it; ++it)
            if (free_index_[it.row()] >= 0) lin.damping(free_index_[it.row()], free_index_[c]) -= it.value();
    }
    for (const auto& r1 : low_rank)  // ∂f/∂x ∋ −g·dFdxᵀ, ∂f/∂v ∋ −g·dFdvᵀ
        for (size_t b = 0; b < r1.dofs.size(); ++b) {
            const int fb = free_index_[r1.dofs[b]];
            if (fb < 0) continue;
            for (size_t i = 0; i < r1.dofs.size(); ++i) {
                const int fi = free_index_[r1.dofs[i]];
                if (fi < 0) continue;
                lin.stiffness(fi, fb) += r1.g[i] * r1.dFdx[b];
                lin.damping(fi, fb) += r1.g[i] * r1.dFdv[b];
            }
        }
    return lin;
}

std::string TongueSimulation::failureMessage(double t, int inverted, const Vector& x) const {
    char buf[200];
    if (inverted >= 0) {
        Eigen::Vector2d c = Eigen::Vector2d::Zero();
        for (int a = 0; a < 4; ++a) c += 0.25 * x.segment<2>(2 * model_.mesh.quads[inverted][a]);
        std::snprintf(buf, sizeof buf,
                      "the tongue simulation failed at t = %.6f s: element %d inverted (at x = %.1f mm, y = %.1f mm)",
                      t, inverted, c.x() * 1e3, c.y() * 1e3);
    } else {
        std::snprintf(buf, sizeof buf,
                      "the tongue simulation failed at t = %.6f s: Newton did not converge "
                      "(largest correction at node %d, x = %.1f mm, y = %.1f mm)",
                      t, stuck_node_, x[2 * stuck_node_] * 1e3, x[2 * stuck_node_ + 1] * 1e3);
    }
    return buf;
}

// Dense output: the cubic Hermite interpolant of positions and velocities at the ends of the
// step [t, t + h] (Hairer, Nørsett & Wanner I, §II.6), exact at both ends, O(h⁴) between.
Vector TongueSimulation::hermite(const State& a, const State& b, double t, double h, double tf) {
    const double u = std::clamp((tf - t) / h, 0.0, 1.0), u2 = u * u, u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * a.x + (u3 - 2 * u2 + u) * h * a.v + (3 * u2 - 2 * u3) * b.x + (u3 - u2) * h * b.v;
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
    f.wall_contact_force_n = rep.wall_contact_force_n;
    return f;
}

std::vector<TongueFrame> TongueSimulation::run(const MotorCommands& commands, double t0, double t1,
                                               const std::function<void(double)>& progress) {
    stats_ = {};
    newton_a0_ = -1;
    slow_step_ = false;
    State st;
    st.x = body_.referencePositions();
    st.v = st.a = Vector::Zero(body_.dofs());
    // Steps land on the commands' breakpoints (the corners of the λ ramps) and on t1; frames
    // in between come from the steps' dense output, so a 5-ms frame grid does not cut the steps
    // into slivers (each sliver changes α₀ enough to need a new factorisation).
    std::vector<double> breaks{t0};
    for (double tc : commands.time_s)
        if (tc > t0 && tc < t1) breaks.push_back(tc);
    breaks.push_back(t1);
    std::sort(breaks.begin(), breaks.end());
    const long nframes = std::lround((t1 - t0) / s_.frame_s);
    std::vector<TongueFrame> frames{frame(t0, st.x, offsets(commands, t0))};
    double t = t0, h = s_.initial_step_s;
    long next_frame = 1;
    for (size_t b = 1; b < breaks.size(); ++b) {
        while (t < breaks[b] - 1e-12) {
            // A step that would leave less than a fifth of itself before the break takes it all.
            const double left = breaks[b] - t, hs = left < 1.2 * h ? left : h;
            const std::vector<double> lambda = offsets(commands, t + hs);
            State trial = st;
            int bad = -1;
            if (!step(hs, lambda, trial, bad)) {
                ++stats_.rejected;
                newton_a0_ = -1;  // a stale matrix may be why it failed
                h = 0.5 * hs;
                if (h < s_.min_step_s) throw SimulationError(failureMessage(t, bad, st.x));
                continue;
            }
            // Local error (corrector − predictor, ∝ h³); accept or retry with a smaller step.
            const double err = trial.error_m;
            // Safety 0.8, growth ≤ 1.5 per step: on the shipped scores this rejects 40 % fewer
            // steps than 0.9 / 2.0 and saves ≈ 12 % of the Newton iterations.
            const double factor = std::clamp(0.8 * std::cbrt(s_.tolerance_m / std::max(err, 1e-30)), 0.3, 1.5);
            if (err > s_.tolerance_m && hs > s_.min_step_s * 4) {
                ++stats_.rejected;
                h = hs * factor;
                continue;
            }
            const double t_end = hs == left ? breaks[b] : t + hs;  // exactly on the break
            for (; next_frame <= nframes && t0 + next_frame * s_.frame_s <= t_end + 1e-12; ++next_frame) {
                const double tf = std::min(t0 + next_frame * s_.frame_s, t_end);
                frames.push_back(frame(tf, hermite(st, trial, t, hs, tf), offsets(commands, tf)));
                if (progress) progress((tf - t0) / (t1 - t0));
            }
            st = std::move(trial);
            t = t_end;
            ++stats_.steps;
            // Change the step only for a clear gain or need, so the factorised Newton matrix of
            // this step size can serve the next steps too.
            if (factor < 0.8 || factor > 1.2) h = std::min(s_.max_step_s, std::max(hs, h) * factor);
        }
    }
    return frames;
}

}  // namespace glossa::biomech
