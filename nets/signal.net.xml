<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 05:52:34 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="signal.nod.xml"/>
        <edge-files value="signal.edg.xml"/>
        <tllogic-files value="signal.tll.xml"/>
    </input>

    <output>
        <output-file value="signal.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <verbose value="false"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-150.00,531.42,150.00" origBoundary="0.00,-150.00,531.42,150.00" projParameter="!"/>

    <edge id=":crossing_0" function="internal">
        <lane id=":crossing_0_0" index="0" speed="13.89" length="11.20" shape="281.42,5.60 281.42,-5.60"/>
    </edge>
    <edge id=":crossing_1" function="internal">
        <lane id=":crossing_1_0" index="0" speed="6.51" length="9.03" shape="281.42,5.60 281.77,3.15 282.82,1.40 284.57,0.35 287.02,0.00"/>
    </edge>
    <edge id=":crossing_2" function="internal">
        <lane id=":crossing_2_0" index="0" speed="6.51" length="9.03" shape="275.82,0.00 278.27,-0.35 280.02,-1.40 281.07,-3.15 281.42,-5.60"/>
    </edge>
    <edge id=":crossing_3" function="internal">
        <lane id=":crossing_3_0" index="0" speed="13.89" length="11.20" shape="275.82,0.00 287.02,0.00"/>
    </edge>

    <edge id="approach" from="approach_start" to="crossing" priority="-1" spreadType="center" shape="0.00,0.00 60.00,0.00 60.98,0.01 61.96,0.04 62.94,0.09 63.92,0.15 64.90,0.24 65.88,0.35 66.85,0.47 67.82,0.62 68.79,0.78 69.75,0.96 70.72,1.16 71.67,1.38 72.62,1.62 73.57,1.88 74.51,2.15 75.45,2.45 76.38,2.76 77.31,3.09 78.22,3.44 79.13,3.81 80.04,4.19 80.93,4.59 81.82,5.01 82.70,5.45 83.57,5.90 84.43,6.38 85.28,6.86 86.12,7.37 86.96,7.89 87.78,8.43 88.59,8.98 89.39,9.55 90.18,10.13 90.95,10.73 91.72,11.35 92.47,11.98 93.21,12.62 93.94,13.28 94.65,13.96 95.36,14.64 96.07,15.34 96.79,16.02 97.53,16.69 98.28,17.34 99.04,17.98 99.81,18.60 100.60,19.21 101.40,19.80 102.21,20.37 103.04,20.93 103.87,21.47 104.71,22.00 105.57,22.51 106.43,23.00 107.31,23.47 108.19,23.93 109.08,24.37 109.98,24.79 110.89,25.19 111.81,25.58 112.73,25.94 113.66,26.29 114.60,26.62 115.54,26.93 116.49,27.23 117.45,27.50 118.41,27.75 119.38,27.99 120.35,28.20 121.32,28.40 122.30,28.58 123.28,28.73 124.27,28.87 125.25,28.99 126.24,29.09 127.23,29.17 128.23,29.23 129.22,29.27 130.21,29.29 131.21,29.29 132.20,29.27 133.20,29.23 134.19,29.17 135.18,29.09 136.17,28.99 137.15,28.87 138.14,28.73 139.12,28.58 140.10,28.40 141.07,28.20 142.04,27.99 143.01,27.75 143.97,27.50 144.93,27.23 145.88,26.93 146.82,26.62 147.76,26.29 148.69,25.94 149.61,25.58 150.53,25.19 151.44,24.79 152.34,24.37 153.23,23.93 154.12,23.47 154.99,23.00 155.85,22.51 156.71,22.00 157.55,21.47 158.39,20.93 159.21,20.37 160.02,19.80 160.82,19.21 161.61,18.60 162.38,17.98 163.15,17.34 163.90,16.69 164.63,16.02 165.36,15.34 166.07,14.64 166.77,13.96 167.48,13.28 168.21,12.62 168.95,11.98 169.70,11.35 170.47,10.73 171.24,10.13 172.03,9.55 172.83,8.98 173.64,8.43 174.46,7.89 175.30,7.37 176.14,6.86 176.99,6.38 177.85,5.90 178.72,5.45 179.60,5.01 180.49,4.59 181.38,4.19 182.29,3.81 183.20,3.44 184.12,3.09 185.04,2.76 185.97,2.45 186.91,2.15 187.85,1.88 188.80,1.62 189.75,1.38 190.71,1.16 191.67,0.96 192.63,0.78 193.60,0.62 194.57,0.47 195.54,0.35 196.52,0.24 197.50,0.15 198.48,0.09 199.46,0.04 200.44,0.01 201.42,0.00 281.42,0.00">
        <lane id="approach_0" index="0" speed="13.89" length="291.48" shape="-0.00,0.00 60.00,0.00 60.98,0.01 61.96,0.04 62.94,0.09 63.92,0.15 64.90,0.24 65.88,0.35 66.85,0.47 67.82,0.62 68.79,0.78 69.75,0.96 70.72,1.16 71.67,1.38 72.62,1.62 73.57,1.88 74.51,2.15 75.45,2.45 76.38,2.76 77.31,3.09 78.22,3.44 79.13,3.81 80.04,4.19 80.93,4.59 81.82,5.01 82.70,5.45 83.57,5.90 84.43,6.38 85.28,6.86 86.12,7.37 86.96,7.89 87.78,8.43 88.59,8.98 89.39,9.55 90.18,10.13 90.95,10.73 91.72,11.35 92.47,11.98 93.21,12.62 93.94,13.28 94.65,13.96 95.36,14.64 96.07,15.34 96.79,16.02 97.53,16.69 98.28,17.34 99.04,17.98 99.81,18.60 100.60,19.21 101.40,19.80 102.21,20.37 103.04,20.93 103.87,21.47 104.71,22.00 105.57,22.51 106.43,23.00 107.31,23.47 108.19,23.93 109.08,24.37 109.98,24.79 110.89,25.19 111.81,25.58 112.73,25.94 113.66,26.29 114.60,26.62 115.54,26.93 116.49,27.23 117.45,27.50 118.41,27.75 119.38,27.99 120.35,28.20 121.32,28.40 122.30,28.58 123.28,28.73 124.27,28.87 125.25,28.99 126.24,29.09 127.23,29.17 128.23,29.23 129.22,29.27 130.21,29.29 131.21,29.29 132.20,29.27 133.20,29.23 134.19,29.17 135.18,29.09 136.17,28.99 137.15,28.87 138.14,28.73 139.12,28.58 140.10,28.40 141.07,28.20 142.04,27.99 143.01,27.75 143.97,27.50 144.93,27.23 145.88,26.93 146.82,26.62 147.76,26.29 148.69,25.94 149.61,25.58 150.53,25.19 151.44,24.79 152.34,24.37 153.23,23.93 154.12,23.47 154.99,23.00 155.85,22.51 156.71,22.00 157.55,21.47 158.39,20.93 159.21,20.37 160.02,19.80 160.82,19.21 161.61,18.60 162.38,17.98 163.15,17.34 163.90,16.69 164.63,16.02 165.36,15.34 166.07,14.64 166.77,13.96 167.48,13.28 168.21,12.62 168.95,11.98 169.70,11.35 170.47,10.73 171.24,10.13 172.03,9.55 172.83,8.98 173.64,8.43 174.46,7.89 175.30,7.37 176.14,6.86 176.99,6.38 177.85,5.90 178.72,5.45 179.60,5.01 180.49,4.59 181.38,4.19 182.29,3.81 183.20,3.44 184.12,3.09 185.04,2.76 185.97,2.45 186.91,2.15 187.85,1.88 188.80,1.62 189.75,1.38 190.71,1.16 191.67,0.96 192.63,0.78 193.60,0.62 194.57,0.47 195.54,0.35 196.52,0.24 197.50,0.15 198.48,0.09 199.46,0.04 200.44,0.01 201.42,0.00 275.82,0.00"/>
    </edge>
    <edge id="cross_in" from="cross_start" to="crossing" priority="-1" spreadType="center">
        <lane id="cross_in_0" index="0" speed="13.89" length="144.40" shape="281.42,150.00 281.42,5.60"/>
    </edge>
    <edge id="cross_out" from="crossing" to="cross_end" priority="-1" spreadType="center">
        <lane id="cross_out_0" index="0" speed="13.89" length="144.40" shape="281.42,-5.60 281.42,-150.00"/>
    </edge>
    <edge id="exit" from="crossing" to="exit_end" priority="-1" spreadType="center">
        <lane id="exit_0" index="0" speed="13.89" length="244.40" shape="287.02,0.00 531.42,0.00"/>
    </edge>

    <tlLogic id="crossing" type="static" programID="0" offset="0">
        <phase duration="15" state="rrGG"/>
        <phase duration="3"  state="rryy"/>
        <phase duration="1"  state="rrrr"/>
        <phase duration="17" state="GGrr"/>
        <phase duration="3"  state="yyrr"/>
        <phase duration="1"  state="rrrr"/>
    </tlLogic>

    <junction id="approach_start" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,1.60 -0.00,-1.60"/>
    <junction id="cross_end" type="dead_end" x="281.42" y="-150.00" incLanes="cross_out_0" intLanes="" shape="279.82,-150.00 283.02,-150.00"/>
    <junction id="cross_start" type="dead_end" x="281.42" y="150.00" incLanes="" intLanes="" shape="283.02,150.00 279.82,150.00"/>
    <junction id="crossing" type="traffic_light" x="281.42" y="0.00" incLanes="cross_in_0 approach_0" intLanes=":crossing_0_0 :crossing_1_0 :crossing_2_0 :crossing_3_0" shape="279.82,5.60 283.02,5.60 283.46,3.38 284.02,2.60 284.80,2.04 285.80,1.71 287.02,1.60 287.02,-1.60 284.80,-2.04 284.02,-2.60 283.46,-3.38 283.13,-4.38 283.02,-5.60 279.82,-5.60 279.38,-3.38 278.82,-2.60 278.04,-2.04 277.04,-1.71 275.82,-1.60 275.82,1.60 278.04,2.04 278.82,2.60 279.38,3.38 279.71,4.38">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="exit_end" type="dead_end" x="531.42" y="0.00" incLanes="exit_0" intLanes="" shape="531.42,-1.60 531.42,1.60"/>

    <connection from="approach" to="cross_out" fromLane="0" toLane="0" via=":crossing_2_0" tl="crossing" linkIndex="2" dir="r" state="O"/>
    <connection from="approach" to="exit" fromLane="0" toLane="0" via=":crossing_3_0" tl="crossing" linkIndex="3" dir="s" state="O"/>
    <connection from="cross_in" to="cross_out" fromLane="0" toLane="0" via=":crossing_0_0" tl="crossing" linkIndex="0" dir="s" state="o"/>
    <connection from="cross_in" to="exit" fromLane="0" toLane="0" via=":crossing_1_0" tl="crossing" linkIndex="1" dir="l" state="o"/>

    <connection from=":crossing_0" to="cross_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":crossing_1" to="exit" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":crossing_2" to="cross_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":crossing_3" to="exit" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
