<?xml version="1.0" encoding="UTF-8"?>
<!-- osm-town's junction 1560223962: u ends its trip with a U-turn from -314415495#6 into
     314415495#6 (link 15) and waits at its internal junction point (the end of the 2.3 m
     :1560223962_15_0) for the ego's left turn from -38159999#0 into the same lane (link
     10), its front corner in the ego's path. Both links are minor ('m'), so the links'
     priorities leave the right of way Unknown; u's response bits and that point's
     internal junction (its foe lanes include :1560223962_10_0) make it wait for the ego.
     u reaches the point as the planner-driven ego nears the junction: it must wait before
     the junction, not brake to a stop inside behind u, where each waits for the other
     (the soak's soak464 behind soak386, t = 942-1 062 s until SUMO teleported it).
     tests/smoke/junctions.cmake. -->
<routes>
    <vType id="car" vClass="passenger"/>
    <route id="left" edges="-38159999#1 -38159999#0 314415495#6 314415495#7"/>
    <route id="uturn" edges="-314415495#7 -314415495#6 314415495#6"/>
    <vehicle id="u" type="car" route="uturn" depart="0" departLane="1" departSpeed="max"/>
    <vehicle id="ego" type="car" route="left" depart="0" departLane="1" departSpeed="max"/>
</routes>
