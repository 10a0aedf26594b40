<?xml version="1.0" encoding="UTF-8"?>
<!-- osm-town's cluster junction (cluster_1704693650_1866350919_38920778_671564358) with
     its phase 6 held (waitpoint.tls.add.xml): lt turns left from -52081075#2 (link 18,
     permissive green) and waits at the end of its first internal lane :..._18_0 for the
     straight traffic from 142575674#3 (link 7); SUMO's box of a car waiting there reaches
     0.15 m into link 7's lane, and every SUMO driver passing it collides by SUMO's
     junction check (the flow s; the soak's soak541, soak664). The planner-driven ego
     follows that flow and must not run into lt. tests/smoke/junctions.cmake. -->
<routes>
    <vType id="car" vClass="passenger"/>
    <route id="left" edges="-52081075#2 143308542#11"/>
    <route id="straight" edges="142575674#1 142575674#2 142575674#3 52081075#0"/>
    <vehicle id="lt" type="car" route="left" depart="0" departLane="1" departSpeed="max"/>
    <flow id="s" type="car" route="straight" begin="0" end="12" period="3" departLane="1" departSpeed="max"/>
    <vehicle id="ego" type="car" route="straight" depart="13" departLane="1" departSpeed="max"/>
</routes>
