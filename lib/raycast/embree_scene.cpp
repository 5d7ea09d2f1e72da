// Ray casting through Embree 3: a robust BVH over the mesh re-centred on its
// bounding box, single-ray and stream queries, and the double-precision
// refinement of every hit on the mesh's own positions.
#include <meshtex/raycast.h>

#include <embree3/rtcore.h>

#include <fmt/format.h>

#include <cmath>
#include <vector>

namespace meshtex::raycast {

namespace {

// Embree reports errors through a callback; the first one is kept and thrown
// after the call that raised it returns.
struct DeviceError {
    RTCError code = RTC_ERROR_NONE;
    std::string message;
};

void record_error(void* user, RTCError code, const char* message) {
    auto* error = static_cast<DeviceError*>(user);
    if (error->code == RTC_ERROR_NONE) {
        error->code = code;
        error->message = message ? message : "";
    }
}

}  // namespace

std::optional<PlaneHit> intersect_plane(const Ray& ray, Vec3 p0, Vec3 p1, Vec3 p2) {
    // Moller-Trumbore without the inside test.
    const Vec3 e1 = p1 - p0, e2 = p2 - p0;
    const Vec3 p = cross(ray.direction, e2);
    const double det = dot(e1, p);
    if (!(std::abs(det) > 0) || !std::isfinite(det)) return std::nullopt;
    const double inverse = 1 / det;
    const Vec3 s = ray.origin - p0;
    const Vec3 q = cross(s, e1);
    const PlaneHit hit{dot(e2, q) * inverse, dot(s, p) * inverse, dot(ray.direction, q) * inverse};
    if (!std::isfinite(hit.t) || !std::isfinite(hit.b1) || !std::isfinite(hit.b2)) return std::nullopt;
    return hit;
}

struct Scene::Impl {
    DeviceError error;
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    Vec3 centre;
    std::vector<Vec3> positions;
    std::vector<uint32_t> triangles;   // 3 per face
    double spacing = 0;

    ~Impl() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }

    void check(const std::string& name, const char* what) const {
        if (error.code != RTC_ERROR_NONE)
            throw Error(ExitStatus::Internal, name, fmt::format("Embree failed to {}: {} (error {})", what,
                                                               error.message, int(error.code)));
    }

    void to_embree(const Ray& ray, RTCRay& out) const {
        const Vec3 o = ray.origin - centre;
        out.org_x = float(o.x), out.org_y = float(o.y), out.org_z = float(o.z);
        out.dir_x = float(ray.direction.x), out.dir_y = float(ray.direction.y), out.dir_z = float(ray.direction.z);
        out.tnear = float(std::max(0.0, ray.t_min));
        out.tfar = std::isfinite(ray.t_max) ? float(ray.t_max) : std::numeric_limits<float>::infinity();
        out.time = 0;
        out.mask = UINT32_MAX;
        out.id = 0;
        out.flags = 0;
    }

