<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 05:51:44 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="uturn.nod.xml"/>
        <edge-files value="uturn.edg.xml"/>
    </input>

    <output>
        <output-file value="uturn.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <verbose value="false"/>
        <no-warnings value="false"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-300.00,0.00,69.29,20.00" origBoundary="-300.00,0.00,69.29,20.00" projParameter="!"/>

    <edge id=":turn_end_0" function="internal">
        <lane id=":turn_end_0_0" index="0" speed="30.00" length="0.10" shape="0.00,20.00 0.00,20.00"/>
    </edge>

    <edge id="runout" from="turn_end" to="end" priority="-1" spreadType="center">
        <lane id="runout_0" index="0" speed="30.00" length="300.00" shape="0.00,20.00 -300.00,20.00"/>
    </edge>
    <edge id="uturn" from="start" to="turn_end" priority="-1" spreadType="center" shape="0.00,0.00 59.29,0.00 60.27,0.05 61.24,0.19 62.19,0.43 63.12,0.76 64.01,1.18 64.85,1.69 65.64,2.27 66.36,2.93 67.02,3.66 67.61,4.44 68.11,5.29 68.53,6.17 68.86,7.10 69.10,8.05 69.24,9.02 69.29,10.00 69.24,10.98 69.10,11.95 68.86,12.90 68.53,13.83 68.11,14.71 67.61,15.56 67.02,16.34 66.36,17.07 65.64,17.73 64.85,18.31 64.01,18.82 63.12,19.24 62.19,19.57 61.24,19.81 60.27,19.95 59.29,20.00 0.00,20.00">
        <lane id="uturn_0" index="0" speed="30.00" length="149.99" shape="-0.00,0.00 59.29,0.00 60.27,0.05 61.24,0.19 62.19,0.43 63.12,0.76 64.01,1.18 64.85,1.69 65.64,2.27 66.36,2.93 67.02,3.66 67.61,4.44 68.11,5.29 68.53,6.17 68.86,7.10 69.10,8.05 69.24,9.02 69.29,10.00 69.24,10.98 69.10,11.95 68.86,12.90 68.53,13.83 68.11,14.71 67.61,15.56 67.02,16.34 66.36,17.07 65.64,17.73 64.85,18.31 64.01,18.82 63.12,19.24 62.19,19.57 61.24,19.81 60.27,19.95 59.29,20.00 0.00,20.00"/>
    </edge>

    <junction id="end" type="dead_end" x="-300.00" y="20.00" incLanes="runout_0" intLanes="" shape="-300.00,21.60 -300.00,18.40"/>
    <junction id="start" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,1.60 -0.00,-1.60"/>
    <junction id="turn_end" type="priority" x="0.00" y="20.00" incLanes="uturn_0" intLanes=":turn_end_0_0" shape="0.00,21.60 0.00,18.40 -0.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <connection from="uturn" to="runout" fromLane="0" toLane="0" via=":turn_end_0_0" dir="s" state="M"/>

    <connection from=":turn_end_0" to="runout" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
