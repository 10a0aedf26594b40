#!/usr/bin/python3
"""Measures a scenario's ego route on its net: length, signals passed, junction turns and
curves. Usage: routes/measure_route.py routes/NAME.sumocfg [--vehicle ego]

The path is the ego's edges joined by the connections SUMO would use: on each edge the
rightmost lane with a connection to the next edge, then that connection's internal
lane(s). Along the joined lane shapes:
- turn at a junction: heading of the next edge's first lane segment minus the heading of
  the incoming lane's last segment (degrees, left positive);
- lane curvature at a vertex: its turning angle spread over its two half segments,
  kappa = angle / ((len_before + len_after) / 2), the profile the planner's lateral limit
  is measured against (issue 11, section 3);
- curve: outside junctions, a run of vertices turning the same way (each by >= 1 deg,
  at most 60 m apart) that turns >= 30 deg in all; reported with its mean radius
  (run length / angle).
Needs sumolib from $SUMO_HOME/tools (Debian's sumo-tools)."""
import argparse
import math
import os
import sys
import xml.etree.ElementTree as ET

sys.path.append(os.path.join(os.environ.get('SUMO_HOME', '/usr/share/sumo'), 'tools'))
import sumolib  # noqa: E402

CURVE_MIN_DEG = 30.0
VERTEX_MIN_DEG = 1.0
VERTEX_MAX_GAP_M = 60.0


def fail(message):
    print(f'measure_route.py: {message}', file=sys.stderr)
    sys.exit(2)


def heading(p, q):
    return math.atan2(q[1] - p[1], q[0] - p[0])


def wrap(angle):
    return (angle + math.pi) % (2 * math.pi) - math.pi


def config_files(config_path):
    """The net file and route files a .sumocfg names, as paths."""
    base = os.path.dirname(config_path)
    root = ET.parse(config_path).getroot()
    net = root.find('./input/net-file')
    routes = root.find('./input/route-files')
    if net is None or routes is None:
        fail(f'{config_path}: expected input/net-file and input/route-files')
    return (os.path.join(base, net.get('value')),
            [os.path.join(base, f) for f in routes.get('value').split(',')])


def vehicle_edges(route_files, vehicle_id):
    for path in route_files:
        root = ET.parse(path).getroot()
        routes = {r.get('id'): r.get('edges') for r in root.iter('route') if r.get('id')}
        for vehicle in root.iter('vehicle'):
            if vehicle.get('id') != vehicle_id:
                continue
            inline = vehicle.find('route')
            edges = inline.get('edges') if inline is not None else routes.get(vehicle.get('route'))
            if edges:
                return edges.split()
    fail(f'no vehicle {vehicle_id!r} with a route in {", ".join(route_files)}')


def internal_chain(net, via_id):
    """The internal lanes of one connection (SUMO splits some at an internal junction)."""
    lanes = []
    while via_id:
        lane = net.getLane(via_id)
        lanes.append(lane)
        nxt = [c.getToLane() for c in lane.getOutgoing()]
        via_id = nxt[0].getID() if nxt and nxt[0].getEdge().getFunction() == 'internal' else None
    return lanes


def route_path(net, edge_ids):
    """[(lane, in_junction)] along the route, the signalised connections and junction turns."""
    pieces, signals, turns = [], [], []
    s = 0.0
    for i, edge_id in enumerate(edge_ids):
        edge = net.getEdge(edge_id)
        if i + 1 == len(edge_ids):
            pieces.append((edge.getLanes()[0], False))
            break
        nxt = net.getEdge(edge_ids[i + 1])
        conns = sorted(edge.getConnections(nxt), key=lambda c: c.getFromLane().getIndex())
        if not conns:
            fail(f'edge {edge_id} has no connection to {edge_ids[i + 1]}')
        conn = conns[0]
        pieces.append((conn.getFromLane(), False))
        s += conn.getFromLane().getLength()
        from_shape, to_shape = conn.getFromLane().getShape(), conn.getToLane().getShape()
        turn = math.degrees(wrap(heading(to_shape[0], to_shape[1]) - heading(from_shape[-2], from_shape[-1])))
        turns.append((s, edge.getToNode().getID(), turn))
        if conn.getTLSID():
            signals.append((s, conn.getTLSID()))
        if conn.getViaLaneID():
            for lane in internal_chain(net, conn.getViaLaneID()):
                pieces.append((lane, True))
                s += lane.getLength()
    return pieces, signals, turns


