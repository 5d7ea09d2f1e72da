// Wavefront OBJ reader and writer (polygonal subset: v, vt, vn, f), with
// OpenSubdiv's crease and corner tags and materials (mtllib, usemtl; the
// .mtl files in mtl.cpp, loaded through MeshReadOptions::load_resource and
// written beside the .obj). The reader makes one pass over the
// bytes; vt and vn lists become face-varying channels with one index per
// corner, so UV seams and hard normals survive exactly.
//
// References: Wavefront "Object Files (.obj)", Advanced Visualizer manual,
// appendix B1 (statements, relative indices, line continuation); OpenSubdiv
// regression/common/shape_utils and far_utils.h (tag lines
// `t name nInts/nFloats/nStrings ints floats strings`, 0-based vertices).
#include "formats.h"
#include "mtl.h"
#include "text_scanner.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

namespace meshtex::io {

namespace {

constexpr uint32_t kMissing = UINT32_MAX;   // a corner without a vt or vn

enum class Element { Position, Uv, Normal };

const char* element_name(Element e) {
    switch (e) {
        case Element::Position: return "vertex";
        case Element::Uv: return "texture coordinate";
        case Element::Normal: return "normal";
    }
    return "";
}

// Statement counts, for reserving the arrays once.
struct ObjCounts {
    size_t positions = 0, uvs = 0, normals = 0, faces = 0, corners = 0;
};

size_t count_words(std::string_view s) {
    size_t words = 0;
    bool in_word = false;
    for (char c : s) {
        bool blank = c == ' ' || c == '\t' || c == '\r';
        words += !blank && !in_word;
        in_word = !blank;
    }
    return words;
}

// Counts the statements in the complete lines of `text`; returns the bytes
// those lines cover.
size_t count_statements(std::string_view text, ObjCounts& counts) {
    size_t covered = 0;
    for (size_t eol; (eol = text.find('\n', covered)) != std::string_view::npos; covered = eol + 1) {
        std::string_view line = text.substr(covered, eol - covered);
        if (line.size() < 2) continue;
        bool blank1 = line[1] == ' ' || line[1] == '\t';
        if (line[0] == 'v') {
            counts.positions += blank1;
            counts.uvs += line[1] == 't';
            counts.normals += line[1] == 'n';
        } else if (line[0] == 'f' && blank1) {
            ++counts.faces;
            counts.corners += count_words(line.substr(1));
        }
    }
    return covered;
}

// Estimates the counts from 32 windows of 4 KiB spread over the file (OBJ
// files usually list all v, then all vt, then all f). The estimate is padded
// by half, since reserved but untouched memory costs only address space while
// a reallocation copies and touches everything, and capped by what the bytes
// could hold at the shortest statement sizes.
ObjCounts estimate_counts(std::string_view bytes) {
    constexpr size_t kWindows = 32, kWindow = 4096;
    ObjCounts sample;
    size_t sampled = 0;
    if (bytes.size() <= kWindows * kWindow) {
        sampled = count_statements(bytes, sample);
    } else {
        for (size_t w = 0; w < kWindows; ++w) {
            std::string_view window = bytes.substr(w * (bytes.size() / kWindows), kWindow);
            size_t start = w == 0 ? 0 : window.find('\n');   // skip a partial first line
            if (start == std::string_view::npos) continue;
            sampled += count_statements(window.substr(start + (w != 0)), sample);
        }
    }
    double scale = sampled ? 1.5 * double(bytes.size()) / double(sampled) : 0;
    auto scaled = [&](size_t n, size_t shortest_statement) {
        return std::min(size_t(double(n) * scale) + 16, bytes.size() / shortest_statement + 1);
    };
    return {scaled(sample.positions, 8), scaled(sample.uvs, 5), scaled(sample.normals, 9), scaled(sample.faces, 8),
            scaled(sample.corners, 2)};
}

bool is_plain_word(std::string_view s) {
    auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
    auto digit = [](char c) { return c >= '0' && c <= '9'; };
    if (s.empty() || !alpha(s[0])) return false;
    return std::all_of(s.begin(), s.end(), [&](char c) { return alpha(c) || digit(c) || c == '_'; });
}

// Counts occurrences per name for "skipped N 'name' ..." warnings, in name
// order so the diagnostics are deterministic.
using NameCounts = std::map<std::string, size_t, std::less<>>;

void count_name(NameCounts& counts, std::string_view name) {
    auto it = counts.find(name);
    if (it == counts.end()) it = counts.emplace(std::string(name), 0).first;
    ++it->second;
}

class ObjReader {
public:
    ObjReader(std::string_view bytes, const MeshReadOptions& options, Diagnostics& diag)
        : in_(without_bom(bytes), {'#', true}), bytes_(bytes), options_(options), diag_(diag) {}

