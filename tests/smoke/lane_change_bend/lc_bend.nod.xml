<?xml version="1.0" encoding="UTF-8"?>
<!-- A two-lane road: 30 m straight, a right-hand bend of 270 degrees (edge centre R 30 m, 5 m lanes:
     the inner lane 0 at R 27.5 m, the outer lane 1 at R 32.5 m), 150 m straight (tests/smoke/lane_change_bend). -->
<nodes>
    <node id="start" x="120.00" y="0.00"/>
    <node id="bend_in" x="150.00" y="0.00"/>
    <node id="bend_out" x="120.00" y="-30.00"/>
    <node id="end" x="120.00" y="120.00"/>
</nodes>
