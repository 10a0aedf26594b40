#!/usr/bin/env bash
# Random traffic for the real-world scenarios (nets copied from $SUMO_HOME/tools by
# nets/import_sumo_tools.sh) with SUMO's own randomTrips.py and duarouter, fixed seeds.
# The output is not committed: CMake runs this at build time (target
# sumo_tools_scenarios). The header comments that randomTrips and duarouter write (dates,
# temporary paths) are removed, so the same nets give the same bytes every time.
#   routes/generate_sumo_tools_traffic.sh            write routes/generated/
#   routes/generate_sumo_tools_traffic.sh OUTDIR     write into OUTDIR instead
#   routes/generate_sumo_tools_traffic.sh --list     print the files it writes (for CMake)
#   routes/generate_sumo_tools_traffic.sh --check    generate twice aside and fail unless
#                                                    both equal routes/generated/ byte for
#                                                    byte (ctest sumo_tools_traffic_deterministic)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
random_trips=$SUMO_HOME/tools/randomTrips.py
nets=$here/../nets/sumo-tools
list_only=false

# trips OUTDIR NET FILE randomTrips-options...: writes OUTDIR/FILE (written aside, then
# renamed, so that an interrupted run leaves no half-written file).
trips() {
  local out=$1 net=$2 file=$3
  shift 3
  if $list_only; then
    echo "$out/$file"
    return
  fi
  local scratch
  scratch=$(mktemp -d)
  (cd "$scratch" && /usr/bin/python3 "$random_trips" --net-file "$nets/$net.net.xml" \
    --route-file "$file" --output-trip-file trips.xml --seed 42 "$@" >/dev/null)
  sed '/<!-- generated on/,/-->/d' "$scratch/$file" >"$out/$file.tmp"
  rm -rf "$scratch"
  mv "$out/$file.tmp" "$out/$file"
}

generate_into() {
  local out=$1
  $list_only || mkdir -p "$out"
  # osm-town (game/DRT): default SUMO cars on random trips
  # of at least 300 m; a burst of 250 anywhere at t = 0.1-1.1 s (the town starts full),
  # then one every second from anywhere (3600/h).
  local town_attrs='departLane="best" departSpeed="max"'
  trips "$out" osm-town osm-town.prefill.rou.xml --begin 0.1 --end 1.1 --period 0.004 \
    --random-departpos --min-distance 300 --prefix pre --vehicle-class passenger \
    --trip-attributes "$town_attrs"
  trips "$out" osm-town osm-town.traffic.rou.xml --begin 1 --end 900 --period 1.0 \
    --min-distance 300 --prefix car --vehicle-class passenger --trip-attributes "$town_attrs"

  # braunschweig (game/bs3d): the same kind of traffic, lighter (14 km of roads): a burst of
  # 100, then one every 1.5 s (2400/h).
  trips "$out" braunschweig braunschweig.prefill.rou.xml --begin 0.1 --end 1.1 --period 0.01 \
    --random-departpos --min-distance 300 --prefix pre --vehicle-class passenger \
    --trip-attributes "$town_attrs"
  trips "$out" braunschweig braunschweig.traffic.rou.xml --begin 1 --end 900 --period 1.5 \
    --min-distance 300 --prefix car --vehicle-class passenger --trip-attributes "$town_attrs"

  # a10kw (game/A10KW): the >= 1000-vehicle scenario. Motorway traffic as in SUMO's own
  # A10KW/build.sh (trip ends drawn with weight speed^100: motorway to motorway through
  # the junction's ramps): a burst of ~600 already driving at t = 0.1-1.1 s, then one every
  # 0.3 s (12000/h) entering at the fringe; and town traffic (speed^3), one every 3 s.
  local motorway_attrs='departLane="best" departSpeed="max"'
  trips "$out" a10kw a10kw.prefill.rou.xml --begin 0.1 --end 1.1 --period 0.001 \
    --random-departpos --min-distance 300 --speed-exponent 100 --prefix pre \
    --vehicle-class passenger --trip-attributes "$motorway_attrs"
  trips "$out" a10kw a10kw.traffic.rou.xml --begin 1 --end 900 --period 0.3 \
    --min-distance 300 --speed-exponent 100 --fringe-factor 1000 --fringe-threshold 0 \
    --prefix car --vehicle-class passenger --trip-attributes "$motorway_attrs"
  trips "$out" a10kw a10kw.town.rou.xml --begin 1 --end 900 --period 3 \
    --min-distance 300 --speed-exponent 3 --prefix town --vehicle-class passenger \
    --trip-attributes "$motorway_attrs"

  # spreewaldring (game/racing): racers (vClass vip: the only class the track allows) on
  # random trips, SUMO's default speed spread; 20 on the track at once, then one every 5 s.
  local racer_attrs='departLane="best" departSpeed="max"'
  trips "$out" spreewaldring spreewaldring.prefill.rou.xml --begin 0.1 --end 1.1 --period 0.05 \
    --random-departpos --prefix pre --vehicle-class vip --vclass vip --trip-attributes "$racer_attrs"
  trips "$out" spreewaldring spreewaldring.traffic.rou.xml --begin 1 --end 900 --period 5 \
    --prefix car --vehicle-class vip --vclass vip --trip-attributes "$racer_attrs"
}

if [ "${1:-}" = "--list" ]; then
  list_only=true
  generate_into "$here/generated"
  exit 0
fi
if [ "${1:-}" = "--check" ]; then
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  generate_into "$tmp/a"
  generate_into "$tmp/b"
  status=0
  for file in "$tmp"/a/*.rou.xml; do
    name=$(basename "$file")
    if ! cmp -s "$file" "$tmp/b/$name"; then
      echo "routes/generate_sumo_tools_traffic.sh --check: two runs gave different $name" >&2
      status=1
    elif ! cmp -s "$file" "$here/generated/$name"; then
      echo "routes/generate_sumo_tools_traffic.sh --check: routes/generated/$name is not what the script makes (rebuild: cmake --build build)" >&2
      status=1
    fi
  done
  [ $status -eq 0 ] && echo "routes/generate_sumo_tools_traffic.sh --check: generated traffic is deterministic and up to date"
  exit $status
fi
generate_into "${1:-$here/generated}"
