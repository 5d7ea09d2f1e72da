// Wavefront .mtl material libraries (Wavefront "Advanced Visualizer" manual,
// appendix B, MTL; the PBR extension keys Pr, Pm, Ke, map_Pr, map_Pm, norm
// as Exocortex, Blender and three.js use them) mapped to glTF's
// metallic-roughness model:
//   Kd, d (or 1 - Tr)  base colour factor     map_Kd       base colour texture
//   Pr, Pm             roughness, metallic    map_Pr/map_Pm metallic-roughness
//   Ns (without Pr)    roughness = 1 - sqrt(Ns) / 30, Blender's conversion
//   Ke                 emissive (a value above 1 becomes the strength)
//   map_Ke             emissive texture
//   map_Bump, bump, norm [-bm s]   normal texture and scale
//   map_ao             occlusion texture (no standard key; meshtex writes it)
//   -clamp on          ClampToEdge wrap
// map_Ks (specular colour), map_d (alpha) and the texture transform options
// (-o, -s, -t) have no place in the model and are dropped with a warning.
// Colours are read as given: Kd is a linear factor, map_Kd and map_Ke sRGB.
#include "mtl.h"
#include "text_scanner.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace meshtex::io {

namespace {

class MtlReader {
public:
    MtlReader(std::string_view text, const std::string& name, const std::string& file,
              const std::function<std::string(const std::string&)>& load, Diagnostics& diag)
        : in_(without_bom(text), {'#', true}), name_(file), load_(load), diag_(diag) {
        const size_t slash = name.find_last_of('/');
        directory_ = slash == std::string::npos ? "" : name.substr(0, slash + 1);
    }

    std::map<std::string, Material> read() {
        while (!in_.at_end()) {
            std::string_view keyword = in_.token();
            if (!keyword.empty()) statement(keyword);
            in_.next_line();
        }
        finish_material();
        for (const auto& [what, count] : dropped_)
            diag_.warn_unmodelled(fmt::format("{}: {} {} dropped (no place in glTF's material model)", name_, count, what));
        return std::move(materials_);
    }

private:
    [[noreturn]] void fail_here(const std::string& what) const {
        throw Error(ExitStatus::InvalidInput, name_, what, in_.where());
    }

    Material& current() {
        if (!current_) fail_here("a material statement before any 'newmtl'");
        return *current_;
    }

    void statement(std::string_view keyword) {
        if (keyword == "newmtl") return new_material();
        if (keyword == "Kd") return colour(current().base_color_factor.data(), "Kd");
        if (keyword == "d") return set_alpha(number("d"), true);
        if (keyword == "Tr") return set_alpha(1 - number("Tr"), false);
        if (keyword == "Ns") return (void)(ns_ = number("Ns"));
        if (keyword == "Pr") return (void)(pr_ = number("Pr"));
        if (keyword == "Pm") return (void)(current().metallic_factor = unit(number("Pm"), "Pm"));
        if (keyword == "Ke") return colour(ke_.data(), "Ke", false);
        if (keyword == "map_Kd") return texture(current().base_color_texture, keyword);
        if (keyword == "map_Ke") return texture(current().emissive_texture, keyword);
        if (keyword == "map_ao") return texture(current().occlusion_texture, keyword);
        if (keyword == "map_Bump" || keyword == "map_bump" || keyword == "bump" || keyword == "norm")
            return texture(current().normal_texture, keyword, &current().normal_scale);
        if (keyword == "map_Pr") return texture(map_pr_, keyword);
        if (keyword == "map_Pm") return texture(map_pm_, keyword);
        if (keyword == "map_Ks" || keyword == "map_d" || keyword == "map_Ka" || keyword == "map_Ns" ||
            keyword == "disp" || keyword == "decal" || keyword == "refl") {
            current();
            ++dropped_[std::string(keyword)];
            return;
        }
        if (!is_keyword(keyword)) fail_here(fmt::format("not an MTL statement: {}", quote_token(keyword)));
        // Ka, Ks, Ni, illum, Tf, sharpness, Pc, ...: no place in the model, and
        // usually what an exporter always writes, so not worth a warning.
    }

    static bool is_keyword(std::string_view s) {
        auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
        return !s.empty() && alpha(s[0]) &&
               std::all_of(s.begin(), s.end(), [&](char c) { return alpha(c) || (c >= '0' && c <= '9') || c == '_'; });
    }

    double number(const char* what) {
        std::string_view token = in_.token();
        double value;
        if (token.empty()) fail_here(fmt::format("'{}' has too few values", what));
        if (!parse_number(token, value) || !std::isfinite(value))
            fail_here(fmt::format("malformed number {} in '{}'", quote_token(token), what));
        return value;
    }

