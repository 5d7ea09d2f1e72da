// The mesh format registry: one entry per format, with its names, what it
// can hold (FormatCapabilities, in the order of the struct) and its sniffer,
// reader and writer. Adding a format is an enumerator in io.h, an entry
// here, and its reader and writer files.
#include "formats.h"

#include <cassert>
#include <utility>

namespace meshtex::io {

namespace {

const FormatEntry kRegistry[] = {
    //                                        poly   uv     normal tangent crease uvseam nseam  isol   float64 uvsets
    {{MeshFormat::Obj, "obj", {"obj"}, "OBJ", {true, true, true, false, true, true, true, true, true, false}},
     SniffPass::Text, sniff_obj, read_obj, write_obj, write_obj_files},
    {{MeshFormat::Ply, "ply", {"ply"}, "PLY", {true, true, true, false, false, false, false, true, true, true}},
     SniffPass::Magic, sniff_ply, read_ply, write_ply},
    {{MeshFormat::Off, "off", {"off"}, "OFF", {true, false, false, false, false, false, false, true, true, false}},
     SniffPass::Text, sniff_off, read_off, write_off},
    {{MeshFormat::Stl, "stl", {"stl", "stla", "stlb"}, "STL",
      {false, false, false, false, false, false, false, false, false, false}},
     SniffPass::Size, sniff_stl, read_stl, write_stl},
    {{MeshFormat::Om, "om", {"om"}, "OM", {true, true, true, false, true, true, true, true, true, true}},
     SniffPass::Magic, sniff_om, read_om, write_om},
    {{MeshFormat::Drc, "drc", {"drc", "draco"}, "DRC (Draco)",
      {false, true, true, true, false, true, true, false, false, true}},
     SniffPass::Magic, sniff_drc, read_drc, write_drc},
    {{MeshFormat::Gltf, "gltf", {"gltf"}, "glTF", {false, true, true, true, false, false, false, false, false, true}},
     SniffPass::Text, sniff_gltf, read_gltf, write_gltf, write_gltf_files},
    {{MeshFormat::Glb, "glb", {"glb"}, "GLB", {false, true, true, true, false, false, false, false, false, true}},
     SniffPass::Magic, sniff_glb, read_gltf, write_glb, write_glb_files},
};

}  // namespace

std::span<const FormatEntry> format_registry() { return kRegistry; }

const FormatEntry& format_entry(MeshFormat format) {
    const size_t i = size_t(format);
    assert(i < std::size(kRegistry) && kRegistry[i].info.format == format);
    return kRegistry[i];
}

}  // namespace meshtex::io

namespace meshtex {

std::span<const MeshFormatInfo> mesh_formats() {
    static const std::vector<MeshFormatInfo> infos = [] {
        std::vector<MeshFormatInfo> out;
        for (const io::FormatEntry& entry : io::format_registry()) out.push_back(entry.info);
        return out;
    }();
    return infos;
}

const MeshFormatInfo& mesh_format_info(MeshFormat format) { return io::format_entry(format).info; }

std::vector<std::string_view> capability_names(const FormatCapabilities& holds) {
    static constexpr std::pair<const char*, bool FormatCapabilities::*> kNames[] = {
        {"polygons", &FormatCapabilities::polygons},
        {"uv", &FormatCapabilities::uv},
        {"normals", &FormatCapabilities::normals},
        {"tangents", &FormatCapabilities::tangents},
        {"creases", &FormatCapabilities::creases},
        {"uv-seams", &FormatCapabilities::uv_seams},
        {"normal-seams", &FormatCapabilities::normal_seams},
        {"isolated-vertices", &FormatCapabilities::isolated_vertices},
        {"float64", &FormatCapabilities::float64},
        {"uv-sets", &FormatCapabilities::uv_sets},
    };
    std::vector<std::string_view> names;
    for (const auto& [name, member] : kNames)
        if (holds.*member) names.push_back(name);
    return names;
}

}  // namespace meshtex