    Mesh read() {
        reserve(estimate_counts(bytes_));
        ProgressCounter progress(options_.progress, in_.remaining());
        size_t statements = 0, counted = 0;
        while (!in_.at_end()) {
            std::string_view keyword = in_.token();
            if (!keyword.empty()) statement(keyword);
            in_.next_line();
            if (++statements % 8192 == 0) {
                progress.add(in_.offset() - counted);
                counted = in_.offset();
            }
        }
        progress.finish();
        check_forward_references();
        finish_materials();
        finish_uvs();
        finish_normals();
        report_skipped();
        return std::move(mesh_);
    }

private:
    // A positive index beyond the list as read so far: legal only if the
    // list grows that far later, so the largest is checked at the end.
    struct ForwardReference {
        uint64_t index = 0;   // 1-based, as in the file
        size_t line = 0;
    };

    [[noreturn]] void fail_here(const std::string& what) const { fail(options_, what, in_.where()); }

    void reserve(const ObjCounts& counts) {
        corner_estimate_ = counts.corners;
        mesh_.positions.reserve(counts.positions);
        mesh_.uv.values.reserve(2 * counts.uvs);
        mesh_.normal.values.reserve(3 * counts.normals);
        mesh_.face_offsets.reserve(counts.faces + 1);
        mesh_.face_vertices.reserve(counts.corners);
    }

    void statement(std::string_view keyword) {
        if (keyword == "v") return read_position();
        if (keyword == "vt") return read_uv();
        if (keyword == "vn") return read_normal();
        if (keyword == "f") return read_face();
        if (keyword == "t") return read_tag();
        if (keyword == "mtllib") return read_mtllib();
        if (keyword == "usemtl") return use_material();
        if (!is_plain_word(keyword)) fail_here("not an OBJ file");
        count_name(skipped_statements_, keyword);   // o, g, s, l, p, curves...
    }

    double number(std::string_view token, const char* what) {
        double value;
        if (token.empty()) fail_here(fmt::format("{} has too few values", what));
        if (!parse_number(token, value)) fail_here(fmt::format("malformed number {}", quote_token(token)));
        if (!std::isfinite(value)) fail_here(fmt::format("non-finite {} value {}", what, quote_token(token)));
        return value;
    }

    // v x y z [w]: w is a rational-curve weight, meaningless for polygons;
    // values beyond it are the common vertex-colour extension.
    void read_position() {
        Vec3 p;
        p.x = number(in_.token(), "vertex");
        p.y = number(in_.token(), "vertex");
        p.z = number(in_.token(), "vertex");
        mesh_.positions.push_back(p);
        if (std::string_view w = in_.token(); !w.empty()) number(w, "vertex");
        coloured_vertices_ += !in_.at_line_end();
    }

    // vt u [v [w]]: v defaults to 0 (appendix B1), w is for 3D textures.
    void read_uv() {
        double u = number(in_.token(), "texture coordinate");
        std::string_view v = in_.token();
        mesh_.uv.values.push_back(u);
        mesh_.uv.values.push_back(v.empty() ? 0.0 : number(v, "texture coordinate"));
        if (std::string_view w = v.empty() ? v : in_.token(); !w.empty()) number(w, "texture coordinate");
        if (!in_.at_line_end()) fail_here("texture coordinate has more than 3 values");
    }

    void read_normal() {
        for (int i = 0; i < 3; ++i) mesh_.normal.values.push_back(number(in_.token(), "normal"));
        if (!in_.at_line_end()) fail_here("normal has more than 3 values");
    }

