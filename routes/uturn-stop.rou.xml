<?xml version="1.0" encoding="UTF-8"?>
<!-- U-turn with a stop task: the ego must come to rest with its front bumper at
     s = 130 m of edge "uturn" (the paper's stop task), wait 5 s, then drive on. -->
<routes>
    <!-- Same ego as routes/uturn.rou.xml (see routes/README.md for the choices). -->
    <vType id="ego_type" vClass="passenger" length="5" width="1.8" minGap="2.5"
           accel="2.0" decel="4.0" emergencyDecel="9" sigma="0" tau="1"
           speedFactor="1" speedDev="0" maxSpeed="30"/>
    <route id="ego_route" edges="uturn runout"/>
    <vehicle id="ego" type="ego_type" route="ego_route" depart="0" departLane="0"
             departPos="0" departSpeed="15" arrivalPos="150">
        <param key="inlane.vref" value="20"/>
        <stop lane="uturn_0" endPos="130" duration="5"/>
    </vehicle>
</routes>
