<?xml version="1.0" encoding="UTF-8"?>
<!-- Two-lane S-bends with traffic: the ego enters the right lane at 15 m/s (v_ref 20 m/s).
     Random traffic (scurve-traffic.traffic.rou.xml, randomTrips.py, seed 42) overtakes and
     keeps right again, cutting in ahead of the ego; "cutin" is a scripted cut-in: it
     starts 30 m ahead in the left lane, slightly faster than the ego, and keeps right
     eagerly (lcKeepRight 10), i.e. it merges in front of the ego in the first seconds. -->
<routes>
    <!-- Same ego as routes/uturn.rou.xml (see routes/README.md), except that it keeps its
         lane (lcSpeedGain 0, no overtaking: the planner plans in-lane), so that faster
         traffic overtakes it on the left and cuts in ahead of it. -->
    <vType id="ego_type" vClass="passenger" length="5" width="1.8" minGap="2.5"
           accel="2.0" decel="4.0" emergencyDecel="9" sigma="0" tau="1"
           speedFactor="1" speedDev="0" maxSpeed="30" lcSpeedGain="0"/>
    <vType id="cutin_type" vClass="passenger" length="4.5" width="1.8"
           speedFactor="1.1" speedDev="0" lcKeepRight="10"/>
    <route id="through" edges="s0 s1 s2 s3"/>
    <vehicle id="ego" type="ego_type" route="through" depart="0" departLane="0"
             departPos="0" departSpeed="15">
        <param key="inlane.vref" value="20"/>
    </vehicle>
    <vehicle id="cutin" type="cutin_type" route="through" depart="0" departLane="1"
             departPos="30" departSpeed="16"/>
</routes>
