#!/usr/bin/env bash
# Rebuilds every SUMO net of nets/: writes the plain-XML sources with generate_sources.py,
# then runs netconvert on each *.netccfg. Deterministic: same inputs, same bytes (except
# the date in netconvert's header comment).
#   nets/build.sh            rebuild in place (nets/; files whose content is unchanged
#                            are left untouched)
#   nets/build.sh OUTDIR     build into OUTDIR instead
#   nets/build.sh --check    build into a temporary directory and fail if any committed
#                            source or net differs (netconvert's header comment ignored)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}

build_into() {
  local out=$1
  mkdir -p "$out"
  /usr/bin/python3 "$here/generate_sources.py" "$out"
  if [ "$out" != "$here" ]; then
    # Hand-written inputs (configs, signal programs) travel with the generated sources.
    cp "$here"/*.netccfg "$out"/
    for extra in "$here"/*.tll.xml "$here"/*.con.xml; do
      [ -e "$extra" ] && cp "$extra" "$out"/
    done
  fi
  for cfg in "$out"/*.netccfg; do
    (cd "$out" && netconvert --configuration-file "$(basename "$cfg")")
  done
}

strip_header() { sed '/<!-- generated on/,/-->/d' "$1"; }

if [ "${1:-}" = "--check" ]; then
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  build_into "$tmp" >/dev/null
  status=0
  for built in "$tmp"/*.nod.xml "$tmp"/*.edg.xml "$tmp"/*.net.xml; do
    committed="$here/$(basename "$built")"
    if [ ! -e "$committed" ]; then
      echo "nets/build.sh --check: $(basename "$built") is built but not committed" >&2
      status=1
    elif ! cmp -s <(strip_header "$built") <(strip_header "$committed"); then
      echo "nets/build.sh --check: nets/$(basename "$built") differs from what build.sh produces (run nets/build.sh)" >&2
      status=1
    fi
  done
  [ $status -eq 0 ] && echo "nets/build.sh --check: all nets match their sources"
  exit $status
fi

if [ -n "${1:-}" ]; then
  build_into "$1"
  exit 0
fi
# In place: build aside, then replace only the files whose content changed, so that a
# rebuild of unchanged sources leaves the committed files (and their dates) alone.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
build_into "$tmp" >/dev/null
for built in "$tmp"/*.nod.xml "$tmp"/*.edg.xml "$tmp"/*.net.xml; do
  target="$here/$(basename "$built")"
  if [ ! -e "$target" ] || ! cmp -s <(strip_header "$built") <(strip_header "$target"); then
    cp "$built" "$target"
    echo "nets/build.sh: rebuilt nets/$(basename "$built")"
  fi
done