    // Embree's float hit, refined on the double triangle.
    Hit refine(const Ray& ray, const RTCRayHit& found) const {
        Hit hit;
        if (found.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
        hit.triangle = found.hit.primID;
        const uint32_t* v = &triangles[3 * size_t(hit.triangle)];
        if (const auto exact = intersect_plane(ray, positions[v[0]], positions[v[1]], positions[v[2]])) {
            hit.t = exact->t, hit.b1 = exact->b1, hit.b2 = exact->b2;
            hit.refinement = std::abs(exact->t - double(found.ray.tfar));
        } else {
            hit.t = found.ray.tfar, hit.b1 = found.hit.u, hit.b2 = found.hit.v;
        }
        return hit;
    }
};

Scene::Scene(const Mesh& mesh, const std::string& name) : impl_(std::make_unique<Impl>()) {
    if (mesh.face_count() == 0) throw Error(ExitStatus::InvalidInput, name, "mesh has no faces to cast rays at");
    if (!mesh.is_triangle_mesh())
        throw Error(ExitStatus::InvalidInput, name, "ray casting needs a triangle mesh (triangulate it first)");
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        const Vec3 p = mesh.positions[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw Error(ExitStatus::InvalidInput, name, fmt::format("vertex {} has a position that is not finite", i));
    }
    Impl& s = *impl_;
    s.positions = mesh.positions;
    s.triangles = mesh.face_vertices;
    const Box3 box = bounding_box(mesh.positions);
    s.centre = (box.min + box.max) * 0.5;
    double largest = 0;
    for (const Vec3& p : mesh.positions)
        largest = std::max({largest, std::abs(p.x - s.centre.x), std::abs(p.y - s.centre.y), std::abs(p.z - s.centre.z)});
    const float top = float(largest);
    s.spacing = 0.5 * (double(std::nextafter(top, std::numeric_limits<float>::infinity())) - double(top));

    const std::string config = fmt::format("threads={},verbose=0", thread_count());
    s.device = rtcNewDevice(config.c_str());
    if (!s.device)
        throw Error(ExitStatus::Internal, name, fmt::format("Embree failed to start (error {})", int(rtcGetDeviceError(nullptr))));
    rtcSetDeviceErrorFunction(s.device, record_error, &s.error);
    s.scene = rtcNewScene(s.device);
    rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(s.scene, RTC_BUILD_QUALITY_HIGH);

    RTCGeometry geometry = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                  3 * sizeof(float), mesh.positions.size()));
    auto* indices = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                    3 * sizeof(uint32_t), mesh.face_count()));
    s.check(name, "allocate the scene");
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        const Vec3 p = mesh.positions[i] - s.centre;
        vertices[3 * i] = float(p.x), vertices[3 * i + 1] = float(p.y), vertices[3 * i + 2] = float(p.z);
    }
    std::copy(mesh.face_vertices.begin(), mesh.face_vertices.end(), indices);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(s.scene, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(s.scene);
    s.check(name, "build the ray-casting hierarchy");
}

Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

size_t Scene::triangle_count() const { return impl_->triangles.size() / 3; }
double Scene::float_spacing() const { return impl_->spacing; }

Hit Scene::intersect(const Ray& ray) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit found;
    impl_->to_embree(ray, found.ray);
    found.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    found.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl_->scene, &context, &found);
    return impl_->refine(ray, found);
}

void Scene::intersect(std::span<const Ray> rays, std::span<Hit> hits) const {
    assert(rays.size() == hits.size());
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    std::vector<RTCRayHit> found(rays.size());
    for (size_t i = 0; i < rays.size(); ++i) {
        impl_->to_embree(rays[i], found[i].ray);
        found[i].hit.geomID = RTC_INVALID_GEOMETRY_ID;
        found[i].hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    }
    if (!found.empty()) rtcIntersect1M(impl_->scene, &context, found.data(), unsigned(found.size()), sizeof(RTCRayHit));
    for (size_t i = 0; i < rays.size(); ++i) hits[i] = impl_->refine(rays[i], found[i]);
}

bool Scene::occluded(const Ray& ray) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r;
    impl_->to_embree(ray, r);
    rtcOccluded1(impl_->scene, &context, &r);
    return r.tfar == -std::numeric_limits<float>::infinity();
}

void Scene::occluded(std::span<const Ray> rays, std::span<uint8_t> blocked) const {
    assert(rays.size() == blocked.size());
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    std::vector<RTCRay> r(rays.size());
    for (size_t i = 0; i < rays.size(); ++i) impl_->to_embree(rays[i], r[i]);
    if (!r.empty()) rtcOccluded1M(impl_->scene, &context, r.data(), unsigned(r.size()), sizeof(RTCRay));
    for (size_t i = 0; i < rays.size(); ++i) blocked[i] = r[i].tfar == -std::numeric_limits<float>::infinity();
}

}  // namespace meshtex::raycast
