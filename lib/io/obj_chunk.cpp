// The statements of one piece of an OBJ file (obj_chunk.h): v, vt, vn, f,
// OpenSubdiv's t tags, mtllib and usemtl; other statements are counted and
// skipped.
//
// References: Wavefront "Object Files (.obj)", Advanced Visualizer manual,
// appendix B1 (statements, relative indices, line continuation); OpenSubdiv
// regression/common/shape_utils and far_utils.h (tag lines
// `t name nInts/nFloats/nStrings ints floats strings`, 0-based vertices).
#include "obj_chunk.h"

#include "formats.h"
#include "text_scanner.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace meshtex::io {

const char* element_name(Element e) {
    switch (e) {
        case Element::Position: return "vertex";
        case Element::Uv: return "texture coordinate";
        case Element::Normal: return "normal";
    }
    return "";
}

void ObjCounts::add(const ObjCounts& more) {
    for (Element e : kElements) {
        elements[int(e)] += more.elements[int(e)];
        named[int(e)] |= more.named[int(e)];
    }
    faces += more.faces;
    corners += more.corners;
    line_ends += more.line_ends;
    usemtl |= more.usemtl;
}

namespace {

bool is_plain_word(std::string_view s) {
    auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
    auto digit = [](char c) { return c >= '0' && c <= '9'; };
    if (s.empty() || !alpha(s[0])) return false;
    return std::all_of(s.begin(), s.end(), [&](char c) { return alpha(c) || digit(c) || c == '_'; });
}

void count_name(NameCounts& counts, std::string_view name) {
    auto it = counts.find(name);
    if (it == counts.end()) it = counts.emplace(std::string(name), 0).first;
    ++it->second;
}

// Reads a piece's statements into `arrays`, or with no arrays only counts
// them: the tokens are read alike, numbers and indices are not converted.
class ChunkParser {
public:
    ChunkParser(std::string_view text, const ObjCounts& before, const ObjArrays* arrays,
                const MeshReadOptions& options, ObjChunk& chunk)
        : in_(text, {'#', true}, before.line_ends + 1), before_(before), arrays_(arrays), options_(options),
          chunk_(chunk) {}

    void parse() {
        while (!in_.at_end()) {
            std::string_view keyword = in_.token();
            if (!keyword.empty()) statement(keyword);
            in_.next_line();
        }
        counts_.line_ends = in_.line() - 1 - before_.line_ends;
    }

    // What the statements read so far add.
    const ObjCounts& counts() const { return counts_; }

private:
    [[noreturn]] void fail_here(const std::string& what) const { fail(options_, what, in_.where()); }

    bool counting() const { return arrays_ == nullptr; }

    // The file's elements of kind `e` before the current statement.
    size_t count_so_far(Element e) const { return before_.elements[int(e)] + counts_.elements[int(e)]; }

    void statement(std::string_view keyword) {
        if (keyword == "v") return read_element(Element::Position);
        if (keyword == "vt") return read_element(Element::Uv);
        if (keyword == "vn") return read_element(Element::Normal);
        if (keyword == "f") return read_face();
        if (keyword == "t") return read_tag();
        if (keyword == "mtllib") return read_mtllib();
        if (keyword == "usemtl") return use_material();
        if (!is_plain_word(keyword)) fail_here("not an OBJ file");
        count_name(chunk_.skipped_statements, keyword);   // o, g, s, l, p, curves...
    }

    // A v, vt or vn statement adds one element or throws, so counting need
    // not read the tokens of one that ends at its line end, which would be
    // most of the time of counting.
    void read_element(Element e) {
        if (counting() && in_.skip_line_unless_continued()) {
            ++counts_.elements[int(e)];
            return;
        }
        switch (e) {
            case Element::Position: return read_position();
            case Element::Uv: return read_uv();
            case Element::Normal: return read_normal();
        }
    }

    double number(std::string_view token, const char* what) {
        if (counting()) return 0;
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
        if (!counting()) arrays_->positions[count_so_far(Element::Position)] = p;
        ++counts_.elements[int(Element::Position)];
        if (std::string_view w = in_.token(); !w.empty()) number(w, "vertex");
        chunk_.coloured_vertices += !in_.at_line_end();
    }

