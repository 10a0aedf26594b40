<?xml version="1.0" encoding="UTF-8"?>
<!-- a10kw's motorway diverge 9671124 (240042212 lane 0 -> ramp 151495018 through the
     3.4 m :9671124_0_0; no link of it has foes): b stands on the ramp for 30 s with its
     rear 7 m behind the junction, room for all but the ego's rear. Nobody crosses a
     diverge, and SUMO's drivers drive in behind b (their junction-blocking check is for
     links with foes); the planner-driven ego must too, not wait 10 m behind b before the
     junction (a10kw P = 0.1: pre829, 40 stalled seconds). tests/smoke/junctions.cmake. -->
<routes>
    <vType id="car" vClass="passenger"/>
    <route id="ramp" edges="240042212 151495018"/>
    <vehicle id="b" type="car" route="ramp" depart="0" departLane="0" departPos="200" departSpeed="10">
        <stop lane="151495018_0" endPos="12" duration="30"/>
    </vehicle>
    <vehicle id="ego" type="car" route="ramp" depart="0" departLane="0" departPos="120" departSpeed="10"/>
</routes>
