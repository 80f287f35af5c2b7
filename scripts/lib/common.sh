# Shared by scripts/run, scripts/test and scripts/bench: the Debian packages the project needs,
# their installation when missing, and the CMake configure-and-build step.
# shellcheck shell=bash

CRYSTALS_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

# What the build and the demo need (scripts/run): headers, libraries and programs, and the target
# that needs each. Installed with --no-install-recommends, so a package missing here fails on a
# fresh machine. Every name exists in Debian 12 and Debian 13 alike.
CRYSTALS_RUN_PACKAGES=(
    cmake ninja-build g++ pkg-config         # the build (CMake presets, Ninja)
    libvulkan-dev                            # vulkan/vulkan.h, the loader libvulkan.so.1
    mesa-vulkan-drivers                      # lavapipe: the device of headless runs and tests
    libvulkan-volk-dev                       # engine/vk: volk.h and volk.c, the entry points
    glslang-tools glslang-dev spirv-tools    # engine/glsl (the GLSL compiler), shaders/glslbake
    libglm-dev                               # scene maths (engine/scene)
    libglfw3-dev                             # engine/window: GLFW/glfw3.h
    libx11-dev libxrandr-dev                 # engine/window: Xlib, and glfw3native.h's Xrandr.h
    libxext-dev                              # engine/present/x11_shm_images: MIT-SHM (XShm.h)
    libstb-dev                               # assets/crystals-assetgen: stb_image_write; tests:
                                             # stb_image, a second PNG decoder
    libdeflate-dev                           # engine/io/png_encode.cpp: the PNG frames' checksums
    libspng-dev                              # engine/io/image_decode.cpp: PNG decoding that
                                             # checks chunk CRCs and the zlib Adler-32
    libimgui-dev                             # render/passes/overlay_pass, app/overlay/overlay_panel: the
                                             # overlay (Dear ImGui builds its draw lists)
    libwayland-dev                           # engine/present/wayland_frames: frame callbacks
    ffmpeg                                   # crystals --out NAME.mp4|webm|gif (the ffmpeg
                                             # program, run at that moment); ffprobe in tests/app
)

# What only the tests, the fuzzers, the benchmarks and the package need (scripts/test), on top of
# CRYSTALS_RUN_PACKAGES. clang's libFuzzer and sanitizer runtimes are added by
# crystals_clang_packages, for the clang that the release's own `clang` package brings.
CRYSTALS_TEST_PACKAGES=(
    vulkan-validationlayers                  # --validate, on in every test
    libtinyobjloader-dev                     # tests/assets/mesh_test (engine/scene reads OBJ itself)
    zlib1g-dev                               # tests/app/cli_assets_test: zlib streams of its PNGs
    libpng-dev                               # tests/io/png_readers_test: libpng reads our PNGs
    libgtest-dev                             # tests/
    xvfb xdotool                             # tests/window: an X server and its input
    weston                                   # tests/wayland: Weston's headless back end, desktop
                                             # shell and weston-screenshooter (10 or 14)
    libwayland-cursor0 libwayland-egl1       # tests/wayland: what GLFW's Wayland platform loads
    libxkbcommon0                            # (Debian 12: the unpacked libglfw3-wayland)
    twm xfonts-base xfonts-75dpi             # tests/window/minimise_test: a window manager; twm
                                             # needs the core font "variable" (xfonts-75dpi)
    time                                     # scripts/bench: peak memory (/usr/bin/time)
    parallel                                 # tests/app/sequence_test and scripts/bench anim:
                                             # --first-frame pieces run side by side (GNU parallel)
    munge slurmctld slurmd slurm-client      # tests/farm: a one-node Slurm (munged, slurmctld,
                                             # slurmd, sbatch) runs docs/rendering.md's job array
    chromium                                 # tests/app/report_browser_test: --compare's
                                             # report page loaded headless, its DOM and a
                                             # screenshot checked
    help2man                                 # cmake/Packaging.cmake: man pages from --help
    dpkg-dev file                            # scripts/package: CPack's dpkg-shlibdeps and its
                                             # ELF detection (file) for the .deb's Depends
    clang                                    # preset sanitize: the ASan + UBSan tree and the
                                             # libFuzzer targets (tests/fuzz, scripts/fuzz)
)

