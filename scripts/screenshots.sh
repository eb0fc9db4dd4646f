#!/usr/bin/env bash
# Renders the dashboard's main screens into docs/screenshots/ (egoreach --screenshot under
# Xvfb) on a freshly generated demonstration clinic, so that they are the same on every
# machine. Needs a build (scripts/run.sh or scripts/test.sh) and xvfb-run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${EGOREACH_BUILD_DIR:-$root/build}"
out="$root/docs/screenshots"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

"$build/bin/egoreach-cli" demo --db "$work/clinic.sqlite" >/dev/null
mkdir -p "$out"
for page in patients patient calibration program progress scores session admin admin-database \
  questionnaires; do
  # English, whatever the machine's language.
  LANG=C.UTF-8 LC_ALL=C.UTF-8 xvfb-run -a -s "-screen 0 1280x1024x24" \
    "$build/bin/egoreach" --db "$work/clinic.sqlite" --screenshot "$out/$page.png" --page "$page"
  echo "$out/$page.png"
done
