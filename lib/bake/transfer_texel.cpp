// One texel of a transfer bake: samples on LOW, rays to HIGH, values from
// the hits, and secondary rays for ambient occlusion and thickness.
#include "transfer_texel.h"

#include "hemisphere_samples.h"

#include <meshtex/texture.h>

#include <cmath>

namespace meshtex::bake {

TransferLayout::TransferLayout(std::span<const TransferRequest> requested) : maps(requested.begin(), requested.end()) {
    for (const TransferRequest& r : maps) {
        offsets.push_back(values);
        values += channels(r);
        secondary |= is_secondary(r.map);
    }
}

int TransferLayout::channels(const TransferRequest& r) {
    switch (r.map) {
    case TransferMap::Normal:
    case TransferMap::ObjectNormal:
    case TransferMap::Position: return 3;
    case TransferMap::Texture: return r.texture ? r.texture->channels : 0;
    default: return 1;
    }
}

TexelShader::TexelShader(const TransferTarget& target, const TransferSource& source, const TransferLayout& layout,
                         const TransferReach& reach, int width)
    : target_(target), source_(source), layout_(layout), reach_(reach), width_(width),
      sums_(size_t(layout.values)) {}

TexelShader::Sample TexelShader::sample_at(Vec2 q, const SurfaceMap::Continuation& c, bool inside) const {
    Sample s;
    s.triangle = c.triangle;
    target_.map.weights(q, c.triangle, s.b);
    if (inside && std::min({s.b[0], s.b[1], s.b[2]}) < 0) {
        // A sample of a chart's border texel past the chart's edge: onto the
        // triangle (weights clamped), since the plane extended past a UV seam
        // leaves the surface (a cube's edge), and rays from there miss.
        double sum = 0;
        for (double& b : s.b) b = std::max(b, 0.0), sum += b;
        for (double& b : s.b) b /= sum;
    }
    const Mesh& m = target_.mesh;
    for (size_t i = 0; i < 3; ++i) {
        const size_t corner = 3 * size_t(c.triangle) + i;
        const double* n = m.normal.value(m.normal.indices[corner]);
        s.point = s.point + m.positions[m.face_vertices[corner]] * s.b[i];
        s.normal = s.normal + Vec3{n[0], n[1], n[2]} * s.b[i];
    }
    s.normal = normalized(s.normal, {0, 0, 1});
    return s;
}

// The sample's rays are rays_[first_ray] and, along the normal, the one
// after it (the opposite direction): the nearer hit wins, the outward one
// on a tie. Distances are from LOW's point either way.
raycast::Hit TexelShader::nearest_hit(const Sample&, size_t first_ray) const {
    const raycast::Hit& out = hits_[first_ray];
    if (!target_.cage.empty()) return out;
    const raycast::Hit& in = hits_[first_ray + 1];
    return in.hit() && in.t < out.t ? in : out;
}

double TexelShader::ambient_occlusion(Vec3 point, Vec3 normal, Vec3 facet, uint64_t texel, uint32_t sample_id) {
    const uint32_t k = uint32_t(reach_.ao_rays);
    const HemisphereSequence sequence(texel, sample_id, k);
    const Basis basis = basis_around(normal);
    const Vec3 origin = point + facet * source_.offset();
    secondary_.resize(k);
    blocked_.resize(k);
    for (uint32_t i = 0; i < k; ++i) secondary_[i] = {origin, sequence.direction(basis, i), 0, reach_.ao_distance};
    source_.scene().occluded(secondary_, blocked_);
    uint32_t open = 0;
    for (uint8_t b : blocked_) open += b == 0;
    return double(open) / k;
}

double TexelShader::thickness(Vec3 point, Vec3 normal, Vec3 facet, uint64_t texel, uint32_t sample_id) {
    const uint32_t k = uint32_t(reach_.ao_rays);
    // Another sequence than the occlusion's, so the two maps' noise differs.
    const HemisphereSequence sequence(~texel, sample_id, k);
    const Basis basis = basis_around(normal * -1.0);
    const Vec3 origin = point - facet * source_.offset();
    secondary_.resize(k);
    secondary_hits_.resize(k);
    for (uint32_t i = 0; i < k; ++i) secondary_[i] = {origin, sequence.direction(basis, i), 0, reach_.ao_distance};
    source_.scene().intersect(secondary_, secondary_hits_);
    double sum = 0;
    for (const raycast::Hit& h : secondary_hits_) sum += h.hit() ? h.t : reach_.ao_distance;
    return sum / k;
}

void TexelShader::add_values(const Sample& s, const raycast::Hit& hit, uint64_t texel, uint32_t sample_id,
                             bool gutter, Outcome& outcome, double* sums) {
    const Vec3 point = source_.point(hit.triangle, hit.b1, hit.b2);
    const Vec3 normal = source_.normal(hit);
    // The facet normal on the shading normal's side: secondary rays leave
    // from just above (or, for thickness, below) the triangle itself.
    Vec3 facet = source_.facet_normal(hit.triangle);
    if (dot(facet, normal) < 0) facet = facet * -1.0;
    for (size_t m = 0; m < layout_.maps.size(); ++m) {
        double* v = sums + layout_.offsets[m];
        const TransferRequest& r = layout_.maps[m];
        if (gutter && TransferLayout::is_secondary(r.map)) continue;
        switch (r.map) {
        case TransferMap::Normal: {
            const normalmap::TangentFrame frame =
                normalmap::tangent_frame(target_.mesh, s.triangle, s.b, reach_.bitangent);
            const Vec3 t = normalmap::to_tangent_space(frame, normal, reach_.y);
            v[0] += t.x, v[1] += t.y, v[2] += t.z;
            break;
        }
        case TransferMap::ObjectNormal: v[0] += normal.x, v[1] += normal.y, v[2] += normal.z; break;
        case TransferMap::Height: v[0] += dot(point - s.point, s.normal); break;
        case TransferMap::Position: v[0] += point.x, v[1] += point.y, v[2] += point.z; break;
        case TransferMap::Curvature: v[0] += source_.curvature(hit); break;
        case TransferMap::Ao:
            v[0] += ambient_occlusion(point, normal, facet, texel, sample_id);
            outcome.secondary_rays += size_t(reach_.ao_rays);
            break;
        case TransferMap::Thickness:
            v[0] += thickness(point, normal, facet, texel, sample_id);
            outcome.secondary_rays += size_t(reach_.ao_rays);
            break;
        case TransferMap::Texture: {
            const Vec2 uv = source_.uv(hit);
            for (int c = 0; c < r.texture->channels; ++c) v[c] += texture::sample(*r.texture, uv, c, {});
            break;
        }
        }
    }
}

TexelShader::Outcome TexelShader::shade(int x, int y, uint32_t id, int n, bool gutter, double* out) {
    Outcome outcome;
    const SurfaceMap& map = target_.map;
    const SurfaceMap::Continuation centre = map.continuation({x + 0.5, y + 0.5}, id);
    const size_t rays_per_sample = target_.cage.empty() ? 2 : 1;
    samples_.clear();
    rays_.clear();
    for (int b = 0; b < n; ++b)
        for (int a = 0; a < n; ++a) {
            const Vec2 q{x + (a + 0.5) / n, y + (b + 0.5) / n};
            const Sample s = sample_at(q, gutter ? centre : map.continuation(q, id), !gutter);
            samples_.push_back(s);
            if (target_.cage.empty()) {
                rays_.push_back({s.point, s.normal, 0, reach_.max_distance});
                rays_.push_back({s.point, s.normal * -1.0, 0, reach_.max_distance});
                continue;
            }
            Vec3 cage;
            for (size_t i = 0; i < 3; ++i)
                cage = cage + target_.cage[target_.mesh.face_vertices[3 * size_t(s.triangle) + i]] * s.b[i];
            const Vec3 towards = s.point - cage;
            const double reach = length(towards);
            // A cage point on LOW itself: cast inward along the normal.
            const Vec3 direction = reach > 0 ? towards * (1 / reach) : s.normal * -1.0;
            rays_.push_back({cage, direction, 0, reach + reach_.max_distance});
        }
    hits_.resize(rays_.size());
    source_.scene().intersect(rays_, hits_);

    std::fill(sums_.begin(), sums_.end(), 0.0);
    const uint64_t texel = uint64_t(y) * uint64_t(width_) + uint64_t(x);
    for (size_t i = 0; i < samples_.size(); ++i) {
        const raycast::Hit hit = nearest_hit(samples_[i], i * rays_per_sample);
        if (!hit.hit()) continue;
        ++outcome.hits;
        outcome.refinement = std::max(outcome.refinement, hit.refinement);
        add_values(samples_[i], hit, texel, (uint32_t(n) << 16) | uint32_t(i), gutter, outcome, sums_.data());
    }
    outcome.samples = int(samples_.size());
    if (outcome.hits == 0) return outcome;
    for (size_t m = 0; m < layout_.maps.size(); ++m) {
        const TransferMap kind = layout_.maps[m].map;
        const int first = layout_.offsets[m], count = TransferLayout::channels(layout_.maps[m]);
        if (kind == TransferMap::Normal || kind == TransferMap::ObjectNormal) {
            const Vec3 mean = normalized({sums_[first], sums_[first + 1], sums_[first + 2]}, {0, 0, 1});
            out[first] = mean.x, out[first + 1] = mean.y, out[first + 2] = mean.z;
        } else {
            for (int c = 0; c < count; ++c) out[first + c] = sums_[first + c] / outcome.hits;
        }
    }
    return outcome;
}

}  // namespace meshtex::bake
