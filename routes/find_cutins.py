#!/usr/bin/python3
"""Lists the lane changes into the ego's lane just ahead of it (cut-ins) in a SUMO run.

    sumo -c routes/scurve-traffic.sumocfg --seed 42 --fcd-output fcd.xml \\
         --lanechange-output lc.xml
    routes/find_cutins.py fcd.xml lc.xml [--ego ego] [--ahead-m 60]

Works for `inlane sim` runs too (pass the two outputs after `--`). Distances are front
bumper to front bumper along the lane. Python standard library only.
"""
import argparse
import sys
import xml.etree.ElementTree as ET


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("fcd", help="SUMO --fcd-output file")
    parser.add_argument("lanechanges", help="SUMO --lanechange-output file")
    parser.add_argument("--ego", default="ego", help="id of the ego vehicle (default ego)")
    parser.add_argument("--ahead-m", type=float, default=60.0,
                        help="count changes at most this far ahead of the ego (default 60)")
    args = parser.parse_args()
    try:
        ego_at = {}  # time (0.1 s ticks) -> (lane, pos)
        for step in ET.parse(args.fcd).getroot().iter("timestep"):
            for vehicle in step.iter("vehicle"):
                if vehicle.get("id") == args.ego:
                    ego_at[round(float(step.get("time")) * 10)] = (vehicle.get("lane"),
                                                                   float(vehicle.get("pos")))
        changes = list(ET.parse(args.lanechanges).getroot().iter("change"))
    except (OSError, ET.ParseError) as error:
        sys.exit(f"find_cutins.py: {error}")
    count = 0
    for change in changes:
        tick = round(float(change.get("time")) * 10)
        if change.get("id") == args.ego or tick not in ego_at:
            continue
        lane, pos = ego_at[tick]
        ahead_m = float(change.get("pos")) - pos
        if change.get("to") == lane and 0.0 < ahead_m <= args.ahead_m:
            count += 1
            print(f"t={float(change.get('time')):.1f} s  {change.get('id')} into {lane} "
                  f"{ahead_m:.1f} m ahead of {args.ego} ({change.get('reason')})")
    print(f"{count} cut-in(s) within {args.ahead_m:g} m ahead of {args.ego}")


if __name__ == "__main__":
    main()
