<?xml version="1.0" encoding="UTF-8"?>
<!-- waitpoint.rou.xml's junction (green.tls.add.xml): the ego and the left-turner lt wait
     at their red lines and move off at the same green. lt yields to the ego's link 7 and
     reaches its wait point, whose box is in the ego's lane, about 4 s after the green:
     the ego, still at its line then, must wait there (it cannot pass the point first),
     not enter and stop behind lt inside the junction, where lt waits for it and lt's
     followers turn into it (the soak's soak664 behind soak698, t = 1 445-1 716 s).
     tests/smoke/junctions.cmake. -->
<routes>
    <vType id="car" vClass="passenger"/>
    <route id="left" edges="-52081075#2 143308542#11"/>
    <route id="straight" edges="142575674#2 142575674#3 52081075#0"/>
    <vehicle id="lt" type="car" route="left" depart="0" departLane="1" departSpeed="max"/>
    <vehicle id="ego" type="car" route="straight" depart="0" departLane="1" departSpeed="max"/>
    <flow id="l" type="car" route="left" begin="3" end="12" period="3" departLane="1" departSpeed="max"/>
</routes>
