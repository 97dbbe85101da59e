#!/usr/bin/env bash
# Packaging test (CTest label "packaging"): builds the DEB and TGZ with cpack from an already
# configured build tree, checks the .deb's file list and Depends, unpacks it into a scratch
# root and runs the installed augmap-cli and augmap (offscreen) from there; then the same
# for the relocatable tarball.
#
# usage: test_package.sh BUILD_DIR SOURCE_DIR VERSION [CMAKE [CPACK]]
# Set AUGMAP_KEEP_PKGTEST=1 to keep the scratch folder for a look afterwards.
set -euo pipefail

if [ $# -lt 3 ]; then
    echo "usage: $0 BUILD_DIR SOURCE_DIR VERSION [CMAKE [CPACK]]" >&2
    exit 2
fi
BUILD=$(cd "$1" && pwd)
SRC=$(cd "$2" && pwd)
VERSION=$3
CMAKE=${4:-cmake}
CPACK=${5:-cpack}

failures=0
fail() { echo "FAIL: $*" >&2; exit 1; }         # stop: later steps need this one
check_fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }  # note and go on
step() { echo "-- $*"; }
show() { echo "---- $1 (last 40 lines) ----" >&2; tail -n 40 "$1" >&2; echo "----" >&2; }

for tool in dpkg-deb dpkg-query dpkg file tar readelf desktop-file-validate appstreamcli timeout; do
    command -v "$tool" >/dev/null ||
        fail "'$tool' is not installed: run scripts/install-deps.sh (it installs what packaging needs)"
done

WORK=$(mktemp -d "${TMPDIR:-/tmp}/augmap-pkgtest.XXXXXX")
WORK=$(realpath "$WORK")
if [ "${AUGMAP_KEEP_PKGTEST:-0}" = 1 ]; then
    echo "scratch folder kept: $WORK"
else
    trap 'rm -rf "$WORK"' EXIT
fi

# 1. Build what the packages contain (a no-op when the tree is up to date): cpack only
#    re-runs the install step, which fails on binaries that were never built.
step "building augmap, augmap-cli and the icon in $BUILD"
if ! "$CMAKE" --build "$BUILD" --target augmap augmap-cli augmap_icon_png >"$WORK/build.log" 2>&1; then
    show "$WORK/build.log"
    fail "building the packaged targets failed (no target augmap_icon_png means rsvg-convert was" \
         "missing at configure time: run scripts/install-deps.sh and re-run cmake)"
fi

# 2. cpack, into the scratch folder so the build tree's own packages are left alone.
step "cpack -G DEB;TGZ"
if ! (cd "$WORK" && "$CPACK" --config "$BUILD/CPackConfig.cmake" -G "DEB;TGZ" -B "$WORK/out") \
        >"$WORK/cpack.log" 2>&1; then
    show "$WORK/cpack.log"
    fail "cpack failed"
fi
ARCH=$(dpkg --print-architecture)
DEB=$WORK/out/augmap_${VERSION}_${ARCH}.deb
TGZ=$WORK/out/augmap-${VERSION}-Linux.tar.gz
[ -f "$DEB" ] || fail "cpack made no $(basename "$DEB"); it made: $(ls "$WORK/out" | tr '\n' ' ')"
[ -f "$TGZ" ] || fail "cpack made no $(basename "$TGZ"); it made: $(ls "$WORK/out" | tr '\n' ' ')"