    double unit(double value, const char* what) {
        if (value < 0 || value > 1) fail_here(fmt::format("'{}' {} is outside [0, 1]", what, value));
        return value;
    }

    // r [g b]: one value stands for grey, as the manual allows.
    void colour(double* rgb, const char* what, bool clamp = true) {
        current();
        std::string_view first = in_.token();
        if (first == "spectral" || first == "xyz") fail_here(fmt::format("'{} {}' colours are not supported", what, first));
        double value;
        if (!parse_number(first, value) || !std::isfinite(value))
            fail_here(fmt::format("malformed number {} in '{}'", quote_token(first), what));
        rgb[0] = rgb[1] = rgb[2] = value;
        if (!in_.at_line_end()) {
            rgb[1] = number(what);
            rgb[2] = number(what);
        }
        for (int k = 0; k < 3; ++k)
            if (rgb[k] < 0 || (clamp && rgb[k] > 1)) fail_here(fmt::format("'{}' value {} is out of range", what, rgb[k]));
    }

    void set_alpha(double alpha, bool from_d) {
        if (!from_d && alpha_from_d_) return;   // d wins over Tr
        alpha_from_d_ |= from_d;
        current().base_color_factor[3] = unit(alpha, from_d ? "d" : "Tr");
    }

    void new_material() {
        finish_material();
        std::string name = in_.rest_of_line();
        if (name.empty()) fail_here("'newmtl' without a name");
        current_ = &materials_[name];
        *current_ = Material{};
        current_->name = name;
    }

    // map_* [options] path
    void texture(std::optional<TextureRef>& slot, std::string_view keyword, double* bump_scale = nullptr) {
        current();
        TextureRef ref;
        std::string path;
        for (std::string_view t = in_.token(); !t.empty(); t = in_.token()) {
            if (!path.empty() || t.size() < 2 || t[0] != '-' || !std::isalpha(static_cast<unsigned char>(t[1]))) {
                if (!path.empty()) path += ' ';
                path += t;
                continue;
            }
            option(t, ref, bump_scale);
        }
        if (path.empty()) fail_here(fmt::format("'{}' without a file name", keyword));
        std::replace(path.begin(), path.end(), '\\', '/');
        ref.image.uri = path.front() == '/' ? path : directory_ + path;
        if (load_) {
            try {
                ref.image.bytes = load_(ref.image.uri);
            } catch (const Error& e) {
                diag_.warn(fmt::format("{}: texture '{}' cannot be read: {}; kept by name", name_, ref.image.uri, e.what()));
            }
        }
        ref.image.mime_type = image_mime_type(ref.image.bytes);
        slot = std::move(ref);
    }

    void option(std::string_view flag, TextureRef& ref, double* bump_scale) {
        auto word = [&] {
            std::string_view v = in_.token();
            if (v.empty()) fail_here(fmt::format("texture option {} without a value", flag));
            return v;
        };
        if (flag == "-bm") {
            const double scale = number("-bm");
            if (bump_scale) *bump_scale = scale;
        } else if (flag == "-clamp") {
            std::string_view v = word();
            if (v == "on") ref.sampler.wrap_s = ref.sampler.wrap_t = TextureWrap::ClampToEdge;
            else if (v != "off") fail_here(fmt::format("-clamp takes on or off, not {}", quote_token(v)));
        } else if (flag == "-o" || flag == "-s" || flag == "-t") {
            number(flag == "-o" ? "-o" : flag == "-s" ? "-s" : "-t");   // u, then optional v and w
            for (int k = 0; k < 2; ++k) {
                double ignored;
                std::string_view peek = peek_token();
                if (!parse_number(peek, ignored)) break;
                in_.token();
            }
            ++dropped_["texture transform option"];
        } else if (flag == "-mm") {
            number("-mm");
            number("-mm");
        } else if (flag == "-boost" || flag == "-texres") {
            number(flag == "-boost" ? "-boost" : "-texres");
        } else if (flag == "-blendu" || flag == "-blendv" || flag == "-cc" || flag == "-imfchan" || flag == "-type") {
            word();
        } else {
            fail_here(fmt::format("unknown texture option {}", quote_token(flag)));
        }
    }

    // The next token without consuming it.
    std::string_view peek_token() {
        TextScanner copy = in_;
        return copy.token();
    }