    size_t element_count(Element e) const {
        switch (e) {
            case Element::Position: return mesh_.positions.size();
            case Element::Uv: return mesh_.uv.values.size() / 2;
            case Element::Normal: return mesh_.normal.values.size() / 3;
        }
        return 0;
    }

    // An OBJ index to a 0-based one: 1-based, or negative counting back from
    // the last element read so far (appendix B1, relative vertex references).
    uint32_t resolve(std::string_view text, Element e) {
        int64_t value;
        if (!parse_number(text, value))
            fail_here(fmt::format("malformed {} index {}", element_name(e), quote_token(text)));
        const int64_t count = int64_t(element_count(e));
        if (value == 0) fail_here(fmt::format("{} index 0 (OBJ indices start at 1)", element_name(e)));
        if (value < 0) {
            if (value < -count)
                fail_here(fmt::format("relative {} index {} reaches before the first of {}", element_name(e), value,
                                      count));
            return uint32_t(count + value);
        }
        if (value >= int64_t(kMissing)) fail_here(fmt::format("{} index {} out of range", element_name(e), value));
        ForwardReference& forward = forward_[int(e)];
        if (value > count && uint64_t(value) > forward.index) forward = {uint64_t(value), in_.line()};
        return uint32_t(value - 1);
    }

    // Appends a corner's vt or vn index. The per-corner array starts at the
    // first corner that has one, filled with kMissing for the corners before.
    void append_optional(std::vector<uint32_t>& per_corner, std::string_view text, Element e) {
        if (!text.empty()) {
            if (per_corner.empty()) {
                per_corner.reserve(std::max(corner_estimate_, mesh_.face_vertices.size()));
                per_corner.assign(mesh_.face_vertices.size() - 1, kMissing);
            }
            per_corner.push_back(resolve(text, e));
        } else if (!per_corner.empty()) {
            per_corner.push_back(kMissing);
        }
    }

    // v, v/vt, v//vn or v/vt/vn. Split by hand: a corner is a few
    // characters, and this runs for every corner of the file.
    void read_corner(std::string_view token) {
        std::string_view field[3];
        size_t fields = 0, start = 0;
        for (size_t i = 0; i <= token.size(); ++i) {
            if (i != token.size() && token[i] != '/') continue;
            if (fields == 3) fail_here(fmt::format("malformed face corner {}", quote_token(token)));
            field[fields++] = token.substr(start, i - start);
            start = i + 1;
        }
        mesh_.face_vertices.push_back(resolve(field[0], Element::Position));
        append_optional(uv_index_, field[1], Element::Uv);
        append_optional(normal_index_, field[2], Element::Normal);
    }

    void read_face() {
        const size_t first = mesh_.face_vertices.size();
        for (std::string_view token = in_.token(); !token.empty(); token = in_.token()) read_corner(token);
        if (mesh_.face_vertices.size() - first < 3) {
            ++short_faces_;
            mesh_.face_vertices.resize(first);
            if (!uv_index_.empty()) uv_index_.resize(first);
            if (!normal_index_.empty()) normal_index_.resize(first);
            return;
        }
        if (mesh_.face_vertices.size() >= kMissing) fail_here("too many face corners");
        mesh_.face_offsets.push_back(uint32_t(mesh_.face_vertices.size()));
        if (!used_materials_.empty()) {
            face_use_.resize(mesh_.face_count() - 1, kMissing);   // faces before the first usemtl
            face_use_.push_back(current_use_);
        }
    }

    // The rest of the line, tokens joined by single spaces: names and paths
    // may hold spaces, and exporters write one library per mtllib.
    std::string rest_of_line() {
        std::string out;
        for (std::string_view t = in_.token(); !t.empty(); t = in_.token()) {
            if (!out.empty()) out += ' ';
            out += t;
        }
        return out;
    }

    void read_mtllib() {
        std::string name = rest_of_line();
        if (name.empty()) fail_here("'mtllib' without a file name");
        std::replace(name.begin(), name.end(), '\\', '/');
        if (!options_.load_resource) {
            diag_.warn_unmodelled(fmt::format("material library '{}' cannot be loaded here: materials keep their names only", name));
            return;
        }
        std::string text;
        try {
            text = options_.load_resource(name);
        } catch (const Error& e) {
            diag_.warn(fmt::format("material library '{}' cannot be read ({}): materials keep their names only", name,
                                   e.what()));
            return;
        }
        const size_t slash = options_.name.find_last_of('/');
        const std::string file = (slash == std::string::npos || name.front() == '/' ? "" : options_.name.substr(0, slash + 1)) + name;
        for (auto& [material_name, material] : read_mtl(text, name, file, options_.load_resource, diag_))
            library_.insert_or_assign(material_name, std::move(material));
    }

