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
    twm xfonts-base xfonts-75dpi             # tests/window/minimise_test: a window manager; twm
                                             # needs the core font "variable" (xfonts-75dpi)
    time                                     # scripts/bench: peak memory (/usr/bin/time)
    ffmpeg                                   # crystals --out NAME.mp4|webm|gif (the ffmpeg
                                             # program, run at that moment); ffprobe in tests/app
    parallel                                 # tests/app/sequence_test and scripts/bench anim:
                                             # --first-frame pieces run side by side (GNU parallel)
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
