<?xml version="1.0" encoding="UTF-8"?>
<!-- routes/signal.rou.xml's ego inserted 91 m before the stop line at t = 12 s: it
     meets yellow at 15 s and stands at red until 40 s. SUMO holds a car jmStoplineGap
     (1 m) before a red light's stop line; a planner-driven ego that plans to rest there
     is never clipped by SUMO while it waits (before: it planned 0.2 m before the line,
     crept towards it and SUMO kept it at 0). tests/smoke/scenarios.cmake. -->
<routes>
    <vType id="ego_type" vClass="passenger" length="5" width="1.8" minGap="2.5"
           accel="2.0" decel="4.0" emergencyDecel="9" sigma="0" tau="1"
           speedFactor="1" speedDev="0" maxSpeed="30"/>
    <route id="ego_route" edges="approach exit"/>
    <vehicle id="ego" type="ego_type" route="ego_route" depart="12" departLane="0"
             departPos="200" departSpeed="10">
        <param key="inlane.vref" value="13.89"/>
    </vehicle>
</routes>
