<?xml version="1.0" encoding="UTF-8"?>
<!-- The ego enters the bend in its outer lane 1 at speed; nothing else on the road. SUMO's
     keepRight moves it into the inner lane 0 in the bend, where the outer lane's speed is
     over a_c,max (tests/smoke/lane_change_bend.cmake). -->
<routes>
    <vType id="ego_type" vClass="passenger" length="5" width="1.8" minGap="2.5"
           accel="2.0" decel="4.0" emergencyDecel="9" sigma="0" tau="1"
           speedFactor="1" speedDev="0" maxSpeed="30"/>
    <vehicle id="ego" type="ego_type" depart="0" departLane="1" departPos="0" departSpeed="7">
        <route edges="in bend out"/>
    </vehicle>
</routes>
