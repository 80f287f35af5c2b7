#!/usr/bin/env bash
# install_test.sh BUILD_DIR: `cmake --install` into a temporary prefix, then the programs run
# from there, outside the build tree, with their man pages and docs; then CPack's .deb, whose
# Depends must come from dpkg-shlibdeps (libc6 and the linked libraries) plus libvulkan1.
set -euo pipefail
build=$1
tmp=$(mktemp -d "${TMPDIR:-/tmp}/crystals-package-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "package_install_test: $*" >&2; exit 1; }

prefix=$tmp/prefix
cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" 2>&1 ||
    { cat "$tmp/install.log" >&2; fail "cmake --install failed"; }
for f in bin/crystals bin/resgen bin/resread share/man/man1/crystals.1 share/man/man1/resgen.1 \
    share/man/man1/resread.1 share/doc/crystals/README.md share/doc/crystals/rendering.md; do
    [ -e "$prefix/$f" ] || fail "the install lacks $f"
done
[ "$(readlink "$prefix/bin/resread")" = resgen ] || fail "bin/resread is not a link to resgen"
grep -q '^\.SH "EXIT STATUS"' "$prefix/share/man/man1/crystals.1" ||
    fail "crystals.1 has no EXIT STATUS section"
grep -q 'headless' "$prefix/share/man/man1/crystals.1" || fail "crystals.1 lists no options"

# From PATH, in an empty folder: the assets are embedded, nothing is read from the build.
mkdir "$tmp/work"
(cd "$tmp/work" && PATH="$prefix/bin:$PATH" crystals --headless --validate --size 64x48 \
    --out first.png) || fail "the installed crystals failed"
[ "$(head -c 8 "$tmp/work/first.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] ||
    fail "the installed crystals wrote no PNG"
(cd "$tmp/work" && echo hello >a.txt && PATH="$prefix/bin:$PATH" resgen -o a.res a.txt &&
    [ "$(PATH="$prefix/bin:$PATH" resread a.res a.txt)" = hello ]) ||
    fail "the installed resgen or resread failed"

# The Debian package, made into this folder.
(cd "$build" && cpack --config CPackConfig.cmake -B "$tmp/deb" >"$tmp/cpack.log" 2>&1) ||
    { cat "$tmp/cpack.log" >&2; fail "cpack failed"; }
deb=$(ls "$tmp"/deb/crystals_*.deb)
depends=$(dpkg-deb -f "$deb" Depends)
for lib in libvulkan1 libc6 libstdc++6 libglfw3; do
    grep -q "\b$lib\b" <<<"$depends" || fail "the package's Depends lacks $lib: $depends"
done
contents=$(dpkg-deb -c "$deb")
for f in ./usr/bin/crystals ./usr/bin/resgen ./usr/bin/resread ./usr/share/man/man1/crystals.1; do
    grep -q " $f\( \|$\)" <<<"$contents" || fail "the package lacks $f"
done
echo "package_install_test: installed, ran from PATH, and packaged ($deb: Depends $depends)"
