#include "glossa/acoustics/LPC.h"

#include <cmath>
#include <numbers>

namespace glossa::acoustics {

bool burg(const double* x, int n, int m, std::vector<double>& a) {
    BurgWorkspace work;
    return burg(x, n, m, a, work);
}

bool burg(const double* x, int n, int m, std::vector<double>& a, BurgWorkspace& work) {
    a.assign(m, 0.0);
    if (n <= m || m < 1) return false;
    // Burg's estimator in Collomb's (2009) arrangement: the denominator Σ(f² + b²) is carried
    // from order to order, D ← (1 − μ²)·D − f_first² − b_last², instead of being summed again.
    std::vector<double>& f = work.forward;
    std::vector<double>& b = work.backward;
    std::vector<double>& ak = work.coefficients;
    f.assign(x, x + n);
    b.assign(x, x + n);
    ak.assign(m + 1, 0.0);
    ak[0] = 1;
    const int N = n - 1;
    double D = 0;
    for (int j = 0; j <= N; ++j) D += 2 * x[j] * x[j];
    D -= x[0] * x[0] + x[N] * x[N];
    if (!(D > 0)) return false;
    for (int k = 0; k < m; ++k) {
        const int len = N - k;  // n = 0 … N−k−1
        const double* fk = f.data() + k + 1;
        double* bk = b.data();
        double s[4] = {0, 0, 0, 0};  // fixed-order partial sums: pipelined and deterministic
        int i = 0;
        for (; i + 4 <= len; i += 4)
            for (int q = 0; q < 4; ++q) s[q] += fk[i + q] * bk[i + q];
        for (; i < len; ++i) s[0] += fk[i] * bk[i];
        const double mu = -2 * ((s[0] + s[1]) + (s[2] + s[3])) / D;
        for (int j = 0; j <= (k + 1) / 2; ++j) {
            const double t1 = ak[j] + mu * ak[k + 1 - j], t2 = ak[k + 1 - j] + mu * ak[j];
            ak[j] = t1;
            ak[k + 1 - j] = t2;
        }
        double* fw = f.data() + k + 1;
        for (int j = 0; j < len; ++j) {
            const double t1 = fw[j] + mu * bk[j], t2 = bk[j] + mu * fw[j];
            fw[j] = t1;
            bk[j] = t2;
        }
        D = (1 - mu * mu) * D - f[k + 1] * f[k + 1] - b[N - k - 1] * b[N - k - 1];
        if (!(D > 0) && k + 1 < m) return false;
    }
    for (int k = 0; k < m; ++k) a[k] = -ak[k + 1];
    return true;
}

namespace {

using cplx = std::complex<double>;

// p(z) and p'(z) for p(z) = z^m − Σ a_k z^{m−k} (Horner).
void evaluate(const std::vector<double>& a, cplx z, cplx& p, cplx& dp) {
    p = 1.0;
    dp = 0.0;
    for (double ak : a) {
        dp = dp * z + p;
        p = p * z - ak;
    }
}

}  // namespace

std::vector<cplx> lpcRoots(const std::vector<double>& a) {
    std::vector<cplx> z;
    lpcRoots(a, z);
    return z;
}

void lpcRoots(const std::vector<double>& a, std::vector<cplx>& z) {
    const int m = static_cast<int>(a.size());
    bool fresh = static_cast<int>(z.size()) != m;
    for (size_t k = 0; k < z.size() && !fresh; ++k)  // a usable guess has distinct finite points
        for (size_t j = 0; j < k; ++j)
            if (!std::isfinite(z[k].real()) || std::norm(z[k] - z[j]) < 1e-20) fresh = true;
    if (fresh) {
        z.resize(m);
        for (int k = 0; k < m; ++k)  // starting points on a circle, off the real axis
            z[k] = std::polar(0.9, 2 * std::numbers::pi * (k + 0.25) / m + 0.4);
    }
    for (int it = 0; it < 200; ++it) {
        double worst = 0;
        for (int k = 0; k < m; ++k) {
            cplx p, dp;
            evaluate(a, z[k], p, dp);
            if (p == 0.0) continue;
            const cplx ratio = p / dp;
            cplx sum = 0;
            for (int j = 0; j < m; ++j)
                if (j != k) sum += 1.0 / (z[k] - z[j]);
            const cplx step = ratio / (1.0 - ratio * sum);
            z[k] -= step;
            worst = std::max(worst, std::norm(step));
        }
        if (worst < 1e-20) break;  // |step| < 1e-10; the Newton polish below supplies the last digits
    }
    for (auto& r : z) {
        for (int it = 0; it < 3; ++it) {  // Newton polish
            cplx p, dp;
            evaluate(a, r, p, dp);
            if (dp == 0.0) break;
            r -= p / dp;
        }
        if (std::norm(r) > 1.0) r = 1.0 / std::conj(r);
    }
}

}  // namespace glossa::acoustics
