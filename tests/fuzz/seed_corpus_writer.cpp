// meshtex-fuzz-seeds DIR: writes every target's seed corpus as
// DIR/<target>/seed-<n>, the corpus directories libFuzzer starts from
// (docs/fuzzing.md). The portable driver builds the same seeds in memory.
#include "seed_corpus.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "meshtex-fuzz-seeds: error: usage: meshtex-fuzz-seeds DIR\n");
        return 2;
    }
    for (std::string_view target : meshtex::fuzz::target_names()) {
        const std::filesystem::path dir = std::filesystem::path(argv[1]) / target;
        std::filesystem::create_directories(dir);
        const std::vector<std::string> seeds = meshtex::fuzz::seed_corpus(target);
        for (size_t k = 0; k < seeds.size(); ++k) {
            std::ofstream out(dir / ("seed-" + std::to_string(k)), std::ios::binary);
            if (!(out << seeds[k])) {
                std::fprintf(stderr, "meshtex-fuzz-seeds: error: %s: cannot be written\n", dir.c_str());
                return 4;
            }
        }
        std::printf("%s: %zu seeds\n", dir.c_str(), seeds.size());
    }
    return 0;
}
