// Wavefront OBJ reader (polygonal subset: v, vt, vn, f), with OpenSubdiv's
// crease and corner tags and materials (mtllib, usemtl; the .mtl files in
// mtl.cpp, loaded through MeshReadOptions::load_resource). vt and vn lists
// become face-varying channels with one index per corner, so UV seams and
// hard normals survive exactly.
//
// Parsing is most of the time of reading a large OBJ, so the file is cut
// into pieces at line ends (text_chunks.h) that every thread parses at once
// (obj_chunk.cpp), in two passes: the first counts each piece's statements,
// so that a running sum of the counts says where each piece's elements go
// (and resolves its relative indices); the second parses each piece
// straight into its place. What only the whole file decides is then joined
// piece by piece in file order, and the first piece in error throws, so
// the mesh, the warnings and the errors are those of one pass over the
// file, whatever the thread count. Parsing into place rather than into
// per-piece arrays then copied touches every array once: in fresh memory,
// page faults cost as much as the copy would save.
#include "formats.h"
#include "mtl.h"
#include "obj_chunk.h"
#include "text_chunks.h"
#include "text_scanner.h"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <exception>
#include <functional>
#include <map>

namespace meshtex::io {

namespace {

// Keeps the larger index, the earlier piece's on a tie: the first line of
// the file that holds it.
void keep_largest(LargestIndex& file, const LargestIndex& piece) {
    if (piece.index > file.index) file = piece;
}

void add_names(NameCounts& file, const NameCounts& piece) {
    for (const auto& [name, count] : piece) file[name] += count;
}

class ObjReader {
public:
    ObjReader(std::string_view bytes, const MeshReadOptions& options, Diagnostics& diag)
        : text_(without_bom(bytes)),
          pieces_(split_at_line_ends(text_)),
          counts_(pieces_.size()),
          before_(pieces_.size()),
          chunks_(pieces_.size()),
          errors_(pieces_.size()),
          inherited_use_(pieces_.size(), kMissing),
          material_numbers_(pieces_.size()),
          options_(options),
          diag_(diag) {}

    Mesh read() {
        count_pieces();
        allocate();
        parse_pieces();
        for (size_t k = 0; k < pieces_.size(); ++k) join(k);
        check_forward_references();
        number_face_materials();
        finish_materials();
        finish_uvs();
        finish_normals();
        report_skipped();
        return std::move(mesh_);
    }

private:
    // The first pass, on all threads, and the running sum of its counts.
    void count_pieces() {
        parallel_for(pieces_.size(), 1, [&](size_t begin, size_t end) {
            for (size_t k = begin; k < end; ++k) counts_[k] = count_obj_chunk(pieces_[k], options_);
        });
        for (size_t k = 0; k < pieces_.size(); ++k) {
            before_[k] = total_;
            total_.add(counts_[k]);
        }
    }

    // The arrays for every piece's counts, each zeroed on its own thread:
    // zeroing fresh memory is mostly page faults, which with small pages
    // (no cli::enable_huge_pages) take about half as long as the parsing.
    void allocate() {
        const size_t* elements = total_.elements;
        const std::function<void()> arrays[] = {
            [&] { mesh_.positions.resize(elements[int(Element::Position)]); },
            [&] { mesh_.uv.values.resize(2 * elements[int(Element::Uv)]); },
            [&] { mesh_.normal.values.resize(3 * elements[int(Element::Normal)]); },
            [&] { mesh_.face_offsets.resize(total_.faces + 1); },
            [&] { mesh_.face_vertices.resize(total_.corners); },
            [&] { uv_index_.resize(total_.named[int(Element::Uv)] ? total_.corners : 0); },
            [&] { normal_index_.resize(total_.named[int(Element::Normal)] ? total_.corners : 0); },
            [&] { face_use_.resize(total_.usemtl ? total_.faces : 0); },
        };
        parallel_for(std::size(arrays), 1, [&](size_t begin, size_t end) {
            for (size_t i = begin; i < end; ++i) arrays[i]();
        });
    }

    // The second pass, on all threads; an error only marks its piece, since
    // which error is the file's is known in file order.
    void parse_pieces() {
        const ObjArrays arrays{mesh_.positions,
                               mesh_.uv.values,
                               mesh_.normal.values,
                               mesh_.face_offsets,
                               {&mesh_.face_vertices, total_.named[int(Element::Uv)] ? &uv_index_ : nullptr,
                                total_.named[int(Element::Normal)] ? &normal_index_ : nullptr},
                               total_.usemtl ? &face_use_ : nullptr};
        ProgressCounter progress(options_.progress, text_.size());
        parallel_for(pieces_.size(), 1, [&](size_t begin, size_t end) {
            for (size_t k = begin; k < end; ++k) {
                try {
                    [[maybe_unused]] const ObjCounts read =
                        parse_obj_chunk(pieces_[k], before_[k], arrays, options_, chunks_[k]);
                    assert(read == counts_[k]);
                } catch (const Error&) {
                    errors_[k] = std::current_exception();
                }
                progress.add(pieces_[k].size());
            }
        });
    }

