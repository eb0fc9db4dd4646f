#!/usr/bin/env bash
# Starts a private PostgreSQL server for the database tests (Debian's postgresql package):
# its own cluster in a temporary folder, listening on localhost only, on its own port
# (EGOREACH_PG_PORT, default 55432), trusting local connections. Already running: reused.
# Prints the connection string the tests read from EGOREACH_TEST_PGSQL:
#   host=127.0.0.1;port=55432;user=postgres;dbname=postgres
# Progress and errors go to standard error.
set -euo pipefail

port="${EGOREACH_PG_PORT:-55432}"
data="${EGOREACH_PG_DATA:-${TMPDIR:-/tmp}/egoreach-test-pg-$port}"
bindir="$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -n 1)"
if [ -z "$bindir" ] || [ ! -x "$bindir/initdb" ]; then
  echo "start-test-postgres: PostgreSQL server binaries not found (install package postgresql)" >&2
  exit 1
fi

# The server refuses to run as root: run it as the postgres account then.
run_as=()
user="$(id -un)"
if [ "$(id -u)" -eq 0 ]; then
  run_as=(runuser -u postgres --)
  user=postgres
fi

conninfo="host=127.0.0.1;port=$port;user=$user;dbname=postgres"
if "$bindir/pg_isready" -q -h 127.0.0.1 -p "$port"; then
  echo "start-test-postgres: reusing the server on port $port" >&2
  echo "$conninfo"
  exit 0
fi

if [ ! -s "$data/PG_VERSION" ]; then
  rm -rf "$data"
  mkdir -p "$data"
  [ "${#run_as[@]}" -eq 0 ] || chown postgres:postgres "$data"
  chmod 700 "$data"
  echo "start-test-postgres: creating a cluster in $data" >&2
  "${run_as[@]}" "$bindir/initdb" -D "$data" -U "$user" --auth=trust --encoding=UTF8 \
    --locale=C.UTF-8 >"$data.initdb.log" 2>&1 || {
    cat "$data.initdb.log" >&2
    exit 1
  }
fi

echo "start-test-postgres: starting the server on 127.0.0.1:$port" >&2
"${run_as[@]}" "$bindir/pg_ctl" -D "$data" -l "$data/server.log" -w -t 60 \
  -o "-c listen_addresses=127.0.0.1 -p $port -k $data -c fsync=off" start >&2
echo "$conninfo"
