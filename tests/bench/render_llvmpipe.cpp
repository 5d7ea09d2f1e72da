// The peer of meshtex-render in tests/bench/render.sh: the same mesh, camera,
// texture filter and Blinn-Phong shading drawn by Mesa's llvmpipe through
// EGL (surfaceless platform, no window system) into a framebuffer object,
// desktop GL 3.3 core. Bench-only: built when the GL and EGL development
// files are found.
//
// Usage: meshtex-bench-render-llvmpipe MESH ALBEDO.png -o OUT.png
//          [--size WxH] [--sampler nearest|bilinear|trilinear|anisotropic] [--frames N]
// Prints one line: "frames N cold_ms C cold_cpu_ms C warm_ms W warm_cpu_ms W
// draw_ms D draw_cpu_ms D loops_ms L renderer NAME...", timed the way meshtex-render's
// mipmap and render stages are (tests/bench/render_frames.cpp), so that the
// set-up is included on both sides:
//   cold  the first frame from the mesh and image in memory: vertex arrays
//         (smooth normals), framebuffer, buffer uploads, texture upload and
//         glGenerateMipmap, shader compile and link, then glClear +
//         glDrawElements + glFinish (which also JIT-compiles llvmpipe's
//         shaders);
//   warm  median of N further frames, each redoing the vertex arrays, the
//         buffer and texture uploads and the mip pyramid before drawing
//         (the shaders and the framebuffer stay, as meshtex's code and
//         allocator do);
//   draw  median of N frames of glClear + glDrawElements + glFinish alone,
//         everything uploaded (set-up excluded; meshtex has no such frame);
//   loops the two loops' total, which a whole-process time leaves out.
// CPU time is the whole process's (llvmpipe's
// rasterizer threads included). LP_NUM_THREADS sets llvmpipe's rasterizer
// threads. Exits 3 (Unsupported) when no llvmpipe context can be made.
//
// What matches meshtex-bench-render-frames (tests/bench/render_frames.cpp):
//   camera    render::frame_camera with the default Framing; the matrix is
//             Camera::clip's (gluPerspective) built from its basis;
//   normals   the mesh's own, else smooth_vertex_normals, normalised per
//             fragment and flipped on back faces;
//   albedo    an 8-bit sRGB texture (GL_SRGB8_ALPHA8, so filtering is in
//             linear light), rows flipped so that v = 0 is the image's
//             bottom as in meshtex; nearest and bilinear sample level 0,
//             trilinear and anisotropic the glGenerateMipmap pyramid, the
//             latter with EXT_texture_filter_anisotropic at 16x; repeat wrap;
//   shading   c = albedo (0.15 + 0.85 max(0, N.L)) + 0.2 (s + 8) / (8 pi)
//             (N.H)^s with s = 32, L = (-1, 1, 1) in the camera's basis;
//   output    linear light into an sRGB framebuffer (GL_FRAMEBUFFER_SRGB)
//             cleared to sRGB 128 grey.
// The remaining differences are the GPU pipeline's, which render.sh
// explains: float instead of double arithmetic, derivatives for the level
// of detail taken per 2 x 2 quad instead of analytically per pixel, 8-bit
// mip levels, and llvmpipe's anisotropic filter, an elliptical weighted
// average rather than Vulkan's equal probes along the major axis.
#include <meshtex/cli.h>
#include <meshtex/render.h>

#include "frame_timing.h"

#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <numbers>
#include <unordered_map>

#ifndef GL_TEXTURE_MAX_ANISOTROPY_EXT
#define GL_TEXTURE_MAX_ANISOTROPY_EXT 0x84FE
#endif

using namespace meshtex;
using bench::median;
using bench::process_cpu_seconds;

namespace {

[[noreturn]] void unsupported(const std::string& what) { throw Error(ExitStatus::Unsupported, "", what); }

// A surfaceless EGL display with a current GL 3.3 core context.
struct GlContext {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;

