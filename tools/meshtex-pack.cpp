// meshtex-pack: a finished asset from a mesh and its baked maps: one glTF
// metallic-roughness material binding them, MikkTSpace tangents for a
// normal map, written as GLB (images embedded), .gltf (embedded, or
// --external files) or OBJ with an .mtl and the images beside it.
#include <meshtex/cli.h>
#include <meshtex/io.h>
#include <meshtex/normalmap.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

using namespace meshtex;

int main(int argc, char** argv) {
    cli::enable_huge_pages(argv);
    cli::Program program("meshtex-pack",
                         "Bind baked maps to a mesh as one glTF PBR material and write a finished GLB, glTF or OBJ.");
    CLI::App& app = program.app();
    std::string input = "-", output;
    std::string base_color, normal, occlusion, metallic_roughness, emissive;
    std::vector<double> base_color_factor, emissive_factor;
    Material material;
    bool normal_y_down = false;
    MeshWriteOptions options;
    app.add_option("INPUT", input, "Input mesh, with UVs for textures (- for standard input)");
    app.add_option("-o,--output", output, "Output asset: .glb, .gltf or .obj")->required();
    program.add_mesh_format_flags(true, false);
    app.add_option("--base-color", base_color, "Base colour texture, sRGB PNG or JPEG (alpha in A)");
    app.add_option("--normal", normal,
                   "Tangent-space normal map, PNG or JPEG, OpenGL orientation (green up); writes MikkTSpace tangents");
    app.add_option("--occlusion", occlusion, "Ambient occlusion texture, linear, in the red channel");
    app.add_option("--metallic-roughness", metallic_roughness,
                   "Metallic-roughness texture, linear: roughness in green, metallic in blue");
    app.add_option("--emissive", emissive, "Emissive texture, sRGB PNG or JPEG");
    app.add_option("--base-color-factor", base_color_factor, "Linear RGBA multiplier of the base colour, R,G,B,A")
        ->delimiter(',')
        ->expected(4);
    app.add_option("--metallic", material.metallic_factor, "Metallic factor, 0 to 1")->capture_default_str();
    app.add_option("--roughness", material.roughness_factor, "Roughness factor, 0 to 1")->capture_default_str();
    app.add_option("--emissive-factor", emissive_factor, "Linear RGB emissive multiplier, R,G,B (default 0,0,0)")
        ->delimiter(',')
        ->expected(3);
    app.add_option("--emissive-strength", material.emissive_strength,
                   "Emissive strength beyond 1 (KHR_materials_emissive_strength)")
        ->capture_default_str();
    app.add_option("--normal-scale", material.normal_scale, "Scale of the normal map's X and Y")->capture_default_str();
    app.add_option("--occlusion-strength", material.occlusion_strength, "Strength of the occlusion, 0 to 1")
        ->capture_default_str();
    app.add_flag("--double-sided", material.double_sided, "Render both sides of every face");
    app.add_option("--material-name", material.name, "Name of the material");
    app.add_flag("--external", options.external,
                 "With a .gltf output: the buffer in a .bin and the images as files beside it (default: embedded)");
    uint32_t uv_set = 0, occlusion_uv_set = 0;
    cli::add_uv_set_flag(app, uv_set, cli::UvSetUse::Read)->description("UV set every map is bound to (glTF texCoord)");
    CLI::Option* occlusion_uv_flag =
        app.add_option("--occlusion-uv-set", occlusion_uv_set,
                       "UV set of the occlusion map alone, e.g. 1 for an AO map baked on a lightmap set (default: "
                       "--uv-set)")
            ->check(CLI::Range(0u, 31u));
    app.add_flag("--normal-y-down", normal_y_down,
                 "The normal map was baked with green down (DirectX, meshtex-normalmap --y-down): "
                 "flip its green channel to glTF's up");
    int png_level = kDefaultPngLevel;
    cli::add_png_level(app, png_level);
    program.bind_parameters({{"Material::base_color_factor", "--base-color-factor"},
                             {"Material::metallic_factor", "--metallic"},
                             {"Material::roughness_factor", "--roughness"},
                             {"Material::emissive_factor", "--emissive-factor"},
                             {"Material::emissive_strength", "--emissive-strength"},
                             {"Material::normal_scale", "--normal-scale"},
                             {"Material::occlusion_strength", "--occlusion-strength"}});

    return program.run(argc, argv, [&] {
        const MeshFormat format = program.output_format_for(output);
        if (format != MeshFormat::Glb && format != MeshFormat::Gltf && format != MeshFormat::Obj)
            throw Error(ExitStatus::Usage, output, "meshtex-pack writes .glb, .gltf or .obj (formats that hold materials)");
        if (options.external && format != MeshFormat::Gltf)
            throw Error(ExitStatus::Usage, "", "--external needs a .gltf output (GLB embeds, OBJ always writes files)");
        if (normal_y_down && normal.empty()) throw Error(ExitStatus::Usage, "", "--normal-y-down needs --normal");
        if (!base_color_factor.empty())
            std::copy(base_color_factor.begin(), base_color_factor.end(), material.base_color_factor.begin());
        if (!emissive_factor.empty())
            std::copy(emissive_factor.begin(), emissive_factor.end(), material.emissive_factor.begin());
        check_material(material);
        Mesh mesh;
        {
            cli::Stage stage(program, "read");
            mesh = program.read_mesh(input);
            auto texture = [&](const std::string& path, std::optional<TextureRef>& slot, uint32_t set) {
                if (path.empty()) return;
                if (set > 0 && set >= uv_set_count(mesh))
                    throw Error(ExitStatus::InvalidInput, input,
                                fmt::format("has {} UV sets: {} cannot be bound to UV set {}", uv_set_count(mesh), path,
                                            set));
                slot = TextureRef{texture_image_from_file(program.read_file(path), path), {}, set};
            };
            texture(base_color, material.base_color_texture, uv_set);
            texture(normal, material.normal_texture, uv_set);
            texture(occlusion, material.occlusion_texture, occlusion_uv_flag->count() ? occlusion_uv_set : uv_set);
            texture(metallic_roughness, material.metallic_roughness_texture, uv_set);
            texture(emissive, material.emissive_texture, uv_set);
        }
        if (normal_y_down) {
            cli::Stage stage(program, "flip normal map");
            material.normal_texture->image = flip_normal_green(material.normal_texture->image, png_level);
            program.note(normal, "green channel flipped to glTF's Y+ orientation");
        }
        if (!mesh.materials.empty())
            program.note(input, fmt::format("the mesh's {} materials are replaced", mesh.materials.size()));
        Diagnostics diag;
        bind_material(mesh, material, input, diag);
        program.print(diag, input);
        const bool tangents = material.normal_texture && mesh_format_capabilities(format).tangents;
        if (tangents) {
            cli::Stage stage(program, "tangents");
            triangulate(mesh);
            if (!mesh.normal.present()) {
                set_smooth_normals(mesh);
                program.note(input, "no normals: smooth vertex normals computed for the tangent frames");
            }
            // MikkTSpace frames follow the UV set the normal map is bound to.
            swap_uv_sets(mesh, uv_set);
            mesh.tangent = normalmap::mikktspace_tangents(mesh, input);
            swap_uv_sets(mesh, uv_set);
        }
        {
            cli::Stage stage(program, "write");
            program.write_mesh(output, mesh, options);
        }
        auto& report = program.report();
        size_t textures = 0;
        for (auto slot : kTextureSlots) textures += bool(material.*slot);
        report.set("/pack/textures", textures);
        report.set("/pack/tangents", tangents);
        report.set("/counts/vertices", mesh.vertex_count());
        report.set("/counts/faces", mesh.face_count());
        return 0;
    });
}
