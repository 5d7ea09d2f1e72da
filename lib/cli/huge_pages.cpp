// Transparent huge pages for the big arrays of mesh programs.
//
// Reading a 140 MB OBJ touches some 300 MB of fresh memory; with 4 KiB pages
// that is ~75,000 page faults, which on the virtual machines our users run
// CI on cost a third of the run (measured: 1.6 s -> 1.2 s for OBJ -> PLY of
// 2 million triangles). Debian's kernels default to THP in "madvise" mode,
// and glibc (2.35+) madvises its heap and large mappings only when the
// glibc.malloc.hugetlb tunable is set, which it reads at start-up from the
// environment. So the program re-executes itself once with the tunable set.
//
// It sets two more while at it, so that freed memory is used again rather
// than given back and faulted in afresh: a fixed mmap threshold of 32 MiB
// (glibc's largest; by default it starts at 128 KiB and each array between
// is its own mapping, unmapped when freed) and a trim threshold no program
// reaches (the heap's free top is kept). A program's resident size stays
// at its peak, which is what it was going to need anyway. Measured on the
// million-triangle grid, meshtex-check: 9,200 page faults -> 1,100 and a
// quarter of the CPU time; meshtex-atlas on kitten: 2,100 -> 600.
// No output depends on any of it.
#include <meshtex/cli.h>

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

namespace meshtex::cli {

static bool kernel_wants_madvise() {
    std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string line;
    std::getline(mode, line);
    return line.find("[madvise]") != std::string::npos;
}

void enable_huge_pages(char** argv) {
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    if (tunables && std::strstr(tunables, "glibc.malloc.hugetlb")) return;   // already done (or opted out)
    if (!kernel_wants_madvise()) return;
    std::string value = "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=33554432"
                        ":glibc.malloc.trim_threshold=4611686018427387904";
    if (tunables && *tunables) value = std::string(tunables) + ":" + value;
    if (::setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
    ::execv("/proc/self/exe", argv);
    // exec failed: carry on with small pages, leaving the marker so a child
    // does not try again.
}

}  // namespace meshtex::cli
