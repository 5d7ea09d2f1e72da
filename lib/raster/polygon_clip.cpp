// Sutherland-Hodgman: the square is clipped by each of the triangle's three
// edge half-planes in turn (a convex polygon stays convex), then its area
// and centroid come from the shoelace formula.
#include "polygon_clip.h"

#include <cmath>
#include <vector>

namespace meshtex::raster {

Overlap clip_square(const TexelTriangle& t, int x, int y) {
    std::vector<Vec2> polygon{{double(x), double(y)}, {x + 1.0, double(y)}, {x + 1.0, y + 1.0}, {double(x), y + 1.0}};
    double orientation = cross2(t.p[1] - t.p[0], t.p[2] - t.p[0]);
    if (orientation == 0) return {};
    double sign = orientation > 0 ? 1 : -1;
    std::vector<Vec2> next;
    for (int e = 0; e < 3 && !polygon.empty(); ++e) {
        Vec2 a = t.p[e], b = t.p[(e + 1) % 3];
        auto side = [&](Vec2 p) { return sign * cross2(b - a, p - a); };   // >= 0: inside
        next.clear();
        for (size_t i = 0; i < polygon.size(); ++i) {
            Vec2 p = polygon[i], q = polygon[(i + 1) % polygon.size()];
            double sp = side(p), sq = side(q);
            if (sp >= 0) next.push_back(p);
            if ((sp >= 0) != (sq >= 0)) next.push_back(p + (q - p) * (sp / (sp - sq)));
        }
        polygon.swap(next);
    }
    if (polygon.size() < 3) return {};
    double area2 = 0;
    Vec2 weighted;
    for (size_t i = 0; i < polygon.size(); ++i) {
        Vec2 p = polygon[i], q = polygon[(i + 1) % polygon.size()];
        double c = cross2(p, q);
        area2 += c;
        weighted = weighted + (p + q) * c;
    }
    if (!(std::abs(area2) > 0)) return {};
    return {std::abs(area2) / 2, weighted * (1 / (3 * area2))};
}

Barycentric barycentric(const TexelTriangle& t, Vec2 p) {
    double area = cross2(t.p[1] - t.p[0], t.p[2] - t.p[0]);
    if (area == 0) return {};
    Vec2 d = p - t.p[0];
    return {cross2(d, t.p[2] - t.p[0]) / area, cross2(t.p[1] - t.p[0], d) / area, true};
}

}  // namespace meshtex::raster