    GlContext() {
        display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr))
            unsupported("no EGL surfaceless display (Mesa's libegl-mesa0 missing?)");
        if (!eglBindAPI(EGL_OPENGL_API)) unsupported("EGL cannot bind desktop OpenGL");
        const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                             EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                             EGL_NONE};
        // EGL_KHR_no_config_context: rendering goes to an FBO, no surface.
        context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, context_attributes);
        if (context == EGL_NO_CONTEXT) unsupported("no GL 3.3 core context");
        if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
            unsupported("cannot make the context current without a surface");
    }
    ~GlContext() {
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display, context);
        eglTerminate(display);
    }
};

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
uniform mat4 clip_from_world;
out vec3 world_position;
out vec3 world_normal;
out vec2 texcoord;
void main() {
    world_position = position;
    world_normal = normal;
    texcoord = uv;
    gl_Position = clip_from_world * vec4(position, 1.0);
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec3 world_position;
in vec3 world_normal;
in vec2 texcoord;
uniform sampler2D albedo;
uniform vec3 eye;
uniform vec3 light;
uniform float ambient, diffuse, specular, shininess, specular_norm;
out vec4 colour;
void main() {
    vec3 n = normalize(world_normal);
    if (!gl_FrontFacing) n = -n;
    vec3 a = texture(albedo, texcoord).rgb;
    vec3 v = normalize(eye - world_position);
    float nl = dot(n, light);
    float k = ambient;
    float highlight = 0.0;
    if (nl > 0.0) {
        k += diffuse * nl;
        float nh = max(0.0, dot(n, normalize(light + v)));
        highlight = specular * specular_norm * pow(nh, shininess);
    }
    colour = vec4(a * k + highlight, 1.0);
}
)";

GLuint compile(GLenum type, const char* source) {
    const GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        unsupported(fmt::format("shader: {}", log));
    }
    return shader;
}

GLuint link_program() {
    const GLuint program = glCreateProgram();
    glAttachShader(program, compile(GL_VERTEX_SHADER, kVertexShader));
    glAttachShader(program, compile(GL_FRAGMENT_SHADER, kFragmentShader));
    glLinkProgram(program);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) unsupported("the shader program does not link");
    return program;
}

// Camera::clip as a column-major matrix: rows x, y, z, w of clip space.
std::array<float, 16> clip_matrix(const render::Camera& c) {
    const double f = 1 / std::tan(c.fov_y * std::numbers::pi / 360);
    const double a = (c.far + c.near) / (c.near - c.far), b = 2 * c.far * c.near / (c.near - c.far);
    // Eye space: x = right.(p - eye), y = up.(p - eye), z = back.(p - eye).
    const Vec3 axes[3] = {c.right, c.up, c.back};
    double eye_space[3][4];
    for (int r = 0; r < 3; ++r) {
        eye_space[r][0] = axes[r].x, eye_space[r][1] = axes[r].y, eye_space[r][2] = axes[r].z;
        eye_space[r][3] = -dot(axes[r], c.eye);
    }
    double rows[4][4];
    for (int k = 0; k < 4; ++k) {
        rows[0][k] = f / c.aspect * eye_space[0][k];
        rows[1][k] = f * eye_space[1][k];
        rows[2][k] = a * eye_space[2][k] + (k == 3 ? b : 0);
        rows[3][k] = -eye_space[2][k];
    }
    std::array<float, 16> m;
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row) m[size_t(col * 4 + row)] = float(rows[row][col]);
    return m;
}

// Interleaved vertices (position, normal, uv) for the distinct corners, so
// llvmpipe transforms each shared vertex once, as meshtex does.
struct VertexData {
    std::vector<float> vertices;   // 8 floats each
    std::vector<uint32_t> indices;
};

VertexData vertex_data(Mesh mesh) {
    triangulate(mesh);   // the same fans as meshtex's render
    std::vector<Vec3> smooth;
    if (!mesh.normal.present()) smooth = smooth_vertex_normals(mesh, mesh.positions);
    VertexData data;
    std::unordered_map<uint64_t, uint32_t> index_of;
    index_of.reserve(mesh.positions.size() * 2);
    for (size_t c = 0; c < mesh.corner_count(); ++c) {
        const uint32_t v = mesh.face_vertices[c];
        const uint32_t n = mesh.normal.present() ? mesh.normal.indices[c] : 0;
        const uint32_t t = mesh.uv.indices[c];
        // 21 bits each: meshes of up to 2M vertices, far over the bench's.
        const uint64_t key = uint64_t(v) << 42 | uint64_t(n) << 21 | t;
        auto [it, added] = index_of.try_emplace(key, uint32_t(data.vertices.size() / 8));
        if (added) {
            const Vec3 p = mesh.positions[v];
            Vec3 normal = smooth.empty() ? Vec3{} : smooth[v];
            if (mesh.normal.present()) {
                const double* value = mesh.normal.value(n);
                normal = {value[0], value[1], value[2]};
            }
            const double* uv = mesh.uv.value(t);
            for (double x : {p.x, p.y, p.z, normal.x, normal.y, normal.z, uv[0], uv[1]})
                data.vertices.push_back(float(x));
        }
        data.indices.push_back(it->second);
    }
    return data;
}

