<?xml version="1.0" encoding="UTF-8"?>
<!-- Braunschweig (nets/sumo-tools/braunschweig.net.xml, copied from $SUMO_HOME/tools/game/bs3d/bs.net.xml).
     Random traffic: generated/braunschweig.*.rou.xml (routes/generate_sumo_tools_traffic.sh).
     The ego's route, measured by routes/measure_route.py: see routes/README.md. -->
<routes>
    <!-- Same ego as routes/uturn.rou.xml (see routes/README.md for the choices). -->
    <vType id="ego_type" vClass="passenger" length="5" width="1.8" minGap="2.5"
           accel="2.0" decel="4.0" emergencyDecel="9" sigma="0" tau="1"
           speedFactor="1" speedDev="0" maxSpeed="30"/>
    <route id="ego_route" edges="-159243113 -165574143 33049407#3 -38167741#5 -5724307 33049438#1 166445406 166445405 30425847#0 -25363135#2 -25363135#1 -25363135#0 -33070760#3 -33070760#2 -33070760#1 5088373#0 8013387"/>
    <vehicle id="ego" type="ego_type" route="ego_route" depart="0" departLane="best"
             departPos="0" departSpeed="8">
        <param key="inlane.vref" value="13.89"/>
    </vehicle>
</routes>
