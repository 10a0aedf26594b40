<?xml version="1.0" encoding="UTF-8"?>
<!-- Motorway interchange A10/A13 at Königs Wusterhausen (nets/sumo-tools/a10kw.net.xml, copied from $SUMO_HOME/tools/game/A10KW/osm.net.xml): the ego leaves the motorway by a ramp into town.
     Random traffic: generated/a10kw.*.rou.xml (routes/generate_sumo_tools_traffic.sh).
     The ego's route, measured by routes/measure_route.py: see routes/README.md. -->
<routes>
    <!-- Same ego as routes/uturn.rou.xml (see routes/README.md for the choices). -->
    <vType id="ego_type" vClass="passenger" length="5" width="1.8" minGap="2.5"
           accel="2.0" decel="4.0" emergencyDecel="9" sigma="0" tau="1"
           speedFactor="1" speedDev="0" maxSpeed="30"/>
    <route id="ego_route" edges="290296351 240042212 151495018 222448597#0 308396219 256366921#0 38234312 225981818#1 225981818#2 225981818#3 -256366931#3 -256366931#1"/>
    <vehicle id="ego" type="ego_type" route="ego_route" depart="0" departLane="best"
             departPos="0" departSpeed="20">
        <param key="inlane.vref" value="27.78"/>
    </vehicle>
</routes>
