<?xml version="1.0" encoding="UTF-8"?>
<!-- waitpoint.rou.xml's junction with no flow: lt and the ego reach it together, lt
     drives to its wait point (it yields to the ego's link 7) while the ego approaches.
     The ego has the right of way, but lt waits where its body is in the ego's lane: the
     ego must see it waiting there before it enters (SUMO's driver drives into it) and
     wait before the junction, not stop behind it inside, where lt waits for it.
     tests/smoke/junctions.cmake. -->
<routes>
    <vType id="car" vClass="passenger"/>
    <route id="left" edges="-52081075#2 143308542#11"/>
    <route id="straight" edges="142575674#1 142575674#2 142575674#3 52081075#0"/>
    <vehicle id="lt" type="car" route="left" depart="0" departLane="1" departSpeed="max"/>
    <vehicle id="ego" type="car" route="straight" depart="0" departLane="1" departSpeed="max"/>
</routes>
