<?xml version="1.0" encoding="UTF-8"?>
<!-- U-turn behind a slow vehicle: "lead" starts 55 m ahead of the ego, just before the
     bend, and drives through it at 3 m/s for 10 s (a waypoint: a <stop> with speed="3"
     over 30 m of lane), then speeds away (accel 2.5 m/s2, up to 25 m/s). The ego enters
     at 15 m/s and must slow down behind it. -->
<routes>
    <!-- Same ego as routes/uturn.rou.xml (see routes/README.md for the choices). -->
    <vType id="ego_type" vClass="passenger" length="5" width="1.8" minGap="2.5"
           accel="2.0" decel="4.0" emergencyDecel="9" sigma="0" tau="1"
           speedFactor="1" speedDev="0" maxSpeed="30"/>
    <vType id="lead_type" vClass="passenger" length="5" width="1.8" minGap="2.5"
           accel="2.5" decel="4.5" sigma="0" speedFactor="1" speedDev="0" maxSpeed="25"/>
    <route id="main_route" edges="uturn runout"/>
    <vehicle id="lead" type="lead_type" route="main_route" depart="0" departLane="0"
             departPos="55" departSpeed="3">
        <stop lane="uturn_0" startPos="55" endPos="85" speed="3"/>
    </vehicle>
    <vehicle id="ego" type="ego_type" route="main_route" depart="0" departLane="0"
             departPos="0" departSpeed="15" arrivalPos="150">
        <param key="inlane.vref" value="20"/>
    </vehicle>
</routes>
