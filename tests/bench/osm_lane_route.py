#!/usr/bin/python3
"""Writes the centre line of about 1 km of consecutive lanes of SUMO's OpenStreetMap town
(tools/game/DRT/osm.net.xml, shipped by Debian's sumo-tools; OpenStreetMap data, ODbL) as
an x,y CSV: the lane shapes the closed loop concatenates (internal junction lanes
included), for phase_one_bench. Usage: osm_lane_route.py NET OUT_CSV"""
import os
import sys

sys.path.insert(0, os.path.join(os.environ.get("SUMO_HOME", "/usr/share/sumo"), "tools"))
import sumolib  # noqa: E402

# A shortest passenger route of 20 edges (1299 m, cut at 1 km) through the town: four
# right-angle junction turns (each spread over 2-3 vertices), curves, no lane change.
FROM_EDGE, TO_EDGE = "-142575657#2", "190083608#1"
LENGTH_M = 1000.0


def lanes_to_end(edges):
    """Per edge, the lanes that reach the last edge without a lane change."""
    good = [set() for _ in edges]
    good[-1] = {lane.getID() for lane in edges[-1].getLanes()}
    for i in range(len(edges) - 2, -1, -1):
        for lane in edges[i].getLanes():
            if any(c.getToLane().getID() in good[i + 1] for c in lane.getOutgoing()):
                good[i].add(lane.getID())
        if not good[i]:
            sys.exit("osm_lane_route.py: route needs a lane change after edge " + edges[i].getID())
    return good


def route_shape(net, edges):
    good = lanes_to_end(edges)
    lane = net.getLane(sorted(good[0])[0])
    points = list(lane.getShape())
    for i in range(1, len(edges)):
        conn = next(c for c in lane.getOutgoing() if c.getToLane().getID() in good[i])
        via = conn.getViaLaneID()
        while via:  # a junction's internal lanes, possibly several in a row
            internal = net.getLane(via)
            points += internal.getShape()
            nxt = [c for c in internal.getOutgoing() if c.getViaLaneID()]
            via = nxt[0].getViaLaneID() if nxt else ""
        lane = conn.getToLane()
        points += lane.getShape()
    return points


def cut(points, length_m):
    out = [points[0]]
    total = 0.0
    for p in points[1:]:
        d = ((p[0] - out[-1][0]) ** 2 + (p[1] - out[-1][1]) ** 2) ** 0.5
        if total + d >= length_m:
            t = (length_m - total) / d
            out.append((out[-1][0] + t * (p[0] - out[-1][0]), out[-1][1] + t * (p[1] - out[-1][1])))
            return out
        total += d
        out.append(p)
    sys.exit("osm_lane_route.py: route shorter than %.0f m" % length_m)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: osm_lane_route.py NET OUT_CSV")
    net = sumolib.net.readNet(sys.argv[1], withInternal=True)
    edges, _ = net.getShortestPath(net.getEdge(FROM_EDGE), net.getEdge(TO_EDGE), vClass="passenger")
    if not edges:
        sys.exit("osm_lane_route.py: no route from %s to %s in %s" % (FROM_EDGE, TO_EDGE, sys.argv[1]))
    points = cut(route_shape(net, edges), LENGTH_M)
    tmp = sys.argv[2] + ".tmp"
    with open(tmp, "w") as f:
        f.write("x,y\n")
        for x, y in points:
            f.write("%.3f,%.3f\n" % (x, y))
    os.replace(tmp, sys.argv[2])


if __name__ == "__main__":
    main()