    void use_material() {
        std::string name = rest_of_line();
        auto it = std::find(used_materials_.begin(), used_materials_.end(), name);
        current_use_ = uint32_t(it - used_materials_.begin());
        if (it == used_materials_.end()) used_materials_.push_back(std::move(name));
    }

    // The materials faces use, in order of first use, from the libraries
    // (an unknown name becomes a default material of that name); faces
    // before the first usemtl get glTF's default material.
    void finish_materials() {
        if (used_materials_.empty()) return;
        for (const std::string& name : used_materials_) {
            auto it = library_.find(name);
            if (it != library_.end()) {
                mesh_.materials.push_back(it->second);
            } else {
                if (!library_.empty() || options_.load_resource) unknown_materials_.push_back(name);
                mesh_.materials.emplace_back().name = name;
            }
        }
        face_use_.resize(mesh_.face_count(), kMissing);
        if (std::count(face_use_.begin(), face_use_.end(), kMissing)) {
            for (uint32_t& use : face_use_)
                if (use == kMissing) use = uint32_t(mesh_.materials.size());
            mesh_.materials.emplace_back();
        }
        mesh_.face_material = std::move(face_use_);
        if (!unknown_materials_.empty())
            diag_.warn(fmt::format("{} material{} used but not defined in any .mtl (first: '{}'): default material used",
                                   unknown_materials_.size(), unknown_materials_.size() == 1 ? "" : "s",
                                   unknown_materials_[0]));
    }

    // t name nInts/nFloats/nStrings ...: only crease and corner are kept.
    void read_tag() {
        std::string_view name = in_.token();
        if (name.empty()) fail_here("tag without a name");
        if (name == "crease" || name == "corner")
            read_sharpness_tag(name == "crease");
        else
            count_name(skipped_tags_, name);
    }

    uint32_t tag_vertex(std::string_view token) {
        int64_t value;
        if (!parse_number(token, value) || value < 0 || value >= int64_t(kMissing))
            fail_here(fmt::format("malformed tag vertex index {}", quote_token(token)));
        if (uint64_t(value) >= tag_vertex_max_.index) tag_vertex_max_ = {uint64_t(value) + 1, in_.line()};
        return uint32_t(value);
    }

    // Reads "nInts/nFloats/nStrings" and that many arguments into tag_ints_ / tag_floats_.
    void read_tag_arguments(const char* tag) {
        std::string_view counts = in_.token();
        size_t n[3];
        for (size_t i = 0, begin = 0; i < 3; ++i) {
            size_t slash = i < 2 ? counts.find('/', begin) : counts.size();
            if (slash == std::string_view::npos || !parse_number(counts.substr(begin, slash - begin), n[i]))
                fail_here(fmt::format("malformed '{}' tag argument counts {}", tag, quote_token(counts)));
            begin = slash + 1;
        }
        auto argument = [&]() {
            std::string_view token = in_.token();
            if (token.empty()) fail_here(fmt::format("'{}' tag has fewer arguments than its counts say", tag));
            return token;
        };
        tag_ints_.clear();
        tag_floats_.clear();
        for (size_t i = 0; i < n[0]; ++i) tag_ints_.push_back(tag_vertex(argument()));
        for (size_t i = 0; i < n[1]; ++i) tag_floats_.push_back(number(argument(), "sharpness"));
        for (size_t i = 0; i < n[2]; ++i) argument();
        if (!in_.at_line_end()) fail_here(fmt::format("'{}' tag has more arguments than its counts say", tag));
    }