    // Joins piece k after the pieces before it: reads the material
    // libraries it names, throws its error (the file's first, the pieces
    // before being sound) and adds what else it holds.
    void join(size_t k) {
        const ObjChunk& chunk = chunks_[k];
        for (const std::string& name : chunk.libraries) read_mtllib(name);
        if (errors_[k]) std::rethrow_exception(errors_[k]);
        number_materials(k);
        for (Element e : kElements) {
            keep_largest(largest_[int(e)], chunk.largest[int(e)]);
            per_corner_[int(e)] |= chunk.starts_indices[int(e)];
        }
        keep_largest(largest_tag_vertex_, chunk.largest_tag_vertex);
        mesh_.creases.insert(mesh_.creases.end(), chunk.creases.begin(), chunk.creases.end());
        mesh_.corners.insert(mesh_.corners.end(), chunk.corners.begin(), chunk.corners.end());
        add_names(skipped_statements_, chunk.skipped_statements);
        add_names(skipped_tags_, chunk.skipped_tags);
        coloured_vertices_ += chunk.coloured_vertices;
        short_faces_ += chunk.short_faces;
    }

    void read_mtllib(const std::string& name) {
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

    // Piece k's usemtl names as the file's materials, numbered in order of
    // first use in the file.
    void number_materials(size_t k) {
        const ObjChunk& chunk = chunks_[k];
        inherited_use_[k] = current_use_;
        for (const std::string& name : chunk.materials) {
            auto it = std::find(used_materials_.begin(), used_materials_.end(), name);
            material_numbers_[k].push_back(uint32_t(it - used_materials_.begin()));
            if (it == used_materials_.end()) used_materials_.push_back(name);
        }
        if (chunk.current_use != kMissing) current_use_ = material_numbers_[k][chunk.current_use];
    }

    // A positive index beyond the list as read so far is legal if the list
    // grows that far later, so the largest is checked at the end.
    void check_forward_references() const {
        for (Element e : kElements) {
            const LargestIndex& largest = largest_[int(e)];
            const size_t count = total_.elements[int(e)];
            if (largest.index > count)
                fail(options_,
                     fmt::format("{} index {} out of range ({} in the file)", element_name(e), largest.index, count),
                     fmt::format("line {}", largest.line));
        }
        const size_t vertices = total_.elements[int(Element::Position)];
        if (largest_tag_vertex_.index > vertices)
            fail(options_,
                 fmt::format("tag vertex {} out of range ({} vertices)", largest_tag_vertex_.index - 1, vertices),
                 fmt::format("line {}", largest_tag_vertex_.line));
    }

    // The faces' materials, written as each piece numbers them, as the
    // file numbers them, on all threads.
    void number_face_materials() {
        if (face_use_.empty()) return;
        parallel_for(pieces_.size(), 1, [&](size_t begin, size_t end) {
            for (size_t k = begin; k < end; ++k) {
                const auto first = face_use_.begin() + ptrdiff_t(before_[k].faces);
                std::transform(first, first + ptrdiff_t(counts_[k].faces), first, [&](uint32_t use) {
                    return use == kMissing ? inherited_use_[k] : material_numbers_[k][use];
                });
            }
        });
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

    // Corners without vt get one added (0,0) value: UVs are kept for the
    // faces that have them, and the channel stays one index per corner.
    void finish_uvs() {
        Channel& uv = mesh_.uv;
        if (!per_corner_[int(Element::Uv)]) uv_index_ = {};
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
        if (!per_corner_[int(Element::Normal)]) normal_index_ = {};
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

    std::string_view text_;
    std::vector<std::string_view> pieces_;
    std::vector<ObjCounts> counts_;              // by piece: what it adds
    std::vector<ObjCounts> before_;              // by piece: what the pieces before it add
    ObjCounts total_;
    std::vector<ObjChunk> chunks_;               // by piece
    std::vector<std::exception_ptr> errors_;     // by piece: the error parsing it threw
    std::vector<uint32_t> inherited_use_;        // by piece: the material in use where it starts
    std::vector<std::vector<uint32_t>> material_numbers_;   // by piece: the file's number of each of its materials
    const MeshReadOptions& options_;
    Diagnostics& diag_;

    // The file, in the pieces joined so far.
    LargestIndex largest_[3];                    // by Element
    LargestIndex largest_tag_vertex_;
    bool per_corner_[3] = {};                    // by Element (vt, vn): a per-corner array has started
    NameCounts skipped_statements_, skipped_tags_;
    size_t coloured_vertices_ = 0, short_faces_ = 0;
    std::map<std::string, Material> library_;   // from every mtllib
    std::vector<std::string> used_materials_;   // by first usemtl
    uint32_t current_use_ = kMissing;           // index into used_materials_

    Mesh mesh_;
    std::vector<uint32_t> uv_index_, normal_index_;   // per corner, kMissing where absent
    std::vector<uint32_t> face_use_;                  // per face: index into used_materials_
    std::vector<std::string> unknown_materials_;
};

}  // namespace

Mesh read_obj(std::string_view bytes, const MeshReadOptions& options, Diagnostics& diag) {
    return ObjReader(bytes, options, diag).read();
}

}  // namespace meshtex::io
