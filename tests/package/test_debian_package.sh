#!/usr/bin/env bash
# The Debian package as a user gets it: `cpack -G DEB` in the build folder, lintian without
# errors nor any hardening tag (even informational), the desktop entry and the AppStream
# metainfo valid, every run-time dependency declared, no RPATH; then `apt-get install
# ./egoreach_*.deb`, the installed programs run from /usr (a demonstration clinic, its check,
# a headless session, a session on the installed simulated OpenXR runtime, a dashboard
# screenshot), and `apt-get purge` leaves nothing of it. A package left installed by an
# earlier failed run is removed first.
# Usage: test_debian_package.sh BUILD_DIR CPACK VERSION
set -euo pipefail
build="$1" cpack="$2" version="$3"

if [ "$(id -u)" -ne 0 ]; then
  echo "SKIP: installing the package needs root (CI runs as root)"
  exit 77
fi

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
step() { echo "--- $*"; }

purge() {
  if dpkg-query -W -f='${Status}' egoreach 2>/dev/null | grep -q "installed"; then
    DEBIAN_FRONTEND=noninteractive apt-get purge -y -qq egoreach >/dev/null
  fi
}
work="$(mktemp -d)"
trap 'purge; rm -rf "$work"' EXIT
step "removing any egoreach package left installed"
purge
for program in egoreach egoreach-cli egoreach-play; do
  [ ! -e "/usr/bin/$program" ] || fail "/usr/bin/$program exists without the package: not ours to replace"
done

step "cpack -G DEB"
cd "$build"
rm -f egoreach_*.deb
"$cpack" -G DEB >"$work/cpack.log" 2>&1 || { cat "$work/cpack.log"; fail "cpack -G DEB failed"; }
debs=(egoreach_*.deb)
[ "${#debs[@]}" -eq 1 ] && [ -f "${debs[0]}" ] || fail "expected one egoreach_*.deb, found: ${debs[*]}"
deb="$build/${debs[0]}"
[ "$(dpkg-deb -f "$deb" Package)" = egoreach ] || fail "package name is not egoreach"
[ "$(dpkg-deb -f "$deb" Version)" = "$version" ] || fail "package version is not $version"

step "dependencies"
depends="$(dpkg-deb -f "$deb" Depends)"
echo "Depends: $depends"
for dependency in libqt6sql6-sqlite qt6-qpa-plugins libopenxr-loader1 libqt6widgets6 libsqlite3-0; do
  grep -Eq "(^|, )$dependency( |,|$)" <<<"$depends" || fail "Depends lacks $dependency"
done
grep -q libqt6sql6-psql <<<"$(dpkg-deb -f "$deb" Recommends)" || fail "Recommends lacks libqt6sql6-psql"

step "lintian"
lintian --fail-on error --display-info --allow-root "$deb" | tee "$work/lintian.log" ||
  fail "lintian reports errors"
grep -q '^E:' "$work/lintian.log" && fail "lintian reports errors"
grep ' hardening-' "$work/lintian.log" && fail "binaries built without Debian's hardening"

step "contents: desktop entry, metainfo, icons, man pages, no RPATH"
dpkg-deb -x "$deb" "$work/root"
share="$work/root/usr/share"
desktop-file-validate "$share/applications/org.egoreach.EgoReach.desktop" ||
  fail "desktop-file-validate"
appstreamcli validate --no-net "$share/metainfo/org.egoreach.EgoReach.metainfo.xml" ||
  fail "appstreamcli validate"
for size in 16 32 48 64 128 256; do
  png="$share/icons/hicolor/${size}x${size}/apps/org.egoreach.EgoReach.png"
  file "$png" | grep -q "PNG image data, $size x $size" || fail "no ${size}x${size} PNG icon"
done
[ -f "$share/icons/hicolor/scalable/apps/org.egoreach.EgoReach.svg" ] || fail "no SVG icon"
for page in egoreach egoreach-cli egoreach-play; do
  man -l "$share/man/man1/$page.1.gz" 2>&1 >/dev/null | grep . && fail "man page $page.1 has warnings"
  zcat "$share/man/man1/$page.1.gz" | grep -q "EgoReach $version" || fail "$page.1 lacks the version"
