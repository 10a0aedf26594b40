<?xml version="1.0" encoding="UTF-8"?>
<!-- green.rou.xml with U-turners instead of left-turners: lt and the flow l turn from
     -52081075#2 back into 52081075#0 (link 19), the ego's exit, and wait at the end of
     :..._19_0, in the ego's path, for the ego's link 7. Merging into the ego's lane, lt
     was predicted to drive on (the wait-point rule was for crossing cars): the ego went
     at the green and stood behind it inside, each waiting for the other to the end of the
     run (the soak's soak664 behind soak722, jam teleport at t = 1 576 s). It must wait
     at its line until they have turned, then arrive. tests/smoke/junctions.cmake. -->
<routes>
    <vType id="car" vClass="passenger"/>
    <route id="uturn" edges="-52081075#2 52081075#0"/>
    <route id="straight" edges="142575674#2 142575674#3 52081075#0"/>
    <vehicle id="lt" type="car" route="uturn" depart="0" departLane="1" departSpeed="max"/>
    <vehicle id="ego" type="car" route="straight" depart="0" departLane="1" departSpeed="max"/>
    <flow id="l" type="car" route="uturn" begin="3" end="12" period="3" departLane="1" departSpeed="max"/>
</routes>
