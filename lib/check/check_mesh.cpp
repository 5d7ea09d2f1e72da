// Checking one mesh: reading it (read errors and import changes become
// findings), then the rule passes in the order of the rule table.
#include "gltf_document.h"
#include "mesh_rules.h"

#include <meshtex/io.h>

#include <algorithm>
#include <atomic>
#include <functional>
#include <numeric>

namespace meshtex::check {

static std::string with_where(const Error& error) {
    return error.where().empty() ? std::string(error.what()) : fmt::format("{} ({})", error.what(), error.where());
}

FileReport unreadable_file(const std::string& name, const Error& error, Subject subject, const Settings& settings) {
    FileReport report;
    report.file = name;
    report.unreadable_status = int(error.status()) ? int(error.status()) : int(ExitStatus::InvalidInput);
    FindingSink sink(report, settings);
    // The data model holds finite numbers only, so every reader refuses a
    // non-finite value with a message saying so; that refusal is this rule
    // (tests/check pin it for each format).
    const bool non_finite = subject == Subject::Mesh && std::string_view(error.what()).starts_with("non-finite");
    const char* code = subject == Subject::Image ? "IMAGE_UNREADABLE" : non_finite ? "MESH_NON_FINITE" : "MESH_UNREADABLE";
    sink.add_message(sink.rule(code), with_where(error), "", error.parameters());
    return report;
}

namespace {

// A rule pass, and whether it runs on one thread throughout (so it starts
// first, and passes that parallelise inside fill the threads after it).
struct RulePass {
    std::function<void(FindingSink&)> run;
    bool serial = true;
};

// The UV rules over set N (N > 0), swapped into a copy; a mesh without set N
// is UV_MISSING.
void check_uv_set(const MeshContext& m, FindingSink& sink) {
    Mesh swapped = m.mesh;
    if (m.settings.uv_set < uv_set_count(swapped)) swap_uv_sets(swapped, m.settings.uv_set);
    else swapped.uv = Channel{2, {}, {}};
    check_uvs(MeshContext(swapped, m.settings), sink);
}

// The rule passes, in the order their findings are listed (the order in
// which they would run one after the other). Each is a few tens of
// milliseconds on a million triangles (the MikkTSpace comparison seconds),
// small enough to balance over the cores when they run at once; the
// longest parallelise inside as well.
std::vector<RulePass> rule_passes(const MeshContext& m, const Settings& settings) {
    std::vector<RulePass> passes;
    auto add = [&](void (*pass)(const MeshContext&, FindingSink&), bool serial = true) {
        passes.push_back({[&m, pass](FindingSink& sink) { pass(m, sink); }, serial});
    };
    add(check_topology, false);
    if (settings.uv_set == 0) {
        add(check_uv_layout);
        add([](const MeshContext& m, FindingSink& sink) {
            if (m.mesh.uv.present()) check_uv_overlap(m, sink);
        });
        add(check_uv_density, false);
    } else {
        add(check_uv_set);
    }
    add(check_vectors);
    add(check_tangent_space);
    add(check_normal_map_convention);
    return passes;
}

}  // namespace

FileReport check_mesh(const Mesh& mesh, const Diagnostics& import, const std::string& name, const Settings& settings) {
    FileReport report;
    report.file = name;
    report.kind = "mesh";
    report.info = {{"vertices", double(mesh.vertex_count())}, {"faces", double(mesh.face_count())},
                   {"corners", double(mesh.corner_count())}};
    FindingSink sink(report, settings);
    const int changed = sink.rule("MESH_IMPORT_CHANGED"), unmodelled = sink.rule("MESH_IMPORT_UNMODELLED");
    for (size_t i = 0; i < import.warnings.size(); ++i) {
        const bool data_only = std::find(import.unmodelled.begin(), import.unmodelled.end(), i) != import.unmodelled.end();
        sink.add_message(data_only ? unmodelled : changed, import.warnings[i], "",
                         import.parameters);
    }
    if (mesh.face_count() == 0) {
        sink.add(sink.rule("MESH_EMPTY"), Pointer{});
        sink.finish();
        return report;
    }
    // A normal map that is not a PNG decodes through OpenImageIO: load it
    // here, on the calling thread, not first on a worker of the passes below.
    for (const Material& material : mesh.materials)
        if (material.normal_texture && !material.normal_texture->image.bytes.empty() &&
            !std::string_view(material.normal_texture->image.bytes).starts_with("\x89PNG")) {
            try {
                load_image_support();
            } catch (const Error&) {
                // The rule then skips the map, as it does any image it cannot decode.
            }
            break;
        }
    const MeshContext context(mesh, settings);
    // The passes at once, each into a report of its own, merged in the order
    // they would run one after the other: the merged report is that of a
    // single thread whatever the thread count.
    const std::vector<RulePass> passes = rule_passes(context, settings);
    std::vector<FileReport> parts(passes.size());
    // Started serial passes first, each thread taking the next pass when it
    // is done with one, so the longest serial one (the overlap raster, or
    // the MikkTSpace comparison) does not start last, alone. Which thread
    // runs which pass changes no part.
    std::vector<size_t> order(passes.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_partition(order.begin(), order.end(), [&](size_t i) { return passes[i].serial; });
    std::atomic<size_t> next{0};
    parallel_for(std::min(passes.size(), size_t(thread_count())), 1, [&](size_t, size_t) {
        for (size_t k; (k = next++) < order.size();) {
            FindingSink part(parts[order[k]], settings);
            passes[order[k]].run(part);
        }
    });
    for (FileReport& part : parts) sink.merge(std::move(part));
    sink.finish();
    return report;
}

// The glTF rules, on the document itself, added to the mesh's report.
static void check_gltf_document(std::string_view bytes, bool glb, const LoadResource& load_resource,
                                const Settings& settings, FileReport& report) {
    report.gltf = true;
    FindingSink sink(report, settings);
    check_gltf_file(bytes, glb, load_resource, sink);
    sink.finish();
}

FileReport check_mesh_file(std::string_view bytes, const std::string& name, const Settings& settings,
                           const std::function<std::string(const std::string&)>& load_resource) {
    Mesh mesh;
    Diagnostics import;
    std::optional<MeshFormat> format;
    FileReport report;
    try {
        MeshReadOptions options;
        options.name = name;
        options.load_resource = load_resource;
        format = detect_mesh_format(bytes, name, std::nullopt);
        mesh = read_mesh(bytes, *format, options, import);
    } catch (const Error& error) {
        report = unreadable_file(name, error, Subject::Mesh, settings);
        report.kind = "mesh";
    }
    if (!report.unreadable_status) report = check_mesh(mesh, import, name, settings);
    if (format == MeshFormat::Gltf || format == MeshFormat::Glb)
        check_gltf_document(bytes, format == MeshFormat::Glb, load_resource, settings, report);
    return report;
}

}  // namespace meshtex::check
