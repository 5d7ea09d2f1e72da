// A meshtex-check run over files: which files a command line names, the
// fan-out that checks them in parallel, and the run's exit status.
#include <meshtex/check.h>

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <mutex>

namespace meshtex::check {

namespace fs = std::filesystem;

namespace {

bool checkable(const fs::path& path) {
    const std::string name = path.string();
    return is_image_path(name) || mesh_format_from_path(name).has_value();
}

// One file: read errors of any kind become that file's finding.
FileReport check_file(const std::string& path, const Settings& settings, const Mesh* layout,
                      const std::function<std::string(const std::string&)>& read) {
    const bool image = is_image_path(path);
    try {
        const std::string bytes = read(path);
        if (image) {
            ImageSourceFormat source;
            const Image pixels = read_image(bytes, path, &source);
            return check_image(pixels, source, path, settings, layout);
        }
        const fs::path dir = fs::path(path).parent_path();
        return check_mesh_file(bytes, path, settings, [&](const std::string& uri) { return read((dir / uri).string()); });
    } catch (const Error& e) {
        return unreadable_file(path, e, image ? Subject::Image : Subject::Mesh, settings);
    }
}

}  // namespace

std::vector<std::string> expand_assets(const std::vector<std::string>& inputs, bool recursive) {
    std::vector<std::string> files;
    for (const std::string& input : inputs) {
        std::error_code ec;
        if (input == "-" || !fs::is_directory(input, ec)) {
            files.push_back(input);
            continue;
        }
        if (!recursive) throw Error(ExitStatus::Usage, input, "is a directory (add --recursive to check its files)");
        std::vector<std::string> found;
        for (auto it = fs::recursive_directory_iterator(input, ec); !ec && it != fs::recursive_directory_iterator();
             it.increment(ec))
            if (it->is_regular_file(ec) && checkable(it->path())) found.push_back(it->path().string());
        if (ec) throw Error(ExitStatus::InvalidInput, input, fmt::format("cannot list the directory: {}", ec.message()));
        std::sort(found.begin(), found.end());
        files.insert(files.end(), found.begin(), found.end());
    }
    return files;
}

std::vector<FileReport> check_files(const std::vector<std::string>& paths, const Settings& settings,
                                    const Mesh* layout, const std::function<std::string(const std::string&)>& read_file,
                                    const ProgressSink& progress) {
    // glTF assets embed images, which the glTF rules and NORMAL_MAP_GREEN_FLIPPED decode.
    auto decodes_images = [](const std::string& p) {
        const std::optional<MeshFormat> format = mesh_format_from_path(p);
        return is_image_path(p) || format == MeshFormat::Gltf || format == MeshFormat::Glb;
    };
    // Only a loop over several files runs check_file on workers; one file is
    // checked on this thread, which loads image support itself when an image
    // first needs it. Loading it is a quarter of a second of dynamic linking
    // (OpenImageIO and the libraries it pulls in), which a glTF asset without
    // images, or with PNGs only, never needs.
    if (paths.size() > 1 && std::any_of(paths.begin(), paths.end(), decodes_images)) {
        try {
            load_image_support();   // on this thread, before the parallel loop
        } catch (const Error&) {
            // Each image then reports IMAGE_UNREADABLE with the reason.
        }
    }
    std::mutex reading;
    auto read = [&](const std::string& path) {
        std::lock_guard<std::mutex> lock(reading);
        return read_file(path);
    };
    std::vector<FileReport> reports(paths.size());
    ProgressCounter counter(progress, paths.size());
    parallel_for(paths.size(), 1, [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) reports[i] = check_file(paths[i], settings, layout, read);
    }, counter);
    return reports;
}

int exit_status(const std::vector<FileReport>& reports, const Settings& settings) {
    for (const FileReport& r : reports)
        if (r.unreadable_status) return r.unreadable_status;
    for (const FileReport& r : reports)
        if (r.fails(settings.fail_on)) return int(ExitStatus::ProblemsFound);
    return 0;
}

SeverityCounts total_counts(const std::vector<FileReport>& reports) {
    SeverityCounts total;
    for (const FileReport& r : reports) total += r.counts;
    return total;
}

}  // namespace meshtex::check