    // vt u [v [w]]: v defaults to 0 (appendix B1), w is for 3D textures.
    void read_uv() {
        const double u = number(in_.token(), "texture coordinate");
        std::string_view v = in_.token();
        const double value = v.empty() ? 0.0 : number(v, "texture coordinate");
        if (!counting()) {
            double* out = arrays_->uvs.data() + 2 * count_so_far(Element::Uv);
            out[0] = u;
            out[1] = value;
        }
        ++counts_.elements[int(Element::Uv)];
        if (std::string_view w = v.empty() ? v : in_.token(); !w.empty()) number(w, "texture coordinate");
        if (!in_.at_line_end()) fail_here("texture coordinate has more than 3 values");
    }

    void read_normal() {
        double n[3];
        for (double& value : n) value = number(in_.token(), "normal");
        if (!counting()) std::copy(n, n + 3, arrays_->normals.data() + 3 * count_so_far(Element::Normal));
        ++counts_.elements[int(Element::Normal)];
        if (!in_.at_line_end()) fail_here("normal has more than 3 values");
    }

    // An OBJ index to a 0-based one: 1-based, or negative counting back from
    // the last element read so far (appendix B1, relative vertex references).
    uint32_t resolve(std::string_view text, Element e) {
        if (counting()) return 0;
        int64_t value;
        if (!parse_number(text, value))
            fail_here(fmt::format("malformed {} index {}", element_name(e), quote_token(text)));
        const int64_t count = int64_t(count_so_far(e));
        if (value == 0) fail_here(fmt::format("{} index 0 (OBJ indices start at 1)", element_name(e)));
        if (value < 0) {
            if (value < -count)
                fail_here(fmt::format("relative {} index {} reaches before the first of {}", element_name(e), value,
                                      count));
            return uint32_t(count + value);
        }
        if (value >= int64_t(kMissing)) fail_here(fmt::format("{} index {} out of range", element_name(e), value));
        // Legal if the list grows that far later: the largest is checked at
        // the end of the file.
        LargestIndex& largest = chunk_.largest[int(e)];
        if (uint64_t(value) > largest.index) largest = {uint64_t(value), in_.line()};
        return uint32_t(value - 1);
    }

    // v, v/vt, v//vn or v/vt/vn, into face_. Split by hand: a corner is a
    // few characters, and this runs for every corner of the file.
    void read_corner(std::string_view token) {
        ++face_size_;
        if (counting()) return note_named_fields(token);
        std::string_view field[3];
        size_t fields = 0, start = 0;
        for (size_t i = 0; i <= token.size(); ++i) {
            if (i != token.size() && token[i] != '/') continue;
            if (fields == 3) fail_here(fmt::format("malformed face corner {}", quote_token(token)));
            field[fields++] = token.substr(start, i - start);
            start = i + 1;
        }
        for (Element e : kElements) {
            const bool named = e == Element::Position || !field[int(e)].empty();
            face_named_[int(e)] |= named;
            face_[int(e)].push_back(named ? resolve(field[int(e)], e) : kMissing);
        }
    }

    // Counting needs only whether a corner names a vt and a vn: whether a
    // character other than '/' follows its first and its second '/'.
    void note_named_fields(std::string_view token) {
        size_t slash = token.find('/');
        for (Element e : {Element::Uv, Element::Normal}) {
            if (slash == std::string_view::npos) return;
            face_named_[int(e)] |= slash + 1 < token.size() && token[slash + 1] != '/';
            slash = token.find('/', slash + 1);
        }
    }

    void read_face() {
        face_size_ = 0;
        for (Element e : kElements) {
            face_[int(e)].clear();
            face_named_[int(e)] = false;
        }
        for (std::string_view token = in_.token(); !token.empty(); token = in_.token()) read_corner(token);
        const size_t first = before_.corners + counts_.corners;   // the file's corners before the face
        if (face_size_ < 3) return drop_face(first);
        if (first + face_size_ >= kMissing) fail_here("too many face corners");
        if (!counting()) write_face(first);
        ++counts_.faces;
        counts_.corners += face_size_;
        for (Element e : {Element::Uv, Element::Normal}) {
            counts_.named[int(e)] |= face_named_[int(e)];
            chunk_.starts_indices[int(e)] |= face_named_[int(e)];
        }
    }