    // OpenSubdiv reads crease vertices in pairs, one edge each, with one
    // sharpness for all edges or one per edge; corners likewise per vertex.
    // Negative sharpness is clamped to 0 (smooth) as OpenSubdiv does.
    void read_sharpness_tag(bool crease) {
        const char* tag = crease ? "crease" : "corner";
        read_tag_arguments(tag);
        const size_t items = crease ? tag_ints_.size() / 2 : tag_ints_.size();
        if (items == 0 || (crease && tag_ints_.size() % 2 != 0))
            fail_here(fmt::format("'{}' tag needs {} and has {} integers", tag, crease ? "vertex pairs" : "vertices",
                                  tag_ints_.size()));
        if (tag_floats_.size() != 1 && tag_floats_.size() != items)
            fail_here(fmt::format("'{}' tag has {} sharpness values for {} {}", tag, tag_floats_.size(), items,
                                  crease ? "edges" : "vertices"));
        for (size_t i = 0; i < items; ++i) {
            double sharpness = std::max(0.0, tag_floats_[tag_floats_.size() == 1 ? 0 : i]);
            if (crease)
                mesh_.creases.push_back({tag_ints_[2 * i], tag_ints_[2 * i + 1], sharpness});
            else
                mesh_.corners.push_back({tag_ints_[i], sharpness});
        }
    }

    void check_forward_references() const {
        for (Element e : {Element::Position, Element::Uv, Element::Normal}) {
            const ForwardReference& forward = forward_[int(e)];
            if (forward.index > element_count(e))
                fail(options_,
                     fmt::format("{} index {} out of range ({} in the file)", element_name(e), forward.index,
                                 element_count(e)),
                     fmt::format("line {}", forward.line));
        }
        if (tag_vertex_max_.index > mesh_.positions.size())
            fail(options_,
                 fmt::format("tag vertex {} out of range ({} vertices)", tag_vertex_max_.index - 1,
                             mesh_.positions.size()),
                 fmt::format("line {}", tag_vertex_max_.line));
    }

    // Corners without vt get one added (0,0) value: UVs are kept for the
    // faces that have them, and the channel stays one index per corner.
    void finish_uvs() {
        Channel& uv = mesh_.uv;
        if (uv_index_.empty()) {
            if (uv.value_count())
                diag_.warn(fmt::format("{} texture coordinates not used by any face: dropped", uv.value_count()));
            uv.values.clear();
            return;
        }
        if (size_t missing = size_t(std::count(uv_index_.begin(), uv_index_.end(), kMissing))) {
            const uint32_t zero = uint32_t(uv.value_count());
            uv.values.insert(uv.values.end(), {0.0, 0.0});
            std::replace(uv_index_.begin(), uv_index_.end(), kMissing, zero);
            diag_.warn(fmt::format("{} face corners without texture coordinates given UV (0,0)", missing));
        }
        uv.indices = std::move(uv_index_);
    }

    // A normal cannot be made up the way a UV can, so normals are kept only
    // when every corner has one.
    void finish_normals() {
        Channel& normal = mesh_.normal;
        size_t missing = size_t(std::count(normal_index_.begin(), normal_index_.end(), kMissing));
        if (!normal_index_.empty() && missing == 0) {
            normal.indices = std::move(normal_index_);
            return;
        }
        if (!normal_index_.empty())
            diag_.warn(
                fmt::format("{} of {} face corners have no normal: normals dropped", missing, normal_index_.size()));
        else if (normal.value_count())
            diag_.warn(fmt::format("{} normals not used by any face: dropped", normal.value_count()));
        normal.values.clear();
    }

    void report_skipped() {
        for (const auto& [keyword, count] : skipped_statements_)
            diag_.warn_unmodelled(fmt::format("skipped {} '{}' statement{}", count, keyword, count == 1 ? "" : "s"));
        for (const auto& [tag, count] : skipped_tags_)
            diag_.warn_unmodelled(fmt::format("skipped {} 't {}' tag{}", count, tag, count == 1 ? "" : "s"));
        if (coloured_vertices_) diag_.warn_unmodelled(fmt::format("vertex colours dropped ({} vertices)", coloured_vertices_));
        if (short_faces_) diag_.warn(fmt::format("skipped {} faces with fewer than 3 vertices", short_faces_));
    }

