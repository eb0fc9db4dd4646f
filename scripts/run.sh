#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine and runs the product: installs missing
# packages, builds with Ninja, then starts the therapist dashboard on the database in the
# user's data folder. Without a display (or while the dashboard is not part of the build)
# it says so and shows the command-line tool instead.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${EGOREACH_BUILD_DIR:-$root/build}"

"$root/scripts/install-dependencies.sh"
cmake -S "$root" -B "$build" -G Ninja
cmake --build "$build"

if [ -x "$build/bin/egoreach" ] && [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec "$build/bin/egoreach" "$@"
fi
if [ -x "$build/bin/egoreach" ]; then
  echo "No display found: the dashboard needs one. Try '$build/bin/egoreach-cli demo' instead."
else
  echo "This build has no dashboard yet; the motion engine and the command line are ready:"
fi
"$build/bin/egoreach-cli" --help
mocap="$root/../shared/mocap/source_animation-boca.bvh"
if [ -f "$mocap" ]; then
  echo
  echo "Example: amplifying the real recording by +3 dB (x2.0):"
  "$build/bin/egoreach-cli" distort --in "$mocap" --out "$build/boca-plus3dB.bvh" --gain-db 3
fi