// The albedo as 8-bit sRGB RGBA rows bottom first (GL's t = 0 is the first row).
std::vector<uint8_t> texture_rows(const Image& image) {
    std::vector<uint8_t> rgba(size_t(image.width) * size_t(image.height) * 4, 255);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const float* p = &image.pixels[(size_t(image.height - 1 - y) * size_t(image.width) + size_t(x)) *
                                           size_t(image.channels)];
            uint8_t* q = &rgba[(size_t(y) * size_t(image.width) + size_t(x)) * 4];
            for (int k = 0; k < 3; ++k) {
                const float value = p[image.channels < 3 ? 0 : k];
                q[k] = uint8_t(std::lround(std::clamp(value, 0.0f, 1.0f) * 255));
            }
        }
    return rgba;
}

void set_filter(const std::string& sampler) {
    if (sampler == "nearest") {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        return;
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    if (sampler == "bilinear") {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        return;
    }
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    if (sampler == "anisotropic") {
        const std::string extensions = [] {
            std::string all;
            GLint n = 0;
            glGetIntegerv(GL_NUM_EXTENSIONS, &n);
            for (GLint i = 0; i < n; ++i) all += reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i))), all += ' ';
            return all;
        }();
        if (extensions.find("GL_EXT_texture_filter_anisotropic ") == std::string::npos &&
            extensions.find("GL_ARB_texture_filter_anisotropic ") == std::string::npos)
            unsupported("no EXT_texture_filter_anisotropic");
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 16.0f);
    }
}

}  // namespace

