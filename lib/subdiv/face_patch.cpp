// A face's tessellation pattern from Bfr, and its points and error measured
// on the limit surface.
#include "face_patch.h"

#include <opensubdiv/bfr/tessellation.h>

#include <algorithm>

namespace meshtex::subdiv {

namespace {

Vec3 mean(Vec3 a, Vec3 b) { return (a + b) * 0.5; }

}  // namespace

double facet_error(const LimitSurface::Face& face, const FacePatch& patch, const int* facet,
                   const FacetError& measure) {
    FacetSamples samples;
    samples.corner_count = is_triangle(facet) ? 3 : 4;
    const int n = samples.corner_count;
    for (int i = 0; i < n; ++i) samples.corners[i] = &patch.points[size_t(facet[i])];
    auto compare = [&](const LimitPoint& limit, Vec3 position, Vec3 normal) {
        samples.position_error = std::max(samples.position_error, length(position - limit.position));
        samples.normal_error = std::max(samples.normal_error, length(normal - limit.normal));
    };
    auto coord = [&](int corner) { return &patch.coords[2 * size_t(facet[corner])]; };
    for (int i = 0; i < n; ++i) {
        int j = (i + 1) % n;
        double st[2] = {0.5 * (coord(i)[0] + coord(j)[0]), 0.5 * (coord(i)[1] + coord(j)[1])};
        const LimitPoint &a = *samples.corners[i], &b = *samples.corners[j];
        compare(face.evaluate(st), mean(a.position, b.position), mean(a.normal, b.normal));
    }
    double centre[2] = {0, 0};
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < 2; ++k) centre[k] += coord(i)[k] / n;
    LimitPoint limit = face.evaluate(centre);
    if (n == 4) {
        // Each diagonal's midpoint against the limit at its own parametric
        // midpoint: the centre for a parallelogram of the domain, not for
        // the trapezoids where a finer side meets a coarser inside.
        for (int i = 0; i < 2; ++i) {
            double middle[2] = {0.5 * (coord(i)[0] + coord(i + 2)[0]), 0.5 * (coord(i)[1] + coord(i + 2)[1])};
            bool at_centre = middle[0] == centre[0] && middle[1] == centre[1];
            const LimitPoint &a = *samples.corners[i], &b = *samples.corners[i + 2];
            compare(at_centre ? limit : face.evaluate(middle), mean(a.position, b.position),
                    mean(a.normal, b.normal));
        }
    } else {
        const LimitPoint &a = *samples.corners[0], &b = *samples.corners[1], &c = *samples.corners[2];
        compare(limit, (a.position + b.position + c.position) * (1.0 / 3),
                (a.normal + b.normal + c.normal) * (1.0 / 3));
    }
    return measure(samples);
}

FacePatch tessellation_pattern(const LimitSurface::Face& face, std::vector<int> rates, DomainCell cell) {
    FacePatch patch;
    patch.rates = std::move(rates);
    Bfr::Tessellation::Options options;
    options.SetFacetSize(4).PreserveQuads(true);
    Bfr::Tessellation pattern(face.parameterization(), int(patch.rates.size()), patch.rates.data(), options);
    patch.coords.resize(size_t(pattern.GetNumCoords()) * 2);
    pattern.GetCoords(patch.coords.data());
    for (size_t i = 0; i < patch.coords.size(); i += 2) {
        patch.coords[i] = cell.s + cell.size * patch.coords[i];
        patch.coords[i + 1] = cell.t + cell.size * patch.coords[i + 1];
    }
    patch.facets.resize(size_t(pattern.GetNumFacets()) * 4);
    pattern.GetFacets(patch.facets.data());
    return patch;
}

void measure_patch(const LimitSurface::Face& face, FacePatch& patch, const FacetError& measure) {
    patch.points.resize(patch.coords.size() / 2);
    for (size_t i = 0; i < patch.points.size(); ++i) patch.points[i] = face.evaluate(&patch.coords[2 * i]);
    patch.error = 0;
    for (size_t f = 0; f < patch.facets.size(); f += 4)
        patch.error = std::max(patch.error, facet_error(face, patch, &patch.facets[f], measure));
}

}  // namespace meshtex::subdiv
