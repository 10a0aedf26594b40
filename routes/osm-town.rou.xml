<?xml version="1.0" encoding="UTF-8"?>
<!-- OpenStreetMap town of SUMO's DRT game (nets/sumo-tools/osm-town.net.xml, copied from
     $SUMO_HOME/tools/game/DRT/osm.net.xml) with ~1080 random vehicles
     (generated/osm-town.*.rou.xml, routes/generate_sumo_tools_traffic.sh). The ego's
     route, measured by routes/measure_route.py: see routes/README.md. -->
<routes>
    <!-- Same ego as routes/uturn.rou.xml (see routes/README.md for the choices). -->
    <vType id="ego_type" vClass="passenger" length="5" width="1.8" minGap="2.5"
           accel="2.0" decel="4.0" emergencyDecel="9" sigma="0" tau="1"
           speedFactor="1" speedDev="0" maxSpeed="30"/>
    <route id="ego_route" edges="-23925124#1 23925119#0 23925119#1 40191606#2 414563781 206889086#1 541676219 318210389#0 670062912#0 670062912#1 81639675#1 670062909#1 670062908#1 670062907#1 670062907#2 670062907#3 670062907#4 670062907#5 670062907#6 143308546#3 143308546#5 -24733698#1 71028777#0 71028777#2 142575693#3 142575693#4 -142575690#8 -142575690#7 -142575690#6 -142575690#5 -142575690#3 -142575690#2 -142575690#0 -142575673#1 -142575673#0"/>
    <vehicle id="ego" type="ego_type" route="ego_route" depart="0" departLane="best"
             departPos="0" departSpeed="8">
        <param key="inlane.vref" value="13.89"/>
    </vehicle>
</routes>
