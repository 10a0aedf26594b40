#!/usr/bin/env python3
"""check_vehicle.py OUT COLLISIONS_XML ID[,ID...] [--max-stalled S] [--arrived]: the listed
controlled vehicles of a run in OUT (single ego: OUT/summary.json; fleet: OUT/vehicles.csv)
took part in no collision in SUMO's collision output (collider or victim), stalled at most
S seconds (default 0), with --arrived reached the end of their routes, and with
--max-clipped N (single ego) had SUMO drive another speed than commanded in at most N
steps (summary.json sumo_clipped_steps)."""
import csv
import json
import os
import sys
import xml.etree.ElementTree as ET


def vehicle_rows(out):
    path = os.path.join(out, "vehicles.csv")
    if os.path.exists(path):
        with open(path) as f:
            return {r["id"]: {"stalled": float(r["stalled"]), "reason": r["reason"]} for r in csv.DictReader(f)}
    summary = json.load(open(os.path.join(out, "summary.json")))
    return {summary["ego"]: {"stalled": float(summary["stalled_s"]), "reason": summary["reason"],
                             "clipped": int(summary["sumo_clipped_steps"])}}


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    out, collisions_xml, ids = argv[0], argv[1], argv[2].split(",")
    max_stalled = float(argv[argv.index("--max-stalled") + 1]) if "--max-stalled" in argv else 0.0
    max_clipped = int(argv[argv.index("--max-clipped") + 1]) if "--max-clipped" in argv else None
    rows = vehicle_rows(out)
    records = ET.parse(collisions_xml).getroot().findall("collision")
    problems = []
    for vid in ids:
        if vid not in rows:
            problems.append(f"{vid}: not among the controlled vehicles of {out}")
            continue
        hits = [c for c in records if vid in (c.get("collider"), c.get("victim"))]
        if hits:
            first = hits[0]
            problems.append(f"{vid}: {len(hits)} collision records, first at t = {first.get('time')} s with "
                            f"{first.get('victim') if first.get('collider') == vid else first.get('collider')} "
                            f"on {first.get('lane')}")
        if rows[vid]["stalled"] > max_stalled:
            problems.append(f"{vid}: stalled {rows[vid]['stalled']} s > {max_stalled}")
        if max_clipped is not None and rows[vid].get("clipped", 0) > max_clipped:
            problems.append(f"{vid}: SUMO clipped {rows[vid]['clipped']} steps > {max_clipped}")
        if "--arrived" in argv and "arrived" not in rows[vid]["reason"]:
            problems.append(f"{vid}: {rows[vid]['reason']!r}, expected to arrive")
    if problems:
        print("\n".join(problems))
        sys.exit(1)
    print(f"vehicles ok: {','.join(ids)} ({len(records)} collision records in the run)")


if __name__ == "__main__":
    main(sys.argv[1:])