int main(int argc, char** argv) {
    cli::Program program("meshtex-bench-render-llvmpipe", "meshtex-render's scene drawn by Mesa's llvmpipe");
    CLI::App& app = program.app();
    std::string mesh_path, albedo_path, output, size = "512x512", sampler = "trilinear";
    int frames = 5;
    app.add_option("MESH", mesh_path)->required();
    app.add_option("ALBEDO", albedo_path)->required();
    app.add_option("-o,--output", output)->required();
    app.add_option("--size", size);
    app.add_option("--sampler", sampler)->check(CLI::IsMember({"nearest", "bilinear", "trilinear", "anisotropic"}));
    app.add_option("--frames", frames)->check(CLI::Range(0, 1000));
    return program.run(argc, argv, [&] {
        int width = 0, height = 0;
        if (std::sscanf(size.c_str(), "%dx%d", &width, &height) != 2 || width < 1 || height < 1 || width > 16384 ||
            height > 16384)
            throw Error(ExitStatus::Usage, "", fmt::format("--size '{}': expected WIDTHxHEIGHT", size));
        const Mesh mesh = program.read_mesh(mesh_path);
        if (!mesh.uv.present()) throw Error(ExitStatus::InvalidInput, mesh_path, "the mesh has no UVs");
        const Image albedo = read_image(program.read_file(albedo_path), albedo_path);
        const render::Camera camera = render::frame_camera(bounding_box(mesh.positions), {}, width, height);

        GlContext gl;
        const std::string renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        if (renderer.find("llvmpipe") == std::string::npos)
            unsupported(fmt::format("the renderer is '{}', not llvmpipe", renderer));

        GLuint vbo[2], texture, shaders = 0;
        // The per-frame set-up meshtex's render() and build_mipmap() redo:
        // vertex arrays, uploads and the texture's pyramid.
        auto upload = [&] {
            const VertexData data = vertex_data(mesh);
            glBindBuffer(GL_ARRAY_BUFFER, vbo[0]);
            glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.vertices.size() * sizeof(float)), data.vertices.data(),
                         GL_STATIC_DRAW);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, vbo[1]);
            glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(data.indices.size() * sizeof(uint32_t)),
                         data.indices.data(), GL_STATIC_DRAW);
            const std::vector<uint8_t> rgba = texture_rows(albedo);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, albedo.width, albedo.height, 0, GL_RGBA,
                         GL_UNSIGNED_BYTE, rgba.data());
            set_filter(sampler);
            return GLsizei(data.indices.size());
        };
        auto frame = [&](GLsizei count) {
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
            glFinish();
        };
        auto setup = [&] {
            GLuint framebuffer, buffers[2];
            glGenFramebuffers(1, &framebuffer);
            glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
            glGenRenderbuffers(2, buffers);
            glBindRenderbuffer(GL_RENDERBUFFER, buffers[0]);
            glRenderbufferStorage(GL_RENDERBUFFER, GL_SRGB8_ALPHA8, width, height);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, buffers[0]);
            glBindRenderbuffer(GL_RENDERBUFFER, buffers[1]);
            glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, buffers[1]);
            if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
                unsupported("the sRGB + depth framebuffer is incomplete");
            glViewport(0, 0, width, height);
            glEnable(GL_FRAMEBUFFER_SRGB);
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_LESS);

            GLuint vao;
            glGenVertexArrays(1, &vao);
            glBindVertexArray(vao);
            glGenBuffers(2, vbo);
            glGenTextures(1, &texture);
            glBindTexture(GL_TEXTURE_2D, texture);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
            const GLsizei count = upload();
            for (GLuint k = 0; k < 3; ++k) {
                glEnableVertexAttribArray(k);
                const GLint components = k == 2 ? 2 : 3;
                glVertexAttribPointer(k, components, GL_FLOAT, GL_FALSE, 8 * sizeof(float),
                                      reinterpret_cast<const void*>(uintptr_t(k * 3 * sizeof(float))));
            }

            shaders = link_program();
            glUseProgram(shaders);
            const render::RenderOptions defaults;
            const Vec3 l = camera.right * defaults.light.x + camera.up * defaults.light.y + camera.back * defaults.light.z;
            const Vec3 light = l * (1 / length(l));
            const std::array<float, 16> matrix = clip_matrix(camera);
            glUniformMatrix4fv(glGetUniformLocation(shaders, "clip_from_world"), 1, GL_FALSE, matrix.data());
            glUniform3f(glGetUniformLocation(shaders, "eye"), float(camera.eye.x), float(camera.eye.y),
                        float(camera.eye.z));
            glUniform3f(glGetUniformLocation(shaders, "light"), float(light.x), float(light.y), float(light.z));
            glUniform1f(glGetUniformLocation(shaders, "ambient"), float(defaults.ambient));
            glUniform1f(glGetUniformLocation(shaders, "diffuse"), float(defaults.diffuse));
            glUniform1f(glGetUniformLocation(shaders, "specular"), float(defaults.specular));
            glUniform1f(glGetUniformLocation(shaders, "shininess"), float(defaults.shininess));
            glUniform1f(glGetUniformLocation(shaders, "specular_norm"),
                        float((defaults.shininess + 8) / (8 * std::numbers::pi)));
            glUniform1i(glGetUniformLocation(shaders, "albedo"), 0);
            // The background in linear light: the sRGB framebuffer encodes it to 128.
            glClearColor(float(defaults.background.x), float(defaults.background.y), float(defaults.background.z), 1);
            return count;
        };

        struct Timer {
            std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
            double cpu = process_cpu_seconds();
            std::pair<double, double> stop() const {
                return {std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count(),
                        process_cpu_seconds() - cpu};
            }
        };
        const Timer cold_timer;
        const GLsizei count = setup();
        frame(count);
        const auto [cold_wall, cold_cpu] = cold_timer.stop();
        std::vector<double> warm_wall, warm_cpu, draw_wall, draw_cpu;
        for (int i = 0; i < frames; ++i) {
            const Timer timer;
            frame(upload());
            const auto [wall, cpu] = timer.stop();
            warm_wall.push_back(wall), warm_cpu.push_back(cpu);
        }
        for (int i = 0; i < frames; ++i) {
            const Timer timer;
            frame(count);
            const auto [wall, cpu] = timer.stop();
            draw_wall.push_back(wall), draw_cpu.push_back(cpu);
        }
        if (glGetError() != GL_NO_ERROR) unsupported("a GL call failed");
        // The time of the warm and draw loops, which a whole-process figure leaves out.
        double loops = 0;
        for (double w : warm_wall) loops += w;
        for (double w : draw_wall) loops += w;

        std::vector<uint8_t> pixels(size_t(width) * size_t(height) * 4);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
        Image image(width, height, 3);
        for (int y = 0; y < height; ++y)   // GL's rows are bottom first
            for (int x = 0; x < width; ++x)
                for (int k = 0; k < 3; ++k)
                    image.pixels[(size_t(y) * size_t(width) + size_t(x)) * 3 + size_t(k)] =
                        pixels[(size_t(height - 1 - y) * size_t(width) + size_t(x)) * 4 + size_t(k)] / 255.0f;
        program.write_file(output, write_image(image, output, {.type = PixelType::UInt8, .color_space = "sRGB"}));
        fmt::print("frames {} cold_ms {:.3f} cold_cpu_ms {:.3f} warm_ms {:.3f} warm_cpu_ms {:.3f} draw_ms {:.3f} "
                   "draw_cpu_ms {:.3f} loops_ms {:.3f} renderer {}\n",
                   frames, cold_wall * 1e3, cold_cpu * 1e3, median(warm_wall) * 1e3, median(warm_cpu) * 1e3,
                   median(draw_wall) * 1e3, median(draw_cpu) * 1e3, loops * 1e3, renderer);
        return 0;
    });
}
