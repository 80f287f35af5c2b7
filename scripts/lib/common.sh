# Shared by scripts/run, scripts/test and scripts/bench: the Debian packages the project needs,
# their installation when missing, and the CMake configure-and-build step.
# shellcheck shell=bash

CRYSTALS_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

# Every header, library and program the build and the tests use, and the target that needs it.
# Installed with --no-install-recommends, so a package missing here fails on a fresh machine.
CRYSTALS_PACKAGES=(
    cmake ninja-build g++ pkg-config         # the build (CMake presets, Ninja)
    libvulkan-dev                            # vulkan/vulkan.h, the loader libvulkan.so.1
    mesa-vulkan-drivers                      # lavapipe: the device of headless runs and tests
    vulkan-validationlayers                  # --validate, on in every test
    libvulkan-volk-dev                       # engine/vk: volk.h and volk.c, the entry points
    glslang-tools glslang-dev spirv-tools    # engine/glsl (the GLSL compiler), shaders/glslbake
    libglm-dev                               # scene maths (engine/scene)
    libglfw3-dev                             # engine/window: GLFW/glfw3.h
    libx11-dev libxrandr-dev                 # engine/window: Xlib, and glfw3native.h's Xrandr.h
    libtinyobjloader-dev                     # tests/assets/mesh_test (engine/scene reads OBJ itself)
    libstb-dev                               # tests: stb_image, a second PNG decoder
    zlib1g-dev                               # tests/app/cli_test: zlib streams of its PNGs
    libdeflate-dev                           # engine/io/png_encode.cpp: the PNG frames' checksums
    libspng-dev                              # engine/io/image_decode.cpp: PNG decoding that
                                             # checks chunk CRCs and the zlib Adler-32
    libimgui-dev                             # render/overlay_pass, app/overlay_panel: the
                                             # overlay (Dear ImGui builds its draw lists)
    libgtest-dev                             # tests/
    xvfb xdotool                             # tests/window: an X server and its input
    weston                                   # tests/wayland: Weston 10, its headless back end
                                             # (libweston-10-0), desktop shell and
                                             # weston-screenshooter
    libwayland-dev                           # engine/window/wayland_frames: frame callbacks
    libwayland-cursor0 libwayland-egl1       # tests/wayland: what the Wayland GLFW (unpacked by
    libxkbcommon0                            # crystals_fetch_wayland_glfw, not installed) loads
    twm xfonts-base xfonts-75dpi             # tests/window/minimise_test: a window manager; twm
                                             # needs the core font "variable" (xfonts-75dpi)
    time                                     # scripts/bench: peak memory (/usr/bin/time)
    ffmpeg                                   # crystals --out NAME.mp4|webm|gif (the ffmpeg
                                             # program, run at that moment); ffprobe in tests/app
    parallel                                 # tests/app/sequence_test and scripts/bench anim:
                                             # --first-frame pieces run side by side (GNU parallel)
    munge slurmctld slurmd slurm-client      # tests/farm: a one-node Slurm (munged, slurmctld,
                                             # slurmd, sbatch) runs docs/rendering.md's job array
    help2man                                 # cmake/Packaging.cmake: man pages from --help
    dpkg-dev file                            # scripts/package: CPack's dpkg-shlibdeps and its
                                             # ELF detection (file) for the .deb's Depends
    clang libfuzzer-14-dev                   # preset sanitize: the ASan + UBSan tree and the
    libclang-rt-14-dev                       # libFuzzer targets (tests/fuzz, scripts/fuzz; clang's
                                             # sanitizer runtimes: not pulled in without Recommends)
)

# Installs whatever of CRYSTALS_PACKAGES is missing; installs nothing when all are present.
crystals_install_missing() {
    local missing=() pkg
    if ! command -v dpkg-query >/dev/null 2>&1; then
        echo "crystals: this system has no dpkg/apt-get. Install the equivalents of these Debian" >&2
        echo "packages, then run again: ${CRYSTALS_PACKAGES[*]}" >&2
        return 1
    fi
    for pkg in "${CRYSTALS_PACKAGES[@]}"; do
        dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' ||
            missing+=("$pkg")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    echo "crystals: installing missing packages: ${missing[*]}" >&2
    if ! command -v apt-get >/dev/null 2>&1; then
        echo "crystals: apt-get not found; install these packages by hand: ${missing[*]}" >&2
        return 1
    fi
    local sudo=()
    if [ "$(id -u)" -ne 0 ]; then
        if ! command -v sudo >/dev/null 2>&1; then
            echo "crystals: not root and no sudo; as root run: apt-get install ${missing[*]}" >&2
            return 1
        fi
        sudo=(sudo)
    fi
    "${sudo[@]}" apt-get update -q >&2 || return 1
    DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends \
        "${missing[@]}" >&2 || return 1
}

# tests/wayland and scripts/bench window: GLFW's Wayland build, Debian's libglfw3-wayland of
# libglfw3-dev's version, unpacked into build/wayland-glfw/ (lib/ holds libglfw.so.3). It is
# never installed: it conflicts with the libglfw3 the build links. Fetched here, where the
# packages are, so that the CMake build needs no network; the .deb is kept, so only the first
# run needs it. Where it cannot be fetched, says why and goes on: the Wayland tests then skip.
crystals_fetch_wayland_glfw() {
    local dir="$CRYSTALS_ROOT/build/wayland-glfw" version deb lib
    version=$(dpkg-query -W -f='${Version}' libglfw3-dev 2>/dev/null) || {
        echo "crystals: libglfw3-dev is not installed; no Wayland GLFW to fetch" >&2
        return 0
    }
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

# crystals_build PRESET [TARGET...]: configure (once) and build with a CMake preset.
crystals_build() {
    local preset=$1
    shift
    cd "$CRYSTALS_ROOT" || return 1
    if [ ! -f "build/$preset/build.ninja" ]; then
        cmake --preset "$preset" >&2 || return 1
    fi
    if [ $# -gt 0 ]; then
        cmake --build --preset "$preset" --target "$@" >&2
    else
        cmake --build --preset "$preset" >&2
    fi
}
