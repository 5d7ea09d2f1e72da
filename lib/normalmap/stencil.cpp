// Stencil tables. One-sided ends for Clamp: second order
// (-3 h0 + 4 h1 - h2) / 2 for Central (weights as in Fornberg 1988), fourth
// order (-25 h0 + 48 h1 - 36 h2 + 16 h3 - 3 h4) / 12 and
// (-3 h0 - 10 h1 + 18 h2 - 6 h3 + h4) / 12 for Central4, backward at the
// last texel for Forward; each is exact on a ramp.
#include "stencil.h"

#include <algorithm>
#include <initializer_list>

namespace meshtex::normalmap {

namespace {

struct Pattern {
    std::vector<int> offset;
    std::vector<float> weight;
};

Pattern pattern(std::initializer_list<int> offsets, std::initializer_list<float> weights, float scale) {
    Pattern p{offsets, weights};
    for (float& w : p.weight) w *= scale;
    return p;
}

Taps taps_at(int i, int n, const Pattern& p, Wrap wrap) {
    Taps t;
    for (size_t k = 0; k < p.offset.size(); ++k) {
        int j = i + p.offset[k];
        j = wrap == Wrap::Repeat ? ((j % n) + n) % n : std::clamp(j, 0, n - 1);
        t.index[t.count] = j;
        t.weight[t.count] = p.weight[k];
        ++t.count;
    }
    return t;
}

// The same taps mirrored for the far end: offsets and weights negated for a
// derivative (reflection flips its sign).
Pattern mirrored(const Pattern& p) {
    Pattern m = p;
    for (int& o : m.offset) o = -o;
    for (float& w : m.weight) w = -w;
    return m;
}

AxisStencil build(int n, const Pattern& interior, int margin, Wrap wrap,
                  const std::vector<Pattern>& left_ends) {
    AxisStencil s;
    s.margin = std::min(margin, n);
    s.interior.count = int(interior.offset.size());
    for (int k = 0; k < s.interior.count; ++k) {
        s.interior.index[k] = interior.offset[size_t(k)];
        s.interior.weight[k] = interior.weight[size_t(k)];
    }
    s.at.resize(size_t(n));
    for (int i = 0; i < n; ++i) {
        int from_end = std::min(i, n - 1 - i);
        if (wrap == Wrap::Clamp && from_end < int(left_ends.size())) {
            const Pattern& end = left_ends[size_t(from_end)];
            s.at[size_t(i)] = taps_at(i, n, i == from_end ? end : mirrored(end), wrap);
        } else {
            s.at[size_t(i)] = taps_at(i, n, interior, wrap);
        }
    }
    return s;
}

}  // namespace

AxisStencil derivative_stencil(Filter filter, Wrap wrap, int n) {
    if (n < 2) return build(n, {}, n, wrap, {});   // a single texel has no slope
    if (filter == Filter::Forward) {
        // Forward's interior is one-sided already; its last texel looks back.
        AxisStencil s = build(n, pattern({0, 1}, {-1, 1}, 1), 1, wrap, {});
        if (wrap == Wrap::Clamp) s.at[size_t(n - 1)] = taps_at(n - 1, n, pattern({-1, 0}, {-1, 1}, 1), wrap);
        return s;
    }
    if (n < 3)   // too short for a centred stencil at the ends
        return build(n, pattern({-1, 1}, {-1, 1}, 0.5f), 1, wrap, {pattern({0, 1}, {-1, 1}, 1)});
    if (filter == Filter::Central4 && n >= 5)
        return build(n, pattern({-2, -1, 1, 2}, {1, -8, 8, -1}, 1.0f / 12), 2, wrap,
                     {pattern({0, 1, 2, 3, 4}, {-25, 48, -36, 16, -3}, 1.0f / 12),
                      pattern({-1, 0, 1, 2, 3}, {-3, -10, 18, -6, 1}, 1.0f / 12)});
    return build(n, pattern({-1, 1}, {-1, 1}, 0.5f), 1, wrap, {pattern({0, 1, 2}, {-3, 4, -1}, 0.5f)});
}

AxisStencil smoothing_stencil(Filter filter, Wrap wrap, int n) {
    if (filter == Filter::Sobel) return build(n, pattern({-1, 0, 1}, {1, 2, 1}, 0.25f), 1, wrap, {});
    if (filter == Filter::Scharr) return build(n, pattern({-1, 0, 1}, {3, 10, 3}, 1.0f / 16), 1, wrap, {});
    return build(n, pattern({0}, {1}, 1), 0, wrap, {});
}

}  // namespace meshtex::normalmap
