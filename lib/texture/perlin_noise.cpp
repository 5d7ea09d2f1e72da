// Ken Perlin's improved noise (SIGGRAPH 2002, "Improving Noise"), bit for
// bit the value of his Java reference implementation in double: the same
// permutation table, the quintic fade 6t^5 - 15t^4 + 10t^3 and the same
// order of every floating-point operation.
#include <meshtex/solid.h>

#include <cmath>
#include <cstdint>

namespace meshtex::texture {

namespace {

// The reference's 256-entry permutation, typed in from the paper's code.
constexpr uint8_t kPermutation[256] = {
    151, 160, 137, 91,  90,  15,  131, 13,  201, 95,  96,  53,  194, 233, 7,   225, 140, 36,  103, 30,  69,  142,
    8,   99,  37,  240, 21,  10,  23,  190, 6,   148, 247, 120, 234, 75,  0,   26,  197, 62,  94,  252, 219, 203,
    117, 35,  11,  32,  57,  177, 33,  88,  237, 149, 56,  87,  174, 20,  125, 136, 171, 168, 68,  175, 74,  165,
    71,  134, 139, 48,  27,  166, 77,  146, 158, 231, 83,  111, 229, 122, 60,  211, 133, 230, 220, 105, 92,  41,
    55,  46,  245, 40,  244, 102, 143, 54,  65,  25,  63,  161, 1,   216, 80,  73,  209, 76,  132, 187, 208, 89,
    18,  169, 200, 196, 135, 130, 116, 188, 159, 86,  164, 100, 109, 198, 173, 186, 3,   64,  52,  217, 226, 250,
    124, 123, 5,   202, 38,  147, 118, 126, 255, 82,  85,  212, 207, 206, 59,  227, 47,  16,  58,  17,  182, 189,
    28,  42,  223, 183, 170, 213, 119, 248, 152, 2,   44,  154, 163, 70,  221, 153, 101, 155, 167, 43,  172, 9,
    129, 22,  39,  253, 19,  98,  108, 110, 79,  113, 224, 232, 178, 185, 112, 104, 218, 246, 97,  228, 251, 34,
    242, 193, 238, 210, 144, 12,  191, 179, 162, 241, 81,  51,  145, 235, 249, 14,  239, 107, 49,  192, 214, 31,
    181, 199, 106, 157, 184, 84,  204, 176, 115, 121, 50,  45,  127, 4,   150, 254, 138, 236, 205, 93,  222, 114,
    67,  29,  24,  72,  243, 141, 128, 195, 78,  66,  215, 61,  156, 180,
};

// The table doubled to 512 entries, as the reference does, so that
// P[P[X] + Y] + 1 never needs a wrap.
struct DoubledTable {
    uint8_t p[512];
    constexpr DoubledTable() : p{} {
        for (int i = 0; i < 512; ++i) p[i] = kPermutation[i & 255];
    }
};
constexpr DoubledTable kP;

// The reference's grad(hash, x, y, z) as a table: h = hash & 15 selects
// u = h < 8 ? x : y, v = h < 4 ? y : (h == 12 || h == 14 ? x : z), and the
// signs from bits 0 and 1. Every product below is by 0 or +-1 (exact) and
// one term of each sum is zero, so g . d equals the reference's u + v bit
// for bit, without its data-dependent branches.
struct Gradient {
    double x, y, z;
};
constexpr Gradient kGradients[16] = {
    {1, 1, 0},  {-1, 1, 0},  {1, -1, 0},  {-1, -1, 0},   // h 0-3:  +-x +-y
    {1, 0, 1},  {-1, 0, 1},  {1, 0, -1},  {-1, 0, -1},   // h 4-7:  +-x +-z
    {0, 1, 1},  {0, -1, 1},  {0, 1, -1},  {0, -1, -1},   // h 8-11: +-y +-z
    {1, 1, 0},  {0, -1, 1},  {-1, 1, 0},  {0, -1, -1},   // h 12-15: y+x, -y+z, y-x, -y-z
};

inline double grad(int hash, double x, double y, double z) {
    const Gradient& g = kGradients[hash & 15];
    return g.x * x + g.y * y + g.z * z;
}

inline double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
inline double lerp(double t, double a, double b) { return a + t * (b - a); }

// floor for |v| < 2^31 without a libm call (baseline x86-64 has no roundsd).
inline int floor_int(double v) {
    int i = int(v);
    return i - (v < i);
}

}  // namespace

double perlin_noise(double x, double y, double z) {
    // Expressions can produce any value (p / 0, sqrt(-1)); converting those to
    // int would be undefined, so they give NaN.
    constexpr double limit = 2147483647.0;
    if (!(std::abs(x) < limit && std::abs(y) < limit && std::abs(z) < limit)) return NAN;
    int fx = floor_int(x), fy = floor_int(y), fz = floor_int(z);
    int X = fx & 255, Y = fy & 255, Z = fz & 255;
    // v - floor(v) is exact in double, so these equal the reference's x -= Math.floor(x).
    x -= fx;
    y -= fy;
    z -= fz;
    double u = fade(x), v = fade(y), w = fade(z);
    const uint8_t* P = kP.p;
    int A = P[X] + Y, AA = P[A] + Z, AB = P[A + 1] + Z;
    int B = P[X + 1] + Y, BA = P[B] + Z, BB = P[B + 1] + Z;
    return lerp(w,
                lerp(v, lerp(u, grad(P[AA], x, y, z), grad(P[BA], x - 1, y, z)),
                     lerp(u, grad(P[AB], x, y - 1, z), grad(P[BB], x - 1, y - 1, z))),
                lerp(v, lerp(u, grad(P[AA + 1], x, y, z - 1), grad(P[BA + 1], x - 1, y, z - 1)),
                     lerp(u, grad(P[AB + 1], x, y - 1, z - 1), grad(P[BB + 1], x - 1, y - 1, z - 1))));
}

}  // namespace meshtex::texture
