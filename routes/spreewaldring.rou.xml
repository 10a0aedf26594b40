<?xml version="1.0" encoding="UTF-8"?>
<!-- Spreewaldring race track (nets/sumo-tools/spreewaldring.net.xml, copied from $SUMO_HOME/tools/game/racing/spreewaldring.net.xml): one lap, no signals. Its lanes allow only vClass vip (racing.typ.xml), so the ego and the traffic are vip.
     Random traffic: generated/spreewaldring.*.rou.xml (routes/generate_sumo_tools_traffic.sh).
     The ego's route, measured by routes/measure_route.py: see routes/README.md. -->
<routes>
    <!-- Same ego as routes/uturn.rou.xml (see routes/README.md for the choices). -->
    <vType id="ego_type" vClass="vip" length="5" width="1.8" minGap="2.5"
           accel="2.0" decel="4.0" emergencyDecel="9" sigma="0" tau="1"
           speedFactor="1" speedDev="0" maxSpeed="30"/>
    <route id="ego_route" edges="172927073#3 172927073#4 172927073#5 172927073#6 172927073#7 172927073#2"/>
    <vehicle id="ego" type="ego_type" route="ego_route" depart="0" departLane="best"
             departPos="0" departSpeed="4">
        <param key="inlane.vref" value="27.78"/>
    </vehicle>
</routes>