    TextScanner in_;
    std::string_view bytes_;
    const MeshReadOptions& options_;
    Diagnostics& diag_;
    Mesh mesh_;
    size_t corner_estimate_ = 0;
    std::vector<uint32_t> uv_index_, normal_index_;   // per corner, kMissing where absent
    ForwardReference forward_[3];                     // by Element
    ForwardReference tag_vertex_max_;                 // largest tag vertex + 1
    std::vector<uint32_t> tag_ints_;                  // reused by every tag line
    std::vector<double> tag_floats_;
    NameCounts skipped_statements_, skipped_tags_;
    size_t coloured_vertices_ = 0, short_faces_ = 0;
    std::map<std::string, Material> library_;         // from every mtllib
    std::vector<std::string> used_materials_;         // by first usemtl
    std::vector<std::string> unknown_materials_;
    std::vector<uint32_t> face_use_;                  // per face: index into used_materials_
    uint32_t current_use_ = kMissing;
};

std::string one_line(std::string text) {
    std::replace_if(
        text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
    return text;
}

// Formats items [0, count) in chunks on every thread, chunk by chunk with
// write(TextWriter&, first, last), and appends them in order, so the bytes
// do not depend on the thread count. Text formatting is most of the time of
// writing a large mesh.
template <class Write>
void write_in_parallel(TextWriter& out, size_t count, size_t bytes_per_item, ProgressCounter& progress,
                       const Write& write) {
    constexpr size_t kChunk = size_t(1) << 15;
    std::vector<std::string> parts((count + kChunk - 1) / kChunk);
    parallel_for(parts.size(), 1, [&](size_t begin, size_t end) {
        for (size_t c = begin; c < end; ++c) {
            size_t first = c * kChunk, last = std::min(count, first + kChunk);
            TextWriter part((last - first) * bytes_per_item + 64);
            write(part, first, last);
            parts[c] = part.finish();
            progress.add(last - first);
        }
    });
    for (const std::string& part : parts) out << std::string_view(part);
}

void write_values(TextWriter& out, const char* keyword, const Channel& channel, ProgressCounter& progress) {
    if (!channel.present()) return;
    write_in_parallel(out, channel.value_count(), size_t(channel.dimension) * 21 + 4, progress,
                      [&](TextWriter& part, size_t first, size_t last) {
                          for (size_t i = first; i < last; ++i) {
                              part << keyword;
                              const double* value = channel.value(i);
                              for (int k = 0; k < channel.dimension; ++k) part << ' ' << value[k];
                              part << '\n';
                          }
                      });
}

// Faces, with a usemtl line wherever the material changes when
// `material_names` are given.
void write_faces(TextWriter& out, const Mesh& mesh, const std::vector<std::string>* material_names,
                 ProgressCounter& progress) {
    const bool uv = mesh.uv.present(), normal = mesh.normal.present();
    write_in_parallel(out, mesh.face_count(), 4 + 4 * 30, progress, [&](TextWriter& part, size_t first, size_t last) {
        for (size_t f = first; f < last; ++f) {
            if (material_names && (f == 0 || mesh.face_material[f] != mesh.face_material[f - 1]))
                part << "usemtl " << std::string_view((*material_names)[mesh.face_material[f]]) << '\n';
            part << 'f';
            for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c) {
                part << ' ' << mesh.face_vertices[c] + 1;
                if (uv) part << '/' << mesh.uv.indices[c] + 1;
                if (normal) part << (uv ? "/" : "//") << mesh.normal.indices[c] + 1;
            }
            part << '\n';
        }
    });
}

void write_positions(TextWriter& out, const std::vector<Vec3>& positions, ProgressCounter& progress) {
    write_in_parallel(out, positions.size(), 64, progress, [&](TextWriter& part, size_t first, size_t last) {
        for (size_t v = first; v < last; ++v)
            part << "v " << positions[v].x << ' ' << positions[v].y << ' ' << positions[v].z << '\n';
    });
}

}   // namespace

// The first statement is one of OBJ's keywords followed by arguments.
bool sniff_obj(std::string_view bytes) {
    std::string_view line = first_statement(bytes.substr(0, 1 << 16));
    static const char* keywords[] = {"v", "vt", "vn", "vp", "f", "o", "g", "s", "l", "p",
                                     "mtllib", "usemtl", "t"};
    size_t end = 0;
    while (end < line.size() && !std::isspace(static_cast<unsigned char>(line[end]))) ++end;
    if (end == line.size()) return false;
    std::string_view word = line.substr(0, end);
    return std::any_of(std::begin(keywords), std::end(keywords), [&](const char* k) { return word == k; });
}

Mesh read_obj(std::string_view bytes, const MeshReadOptions& options, Diagnostics& diag) {
    return ObjReader(bytes, options, diag).read();
}

// Material names as usemtl and newmtl take them: one line, not empty, unique.
static std::vector<std::string> material_names(const std::vector<Material>& materials) {
    std::vector<std::string> names;
    for (size_t i = 0; i < materials.size(); ++i) {
        std::string name = one_line(materials[i].name);
        name.erase(0, name.find_first_not_of(" \t"));
        name.erase(name.find_last_not_of(" \t") + 1);
        if (name.empty() || std::find(names.begin(), names.end(), name) != names.end())
            name = fmt::format("material_{}", i);
        names.push_back(std::move(name));
    }
    return names;
}

static std::string write_obj_text(const Mesh& mesh, const MeshWriteOptions& options, const std::string& mtl_name,
                                  const std::vector<std::string>* names) {
    // Reserved for typical sizes: shortest doubles of up to ~20 characters, indices of ~8.
    TextWriter out(64 + mesh.vertex_count() * 64 + mesh.uv.values.size() * 21 + mesh.normal.values.size() * 21 +
                   mesh.face_count() * 4 + mesh.corner_count() * 30 +
                   (mesh.creases.size() + mesh.corners.size()) * 48);
    if (!options.generator.empty()) out << "# generated by " << one_line(options.generator) << '\n';
    if (!mtl_name.empty()) out << "mtllib " << std::string_view(mtl_name) << '\n';
    const size_t uvs = mesh.uv.present() ? mesh.uv.value_count() : 0;
    const size_t normals = mesh.normal.present() ? mesh.normal.value_count() : 0;
    ProgressCounter progress(options.progress, mesh.vertex_count() + uvs + normals + mesh.face_count());
    write_positions(out, mesh.positions, progress);
    write_values(out, "vt", mesh.uv, progress);
    write_values(out, "vn", mesh.normal, progress);
    write_faces(out, mesh, names, progress);
    for (const EdgeCrease& crease : mesh.creases)
        out << "t crease 2/1/0 " << crease.v0 << ' ' << crease.v1 << ' ' << crease.sharpness << '\n';
    for (const VertexCorner& corner : mesh.corners)
        out << "t corner 1/1/0 " << corner.vertex << ' ' << corner.sharpness << '\n';
    return out.finish();
}

MeshFiles write_obj_files(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag) {
    MeshFiles files;
    if (mesh.face_material.empty()) {
        files.bytes = write_obj_text(mesh, options, "", nullptr);
        return files;
    }
    const std::vector<std::string> names = material_names(mesh.materials);
    if (options.file_name.empty()) {
        // usemtl keeps the names and the grouping; only an .mtl could hold more.
        const bool only_names = std::all_of(mesh.materials.begin(), mesh.materials.end(), [](const Material& m) {
            Material named;
            named.name = m.name;
            return m == named;
        });
        if (!only_names)
            diag.warn_unmodelled(fmt::format("OBJ materials go to an .mtl beside the file, and there is none here: "
                                             "the properties of {} materials dropped (usemtl names kept)",
                                             mesh.materials.size()));
        files.bytes = write_obj_text(mesh, options, "", &names);
        return files;
    }
    const std::string stem = file_stem(options.file_name), mtl_name = stem + ".mtl";
    files.bytes = write_obj_text(mesh, options, mtl_name, &names);
    ImageFileNames images(stem);
    std::vector<SideFile> image_files;
    files.side_files.push_back({mtl_name, write_mtl(mesh.materials, names, images, image_files, diag)});
    for (SideFile& image : image_files) files.side_files.push_back(std::move(image));
    return files;
}

std::string write_obj(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag) {
    MeshWriteOptions one_file = options;
    one_file.file_name.clear();
    return write_obj_files(mesh, one_file, diag).bytes;
}

}   // namespace meshtex::io
