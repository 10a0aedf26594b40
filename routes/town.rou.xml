<?xml version="1.0" encoding="UTF-8"?>
<!-- Grid town with heavy random traffic (town.prefill.rou.xml, town.traffic.rou.xml,
     randomTrips.py seed 42): the ego drives 7 blocks with four turns through 4 m-radius
     junctions whose turning lanes keep the 13.89 m/s approach limit: east on the avenue
     (row 2), left onto the avenue of column 2 after one block, right, right, left. -->
<routes>
    <!-- Same ego as routes/uturn.rou.xml (see routes/README.md for the choices). -->
    <vType id="ego_type" vClass="passenger" length="5" width="1.8" minGap="2.5"
           accel="2.0" decel="4.0" emergencyDecel="9" sigma="0" tau="1"
           speedFactor="1" speedDev="0" maxSpeed="30"/>
    <route id="ego_route" edges="n2_1to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_4"/>
    <vehicle id="ego" type="ego_type" route="ego_route" depart="0" departLane="0"
             departPos="0" departSpeed="10">
        <param key="inlane.vref" value="13.89"/>
    </vehicle>
</routes>
