// Internal: the ray directions of ambient occlusion and thickness. Each
// sample's directions are a Hammersley point set (stratified: one point in
// each of K equal strips of the unit square) moved by a Cranley-Patterson
// rotation hashed from the texel and sample index, mapped to a
// cosine-weighted hemisphere (Malley's method: uniform on the disk, lifted).
// The sequence is a function of (texel, sample, k) alone, so a bake gives
// the same image for any thread count and any order of work, and
// neighbouring texels do not share one pattern (which would band).
#pragma once

#include <meshtex/core.h>

#include <cmath>
#include <cstdint>

namespace meshtex::bake {

// SplitMix64's finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mix.
inline uint64_t mix64(uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

// The top 53 bits of x as a double in [0, 1).
inline double unit_interval(uint64_t x) { return double(x >> 11) * 0x1.0p-53; }

// Van der Corput's radical inverse in base 2 of k, in [0, 1).
inline double radical_inverse(uint32_t k) {
    k = (k << 16) | (k >> 16);
    k = ((k & 0x00ff00ffu) << 8) | ((k & 0xff00ff00u) >> 8);
    k = ((k & 0x0f0f0f0fu) << 4) | ((k & 0xf0f0f0f0u) >> 4);
    k = ((k & 0x33333333u) << 2) | ((k & 0xccccccccu) >> 2);
    k = ((k & 0x55555555u) << 1) | ((k & 0xaaaaaaaau) >> 1);
    return double(k) * 0x1.0p-32;
}

// An orthonormal basis (t, b, n) around unit n (Duff et al. 2017, "Building
// an Orthonormal Basis, Revisited": continuous except where n.z = 0 changes
// sign, without a branch on a threshold).
struct Basis {
    Vec3 t, b, n;
};
inline Basis basis_around(Vec3 n) {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1 / (sign + n.z), c = n.x * n.y * a;
    return {{1 + sign * n.x * n.x * a, sign * c, -sign * n.x}, {c, sign + n.y * n.y * a, -n.y}, n};
}

// The points of one sample's hemisphere: K directions about a normal.
class HemisphereSequence {
public:
    HemisphereSequence(uint64_t texel, uint32_t sample, uint32_t count)
        : count_(count), shift_u_(unit_interval(mix64(texel * 0x10001ull + sample))),
          shift_v_(unit_interval(mix64(~(texel * 0x10001ull + sample)))) {}

    // Direction k (< count) about `basis.n`, cosine-weighted.
    Vec3 direction(const Basis& basis, uint32_t k) const {
        double u = (k + 0.5) / count_ + shift_u_, v = radical_inverse(k) + shift_v_;
        u -= std::floor(u), v -= std::floor(v);
        const double r = std::sqrt(u), phi = 2 * M_PI * v;
        const double x = r * std::cos(phi), y = r * std::sin(phi), z = std::sqrt(std::max(0.0, 1 - u));
        return basis.t * x + basis.b * y + basis.n * z;
    }

private:
    uint32_t count_;
    double shift_u_, shift_v_;
};

}  // namespace meshtex::bake
