// Noise: a small deterministic generator (SplitMix64 seeding xoshiro256**, Blackman & Vigna
// 2018) with Gaussian samples by Box–Muller. Each noise source owns one, seeded explicitly,
// so renders are bit-for-bit reproducible.
#pragma once
#include <cmath>
#include <cstdint>
#include <numbers>

namespace glossa::acoustics {

class Noise {
public:
    explicit Noise(uint64_t seed = 1) { reseed(seed); }
    void reseed(uint64_t seed) {
        for (auto& s : s_) {  // SplitMix64
            seed += 0x9e3779b97f4a7c15ULL;
            uint64_t z = seed;
            z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
            z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
            s = z ^ (z >> 31);
        }
        have_spare_ = false;
    }
    uint64_t next() {
        const uint64_t result = rotl(s_[1] * 5, 7) * 9, t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
    double gaussian() {
        if (have_spare_) {
            have_spare_ = false;
            return spare_;
        }
        const double u = 1.0 - uniform(), v = uniform();
        const double r = std::sqrt(-2 * std::log(u));
        spare_ = r * std::sin(2 * std::numbers::pi * v);
        have_spare_ = true;
        return r * std::cos(2 * std::numbers::pi * v);
    }

private:
    static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    uint64_t s_[4]{};
    double spare_ = 0;
    bool have_spare_ = false;
};

}  // namespace glossa::acoustics