done
while IFS= read -r -d '' elf; do
  if file "$elf" | grep -q ELF && readelf -d "$elf" | grep -Eq 'RPATH|RUNPATH'; then
    fail "$elf has an RPATH: $(readelf -d "$elf" | grep -E 'RPATH|RUNPATH')"
  fi
done < <(find "$work/root" -type f -print0)

step "apt-get install ./$(basename "$deb")"
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$deb" >"$work/apt.log" 2>&1 ||
  { cat "$work/apt.log"; fail "apt-get install"; }
dpkg -L egoreach >"$work/files"

# The installed programs, on their own: nothing from the build or the test environment.
unset EGOREACH_INSTRUMENTS_DIR EGOREACH_DB XR_RUNTIME_JSON
run() { HOME="$work/home" XDG_DATA_HOME= XDG_CONFIG_HOME= "$@"; }
mkdir -p "$work/home"
clinic="$work/clinic.sqlite"

step "egoreach-cli --version"
[ "$(run /usr/bin/egoreach-cli --version)" = "egoreach $version" ] || fail "--version"

step "egoreach-cli demo"
run /usr/bin/egoreach-cli demo --db "$clinic" >"$work/demo.log" || { cat "$work/demo.log"; fail "demo"; }
step "egoreach-cli db check"
run /usr/bin/egoreach-cli db check --db "$clinic" | tee "$work/check.log"
grep -q "^ok " "$work/check.log" || fail "db check"

step "egoreach-cli instruments list (the installed definitions)"
installed="$(ls /usr/share/egoreach/instruments/*.instrument | wc -l)"
[ "$installed" -gt 0 ] || fail "no instrument definitions installed"
[ "$(run /usr/bin/egoreach-cli instruments list | wc -l)" -eq "$installed" ] ||
  fail "instruments list does not list the $installed installed definitions"

step "egoreach-play --headless"
run /usr/bin/egoreach-play --headless --game reaching --db "$clinic" --patient 1 --trials 3 \
  >"$work/headless.log" || { cat "$work/headless.log"; fail "egoreach-play --headless"; }
[ "$(grep -c '^committed trial' "$work/headless.log")" -eq 3 ] || fail "headless: not 3 trials"

step "egoreach-play --xr on the installed simulated runtime"
# The in-headset calibration takes 2,160 frames (24 s at 90 Hz) before the session; free
# pacing runs them on the runtime's virtual clock.
XR_RUNTIME_JSON=/usr/share/egoreach/egoreach-simxr.json EGOREACH_SIMXR_FRAMES=5000 \
  EGOREACH_SIMXR_PACING=free \
  run xvfb-run -a -s "-screen 0 1280x1024x24" /usr/bin/egoreach-play --xr --game self-touch \
  --db "$clinic" --patient 1 --trials 2 >"$work/xr.log" 2>&1 ||
  { cat "$work/xr.log"; fail "egoreach-play --xr"; }
[ "$(grep -c '^committed trial' "$work/xr.log")" -eq 2 ] || { cat "$work/xr.log"; fail "xr: not 2 trials"; }

step "egoreach --screenshot (Qt's platform plug-ins and SQLite driver)"
run xvfb-run -a -s "-screen 0 1280x1024x24" /usr/bin/egoreach --db "$clinic" \
  --screenshot "$work/patients.png" --page patients >"$work/dashboard.log" 2>&1 ||
  { cat "$work/dashboard.log"; fail "egoreach --screenshot"; }
file "$work/patients.png" | grep -q "PNG image data" || fail "no dashboard screenshot"

step "apt-get purge egoreach"
DEBIAN_FRONTEND=noninteractive apt-get purge -y -qq egoreach >/dev/null
dpkg-query -W egoreach >/dev/null 2>&1 && fail "dpkg still knows egoreach"
while IFS= read -r path; do
  [ -d "$path" ] || [ ! -e "$path" ] || fail "$path left after purge"
done <"$work/files"
for dir in /usr/lib/egoreach /usr/share/egoreach /usr/share/doc/egoreach; do
  [ ! -e "$dir" ] || fail "$dir left after purge"
done
echo "PASS"
