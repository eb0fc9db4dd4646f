#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine and runs the product: installs missing
# packages, builds with Ninja, then starts the therapist dashboard on the database in the
# user's data folder, filled with the demonstration clinic on the first run. Without a
# display it says so and shows what to run instead.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${EGOREACH_BUILD_DIR:-$root/build}"

"$root/scripts/install-dependencies.sh"
# Configured as scripts/test.sh configures, so that running one after the other builds once.
cmake -S "$root" -B "$build" -G Ninja -DEGOREACH_WARNINGS_AS_ERRORS=ON
cmake --build "$build"

# The file the dashboard and egoreach-cli open by default (db::default_database_path).
database="${EGOREACH_DB:-${XDG_DATA_HOME:-$HOME/.local/share}/EgoReach/egoreach.sqlite}"
if [ ! -e "$database" ]; then
  echo "First run: creating the demonstration clinic in $database"
  # egoreach-cli demo creates the file, not its folder (the data folder of a new account).
  mkdir -p "$(dirname "$database")"
  EGOREACH_DB="$database" "$build/bin/egoreach-cli" demo
fi

if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec "$build/bin/egoreach" --db "$database" "$@"
fi
cat <<MSG
No display found: the dashboard is a desktop application and needs one (run this script
in a desktop session, or over 'ssh -X'). Meanwhile:
  $build/bin/egoreach-cli patients list --db "$database"
  xvfb-run -a $build/bin/egoreach --db "$database" --screenshot patients.png --page patients
  scripts/screenshots.sh    # renders every main screen into docs/screenshots/
MSG
mocap="$root/../shared/mocap/source_animation-boca.bvh"
if [ -f "$mocap" ]; then
  echo
  echo "Example: amplifying the real recording by +3 dB (x2.0):"
  "$build/bin/egoreach-cli" distort --in "$mocap" --out "$build/boca-plus3dB.bvh" --gain-db 3
fi
