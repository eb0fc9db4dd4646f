#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine and runs every test:
# installs missing packages, configures and builds with Ninja (warnings as errors),
# then runs CTest. Exits non-zero when anything fails.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${EGOREACH_BUILD_DIR:-$root/build}"

"$root/scripts/install-dependencies.sh"
cmake -S "$root" -B "$build" -G Ninja -DEGOREACH_WARNINGS_AS_ERRORS=ON
cmake --build "$build"
EGOREACH_TEST_PGSQL="$("$root/scripts/start-test-postgres.sh")"; export EGOREACH_TEST_PGSQL
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 900