# 3. The .deb's file list.
step "dpkg-deb -c $(basename "$DEB")"
dpkg-deb -c "$DEB" >"$WORK/contents.txt"
awk '{print $6}' "$WORK/contents.txt" | sed 's|^\./|/|; s|/$||' >"$WORK/paths.txt"
expected=(
    /usr/bin/augmap
    /usr/bin/augmap-cli
    /usr/share/applications/augmap.desktop
    /usr/share/metainfo/io.github.augmap.augmap.metainfo.xml
    /usr/share/icons/hicolor/scalable/apps/augmap.svg
    /usr/share/icons/hicolor/256x256/apps/augmap.png
    /usr/share/doc/augmap/copyright
)
for s in "$SRC"/resources/scenarios/*.json; do
    expected+=("/usr/share/augmap/scenarios/$(basename "$s")")
done
for p in "${expected[@]}"; do
    grep -qxF "$p" "$WORK/paths.txt" || check_fail "the .deb lacks $p"
done
for b in augmap augmap-cli; do
    grep -qE "^-rwxr-xr-x root/root .* \./usr/bin/$b\$" "$WORK/contents.txt" ||
        check_fail "/usr/bin/$b is not an executable owned by root/root in the .deb"
done
# Nothing outside the expected folders: a static library, a header or a /usr/local path
# would mean a stray install() rule. Update this list if a new kind of file is meant to ship.
unexpected=$(grep -vE '^/usr(/bin(/augmap|/augmap-cli)?|/share(/applications(/augmap\.desktop)?|/metainfo(/io\.github\.augmap\.augmap\.metainfo\.xml)?|/icons(/hicolor(/scalable(/apps(/augmap\.svg)?)?|/256x256(/apps(/augmap\.png)?)?)?)?|/augmap(/scenarios(/.*\.json|/[^/]+)?)?|/doc(/augmap(/copyright)?)?)?)?$' \
    "$WORK/paths.txt" || true)
[ -z "$unexpected" ] || check_fail "unexpected files in the .deb (stray install() rule?):
$unexpected"

# 4. Control fields.
step "dpkg-deb -f (Package, Version, Architecture, Depends)"
field() { dpkg-deb -f "$DEB" "$1"; }
[ "$(field Package)" = augmap ] || check_fail "Package is '$(field Package)', not augmap"
[ "$(field Version)" = "$VERSION" ] ||
    check_fail "Version is '$(field Version)', not the project version $VERSION"
[ "$(field Architecture)" = "$ARCH" ] || check_fail "Architecture is '$(field Architecture)', not $ARCH"
DEPENDS=$(field Depends)
echo "   Depends: $DEPENDS"
dep_names=$(echo "$DEPENDS" | tr ',|' '\n\n' | sed 's/(.*)//; s/[[:space:]]//g' | grep -v '^$' | sort -u)
# A here-string, not `echo | grep -q`: grep -q stops at the first match, and under pipefail the
# echo's SIGPIPE on the lines after it failed the check now and then (once in CI, 2026-12-18).
has_dep() { grep -qxF "$1" <<<"$dep_names"; }
# Found by CPACK_DEBIAN_PACKAGE_SHLIBDEPS from the binaries' libraries.
for lib in libqt6core6 libqt6gui6 libqt6qml6 libqt6quick6 libc6 libstdc++6; do
    has_dep "$lib" || check_fail "Depends lacks $lib (is CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON?)"
done
# Not found by dpkg-shlibdeps: the QML modules the UI imports, listed by hand in
# packaging/CMakeLists.txt. Debian names the package of module A.B.C qml6-module-a-b-c.
while read -r module file; do
    pkg="qml6-module-$(echo "$module" | tr 'A-Z.' 'a-z-')"
    has_dep "$pkg" || check_fail "$(basename "$file") (and maybe others) imports $module: add $pkg" \
        "to CPACK_DEBIAN_PACKAGE_DEPENDS in packaging/CMakeLists.txt"
done < <(grep -HE '^[[:space:]]*import[[:space:]]+[A-Za-z]' "$SRC"/qml/*.qml |
         sed -E 's|^([^:]*):[[:space:]]*import[[:space:]]+([A-Za-z0-9_.]+).*|\2 \1|' |
         grep -v '^Augmap\.' | sort -u -k1,1)
# Every dependency must be a package this system has, in a version that satisfies it: a
# misspelt name would make the .deb uninstallable. (One dpkg-query for all of them.)
declare -A installed=()
while read -r name status version; do
    [ "$status" = installed ] && installed[$name]=$version
done < <(dpkg-query -W -f='${Package} ${db:Status-Status} ${Version}\n' $dep_names 2>/dev/null || true)
# Virtual packages (e.g. qt6-websockets-abi, which shlibdeps takes from a symbols file) count as
# installed in the version their installed provider gives them.
while read -r provides; do
    IFS=',' read -ra provided <<<"$provides"
    for p in "${provided[@]}"; do
        pname=$(echo "$p" | sed 's/(.*)//; s/[[:space:]]//g')
        pver=$(echo "$p" | sed -n 's/.*(= *\(.*\)).*/\1/p')
        [ -n "$pname" ] && [ -z "${installed[$pname]:-}" ] && installed[$pname]=${pver:-0}
    done