    // A face of fewer than 3 corners is dropped (its indices were checked
    // all the same). Reading the file in one pass, a vt or vn it names
    // still starts the per-corner array if kept corners come before it.
    void drop_face(size_t first) {
        ++chunk_.short_faces;
        for (Element e : {Element::Uv, Element::Normal}) {
            counts_.named[int(e)] |= face_named_[int(e)];
            chunk_.starts_indices[int(e)] |= face_named_[int(e)] && first > 0;
        }
    }

    // The face in face_ into the file's arrays, from corner `first` on.
    void write_face(size_t first) {
        const size_t face = before_.faces + counts_.faces;
        arrays_->face_offsets[face + 1] = uint32_t(first + face_size_);
        for (Element e : kElements)
            if (std::vector<uint32_t>* indices = arrays_->indices[int(e)])
                std::copy(face_[int(e)].begin(), face_[int(e)].end(), indices->begin() + ptrdiff_t(first));
        if (arrays_->face_use) (*arrays_->face_use)[face] = chunk_.current_use;
    }

    // One library per mtllib, as exporters write it: its path may hold spaces.
    void read_mtllib() {
        std::string name = in_.rest_of_line();
        if (name.empty()) fail_here("'mtllib' without a file name");
        std::replace(name.begin(), name.end(), '\\', '/');
        chunk_.libraries.push_back(std::move(name));
    }

    void use_material() {
        std::string name = in_.rest_of_line();
        auto it = std::find(chunk_.materials.begin(), chunk_.materials.end(), name);
        chunk_.current_use = uint32_t(it - chunk_.materials.begin());
        if (it == chunk_.materials.end()) chunk_.materials.push_back(std::move(name));
        counts_.usemtl = true;
    }

    // t name nInts/nFloats/nStrings ...: only crease and corner are kept.
    void read_tag() {
        std::string_view name = in_.token();
        if (name.empty()) fail_here("tag without a name");
        if (name == "crease" || name == "corner")
            read_sharpness_tag(name == "crease");
        else
            count_name(chunk_.skipped_tags, name);
    }

    uint32_t tag_vertex(std::string_view token) {
        int64_t value;
        if (!parse_number(token, value) || value < 0 || value >= int64_t(kMissing))
            fail_here(fmt::format("malformed tag vertex index {}", quote_token(token)));
        LargestIndex& largest = chunk_.largest_tag_vertex;
        if (uint64_t(value) >= largest.index) largest = {uint64_t(value) + 1, in_.line()};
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
                chunk_.creases.push_back({tag_ints_[2 * i], tag_ints_[2 * i + 1], sharpness});
            else
                chunk_.corners.push_back({tag_ints_[i], sharpness});
        }
    }

    TextScanner in_;
    const ObjCounts& before_;
    const ObjArrays* arrays_;   // null: counting
    const MeshReadOptions& options_;
    ObjChunk& chunk_;
    ObjCounts counts_;
    // The face being read: its corners, and by Element their indices
    // (kMissing: none; not kept when counting) and whether one names any.
    size_t face_size_ = 0;
    std::vector<uint32_t> face_[3];
    bool face_named_[3] = {};
    std::vector<uint32_t> tag_ints_;  // reused by every tag line
    std::vector<double> tag_floats_;
};

}  // namespace

ObjCounts count_obj_chunk(std::string_view text, const MeshReadOptions& options) {
    const ObjCounts none;
    ObjChunk ignored;
    ChunkParser parser(text, none, nullptr, options, ignored);
    try {
        parser.parse();
    } catch (const Error&) {
        // Parsing the piece throws at this error or an earlier one.
    }
    return parser.counts();
}

ObjCounts parse_obj_chunk(std::string_view text, const ObjCounts& before, const ObjArrays& arrays,
                          const MeshReadOptions& options, ObjChunk& chunk) {
    ChunkParser parser(text, before, &arrays, options, chunk);
    parser.parse();
    return parser.counts();
}

}  // namespace meshtex::io
