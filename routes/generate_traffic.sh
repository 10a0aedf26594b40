#!/usr/bin/env bash
# Regenerates the random traffic of the scenarios with SUMO's own randomTrips.py (fixed
# seeds, so the same files come out). Run after nets/build.sh changed a net.
#   routes/generate_traffic.sh           regenerate (files that only differ in their
#                                        header comments are left alone)
#   routes/generate_traffic.sh --check   fail if a committed traffic file is not what
#                                        this script produces (ctest traffic_matches_nets)
set -euo pipefail
check_only=false
[ "${1:-}" = "--check" ] && check_only=true
status=0
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
random_trips=$SUMO_HOME/tools/randomTrips.py
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$here"

strip_header() { sed '/<!-- generated on/,/-->/d' "$1"; }

# trips NET ROUTE_FILE randomTrips-options...: generates aside and replaces ROUTE_FILE only
# when more than its header comments (dates, temporary paths) changed.
trips() {
  local net=$1 out=$2
  shift 2
  (cd "$scratch" && /usr/bin/python3 "$random_trips" --net-file "$here/../nets/$net.net.xml" \
    --route-file "$out" --output-trip-file "$out.trips.xml" --seed 42 "$@" >/dev/null)
  if [ ! -e "$out" ] || ! cmp -s <(strip_header "$scratch/$out") <(strip_header "$out"); then
    if $check_only; then
      echo "routes/generate_traffic.sh --check: routes/$out differs from what the script produces (run routes/generate_traffic.sh)" >&2
      status=1
      return
    fi
    cp "$scratch/$out" "$out"
    echo "$out: regenerated"
  fi
  echo "$out: $(grep -c '<vehicle ' "$out") vehicles"
}

# scurve-traffic: faster-than-the-ego drivers (speedFactor ~1.2) that keep right eagerly,
# entering at the west end and the on-ramp, leaving at the east end or the off-ramps.
scurve_attrs='departLane="random" departSpeed="max" speedFactor="normc(1.2,0.1,0.8,1.5)" lcKeepRight="5"'
# A burst at t = 0.1-1.1 s anywhere on the road, so the ego meets traffic ahead at once...
trips scurve-traffic scurve-traffic.prefill.rou.xml --begin 0.1 --end 1.1 --period 0.015 \
  --random-departpos --prefix pre --vehicle-class passenger --trip-attributes "$scurve_attrs"
# ...then a steady stream from the fringe (about 5000 vehicles/h).
trips scurve-traffic scurve-traffic.traffic.rou.xml --begin 1 --end 600 --period 0.7 \
  --fringe-factor 10 --prefix car --vehicle-class passenger --trip-attributes "$scurve_attrs"

# town: heavy traffic of default SUMO cars (speedDev 0.1) on random trips of at least
# 300 m; a burst of 200 anywhere at t = 0.1-1.1 s, then one every 0.4 s (9000/h).
town_attrs='departLane="best" departSpeed="max"'
trips town town.prefill.rou.xml --begin 0.1 --end 1.1 --period 0.005 --random-departpos \
  --min-distance 300 --prefix pre --trip-attributes "$town_attrs"
trips town town.traffic.rou.xml --begin 1 --end 900 --period 0.4 --min-distance 300 \
  --prefix car --trip-attributes "$town_attrs"
exit $status