    // What depends on several statements: Pr over Ns, Ke beyond 1, map_Pr
    // and map_Pm into one texture.
    void finish_material() {
        if (current_) {
            Material& m = *current_;
            if (pr_) m.roughness_factor = unit(*pr_, "Pr");
            else if (ns_) m.roughness_factor = std::clamp(1 - std::sqrt(std::max(*ns_, 0.0)) / 30, 0.0, 1.0);
            const double peak = std::max({ke_[0], ke_[1], ke_[2]});
            if (peak > 1) m.emissive_strength = peak;
            for (int k = 0; k < 3; ++k) m.emissive_factor[k] = peak > 1 ? ke_[k] / peak : ke_[k];
            if (map_pr_ && map_pm_ && map_pr_->image.uri != map_pm_->image.uri)
                diag_.warn(fmt::format("{}: material '{}' has separate roughness and metallic maps; glTF reads both "
                                       "from one (roughness green, metallic blue): map_Pr's '{}' is used",
                                       name_, m.name, map_pr_->image.uri));
            if (map_pr_ || map_pm_) m.metallic_roughness_texture = map_pr_ ? map_pr_ : map_pm_;
            if (m.base_color_factor[3] < 1) m.alpha_mode = AlphaMode::Blend;
        }
        pr_.reset();
        ns_.reset();
        ke_ = {0, 0, 0};
        map_pr_.reset();
        map_pm_.reset();
        alpha_from_d_ = false;
    }

    TextScanner in_;
    std::string name_, directory_;
    const std::function<std::string(const std::string&)>& load_;
    Diagnostics& diag_;
    std::map<std::string, Material> materials_;
    Material* current_ = nullptr;
    std::optional<double> pr_, ns_;
    std::array<double, 3> ke_{0, 0, 0};
    std::optional<TextureRef> map_pr_, map_pm_;
    bool alpha_from_d_ = false;
    std::map<std::string, size_t> dropped_;
};

void write_colour(TextWriter& out, const char* key, const double* rgb) {
    out << key << ' ' << rgb[0] << ' ' << rgb[1] << ' ' << rgb[2] << '\n';
}

}  // namespace

std::map<std::string, Material> read_mtl(std::string_view text, const std::string& name, const std::string& file,
                                         const std::function<std::string(const std::string&)>& load,
                                         Diagnostics& diag) {
    return MtlReader(text, name, file, load, diag).read();
}

std::string write_mtl(const std::vector<Material>& materials, const std::vector<std::string>& names,
                      ImageFileNames& images, std::vector<SideFile>& files, Diagnostics& diag) {
    TextWriter out(256 * materials.size() + 64);
    out << "# glTF metallic-roughness materials; map_ao is the occlusion texture\n";
    for (size_t i = 0; i < materials.size(); ++i) {
        const Material& m = materials[i];
        auto map = [&](const char* key, const std::optional<TextureRef>& texture, const char* hint,
                       const std::string& options = "") {
            if (!texture) return;
            std::string path = texture->image.uri;
            if (!texture->image.bytes.empty()) {
                auto [name, fresh] = images.name(texture->image, fmt::format("{}_{}", i, hint));
                if (fresh) files.push_back({name, texture->image.bytes});
                path = name;
            }
            if (texture->uv_set != 0)
                diag.warn(fmt::format("OBJ holds one UV set: material {} {} texture moved from UV set {} to 0", i,
                                      hint, texture->uv_set));
            const bool clamp = texture->sampler.wrap_s == TextureWrap::ClampToEdge &&
                               texture->sampler.wrap_t == TextureWrap::ClampToEdge;
            out << key << options << (clamp ? " -clamp on " : " ") << std::string_view(path) << '\n';
        };
        out << "\nnewmtl " << std::string_view(names[i]) << '\n';
        write_colour(out, "Kd", m.base_color_factor.data());
        if (m.base_color_factor[3] != 1) out << "d " << m.base_color_factor[3] << '\n';
        const double ns = 30 * (1 - m.roughness_factor);
        out << "Ns " << ns * ns << '\n' << "Pr " << m.roughness_factor << '\n' << "Pm " << m.metallic_factor << '\n';
        const double ke[3] = {m.emissive_factor[0] * m.emissive_strength, m.emissive_factor[1] * m.emissive_strength,
                              m.emissive_factor[2] * m.emissive_strength};
        if (ke[0] || ke[1] || ke[2]) write_colour(out, "Ke", ke);
        map("map_Kd", m.base_color_texture, "basecolor");
        map("map_Bump", m.normal_texture, "normal", fmt::format(" -bm {}", m.normal_scale));
        map("map_ao", m.occlusion_texture, "occlusion");
        map("map_Pr", m.metallic_roughness_texture, "metallicroughness");
        map("map_Pm", m.metallic_roughness_texture, "metallicroughness");
        map("map_Ke", m.emissive_texture, "emissive");
    }
    return out.finish();
}

}  // namespace meshtex::io