# The major version of the clang that the release's `clang` package depends on (14 on Debian
# 12, 19 on Debian 13), from the installed package or else the package lists; empty when
# neither knows.
crystals_clang_major() {
    { dpkg-query -W -f='${Depends}\n' clang 2>/dev/null ||
        apt-cache show --no-all-versions clang 2>/dev/null | sed -n 's/^Depends: //p'; } |
        grep -o 'clang-[0-9][0-9]*' | head -n 1 | cut -d- -f2
}

# libFuzzer and the sanitizer runtimes of that clang (not pulled in without Recommends).
crystals_clang_packages() {
    local major
    major=$(crystals_clang_major)
    [ -n "$major" ] && echo "libfuzzer-$major-dev libclang-rt-$major-dev"
}

# crystals_install_missing [run|test]: installs whatever is missing of what scripts/run needs
# (run) or of everything (test, the default); installs nothing when all are present.
crystals_install_missing() {
    local what=${1:-test} packages=("${CRYSTALS_RUN_PACKAGES[@]}") missing clang_packages=""
    [ "$what" = test ] && packages+=("${CRYSTALS_TEST_PACKAGES[@]}")
    if ! command -v dpkg-query >/dev/null 2>&1; then
        echo "crystals: this system has no dpkg/apt-get. Install the equivalents of these Debian" >&2
        echo "packages, then run again: ${packages[*]}" >&2
        return 1
    fi
    # The clang runtimes are named by clang's version: known once clang is installed, otherwise
    # from the package lists (read before installing anyway).
    [ "$what" = test ] && clang_packages=$(crystals_clang_packages)
    # shellcheck disable=SC2086 # clang_packages: two names or none
    missing=$(crystals_not_installed "${packages[@]}" $clang_packages)
    [ -z "$missing" ] && { [ "$what" != test ] || [ -n "$clang_packages" ]; } && return 0
    local sudo=()
    if [ "$(id -u)" -ne 0 ]; then
        if ! command -v sudo >/dev/null 2>&1; then
            echo "crystals: not root and no sudo; as root run: apt-get install $missing" >&2
            return 1
        fi
        sudo=(sudo)
    fi
    if ! command -v apt-get >/dev/null 2>&1; then
        echo "crystals: apt-get not found; install these packages by hand: $missing" >&2
        return 1
    fi
    "${sudo[@]}" apt-get update -q >&2 || return 1
    if [ "$what" = test ] && [ -z "$clang_packages" ]; then
        clang_packages=$(crystals_clang_packages)
        [ -n "$clang_packages" ] || {
            echo "crystals: apt-cache knows no package clang-N behind clang" >&2
            return 1
        }
        # shellcheck disable=SC2086
        missing=$(crystals_not_installed "${packages[@]}" $clang_packages)
    fi
    [ -z "$missing" ] && return 0
    echo "crystals: installing missing packages: $missing" >&2
    # shellcheck disable=SC2086 # package names
    DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends \
        $missing >&2 || return 1
}

# The packages named that are not installed, on one line.
crystals_not_installed() {
    local pkg out=()
    for pkg in "$@"; do
        dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' ||
            out+=("$pkg")
    done
    echo "${out[*]}"
}

