#include "glossa/biomech/TongueDynamics.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "glossa/InputError.h"

namespace glossa::biomech {

TongueDynamics::TongueDynamics(const TongueModel& model, const ForceSettings& forces, TissueDamping damping,
                               bool lagged)
    : model_(model),
      damping_kind_(damping),
      lagged_(lagged),
      body_(model.mesh, model.material),
      forces_(model, forces) {
    mass_ = body_.lumpedMass();
    const int dofs = body_.dofs();
    std::vector<Eigen::Triplet<double>> entries;
    for (int c = 0; c < body_.pattern().outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(body_.pattern(), c); it; ++it)
            entries.emplace_back(it.row(), it.col(), 0.0);
    forces_.patternEntries(entries);
    pattern_.resize(dofs, dofs);
    pattern_.setFromTriplets(entries.begin(), entries.end());
    pattern_.makeCompressed();
    forces_.bindPattern(pattern_);
    fixed_.assign(dofs, false);
    for (int n : model.fixed_nodes) fixed_[2 * n] = fixed_[2 * n + 1] = true;
    free_index_.assign(dofs, -1);
    for (int d = 0; d < dofs; ++d)
        if (!fixed_[d]) {
            free_index_[d] = static_cast<int>(free_dofs_.size());
            free_dofs_.push_back(d);
        }
    const SparseMatrix& fp = body_.pattern();
    for (int c = 0; c < fp.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(fp, c); it; ++it)
            fem_slot_.push_back(sparseSlot(pattern_, it.row(), it.col()));
    for (int d = 0; d < dofs; ++d) diag_slot_.push_back(sparseSlot(pattern_, d, d));
    buildNewtonPattern();
    stiffening_.assign(model.mesh.elementCount(), 1.0);
    damping_k_ = pattern_;
    d_ = {pattern_, pattern_, {}};
    refreshDamping(body_.referencePositions(), Vector::Zero(dofs), std::vector<double>(forces_.muscleNames().size()));
}

// The bordered Newton matrix (TongueDynamics.h): N₀ on the free dofs in the joint pattern, and
// per fibre f the column g_f and the row q_fᵀ on its free dofs, −1 on the diagonal; and where
// jacobian() writes each of its values.
void TongueDynamics::buildNewtonPattern() {
    const int n = unknowns();
    const std::vector<std::vector<int>> fibres = forces_.fiberDofs();
    const int size = n + static_cast<int>(fibres.size());
    std::vector<Eigen::Triplet<double>> bordered;
    for (int c = 0; c < pattern_.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(pattern_, c); it; ++it)
            if (free_index_[it.row()] >= 0 && free_index_[c] >= 0)
                bordered.emplace_back(free_index_[it.row()], free_index_[c], 0.0);
    for (int k = 0; k < n; ++k) bordered.emplace_back(k, k, 0.0);
    for (size_t f = 0; f < fibres.size(); ++f) {
        const int row = n + static_cast<int>(f);
        bordered.emplace_back(row, row, 0.0);
        for (int dof : fibres[f])
            if (free_index_[dof] >= 0) {
                bordered.emplace_back(free_index_[dof], row, 0.0);
                bordered.emplace_back(row, free_index_[dof], 0.0);
            }
    }
    newton_.resize(size, size);
    newton_.setFromTriplets(bordered.begin(), bordered.end());
    newton_.makeCompressed();
    for (int c = 0; c < pattern_.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(pattern_, c); it; ++it) {
            const int fr = free_index_[it.row()], fc = free_index_[c];
            joint_to_newton_.push_back(fr >= 0 && fc >= 0 ? sparseSlot(newton_, fr, fc) : -1);
        }
    for (int k = 0; k < n; ++k) mass_slot_.push_back(sparseSlot(newton_, k, k));
    for (size_t f = 0; f < fibres.size(); ++f) {
        const int row = n + static_cast<int>(f);
        FiberSlots fs;
        fs.diagonal = sparseSlot(newton_, row, row);
        for (int dof : fibres[f]) {
            const int k = free_index_[dof];
            fs.column.push_back(k >= 0 ? sparseSlot(newton_, k, row) : -1);
            fs.row.push_back(k >= 0 ? sparseSlot(newton_, row, k) : -1);
        }
        fiber_slots_.push_back(std::move(fs));
    }
}

Vector TongueDynamics::positions(const double* x_free) const {
    Vector x = body_.referencePositions();
    for (size_t k = 0; k < free_dofs_.size(); ++k) x[free_dofs_[k]] = x_free[k];
    return x;
}

Vector TongueDynamics::velocities(const double* v_free) const {
    Vector v = Vector::Zero(body_.dofs());
    for (size_t k = 0; k < free_dofs_.size(); ++k) v[free_dofs_[k]] = v_free[k];
    return v;
}

void TongueDynamics::gather(const Vector& full, double* free) const {
    for (size_t k = 0; k < free_dofs_.size(); ++k) free[k] = full[free_dofs_[k]];
}

std::vector<double> TongueDynamics::lambdaAt(const MotorCommands& c, double t) const {
    std::vector<double> lambda(forces_.muscleNames().size(), 0.0);
    const std::vector<double> v = c.at(t);
    for (size_t k = 0; k < c.muscles.size(); ++k) {
        const int m = forces_.muscleIndex(c.muscles[k]);
        if (m < 0) throw std::invalid_argument("unknown muscle '" + c.muscles[k] + "'");
        lambda[m] = v[k];
    }
    return lambda;
}

// The stiffness part of the tissue's damping, β·K_mat(x, s): the material part of the tissue's
// tangent at x with the activation stiffening s (without the initial-stress part, which is
// indefinite under compression and would give negative damping). Its product with v is the
// viscous force of a Kelvin–Voigt solid whose viscous stress is β times the elastic stress rate
// (S_v = β·ℂ:Ė, the tangent modulus ℂ at x), so an active, stiffened region is as well damped as
// at rest, and a deformed tongue is damped in proportion to the stiffness it has, not the one
// it had at rest: with the rest tangent K₀, β = 0.03 s made a held posture creep for 0.3 s
// (docs/tongue-model.md). The stiffening follows the muscle forces at the same state.
void TongueDynamics::refreshDamping(const Vector& x, const Vector& v, const std::vector<double>& lambda) {
    Vector scratch = Vector::Zero(body_.dofs());
    setStiffening(forces_.add(x, v, lambda, scratch));
    if (!setDampingTangent(x)) throw SimulationError("the damping tangent is undefined: an element is inverted");
}

void TongueDynamics::stepAccepted(const Vector& x, const Vector& v, const std::vector<double>& lambda) {
    if (lagged_) refreshDamping(x, v, lambda);
}

void TongueDynamics::setStiffening(const std::vector<double>& tension) {
    stiffening_ = forces_.stiffening(tension);
    if (forces_.settings().muscle.stiffening == MuscleLaw::Stiffening::fibre_shear) {
        forces_.fibreShear(tension, fibre_shear_);
        body_.swapFibreShear(fibre_shear_);
        body_.setVolumetricStiffening(stiffening_);  // incompressible however stiff its shear
    } else {
        body_.setStiffening(stiffening_);
    }
}

bool TongueDynamics::setDampingTangent(const Vector& x) {
    if (damping_kind_ == TissueDamping::material) {
        if (!body_.materialTangent(x, kdamp_)) return false;
    } else {
        body_.restTangent(kdamp_);
    }
    copyDampingTangent();
    return true;
}

void TongueDynamics::copyDampingTangent() {
    double* d = damping_k_.valuePtr();
    std::fill(d, d + damping_k_.nonZeros(), 0.0);
    for (size_t k = 0; k < fem_slot_.size(); ++k) d[fem_slot_[k]] += kdamp_.valuePtr()[k];
}

// Forces first (their tensions set the stiffening), then the tissue. The Kelvin–Voigt damping at
// the current state (the default) is integrated in the tissue's element pass as a viscous stress;
// a lagged or rest damping tangent is a fixed matrix applied to v. The Jacobian leaves out the
// derivatives of the stiffening and of K_mat(x)·v.
bool TongueDynamics::evaluate(const Vector& x, const Vector& v, const std::vector<double>& lambda, Vector& r,
                              TongueForces::Derivatives* d, int& inverted) {
    r = Vector::Zero(body_.dofs());
    if (d) {
        std::fill(d->dfdx.valuePtr(), d->dfdx.valuePtr() + d->dfdx.nonZeros(), 0.0);
        std::fill(d->dfdv.valuePtr(), d->dfdv.valuePtr() + d->dfdv.nonZeros(), 0.0);
    }
    const std::vector<double> tension = d ? forces_.add(x, v, lambda, r, *d) : forces_.add(x, v, lambda, r);
    const Material& mat = model_.material;
    const bool at_state = !lagged_ && damping_kind_ == TissueDamping::material;
    if (!lagged_) {
        setStiffening(tension);
        if (!at_state) setDampingTangent(x);  // the rest tangent: cannot fail
    }
    FemBody::ElementPass pass;
    pass.tangent = d ? &kint_ : nullptr;
    if (at_state) {
        pass.velocity = &v;
        pass.viscosity_s = mat.rayleigh_stiffness_s;
        pass.material_tangent = d ? &kdamp_ : nullptr;
    }
    Vector fint;
    if (!body_.internalForces(x, fint, pass, &inverted)) return false;
    r -= fint + mat.rayleigh_mass_per_s * mass_.cwiseProduct(v);
    if (at_state) {
        if (d) copyDampingTangent();
    } else {
        r -= mat.rayleigh_stiffness_s * (damping_k_ * v);
    }
    if (forces_.settings().gravity)
        for (int n = 0; n < model_.mesh.nodeCount(); ++n) r[2 * n + 1] -= 9.81 * mass_[2 * n + 1];
    if (d) {
        double* kx = d->dfdx.valuePtr();
        double* kv = d->dfdv.valuePtr();
        const double* k0 = damping_k_.valuePtr();
        for (size_t k = 0; k < fem_slot_.size(); ++k) kx[fem_slot_[k]] -= kint_.valuePtr()[k];
        for (int k = 0; k < d->dfdv.nonZeros(); ++k) kv[k] -= mat.rayleigh_stiffness_s * k0[k];
        for (int dof = 0; dof < body_.dofs(); ++dof) kv[diag_slot_[dof]] -= mat.rayleigh_mass_per_s * mass_[dof];
    }
    return r.allFinite();
}

bool TongueDynamics::residual(const double* y, const double* ydot, const std::vector<double>& lambda, double* F,
                              int& inverted) {
    const int n = unknowns();
    Vector r;
    if (!evaluate(positions(y), velocities(y + n), lambda, r, nullptr, inverted)) return false;
    for (int k = 0; k < n; ++k) {
        const int dof = free_dofs_[k];
        F[k] = ydot[k] - y[n + k];
        F[n + k] = mass_[dof] * ydot[n + k] - r[dof];
    }
    return true;
}

bool TongueDynamics::jacobian(const double* y, const std::vector<double>& lambda, double c, int& inverted) {
    const int n = unknowns();
    Vector r;
    if (!evaluate(positions(y), velocities(y + n), lambda, r, &d_, inverted)) return false;
    c_ = c;
    double* N = newton_.valuePtr();
    std::fill(N, N + newton_.nonZeros(), 0.0);
    const double* kx = d_.dfdx.valuePtr();
    const double* kv = d_.dfdv.valuePtr();
    for (size_t k = 0; k < joint_to_newton_.size(); ++k)
        if (joint_to_newton_[k] >= 0) N[joint_to_newton_[k]] -= kx[k] + c * kv[k];
    for (int k = 0; k < n; ++k) N[mass_slot_[k]] += c * c * mass_[free_dofs_[k]];
    for (const FiberSlots& fs : fiber_slots_) N[fs.diagonal] = -1;
    for (const auto& r1 : d_.low_rank) {  // the border: g and dFdx + c·dFdv on the fibre's free dofs
        const FiberSlots& fs = fiber_slots_[r1.fiber];
        for (size_t i = 0; i < r1.dofs.size(); ++i)
            if (fs.column[i] >= 0) {
                N[fs.column[i]] = r1.g[i];
                N[fs.row[i]] = r1.dFdx[i] + c * r1.dFdv[i];
            }
    }
    return Eigen::Map<const Vector>(N, newton_.nonZeros()).allFinite();
}

void TongueDynamics::qTimes(const double* b, double* out) const {
    const int n = unknowns();
    const Vector bf = velocities(b);
    const Vector kb = d_.dfdv * bf;  // the sparse part of ∂r/∂v
    for (int k = 0; k < n; ++k) out[k] = c_ * mass_[free_dofs_[k]] * b[k] - kb[free_dofs_[k]];
    for (const auto& r1 : d_.low_rank) {  // ∂r/∂v ∋ −g·dFdvᵀ
        double s = 0;
        for (size_t j = 0; j < r1.dofs.size(); ++j) s += r1.dFdv[j] * bf[r1.dofs[j]];
        for (size_t i = 0; i < r1.dofs.size(); ++i)
            if (free_index_[r1.dofs[i]] >= 0) out[free_index_[r1.dofs[i]]] += r1.g[i] * s;
    }
}

Linearisation TongueDynamics::linearise(const Vector& x, const std::vector<double>& lambda) {
    const Vector v = Vector::Zero(body_.dofs());
    refreshDamping(x, v, lambda);
    Vector r;
    int bad = -1;
    if (!evaluate(x, v, lambda, r, &d_, bad))
        throw SimulationError("linearise: element " + std::to_string(bad) + " is inverted");
    const int n = unknowns();
    Linearisation lin;
    lin.mass.resize(n);
    lin.damping = Eigen::MatrixXd::Zero(n, n);
    lin.stiffness = Eigen::MatrixXd::Zero(n, n);
    for (int k = 0; k < n; ++k) lin.mass[k] = mass_[free_dofs_[k]];
    for (int c = 0; c < body_.dofs(); ++c) {
        if (free_index_[c] < 0) continue;
        for (SparseMatrix::InnerIterator it(d_.dfdx, c); it; ++it)
            if (free_index_[it.row()] >= 0) lin.stiffness(free_index_[it.row()], free_index_[c]) -= it.value();
        for (SparseMatrix::InnerIterator it(d_.dfdv, c); it; ++it)
            if (free_index_[it.row()] >= 0) lin.damping(free_index_[it.row()], free_index_[c]) -= it.value();
    }
    for (const auto& r1 : d_.low_rank)  // ∂r/∂x ∋ −g·dFdxᵀ, ∂r/∂v ∋ −g·dFdvᵀ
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

TongueFrame TongueDynamics::frame(double t, const Vector& x, const std::vector<double>& lambda) const {
    TongueFrame f;
    f.time_s = t;
    for (int n = 0; n < model_.mesh.nodeCount(); ++n) f.x.push_back(x.segment<2>(2 * n));
    TongueForces::Report rep = forces_.report(x, Vector::Zero(body_.dofs()), lambda);
    f.penetration_m = rep.penetration_m;
    f.contact_force_n = rep.contact_force_n;
    f.muscle_force_n = std::move(rep.muscle_force_n);
    f.wall_contact_force_n = std::move(rep.wall_contact_force_n);
    return f;
}

std::string TongueDynamics::elementLocation(int element, const Vector& x) const {
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (int a = 0; a < 4; ++a) c += 0.25 * x.segment<2>(2 * model_.mesh.quads[element][a]);
    char buf[120];
    std::snprintf(buf, sizeof buf, "element %d inverted (at x = %.1f mm, y = %.1f mm)", element, c.x() * 1e3,
                  c.y() * 1e3);
    return buf;
}

std::string TongueDynamics::nodeLocation(int free_dof, const Vector& x) const {
    const int node = free_dofs_[free_dof] / 2;
    char buf[120];
    std::snprintf(buf, sizeof buf, "node %d (x = %.1f mm, y = %.1f mm)", node, x[2 * node] * 1e3,
                  x[2 * node + 1] * 1e3);
    return buf;
}

}  // namespace glossa::biomech
