<?xml version="1.0" encoding="UTF-8"?>
<!-- Mountain road (5.0 km, ten hairpins of R 12-15 m, bends of R 25-80 m, 25 m/s):
     the ego alone, entering at 15 m/s with v_ref = the 25 m/s speed limit. -->
<routes>
    <!-- Same ego as routes/uturn.rou.xml (see routes/README.md for the choices). -->
    <vType id="ego_type" vClass="passenger" length="5" width="1.8" minGap="2.5"
           accel="2.0" decel="4.0" emergencyDecel="9" sigma="0" tau="1"
           speedFactor="1" speedDev="0" maxSpeed="30"/>
    <route id="ego_route" edges="m0 m1 m2 m3 m4 m5 m6 m7 m8 m9 m10"/>
    <vehicle id="ego" type="ego_type" route="ego_route" depart="0" departLane="0"
             departPos="0" departSpeed="15">
        <param key="inlane.vref" value="25"/>
    </vehicle>
</routes>
