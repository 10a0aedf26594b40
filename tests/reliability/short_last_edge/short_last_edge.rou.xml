<?xml version="1.0" encoding="UTF-8"?>
<!-- The soak's "left the simulation before the end of its route" (README, Reliability,
     "Soak"): osm-town's edge 52081116#3 is 0.20 m long, so a vehicle whose route ends on
     it crosses the junction before it, enters it and arrives within one 0.1 s step; it is
     never seen on its last edge. The ego drives the soak's soak189's last five edges. -->
<routes>
    <vType id="car" vClass="passenger"/>
    <route id="to_short_edge" edges="259466417#4 578659321#0 52081116#1 52081116#2 52081116#3"/>
    <vehicle id="ego" type="car" route="to_short_edge" depart="0" departLane="best" departSpeed="max"/>
</routes>