done < <(dpkg-query -W -f='${db:Status-Status} ${Provides}\n' 2>/dev/null |
         sed -n 's/^installed //p' | grep -v '^$')
IFS=',' read -ra clauses <<<"$DEPENDS"
for clause in "${clauses[@]}"; do
    ok=0
    IFS='|' read -ra alts <<<"$clause"
    for alt in "${alts[@]}"; do
        name=$(echo "$alt" | sed 's/(.*)//; s/[[:space:]]//g')
        constraint=$(echo "$alt" | sed -n 's/.*(\(.*\)).*/\1/p')
        have=${installed[$name]:-}
        [ -n "$have" ] || continue
        if [ -n "$constraint" ]; then
            read -r op ver <<<"$constraint"
            dpkg --compare-versions "$have" "$op" "$ver" || continue
        fi
        ok=1
    done
    [ $ok = 1 ] || check_fail "Depends '$(echo "$clause" | xargs)' is not satisfied on this system" \
        "(misspelt package name, or scripts/install-deps.sh lacks it)"
done

# 5. Unpack into a scratch root and look at the files.
ROOT=$WORK/root
step "dpkg-deb -x into $ROOT"
dpkg-deb -x "$DEB" "$ROOT"
for b in augmap augmap-cli; do
    grep -q '^ELF' <<<"$(file -b "$ROOT/usr/bin/$b")" || check_fail "$ROOT/usr/bin/$b is not an ELF executable"
    runpath=$(readelf -d "$ROOT/usr/bin/$b" | grep -E 'R(UN)?PATH' || true)
    case "$runpath" in *"$BUILD"* | *"$SRC"*)
        check_fail "/usr/bin/$b has a build-tree RUNPATH: $runpath" ;;
    esac
done
grep -q 'PNG image data, 256 x 256' <<<"$(file -b "$ROOT/usr/share/icons/hicolor/256x256/apps/augmap.png")" ||
    check_fail "augmap.png is not a 256 x 256 PNG: $(file -b "$ROOT/usr/share/icons/hicolor/256x256/apps/augmap.png")"
desktop-file-validate "$ROOT/usr/share/applications/augmap.desktop" >"$WORK/desktop.log" 2>&1 &&
    [ ! -s "$WORK/desktop.log" ] ||
    { show "$WORK/desktop.log"; check_fail "desktop-file-validate rejects augmap.desktop"; }
METAINFO=$ROOT/usr/share/metainfo/io.github.augmap.augmap.metainfo.xml
appstreamcli validate --no-net "$METAINFO" >"$WORK/metainfo.log" 2>&1 ||
    { show "$WORK/metainfo.log"; check_fail "appstreamcli validate rejects the metainfo"; }
newest=$(grep -o '<release [^>]*version="[^"]*"' "$METAINFO" | head -n 1 | sed 's/.*version="//; s/"$//')
[ "$newest" = "$VERSION" ] || check_fail "the metainfo's newest <release> is '$newest', not $VERSION:" \
    "add a release entry to packaging/io.github.augmap.augmap.metainfo.xml"

# 6. The installed binaries.
step "installed --version"
for b in augmap augmap-cli; do
    got=$("$ROOT/usr/bin/$b" --version 2>&1 || true)
    [ "$got" = "$b $VERSION" ] || check_fail "'$b --version' printed '$got', not '$b $VERSION'"
done

# The exe-relative scenario folder must be found, and first: an unknown name lists the
# folders searched, in order.
step "installed augmap-cli finds <root>/usr/share/augmap/scenarios"
"$ROOT/usr/bin/augmap-cli" run --scenario augmap-pkgtest-no-such-scenario --out "$WORK/none" \
    >"$WORK/search.log" 2>&1 && check_fail "an unknown scenario did not fail"