# tests/wayland and scripts/bench window on GLFW 3.3 (Debian 12): GLFW's Wayland build, Debian's
# libglfw3-wayland of libglfw3-dev's version, unpacked into build/wayland-glfw/ (lib/ holds
# libglfw.so.3). It is never installed: it conflicts with the libglfw3 the build links. Fetched
# here, where the packages are, so that the CMake build needs no network; the .deb is kept, so
# only the first run needs it. Where it cannot be fetched, says why and goes on: the Wayland
# tests then skip. GLFW 3.4 (Debian 13) has X11 and Wayland in one libglfw3, which the tests
# use as installed: nothing to fetch (libglfw3-wayland is an empty transitional package there).
crystals_fetch_wayland_glfw() {
    local dir="$CRYSTALS_ROOT/build/wayland-glfw" version deb lib
    version=$(dpkg-query -W -f='${Version}' libglfw3-dev 2>/dev/null) || {
        echo "crystals: libglfw3-dev is not installed; no Wayland GLFW to fetch" >&2
        return 0
    }
    if crystals_glfw_has_wayland; then
        rm -rf "$dir"
        return 0
    fi
    [ -e "$dir/lib/libglfw.so.3" ] && [ "$(cat "$dir/version" 2>/dev/null)" = "$version" ] &&
        return 0
    deb="$dir/libglfw3-wayland.deb"
    mkdir -p "$dir" || return 1
    if [ "$(dpkg-deb -f "$deb" Version 2>/dev/null)" != "$version" ]; then
        rm -rf "$dir/download" && mkdir -p "$dir/download" || return 1
        local get=(apt-get download -q "libglfw3-wayland=$version")
        if ! (cd "$dir/download" && "${get[@]}") >"$dir/download.log" 2>&1; then
            # No package lists yet (a fresh root): read them, as root only.
            [ "$(id -u)" -eq 0 ] && apt-get update -q >>"$dir/download.log" 2>&1 &&
                (cd "$dir/download" && "${get[@]}") >>"$dir/download.log" 2>&1
        fi
        local got=("$dir"/download/libglfw3-wayland_*.deb)
        if [ ! -f "${got[0]}" ]; then
            echo "crystals: could not fetch libglfw3-wayland $version (apt-get download;" \
                "$dir/download.log); the Wayland tests will skip" >&2
            return 0
        fi
        mv "${got[0]}" "$deb" && rm -rf "$dir/download" || return 1
    fi
    rm -rf "$dir/root" "$dir/lib" && dpkg-deb -x "$deb" "$dir/root" || return 1
    lib=$(find "$dir/root" -name libglfw.so.3 -printf '%h\n' | head -n 1)
    [ -n "$lib" ] || { echo "crystals: $deb holds no libglfw.so.3" >&2; return 1; }
    ln -s "${lib#"$dir/"}" "$dir/lib" && echo "$version" >"$dir/version"
}

# Whether the installed libglfw3-dev is GLFW 3.4 or later, whose libglfw3 has both platforms.
crystals_glfw_has_wayland() {
    local version
    version=$(dpkg-query -W -f='${Version}' libglfw3-dev 2>/dev/null) || return 1
    dpkg --compare-versions "$version" ge 3.4
}

# crystals_build PRESET [TARGET...]: configure (once) and build with a CMake preset, the test
# suite included (what scripts/test and the benchmarks need).
crystals_build() {
    crystals_configure_and_build ON "$@"
}

# crystals_build_demo: the release program alone, as scripts/run builds it: a tree configured
# here has no tests, so that neither GoogleTest nor the other test packages are needed. A tree
# already configured with tests keeps them.
crystals_build_demo() {
    crystals_configure_and_build "" release crystals
}

# crystals_configure_and_build TESTS PRESET [TARGET...]: TESTS is ON (the tree must have the
# tests: configured again with them when it has not) or empty (whatever the tree has; OFF for a
# new one).
crystals_configure_and_build() {
    local tests=$1 preset=$2
    shift 2
    cd "$CRYSTALS_ROOT" || return 1
    local cache="build/$preset/CMakeCache.txt"
    if [ ! -f "build/$preset/build.ninja" ]; then
        cmake --preset "$preset" "-DCRYSTALS_BUILD_TESTS=${tests:-OFF}" >&2 || return 1
    elif [ "$tests" = ON ] && grep -q '^CRYSTALS_BUILD_TESTS:BOOL=OFF$' "$cache"; then
        cmake --preset "$preset" -DCRYSTALS_BUILD_TESTS=ON >&2 || return 1
    fi
    if [ $# -gt 0 ]; then
        cmake --build --preset "$preset" --target "$@" >&2
    else
        cmake --build --preset "$preset" >&2
    fi
}
