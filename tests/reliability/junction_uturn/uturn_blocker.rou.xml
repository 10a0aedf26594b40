<?xml version="1.0" encoding="UTF-8"?>
<!-- uturn_wait.rou.xml's scene with the ego inserted at 8 m/s instead of full speed, so
     that it can still wait before the junction: l0 makes the U-turner u wait at its
     internal wait point :1560223636_15_0, whose body (SUMO's box from its back to its
     front) lies across the left turn :1560223636_10_0. A planner-driven ego must treat u
     as a blocker (no junction collision with it), wait before the junction rather than
     behind u inside it (where u waits for the ego on its foe lane), and stand still
     there (a creep is a link request to SUMO): u then turns and the ego follows, to the
     end of its route. tests/smoke/junctions.cmake. -->
<routes>
    <vType id="car" vClass="passenger"/>
    <route id="left" edges="-38159999#6 -38159999#5 -142575704#11 -142575704#9"/>
    <route id="uturn" edges="142575704#11 -142575704#11"/>
    <vehicle id="l0" type="car" route="left" depart="0" departLane="1" departSpeed="max"/>
    <vehicle id="u" type="car" route="uturn" depart="0" departLane="1" departSpeed="max"/>
    <vehicle id="ego" type="car" route="left" depart="4.3" departLane="1" departSpeed="8"/>
</routes>
