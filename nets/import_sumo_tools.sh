#!/usr/bin/env bash
# Copies the real-world networks that Debian's sumo-tools ships under $SUMO_HOME/tools into
# nets/sumo-tools/ (ignored by git: the repository stays small; CMake runs this at build
# time, target sumo_tools_scenarios). The nets are copied byte for byte, so the result is
# deterministic; see nets/README.md for their origin and licences.
#   nets/import_sumo_tools.sh            import into nets/sumo-tools/
#   nets/import_sumo_tools.sh OUTDIR     import into OUTDIR instead
#   nets/import_sumo_tools.sh --list     print source:target pairs (CMake's dependencies)
#   nets/import_sumo_tools.sh --check    fail unless nets/sumo-tools/ holds exact copies
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
tools=${SUMO_HOME:-/usr/share/sumo}/tools

# Our name : path under $SUMO_HOME/tools.
nets=(
  "osm-town:game/DRT/osm.net.xml"
  "braunschweig:game/bs3d/bs.net.xml"
  "spreewaldring:game/racing/spreewaldring.net.xml"
  "a10kw:game/A10KW/osm.net.xml"
)

mode=import
case "${1:-}" in
  --list) mode=list; shift ;;
  --check) mode=check; shift ;;
esac
out=${1:-$here/sumo-tools}
[ $mode = import ] && mkdir -p "$out"
status=0
for entry in "${nets[@]}"; do
  source=$tools/${entry#*:}
  target=$out/${entry%%:*}.net.xml
  if [ $mode = list ]; then
    echo "$source:$target"
  elif [ ! -r "$source" ]; then
    echo "nets/import_sumo_tools.sh: $source is missing (install Debian's sumo-tools, or set SUMO_HOME)" >&2
    exit 1
  elif [ $mode = check ]; then
    if ! cmp -s "$source" "$target"; then
      echo "nets/import_sumo_tools.sh --check: $target is not a copy of $source (rebuild: cmake --build build)" >&2
      status=1
    fi
  else
    # Written aside and renamed: an interrupted import leaves no half-written net. Always
    # rewritten, so that the copy is newer than its source for make.
    cp "$source" "$target.tmp"
    mv "$target.tmp" "$target"
  fi
done
exit $status
