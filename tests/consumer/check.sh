#!/usr/bin/env bash
# Uses meshtex as a user's project would (tests/consumer/, docs/library.md):
#   check.sh find_package BUILD   install BUILD into a temporary prefix, build
#                                 the consumer there with find_package, run it
#   check.sh pkg_config BUILD     the same install, the consumer compiled with
#                                 the flags of `pkg-config --cflags --libs meshtex`
#   (both also link all of libmeshtex.a, so a dependency missing from the
#   package fails even where the consumer does not use it)
#   check.sh subdirectory BUILD   configure the consumer with meshtex's source
#                                 tree as a subproject, compile its source and
#                                 check its link line (building the library a
#                                 second time would take minutes)
#   check.sh shared_config BUILD  configure with MESHTEX_SHARED=ON: the exported
#                                 targets, the SONAME and meshtex.pc
#   check.sh deb BUILD            cpack -G DEB, the packages' Depends, and the
#                                 consumer built against them unpacked (dpkg -x)
# The consumer's output must equal the installed meshtex-uv's, so a consumer
# linked against a broken library fails as well as one that does not build.
# MESHTEX_CONSUMER_FLAGS: compiler and linker flags the library was built with
# that its users need too (the sanitizers).
set -euo pipefail
mode=$1
build=$(cd "$2" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
cxx=${CXX:-c++}
flags=${MESHTEX_CONSUMER_FLAGS:-}
cube=$source_dir/samples/cube.obj

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

install_prefix() {
    prefix=$work/prefix
    cmake --install "$build" --prefix "$prefix" > "$work/install.log" || { cat "$work/install.log"; fail "cmake --install"; }
    check_installed_tree
}

# The programs, manuals and image codec under $prefix.
check_installed_tree() {
    for page in "$source_dir"/man/*.[17]; do
        name=$(basename "$page")
        installed=$prefix/share/man/man${name##*.}/$name.gz
        [ -f "$installed" ] || fail "manual $name.gz not installed"
        # gzip -9n: the page itself, and no name or time stamped in it.
        cmp <(gzip -dc "$installed") "$page" || fail "$installed is not man/$name"
        [ "$(od -An -tu4 -j4 -N4 "$installed" | tr -d ' ')" = 0 ] || fail "$installed carries a time stamp"
    done
    grep -q "^Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/" \
        "$prefix/share/doc/meshtex/copyright" || fail "no machine-readable copyright file in share/doc/meshtex"
    "$prefix/bin/meshtex-info" --version > /dev/null || fail "installed meshtex-info --version"
    # The installed programs find the installed image codec (not the build's).
    env -u MESHTEX_IMAGE_CODEC "$prefix/bin/meshtex-diff" "$source_dir/samples/bumps.png" \
        "$source_dir/samples/bumps.png" > /dev/null || fail "installed meshtex-diff on a PNG"
}

# Builds the consumer with find_package against $prefix.
build_with_find_package() {
    cmake -S "$here" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" \
        -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
        -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" > "$work/configure.log" ||
        { cat "$work/configure.log"; fail "configure against the installed package"; }
    cmake --build "$work/build" || fail "build against the installed package"
    # The headers came from the install, not from the source tree.
    ! grep -q "$source_dir/lib/include" "$work/build/compile_commands.json" || fail "compiled with the source tree's headers"
}

# With a shared libmeshtex (MESHTEX_SHARED, as CI's sanitizer build makes
# it), the consumer $1 must load it rather than link the static archive.
check_linkage() {
    grep -q '^MESHTEX_SHARED:BOOL=ON$' "$build/CMakeCache.txt" || return 0
    readelf -d "$1" | grep -q 'NEEDED.*\[libmeshtex\.so\.0\.1\]' || fail "$1 does not load libmeshtex.so.0.1"
}

# Runs the consumer binary $1 on the sample cube and compares its mesh with
# meshtex-uv's (after the generator comment), then on garbage input.
check_consumer() {
    local program=$1
    check_linkage "$program"
    "$program" "$cube" "$work/consumer.obj" > "$work/consumer.out" || fail "$program on cube.obj"
    grep -q "^12 faces" "$work/consumer.out" || fail "$program printed: $(cat "$work/consumer.out")"
    "$prefix/bin/meshtex-uv" --map sphere --replace "$cube" -o "$work/reference.obj"
    cmp <(tail -n +2 "$work/consumer.obj") <(tail -n +2 "$work/reference.obj") ||
        fail "the consumer's sphere UVs differ from meshtex-uv's"
    printf 'ply\nformat ascii 1.0\nelement vertex 9\n' > "$work/garbage.ply"
    local status=0
    "$program" "$work/garbage.ply" "$work/garbage.obj" 2> "$work/garbage.err" || status=$?
    [ "$status" -eq 3 ] || fail "garbage input: exit $status, expected 3"
    grep -q "^sphere-uv: error: $work/garbage.ply: " "$work/garbage.err" ||
        fail "garbage input: $(cat "$work/garbage.err")"
}

# The version file accepts 0.1 and 0.1.0 only.
check_version_file() {
    local file=$prefix/lib/cmake/meshtex/meshtexConfigVersion.cmake
    [ -f "$file" ] || file=$(find "$prefix" -name meshtexConfigVersion.cmake)
    for want in 0.1:TRUE 0.1.0:TRUE 0.2:FALSE 1.0:FALSE; do
        cat > "$work/version.cmake" <<EOF
set(PACKAGE_FIND_VERSION ${want%:*})
string(REPLACE "." ";" _parts \${PACKAGE_FIND_VERSION})
list(GET _parts 0 PACKAGE_FIND_VERSION_MAJOR)
list(GET _parts 1 PACKAGE_FIND_VERSION_MINOR)
set(PACKAGE_FIND_VERSION_COUNT 2)
set(CMAKE_SIZEOF_VOID_P 8)
include($file)
if(NOT "\${PACKAGE_VERSION_COMPATIBLE}" STREQUAL "${want#*:}")
  message(FATAL_ERROR "find_package(meshtex ${want%:*}): compatible = \${PACKAGE_VERSION_COMPATIBLE}")
endif()
EOF
        cmake -P "$work/version.cmake" || fail "version file"
    done
}

case $mode in
find_package)
    # docs/library.md shows the consumer's program as it is.
    sed -n '/^```cpp$/,/^```$/p' "$source_dir/docs/library.md" | sed '1d;$d' | cmp - "$here/sphere_uv.cpp" ||
        fail "docs/library.md's example is not tests/consumer/sphere_uv.cpp"
    install_prefix
    check_version_file
    build_with_find_package
    check_consumer "$work/build/sphere-uv"
    cmake -S "$here" -B "$work/build" -DCONSUMER_WHOLE_ARCHIVE=ON > /dev/null &&
        cmake --build "$work/build" --target sphere-uv-whole > "$work/whole.log" ||
        { cat "$work/whole.log"; fail "link all of libmeshtex.a through meshtex::meshtex's link interface"; }
    ;;
pkg_config)
    command -v pkg-config > /dev/null || { echo "skipped: no pkg-config (run scripts/install-deps)"; exit 77; }
    install_prefix
    pc=$(find "$prefix" -name meshtex.pc)
    [ -n "$pc" ] || fail "meshtex.pc not installed"
    export PKG_CONFIG_PATH=$(dirname "$pc")
    LD_LIBRARY_PATH=$(pkg-config --variable=libdir meshtex)${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}   # a shared libmeshtex
    export LD_LIBRARY_PATH
    [ "$(pkg-config --modversion meshtex)" = "$(sed -n 's/.*VERSION_STRING "\(.*\)"/\1/p' "$prefix/include/meshtex/version.h")" ] ||
        fail "meshtex.pc's version is not version.h's"
    # shellcheck disable=SC2046,SC2086
    "$cxx" -std=c++20 -O1 $flags "$here/sphere_uv.cpp" $(pkg-config --cflags --libs meshtex) -o "$work/sphere-uv" ||
        fail "compile and link with pkg-config --cflags --libs meshtex"
    check_consumer "$work/sphere-uv"
    # Every object of libmeshtex.a links with the libraries meshtex.pc names.
    # shellcheck disable=SC2046,SC2086
    "$cxx" -std=c++20 -O1 $flags "$here/sphere_uv.cpp" -o "$work/sphere-uv-whole" $(pkg-config --cflags meshtex) \
        -Wl,--whole-archive "$(pkg-config --variable=libdir meshtex)/libmeshtex.a" -Wl,--no-whole-archive \
        $(pkg-config --libs --static meshtex) || fail "link all of libmeshtex.a with pkg-config --libs --static meshtex"
    ;;
subdirectory)
    cmake -S "$here" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" \
        -DMESHTEX_SOURCE_DIR="$source_dir" > "$work/configure.log" ||
        { cat "$work/configure.log"; fail "configure with meshtex as a subproject"; }
    for option in MESHTEX_TESTS MESHTEX_BENCHMARKS MESHTEX_INSTALL; do
        grep -q "^$option:BOOL=OFF$" "$work/build/CMakeCache.txt" || fail "$option is not OFF in a subproject"
    done
    targets=$(ninja -C "$work/build" -t targets all)
    [[ $targets != *meshtex-test* ]] || fail "a subproject builds meshtex's tests"
    ninja -C "$work/build" CMakeFiles/sphere-uv.dir/sphere_uv.cpp.o > "$work/compile.log" ||
        { cat "$work/compile.log"; fail "compile the consumer with meshtex as a subproject"; }
    link=$(ninja -C "$work/build" -t commands sphere-uv | tail -n 1)
    for library in meshtex/lib/libmeshtex.a libosdCPU libtbb libdraco libOpenMeshCore libmeshoptimizer libtomlplusplus libfmt; do
        [[ $link == *"$library"* ]] || fail "the consumer's link line lacks $library: $link"
    done
    # The image codec is built with the consumer, beside the programs.
    all=$(ninja -C "$work/build" -t query all)
    [[ $all != *meshtex/all* ]] || fail "EXCLUDE_FROM_ALL: the consumer's all builds meshtex's programs"
    inputs=$(ninja -C "$work/build" -t query sphere-uv)
    [[ $inputs == *meshtex/bin/meshtex-image-codec.so* ]] || fail "the consumer does not depend on the image codec"
    ;;
shared_config)
    # Configure only: the README's build makes the static library, and a
    # shared one would compile everything again with -fPIC. CI's sanitizer
    # build makes the shared one, and find_package, pkg_config and deb run
    # the consumer against it there (check_linkage).
    cmake -S "$source_dir" -B "$work/shared" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" \
        -DMESHTEX_SHARED=ON -DMESHTEX_TESTS=OFF > "$work/configure.log" ||
        { cat "$work/configure.log"; fail "configure with MESHTEX_SHARED=ON"; }
    targets=$(cat "$work"/shared/CMakeFiles/Export/*/meshtexTargets.cmake)
    [[ $targets == *"add_library(meshtex::meshtex SHARED IMPORTED)"* ]] || fail "meshtex::meshtex is not the shared library"
    [[ $targets == *"add_library(meshtex::meshtex_static STATIC IMPORTED)"* ]] || fail "no meshtex::meshtex_static"
    commands=$(ninja -C "$work/shared" -t commands meshtex_shared)
    [[ $commands == *"-soname,libmeshtex.so.0.1 "* ]] || fail "libmeshtex.so's SONAME is not libmeshtex.so.0.1"
    pc=$(cat "$work/shared/meshtex.pc")
    [[ $pc == *"Libs.private: -lOpenMeshCore"* && $pc == *"Requires.private: tbb"* ]] ||
        fail "meshtex.pc of a shared library: $pc"
    ;;
deb)
    command -v dpkg-shlibdeps > /dev/null || { echo "skipped: no dpkg-shlibdeps (dpkg-dev; run scripts/install-deps)"; exit 77; }
    (cd "$work" && cpack -G DEB -B "$work/packages" --config "$build/CPackConfig.cmake" > "$work/cpack.log") ||
        { cat "$work/cpack.log"; fail "cpack -G DEB"; }
    runtime=$(echo "$work"/packages/meshtex_*.deb)
    dev=$(echo "$work"/packages/meshtex-dev_*.deb)
    [ -f "$runtime" ] && [ -f "$dev" ] || fail "cpack made $(ls "$work/packages")"
    # Depends: the runtime libraries dpkg-shlibdeps found, every one installable.
    depends=$(dpkg-deb -f "$runtime" Depends)
    for package in libopenimageio2.4 libosdcpu3.5.0 libdraco7 libtbb12 libopenmesh1 libmeshoptimizer2d libtomlplusplus3; do
        [[ $depends == *"$package "* ]] || fail "meshtex's Depends lack $package: $depends"
    done
    for package in $(echo "$depends" | sed 's/([^)]*)//g; s/,/ /g'); do
        dpkg-query -W "$package" > /dev/null 2>&1 || fail "meshtex depends on $package, which is not a package here"
    done
    [[ $(dpkg-deb -f "$dev" Depends) == "meshtex (= "* ]] || fail "meshtex-dev does not depend on meshtex"
    # Debian policy as lintian reads it: no errors (its warnings are printed;
    # a test build's relocated /usr/lib/pkgconfig is one of them).
    if command -v lintian > /dev/null; then
        lintian --tag-display-limit 0 "$runtime" "$dev" > "$work/lintian.log" 2>&1 || true
        cat "$work/lintian.log"
        ! grep -q "^E: " "$work/lintian.log" || fail "lintian reports errors"
    fi
    # Unpacked into a root of its own: programs, manuals and the library.
    dpkg -x "$runtime" "$work/root"
    dpkg -x "$dev" "$work/root"
    prefix=$work/root/usr
    [ -x "$prefix/bin/meshtex-info" ] || fail "the package does not hold /usr/bin/meshtex-info"
    check_installed_tree
    if command -v mandoc > /dev/null; then
        mandoc -T lint -W error "$prefix/share/man/man1/meshtex-uv.1.gz" || fail "mandoc -T lint meshtex-uv.1.gz"
    fi
    build_with_find_package
    check_consumer "$work/build/sphere-uv"
    ;;
*)
    fail "unknown mode $mode"
    ;;
esac
echo "ok: consumer $mode"