grep -qF "(searched: $ROOT/usr/share/augmap/scenarios" "$WORK/search.log" ||
    { show "$WORK/search.log"; check_fail "augmap-cli does not look in $ROOT/usr/share/augmap/scenarios first"; }

step "installed augmap-cli run --scenario lab --mapper odometry"
if timeout 60 "$ROOT/usr/bin/augmap-cli" run --scenario lab --mapper odometry --out "$WORK/run-deb" \
        --quiet >"$WORK/cli.log" 2>&1; then
    for f in map.yaml map.pgm trajectory.txt metrics.json; do
        [ -s "$WORK/run-deb/$f" ] || check_fail "augmap-cli run wrote no $f"
    done
else
    show "$WORK/cli.log"
    check_fail "the installed augmap-cli run --scenario lab failed"
fi

step "installed augmap offscreen --quit-after 3"
# QML_IMPORT_TRACE lists every qmldir the engine reads; the system ones must all belong to a
# package in Depends.
rc=0
QT_QPA_PLATFORM=offscreen QML_IMPORT_TRACE=1 timeout 30 \
    "$ROOT/usr/bin/augmap" --scenario lab --mapper odometry --quit-after 3 >"$WORK/gui.log" 2>&1 || rc=$?
if [ $rc -ne 0 ]; then
    grep -v '^qt.qml.import' "$WORK/gui.log" >"$WORK/gui-errors.log" || true
    show "$WORK/gui-errors.log"
    check_fail "the installed augmap exited with $rc (124: did not quit after 3 s)"
fi
grep -oE '"/[^"]*/qmldir"' "$WORK/gui.log" | tr -d '"' | grep -vF "$ROOT/" | sort -u \
    >"$WORK/qmldirs.txt" || true
if [ ! -s "$WORK/qmldirs.txt" ]; then
    check_fail "augmap read no system QML module (no QML_IMPORT_TRACE output?)"
else
    # "pkg[:arch]: path" per owned path, in one dpkg-query.
    dpkg-query -S $(cat "$WORK/qmldirs.txt") 2>/dev/null | sed -E 's/^([^:,]+)(:[^:]+)?: /\1 /' \
        >"$WORK/owners.txt" || true
    while read -r qmldir; do
        grep -q " $qmldir\$" "$WORK/owners.txt" ||
            check_fail "augmap loaded $qmldir, which no Debian package owns"
    done <"$WORK/qmldirs.txt"
    for owner in $(awk '{print $1}' "$WORK/owners.txt" | sort -u); do
        has_dep "$owner" || check_fail "augmap reads QML modules from $owner" \
            "($(awk -v o="$owner" '$1 == o {print $2; exit}' "$WORK/owners.txt"), ...):" \
            "add $owner to CPACK_DEBIAN_PACKAGE_DEPENDS in packaging/CMakeLists.txt"
    done
fi

# 7. The tarball: relocatable, runs from where it is unpacked.
step "TGZ $(basename "$TGZ")"
top=augmap-${VERSION}-Linux
tar -tzf "$TGZ" | sed 's|/$||' >"$WORK/tgz.txt"
for p in bin/augmap bin/augmap-cli share/augmap/scenarios/lab.json share/applications/augmap.desktop; do
    grep -qxF "$top/$p" "$WORK/tgz.txt" || check_fail "the tarball lacks $top/$p"
done
mkdir "$WORK/tgz"
tar -xzf "$TGZ" -C "$WORK/tgz"
if ! timeout 60 "$WORK/tgz/$top/bin/augmap-cli" run --scenario lab --mapper odometry \
        --out "$WORK/run-tgz" --quiet >"$WORK/cli-tgz.log" 2>&1; then
    show "$WORK/cli-tgz.log"
    check_fail "augmap-cli from the unpacked tarball failed on the lab scenario"
fi

if [ $failures -ne 0 ]; then
    echo "packaging test: $failures check(s) failed" >&2
    exit 1
fi
echo "packaging test: OK ($(basename "$DEB"), $(basename "$TGZ"))"