def vertices(pieces):
    """Joined shape as [(x, y, in_junction, s)], duplicates at lane joints removed; s is
    the route position in SUMO's lane lengths (which differ a little from shape lengths)."""
    points = []
    start = 0.0
    for lane, in_junction in pieces:
        shape = lane.getShape()
        shape_length = sum(math.dist(a, b) for a, b in zip(shape, shape[1:])) or 1.0
        along = 0.0
        for k, (x, y) in enumerate(shape):
            along += math.dist(shape[k - 1], shape[k]) if k else 0.0
            if points and math.dist(points[-1][:2], (x, y)) < 1e-6:
                continue
            points.append((x, y, in_junction, start + along / shape_length * lane.getLength()))
        start += lane.getLength()
    return points


def bends(points):
    """Vertex turning angles (deg), half-segment curvature (1/m) and arc length (m)."""
    out = []
    for k in range(1, len(points) - 1):
        before = math.dist(points[k - 1][:2], points[k][:2])
        after = math.dist(points[k][:2], points[k + 1][:2])
        s = points[k][3]
        angle = math.degrees(wrap(heading(points[k][:2], points[k + 1][:2]) - heading(points[k - 1][:2], points[k][:2])))
        out.append({'s': s, 'deg': angle, 'kappa': math.radians(abs(angle)) / (0.5 * (before + after)),
                    'gap': before, 'junction': points[k][2]})
    return out


def curves(vertex_bends):
    """Runs of same-direction turning outside junctions totalling >= CURVE_MIN_DEG."""
    found, run = [], []

    def close():
        total = sum(abs(b['deg']) for b in run)
        if total >= CURVE_MIN_DEG:
            length = run[-1]['s'] - run[0]['s'] + 0.5 * (run[0]['gap'] + run[-1]['gap'])
            found.append({'s0': run[0]['s'], 's1': run[-1]['s'], 'deg': math.copysign(total, run[0]['deg']),
                          'radius': length / math.radians(total), 'vertices': len(run)})

    for b in vertex_bends:
        turning = abs(b['deg']) >= VERTEX_MIN_DEG and not b['junction']
        same = run and turning and (b['deg'] > 0) == (run[0]['deg'] > 0) and b['gap'] <= VERTEX_MAX_GAP_M
        if same:
            run.append(b)
            continue
        if run:
            close()
        run = [b] if turning else []
    if run:
        close()
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('config')
    parser.add_argument('--vehicle', default='ego')
    args = parser.parse_args()
    if not os.path.isfile(args.config):
        fail(f'{args.config}: no such file')
    net_path, route_files = config_files(args.config)
    net = sumolib.net.readNet(net_path, withInternal=True)
    edges = vehicle_edges(route_files, args.vehicle)
    pieces, signals, turns = route_path(net, edges)
    length = sum(lane.getLength() for lane, _ in pieces)
    vertex_bends = bends(vertices(pieces))
    found = curves(vertex_bends)
    big_turns = [t for t in turns if abs(t[2]) >= 90]
    max_kappa = max((b['kappa'] for b in vertex_bends), default=0.0)
    max_kappa_road = max((b['kappa'] for b in vertex_bends if not b['junction']), default=0.0)
    print(f'{args.config}: vehicle {args.vehicle}, {len(edges)} edges')
    print(f'length {length:.0f} m; signalised junctions passed {len(signals)}; '
          f'junction turns >= 90 deg {len(big_turns)}; curves >= {CURVE_MIN_DEG:.0f} deg {len(found)}')
    print(f'lane curvature (half-segment): max {max_kappa:.3f} 1/m in junctions and on roads, '
          f'{max_kappa_road:.3f} 1/m on roads')
    for s, tls in signals:
        print(f'  signal at s = {s:.0f} m ({tls})')
    for s, node, turn in turns:
        if abs(turn) >= 45:
            print(f'  turn {turn:+.0f} deg at s = {s:.0f} m (junction {node})')
    for c in found:
        print(f'  curve {c["deg"]:+.0f} deg at s = {c["s0"]:.0f}-{c["s1"]:.0f} m, mean radius {c["radius"]:.0f} m, {c["vertices"]} vertices')


if __name__ == '__main__':
    main()
