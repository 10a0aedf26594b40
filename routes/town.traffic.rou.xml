<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 06:00:46.362516 by randomTrips.py UNKNOWN
<configuration>
    <begin value="1"/>
    <end value="900"/>
    <min-distance value="300.0"/>
    <net-file value="../nets/town.net.xml"/>
    <period value="0.4"/>
    <route-file value="town.traffic.rou.xml"/>
    <trip-attributes value="departLane=&quot;best&quot; departSpeed=&quot;max&quot;"/>
    <output-trip-file value="/tmp/tmp.99RY54lC52/town.traffic.rou.xml.trips.xml"/>
    <prefix value="car"/>
</configuration>
-->

<!-- generated on 2026-12-12 06:00:46 by Eclipse SUMO duarouter Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="../nets/town.net.xml"/>
        <route-files value="/tmp/tmp.99RY54lC52/town.traffic.rou.xml.trips.xml"/>
    </input>

    <output>
        <output-file value="town.traffic.rou.xml"/>
        <alternatives-output value="NUL"/>
    </output>

    <time>
        <begin value="1"/>
        <end value="900"/>
    </time>

    <report>
        <no-warnings value="true"/>
        <ignore-errors value="true"/>
        <no-step-log value="true"/>
    </report>

</configuration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vehicle id="car0" depart="1.00" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car1" depart="1.40" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car2" depart="1.80" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car3" depart="2.20" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car4" depart="2.60" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car5" depart="3.00" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car6" depart="3.40" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="car7" depart="3.80" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4 n2_4to2_3"/>
    </vehicle>
    <vehicle id="car8" depart="4.20" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car9" depart="4.60" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car10" depart="5.00" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car11" depart="5.40" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car12" depart="5.80" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car13" depart="6.20" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car14" depart="6.60" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car15" depart="7.00" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car16" depart="7.40" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car17" depart="7.80" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car18" depart="8.20" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car19" depart="8.60" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car20" depart="9.00" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car21" depart="9.40" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car22" depart="9.80" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car23" depart="10.20" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car24" depart="10.60" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car25" depart="11.00" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car26" depart="11.40" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car27" depart="11.80" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car28" depart="12.20" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car29" depart="12.60" departLane="best" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car30" depart="13.00" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car31" depart="13.40" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car32" depart="13.80" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car33" depart="14.20" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car34" depart="14.60" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car35" depart="15.00" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car36" depart="15.40" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car37" depart="15.80" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car38" depart="16.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car39" depart="16.60" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car40" depart="17.00" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car41" depart="17.40" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car42" depart="17.80" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car43" depart="18.20" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to0_3 n0_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car44" depart="18.60" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car45" depart="19.00" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car46" depart="19.40" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car47" depart="19.80" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car48" depart="20.20" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="car49" depart="20.60" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car50" depart="21.00" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car51" depart="21.40" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car52" depart="21.80" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_2 n0_2to1_2 n1_2to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car53" depart="22.20" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car54" depart="22.60" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car55" depart="23.00" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car56" depart="23.40" departLane="best" departSpeed="max">
        <route edges="n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1 n4_1to4_2 n4_2to3_2"/>
    </vehicle>
    <vehicle id="car57" depart="23.80" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car58" depart="24.20" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car59" depart="24.60" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car60" depart="25.00" departLane="best" departSpeed="max">
        <route edges="n2_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car61" depart="25.40" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car62" depart="25.80" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3 n0_3to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car63" depart="26.20" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car64" depart="26.60" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car65" depart="27.00" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car66" depart="27.40" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car67" depart="27.80" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car68" depart="28.20" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car69" depart="28.60" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car70" depart="29.00" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car71" depart="29.40" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car72" depart="29.80" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car73" depart="30.20" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car74" depart="30.60" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car75" depart="31.00" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car76" depart="31.40" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car77" depart="31.80" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car78" depart="32.20" departLane="best" departSpeed="max">
        <route edges="n2_2to2_3 n2_3to3_3 n3_3to3_2 n3_2to3_1 n3_1to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car79" depart="32.60" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car80" depart="33.00" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car81" depart="33.40" departLane="best" departSpeed="max">
        <route edges="n1_1to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car82" depart="33.80" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car83" depart="34.20" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car84" depart="34.60" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car85" depart="35.00" departLane="best" departSpeed="max">
        <route edges="n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car86" depart="35.40" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car87" depart="35.80" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car88" depart="36.20" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car89" depart="36.60" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="car90" depart="37.00" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car91" depart="37.40" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car92" depart="37.80" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car93" depart="38.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car94" depart="38.60" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car95" depart="39.00" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car96" depart="39.40" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car97" depart="39.80" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car98" depart="40.20" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car99" depart="40.60" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car100" depart="41.00" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car101" depart="41.40" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car102" depart="41.80" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car103" depart="42.20" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car104" depart="42.60" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car105" depart="43.00" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car106" depart="43.40" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car107" depart="43.80" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car108" depart="44.20" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car109" depart="44.60" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car110" depart="45.00" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car111" depart="45.40" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car112" depart="45.80" departLane="best" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car113" depart="46.20" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car114" depart="46.60" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car115" depart="47.00" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car116" depart="47.40" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car117" depart="47.80" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car118" depart="48.20" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to2_1 n2_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car119" depart="48.60" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car120" depart="49.00" departLane="best" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car121" depart="49.40" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car122" depart="49.80" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car123" depart="50.20" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car124" depart="50.60" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car125" depart="51.00" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car126" depart="51.40" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car127" depart="51.80" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car128" depart="52.20" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car129" depart="52.60" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car130" depart="53.00" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car131" depart="53.40" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car132" depart="53.80" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car133" depart="54.20" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car134" depart="54.60" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car135" depart="55.00" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to2_1"/>
    </vehicle>
    <vehicle id="car136" depart="55.40" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to1_1 n1_1to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car137" depart="55.80" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car138" depart="56.20" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car139" depart="56.60" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car140" depart="57.00" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car141" depart="57.40" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car142" depart="57.80" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="car143" depart="58.20" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car144" depart="58.60" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car145" depart="59.00" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car146" depart="59.40" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to2_1 n2_1to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car147" depart="59.80" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car148" depart="60.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car149" depart="60.60" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car150" depart="61.00" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car151" depart="61.40" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car152" depart="61.80" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to4_0 n4_0to4_1 n4_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car153" depart="62.20" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car154" depart="62.60" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car155" depart="63.00" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="car156" depart="63.40" departLane="best" departSpeed="max">
        <route edges="n2_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car157" depart="63.80" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car158" depart="64.20" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car159" depart="64.60" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car160" depart="65.00" departLane="best" departSpeed="max">
        <route edges="n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car161" depart="65.40" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car162" depart="65.80" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_3 n1_3to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="car163" depart="66.20" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car164" depart="66.60" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2"/>
    </vehicle>
    <vehicle id="car165" depart="67.00" departLane="best" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car166" depart="67.40" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to4_3 n4_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car167" depart="67.80" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car168" depart="68.20" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car169" depart="68.60" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car170" depart="69.00" departLane="best" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car171" depart="69.40" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to1_1 n1_1to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car172" depart="69.80" departLane="best" departSpeed="max">
        <route edges="n2_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car173" depart="70.20" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car174" depart="70.60" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car175" depart="71.00" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car176" depart="71.40" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car177" depart="71.80" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car178" depart="72.20" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_2 n0_2to1_2 n1_2to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car179" depart="72.60" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="car180" depart="73.00" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car181" depart="73.40" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car182" depart="73.80" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to3_2 n3_2to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="car183" depart="74.20" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car184" depart="74.60" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car185" depart="75.00" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car186" depart="75.40" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car187" depart="75.80" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car188" depart="76.20" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car189" depart="76.60" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car190" depart="77.00" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car191" depart="77.40" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car192" depart="77.80" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car193" depart="78.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car194" depart="78.60" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car195" depart="79.00" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car196" depart="79.40" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car197" depart="79.80" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car198" depart="80.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car199" depart="80.60" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car200" depart="81.00" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car201" depart="81.40" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car202" depart="81.80" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car203" depart="82.20" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car204" depart="82.60" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car205" depart="83.00" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car206" depart="83.40" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to1_0 n1_0to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car207" depart="83.80" departLane="best" departSpeed="max">
        <route edges="n2_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car208" depart="84.20" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car209" depart="84.60" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car210" depart="85.00" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car211" depart="85.40" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car212" depart="85.80" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car213" depart="86.20" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car214" depart="86.60" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car215" depart="87.00" departLane="best" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car216" depart="87.40" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car217" depart="87.80" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car218" depart="88.20" departLane="best" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car219" depart="88.60" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car220" depart="89.00" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car221" depart="89.40" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car222" depart="89.80" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car223" depart="90.20" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car224" depart="90.60" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="car225" depart="91.00" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car226" depart="91.40" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car227" depart="91.80" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car228" depart="92.20" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car229" depart="92.60" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car230" depart="93.00" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car231" depart="93.40" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car232" depart="93.80" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0 n2_0to2_1"/>
    </vehicle>
    <vehicle id="car233" depart="94.20" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car234" depart="94.60" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car235" depart="95.00" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car236" depart="95.40" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car237" depart="95.80" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to2_1 n2_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car238" depart="96.20" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car239" depart="96.60" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car240" depart="97.00" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car241" depart="97.40" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car242" depart="97.80" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car243" depart="98.20" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car244" depart="98.60" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car245" depart="99.00" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car246" depart="99.40" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car247" depart="99.80" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car248" depart="100.20" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car249" depart="100.60" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to3_2 n3_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car250" depart="101.00" departLane="best" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to1_1 n1_1to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car251" depart="101.40" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car252" depart="101.80" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car253" depart="102.20" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car254" depart="102.60" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="car255" depart="103.00" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car256" depart="103.40" departLane="best" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car257" depart="103.80" departLane="best" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car258" depart="104.20" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car259" depart="104.60" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car260" depart="105.00" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="car261" depart="105.40" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car262" depart="105.80" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car263" depart="106.20" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car264" depart="106.60" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car265" depart="107.00" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car266" depart="107.40" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car267" depart="107.80" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to3_0 n3_0to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car268" depart="108.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car269" depart="108.60" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car270" depart="109.00" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car271" depart="109.40" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car272" depart="109.80" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car273" depart="110.20" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car274" depart="110.60" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car275" depart="111.00" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car276" depart="111.40" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car277" depart="111.80" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car278" depart="112.20" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car279" depart="112.60" departLane="best" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car280" depart="113.00" departLane="best" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car281" depart="113.40" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to2_1 n2_1to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car282" depart="113.80" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car283" depart="114.20" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car284" depart="114.60" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car285" depart="115.00" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car286" depart="115.40" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car287" depart="115.80" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car288" depart="116.20" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car289" depart="116.60" departLane="best" departSpeed="max">
        <route edges="n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car290" depart="117.00" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car291" depart="117.40" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car292" depart="117.80" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car293" depart="118.20" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car294" depart="118.60" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car295" depart="119.00" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car296" depart="119.40" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car297" depart="119.80" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car298" depart="120.20" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car299" depart="120.60" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car300" depart="121.00" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car301" depart="121.40" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car302" depart="121.80" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to0_2 n0_2to1_2 n1_2to1_1 n1_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car303" depart="122.20" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car304" depart="122.60" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car305" depart="123.00" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car306" depart="123.40" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car307" depart="123.80" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car308" depart="124.20" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car309" depart="124.60" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car310" depart="125.00" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car311" depart="125.40" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car312" depart="125.80" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car313" depart="126.20" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car314" depart="126.60" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car315" depart="127.00" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car316" depart="127.40" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car317" depart="127.80" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car318" depart="128.20" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car319" depart="128.60" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car320" depart="129.00" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car321" depart="129.40" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car322" depart="129.80" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car323" depart="130.20" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car324" depart="130.60" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to4_1 n4_1to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car325" depart="131.00" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car326" depart="131.40" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car327" depart="131.80" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car328" depart="132.20" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car329" depart="132.60" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car330" depart="133.00" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car331" depart="133.40" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to4_3 n4_3to4_2 n4_2to3_2"/>
    </vehicle>
    <vehicle id="car332" depart="133.80" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to2_1"/>
    </vehicle>
    <vehicle id="car333" depart="134.20" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car334" depart="134.60" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car335" depart="135.00" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car336" depart="135.40" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car337" depart="135.80" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car338" depart="136.20" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car339" depart="136.60" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car340" depart="137.00" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car341" depart="137.40" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car342" depart="137.80" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car343" depart="138.20" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car344" depart="138.60" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car345" depart="139.00" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car346" depart="139.40" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="car347" depart="139.80" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car348" depart="140.20" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car349" depart="140.60" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car350" depart="141.00" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car351" depart="141.40" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2 n4_2to3_2"/>
    </vehicle>
    <vehicle id="car352" depart="141.80" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car353" depart="142.20" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_1 n0_1to1_1 n1_1to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car354" depart="142.60" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car355" depart="143.00" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car356" depart="143.40" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car357" depart="143.80" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car358" depart="144.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car359" depart="144.60" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car360" depart="145.00" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car361" depart="145.40" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car362" depart="145.80" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car363" depart="146.20" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car364" depart="146.60" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="car365" depart="147.00" departLane="best" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car366" depart="147.40" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car367" depart="147.80" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to2_1 n2_1to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car368" depart="148.20" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car369" depart="148.60" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car370" depart="149.00" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car371" depart="149.40" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car372" depart="149.80" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car373" depart="150.20" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car374" depart="150.60" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to4_1 n4_1to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car375" depart="151.00" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car376" depart="151.40" departLane="best" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car377" depart="151.80" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car378" depart="152.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car379" depart="152.60" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car380" depart="153.00" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car381" depart="153.40" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car382" depart="153.80" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car383" depart="154.20" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car384" depart="154.60" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car385" depart="155.00" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car386" depart="155.40" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car387" depart="155.80" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car388" depart="156.20" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car389" depart="156.60" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car390" depart="157.00" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car391" depart="157.40" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car392" depart="157.80" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car393" depart="158.20" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car394" depart="158.60" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car395" depart="159.00" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car396" depart="159.40" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car397" depart="159.80" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car398" depart="160.20" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car399" depart="160.60" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to2_4 n2_4to2_3"/>
    </vehicle>
    <vehicle id="car400" depart="161.00" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car401" depart="161.40" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car402" depart="161.80" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_3 n0_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car403" depart="162.20" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car404" depart="162.60" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car405" depart="163.00" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car406" depart="163.40" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="car407" depart="163.80" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car408" depart="164.20" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car409" depart="164.60" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to1_0 n1_0to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car410" depart="165.00" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="car411" depart="165.40" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car412" depart="165.80" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car413" depart="166.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car414" depart="166.60" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car415" depart="167.00" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car416" depart="167.40" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car417" depart="167.80" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car418" depart="168.20" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car419" depart="168.60" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car420" depart="169.00" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car421" depart="169.40" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car422" depart="169.80" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car423" depart="170.20" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car424" depart="170.60" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car425" depart="171.00" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car426" depart="171.40" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car427" depart="171.80" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to3_4 n3_4to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car428" depart="172.20" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car429" depart="172.60" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car430" depart="173.00" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car431" depart="173.40" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car432" depart="173.80" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car433" depart="174.20" departLane="best" departSpeed="max">
        <route edges="n2_2to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car434" depart="174.60" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car435" depart="175.00" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car436" depart="175.40" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car437" depart="175.80" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to2_4 n2_4to2_3"/>
    </vehicle>
    <vehicle id="car438" depart="176.20" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car439" depart="176.60" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car440" depart="177.00" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car441" depart="177.40" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to3_3 n3_3to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car442" depart="177.80" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car443" depart="178.20" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car444" depart="178.60" departLane="best" departSpeed="max">
        <route edges="n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car445" depart="179.00" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car446" depart="179.40" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car447" depart="179.80" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car448" depart="180.20" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car449" depart="180.60" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car450" depart="181.00" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car451" depart="181.40" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car452" depart="181.80" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car453" depart="182.20" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_1 n4_1to3_1 n3_1to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car454" depart="182.60" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car455" depart="183.00" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car456" depart="183.40" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car457" depart="183.80" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car458" depart="184.20" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car459" depart="184.60" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car460" depart="185.00" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car461" depart="185.40" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car462" depart="185.80" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car463" depart="186.20" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car464" depart="186.60" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car465" depart="187.00" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car466" depart="187.40" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car467" depart="187.80" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car468" depart="188.20" departLane="best" departSpeed="max">
        <route edges="n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car469" depart="188.60" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car470" depart="189.00" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car471" depart="189.40" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car472" depart="189.80" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car473" depart="190.20" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="car474" depart="190.60" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="car475" depart="191.00" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car476" depart="191.40" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car477" depart="191.80" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car478" depart="192.20" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car479" depart="192.60" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to3_3 n3_3to3_4 n3_4to2_4 n2_4to2_3"/>
    </vehicle>
    <vehicle id="car480" depart="193.00" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="car481" depart="193.40" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car482" depart="193.80" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car483" depart="194.20" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car484" depart="194.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car485" depart="195.00" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car486" depart="195.40" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="car487" depart="195.80" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car488" depart="196.20" departLane="best" departSpeed="max">
        <route edges="n2_1to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car489" depart="196.60" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car490" depart="197.00" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car491" depart="197.40" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car492" depart="197.80" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car493" depart="198.20" departLane="best" departSpeed="max">
        <route edges="n2_2to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car494" depart="198.60" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car495" depart="199.00" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car496" depart="199.40" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car497" depart="199.80" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car498" depart="200.20" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car499" depart="200.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car500" depart="201.00" departLane="best" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car501" depart="201.40" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car502" depart="201.80" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car503" depart="202.20" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car504" depart="202.60" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car505" depart="203.00" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to0_2 n0_2to1_2 n1_2to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car506" depart="203.40" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car507" depart="203.80" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car508" depart="204.20" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car509" depart="204.60" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car510" depart="205.00" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car511" depart="205.40" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car512" depart="205.80" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car513" depart="206.20" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car514" depart="206.60" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car515" depart="207.00" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car516" depart="207.40" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car517" depart="207.80" departLane="best" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to1_1 n1_1to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car518" depart="208.20" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to3_1 n3_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car519" depart="208.60" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car520" depart="209.00" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car521" depart="209.40" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car522" depart="209.80" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car523" depart="210.20" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car524" depart="210.60" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="car525" depart="211.00" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car526" depart="211.40" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car527" depart="211.80" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car528" depart="212.20" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car529" depart="212.60" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car530" depart="213.00" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car531" depart="213.40" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car532" depart="213.80" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car533" depart="214.20" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car534" depart="214.60" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car535" depart="215.00" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car536" depart="215.40" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car537" depart="215.80" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car538" depart="216.20" departLane="best" departSpeed="max">
        <route edges="n2_2to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car539" depart="216.60" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car540" depart="217.00" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car541" depart="217.40" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car542" depart="217.80" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car543" depart="218.20" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car544" depart="218.60" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car545" depart="219.00" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car546" depart="219.40" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car547" depart="219.80" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to1_1 n1_1to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car548" depart="220.20" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car549" depart="220.60" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car550" depart="221.00" departLane="best" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car551" depart="221.40" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car552" depart="221.80" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="car553" depart="222.20" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to3_2 n3_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car554" depart="222.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car555" depart="223.00" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car556" depart="223.40" departLane="best" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car557" depart="223.80" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car558" depart="224.20" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car559" depart="224.60" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0 n2_0to2_1"/>
    </vehicle>
    <vehicle id="car560" depart="225.00" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car561" depart="225.40" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car562" depart="225.80" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car563" depart="226.20" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car564" depart="226.60" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car565" depart="227.00" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="car566" depart="227.40" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car567" depart="227.80" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="car568" depart="228.20" departLane="best" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car569" depart="228.60" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car570" depart="229.00" departLane="best" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car571" depart="229.40" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car572" depart="229.80" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car573" depart="230.20" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car574" depart="230.60" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car575" depart="231.00" departLane="best" departSpeed="max">
        <route edges="n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car576" depart="231.40" departLane="best" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car577" depart="231.80" departLane="best" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car578" depart="232.20" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car579" depart="232.60" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car580" depart="233.00" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car581" depart="233.40" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car582" depart="233.80" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car583" depart="234.20" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car584" depart="234.60" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car585" depart="235.00" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to0_2 n0_2to1_2 n1_2to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car586" depart="235.40" departLane="best" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car587" depart="235.80" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_2 n4_2to3_2"/>
    </vehicle>
    <vehicle id="car588" depart="236.20" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car589" depart="236.60" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car590" depart="237.00" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car591" depart="237.40" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car592" depart="237.80" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to0_1 n0_1to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car593" depart="238.20" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car594" depart="238.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car595" depart="239.00" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car596" depart="239.40" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car597" depart="239.80" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car598" depart="240.20" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car599" depart="240.60" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car600" depart="241.00" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car601" depart="241.40" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car602" depart="241.80" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car603" depart="242.20" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car604" depart="242.60" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car605" depart="243.00" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car606" depart="243.40" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car607" depart="243.80" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car608" depart="244.20" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car609" depart="244.60" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car610" depart="245.00" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car611" depart="245.40" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car612" depart="245.80" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car613" depart="246.20" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car614" depart="246.60" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car615" depart="247.00" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car616" depart="247.40" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car617" depart="247.80" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car618" depart="248.20" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car619" depart="248.60" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="car620" depart="249.00" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car621" depart="249.40" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car622" depart="249.80" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car623" depart="250.20" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car624" depart="250.60" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car625" depart="251.00" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car626" depart="251.40" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car627" depart="251.80" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="car628" depart="252.20" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car629" depart="252.60" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car630" depart="253.00" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="car631" depart="253.40" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car632" depart="253.80" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="car633" depart="254.20" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car634" depart="254.60" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car635" depart="255.00" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="car636" depart="255.40" departLane="best" departSpeed="max">
        <route edges="n2_2to3_2 n3_2to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car637" depart="255.80" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car638" depart="256.20" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car639" depart="256.60" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1 n1_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car640" depart="257.00" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car641" depart="257.40" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car642" depart="257.80" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car643" depart="258.20" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car644" depart="258.60" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car645" depart="259.00" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car646" depart="259.40" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car647" depart="259.80" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car648" depart="260.20" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car649" depart="260.60" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car650" depart="261.00" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car651" depart="261.40" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car652" depart="261.80" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car653" depart="262.20" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car654" depart="262.60" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car655" depart="263.00" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car656" depart="263.40" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car657" depart="263.80" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car658" depart="264.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car659" depart="264.60" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car660" depart="265.00" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car661" depart="265.40" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car662" depart="265.80" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car663" depart="266.20" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car664" depart="266.60" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car665" depart="267.00" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car666" depart="267.40" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car667" depart="267.80" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car668" depart="268.20" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car669" depart="268.60" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car670" depart="269.00" departLane="best" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car671" depart="269.40" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to3_2 n3_2to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car672" depart="269.80" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car673" depart="270.20" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car674" depart="270.60" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car675" depart="271.00" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to3_4 n3_4to3_3 n3_3to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car676" depart="271.40" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car677" depart="271.80" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to2_1 n2_1to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car678" depart="272.20" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car679" depart="272.60" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car680" depart="273.00" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="car681" depart="273.40" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car682" depart="273.80" departLane="best" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car683" depart="274.20" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car684" depart="274.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car685" depart="275.00" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car686" depart="275.40" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car687" depart="275.80" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car688" depart="276.20" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to1_3 n1_3to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car689" depart="276.60" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car690" depart="277.00" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car691" depart="277.40" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car692" depart="277.80" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car693" depart="278.20" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car694" depart="278.60" departLane="best" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car695" depart="279.00" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car696" depart="279.40" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car697" depart="279.80" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car698" depart="280.20" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car699" depart="280.60" departLane="best" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car700" depart="281.00" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car701" depart="281.40" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car702" depart="281.80" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car703" depart="282.20" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car704" depart="282.60" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car705" depart="283.00" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car706" depart="283.40" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car707" depart="283.80" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car708" depart="284.20" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to4_0 n4_0to4_1 n4_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car709" depart="284.60" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car710" depart="285.00" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car711" depart="285.40" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car712" depart="285.80" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car713" depart="286.20" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car714" depart="286.60" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to2_1 n2_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car715" depart="287.00" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car716" depart="287.40" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car717" depart="287.80" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to3_1 n3_1to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car718" depart="288.20" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car719" depart="288.60" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car720" depart="289.00" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car721" depart="289.40" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car722" depart="289.80" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car723" depart="290.20" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car724" depart="290.60" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car725" depart="291.00" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car726" depart="291.40" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car727" depart="291.80" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car728" depart="292.20" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car729" depart="292.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car730" depart="293.00" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car731" depart="293.40" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car732" depart="293.80" departLane="best" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car733" depart="294.20" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car734" depart="294.60" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car735" depart="295.00" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car736" depart="295.40" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car737" depart="295.80" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car738" depart="296.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car739" depart="296.60" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car740" depart="297.00" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to1_3 n1_3to1_4 n1_4to2_4 n2_4to2_3"/>
    </vehicle>
    <vehicle id="car741" depart="297.40" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car742" depart="297.80" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2 n4_2to3_2"/>
    </vehicle>
    <vehicle id="car743" depart="298.20" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to3_3 n3_3to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car744" depart="298.60" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car745" depart="299.00" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car746" depart="299.40" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car747" depart="299.80" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car748" depart="300.20" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car749" depart="300.60" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car750" depart="301.00" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car751" depart="301.40" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car752" depart="301.80" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car753" depart="302.20" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car754" depart="302.60" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car755" depart="303.00" departLane="best" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car756" depart="303.40" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car757" depart="303.80" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car758" depart="304.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car759" depart="304.60" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car760" depart="305.00" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car761" depart="305.40" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car762" depart="305.80" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car763" depart="306.20" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car764" depart="306.60" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car765" depart="307.00" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car766" depart="307.40" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to3_2 n3_2to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car767" depart="307.80" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car768" depart="308.20" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car769" depart="308.60" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car770" depart="309.00" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car771" depart="309.40" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car772" depart="309.80" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car773" depart="310.20" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="car774" depart="310.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car775" depart="311.00" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to1_1 n1_1to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car776" depart="311.40" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car777" depart="311.80" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car778" depart="312.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car779" depart="312.60" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to3_0 n3_0to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car780" depart="313.00" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car781" depart="313.40" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car782" depart="313.80" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car783" depart="314.20" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car784" depart="314.60" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car785" depart="315.00" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car786" depart="315.40" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car787" depart="315.80" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car788" depart="316.20" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car789" depart="316.60" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car790" depart="317.00" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car791" depart="317.40" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car792" depart="317.80" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="car793" depart="318.20" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car794" depart="318.60" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car795" depart="319.00" departLane="best" departSpeed="max">
        <route edges="n2_2to2_3 n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car796" depart="319.40" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car797" depart="319.80" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car798" depart="320.20" departLane="best" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car799" depart="320.60" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car800" depart="321.00" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car801" depart="321.40" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car802" depart="321.80" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car803" depart="322.20" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car804" depart="322.60" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car805" depart="323.00" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car806" depart="323.40" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car807" depart="323.80" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car808" depart="324.20" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car809" depart="324.60" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car810" depart="325.00" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car811" depart="325.40" departLane="best" departSpeed="max">
        <route edges="n1_1to1_2 n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car812" depart="325.80" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to1_3 n1_3to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car813" depart="326.20" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car814" depart="326.60" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car815" depart="327.00" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car816" depart="327.40" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car817" depart="327.80" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car818" depart="328.20" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car819" depart="328.60" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car820" depart="329.00" departLane="best" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car821" depart="329.40" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car822" depart="329.80" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car823" depart="330.20" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car824" depart="330.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car825" depart="331.00" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car826" depart="331.40" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car827" depart="331.80" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car828" depart="332.20" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car829" depart="332.60" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car830" depart="333.00" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car831" depart="333.40" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car832" depart="333.80" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car833" depart="334.20" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car834" depart="334.60" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car835" depart="335.00" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car836" depart="335.40" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2 n4_2to3_2"/>
    </vehicle>
    <vehicle id="car837" depart="335.80" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car838" depart="336.20" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car839" depart="336.60" departLane="best" departSpeed="max">
        <route edges="n1_1to1_2 n1_2to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car840" depart="337.00" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car841" depart="337.40" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car842" depart="337.80" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car843" depart="338.20" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car844" depart="338.60" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car845" depart="339.00" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car846" depart="339.40" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car847" depart="339.80" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car848" depart="340.20" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car849" depart="340.60" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0 n2_0to2_1"/>
    </vehicle>
    <vehicle id="car850" depart="341.00" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car851" depart="341.40" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car852" depart="341.80" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car853" depart="342.20" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car854" depart="342.60" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car855" depart="343.00" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car856" depart="343.40" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car857" depart="343.80" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car858" depart="344.20" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="car859" depart="344.60" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car860" depart="345.00" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="car861" depart="345.40" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car862" depart="345.80" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car863" depart="346.20" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car864" depart="346.60" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car865" depart="347.00" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car866" depart="347.40" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car867" depart="347.80" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car868" depart="348.20" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car869" depart="348.60" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car870" depart="349.00" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car871" depart="349.40" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car872" depart="349.80" departLane="best" departSpeed="max">
        <route edges="n2_2to3_2 n3_2to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car873" depart="350.20" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car874" depart="350.60" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car875" depart="351.00" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car876" depart="351.40" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car877" depart="351.80" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car878" depart="352.20" departLane="best" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car879" depart="352.60" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car880" depart="353.00" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car881" depart="353.40" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car882" depart="353.80" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to2_1 n2_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car883" depart="354.20" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car884" depart="354.60" departLane="best" departSpeed="max">
        <route edges="n2_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car885" depart="355.00" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car886" depart="355.40" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car887" depart="355.80" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car888" depart="356.20" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car889" depart="356.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car890" depart="357.00" departLane="best" departSpeed="max">
        <route edges="n2_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car891" depart="357.40" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car892" depart="357.80" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car893" depart="358.20" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car894" depart="358.60" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car895" depart="359.00" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2"/>
    </vehicle>
    <vehicle id="car896" depart="359.40" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car897" depart="359.80" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to1_1 n1_1to1_0 n1_0to2_0 n2_0to2_1"/>
    </vehicle>
    <vehicle id="car898" depart="360.20" departLane="best" departSpeed="max">
        <route edges="n1_1to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car899" depart="360.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car900" depart="361.00" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car901" depart="361.40" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="car902" depart="361.80" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car903" depart="362.20" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car904" depart="362.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car905" depart="363.00" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car906" depart="363.40" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to3_1 n3_1to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car907" depart="363.80" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car908" depart="364.20" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to3_3 n3_3to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="car909" depart="364.60" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car910" depart="365.00" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car911" depart="365.40" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car912" depart="365.80" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car913" depart="366.20" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car914" depart="366.60" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car915" depart="367.00" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car916" depart="367.40" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car917" depart="367.80" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car918" depart="368.20" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car919" depart="368.60" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="car920" depart="369.00" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car921" depart="369.40" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car922" depart="369.80" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car923" depart="370.20" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car924" depart="370.60" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to0_2 n0_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car925" depart="371.00" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car926" depart="371.40" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car927" depart="371.80" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car928" depart="372.20" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car929" depart="372.60" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car930" depart="373.00" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2 n4_2to3_2"/>
    </vehicle>
    <vehicle id="car931" depart="373.40" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car932" depart="373.80" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to1_1 n1_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car933" depart="374.20" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car934" depart="374.60" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car935" depart="375.00" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to3_0 n3_0to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car936" depart="375.40" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car937" depart="375.80" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car938" depart="376.20" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car939" depart="376.60" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car940" depart="377.00" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car941" depart="377.40" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="car942" depart="377.80" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car943" depart="378.20" departLane="best" departSpeed="max">
        <route edges="n2_2to2_3 n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car944" depart="378.60" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car945" depart="379.00" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car946" depart="379.40" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car947" depart="379.80" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car948" depart="380.20" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car949" depart="380.60" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car950" depart="381.00" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car951" depart="381.40" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car952" depart="381.80" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car953" depart="382.20" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car954" depart="382.60" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to2_4 n2_4to2_3"/>
    </vehicle>
    <vehicle id="car955" depart="383.00" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car956" depart="383.40" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car957" depart="383.80" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car958" depart="384.20" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car959" depart="384.60" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car960" depart="385.00" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car961" depart="385.40" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car962" depart="385.80" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car963" depart="386.20" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car964" depart="386.60" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car965" depart="387.00" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car966" depart="387.40" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car967" depart="387.80" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car968" depart="388.20" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car969" depart="388.60" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car970" depart="389.00" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car971" depart="389.40" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car972" depart="389.80" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car973" depart="390.20" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car974" depart="390.60" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car975" depart="391.00" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car976" depart="391.40" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car977" depart="391.80" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car978" depart="392.20" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car979" depart="392.60" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car980" depart="393.00" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car981" depart="393.40" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car982" depart="393.80" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car983" depart="394.20" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car984" depart="394.60" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car985" depart="395.00" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="car986" depart="395.40" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car987" depart="395.80" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car988" depart="396.20" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car989" depart="396.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car990" depart="397.00" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car991" depart="397.40" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car992" depart="397.80" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car993" depart="398.20" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car994" depart="398.60" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car995" depart="399.00" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car996" depart="399.40" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car997" depart="399.80" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to2_1 n2_1to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car998" depart="400.20" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car999" depart="400.60" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car1000" depart="401.00" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car1001" depart="401.40" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car1002" depart="401.80" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car1003" depart="402.20" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car1004" depart="402.60" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car1005" depart="403.00" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car1006" depart="403.40" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="car1007" depart="403.80" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car1008" depart="404.20" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3"/>
    </vehicle>
    <vehicle id="car1009" depart="404.60" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car1010" depart="405.00" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car1011" depart="405.40" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car1012" depart="405.80" departLane="best" departSpeed="max">
        <route edges="n2_1to3_1 n3_1to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car1013" depart="406.20" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car1014" depart="406.60" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car1015" depart="407.00" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car1016" depart="407.40" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car1017" depart="407.80" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car1018" depart="408.20" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car1019" depart="408.60" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car1020" depart="409.00" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1021" depart="409.40" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_2 n4_2to3_2"/>
    </vehicle>
    <vehicle id="car1022" depart="409.80" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car1023" depart="410.20" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car1024" depart="410.60" departLane="best" departSpeed="max">
        <route edges="n2_2to3_2 n3_2to3_1 n3_1to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car1025" depart="411.00" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car1026" depart="411.40" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_4 n3_4to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car1027" depart="411.80" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0 n2_0to2_1"/>
    </vehicle>
    <vehicle id="car1028" depart="412.20" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car1029" depart="412.60" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car1030" depart="413.00" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1031" depart="413.40" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car1032" depart="413.80" departLane="best" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to0_4 n0_4to0_3 n0_3to0_2 n0_2to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car1033" depart="414.20" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="car1034" depart="414.60" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car1035" depart="415.00" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car1036" depart="415.40" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car1037" depart="415.80" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car1038" depart="416.20" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car1039" depart="416.60" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car1040" depart="417.00" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car1041" depart="417.40" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="car1042" depart="417.80" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car1043" depart="418.20" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car1044" depart="418.60" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car1045" depart="419.00" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car1046" depart="419.40" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car1047" depart="419.80" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car1048" depart="420.20" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car1049" depart="420.60" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car1050" depart="421.00" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car1051" depart="421.40" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car1052" depart="421.80" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car1053" depart="422.20" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car1054" depart="422.60" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car1055" depart="423.00" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car1056" depart="423.40" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car1057" depart="423.80" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car1058" depart="424.20" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car1059" depart="424.60" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car1060" depart="425.00" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car1061" depart="425.40" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car1062" depart="425.80" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car1063" depart="426.20" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car1064" depart="426.60" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="car1065" depart="427.00" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car1066" depart="427.40" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car1067" depart="427.80" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car1068" depart="428.20" departLane="best" departSpeed="max">
        <route edges="n2_2to2_3 n2_3to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car1069" depart="428.60" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to0_1 n0_1to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car1070" depart="429.00" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car1071" depart="429.40" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car1072" depart="429.80" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car1073" depart="430.20" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car1074" depart="430.60" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car1075" depart="431.00" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car1076" depart="431.40" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to1_3 n1_3to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car1077" depart="431.80" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car1078" depart="432.20" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car1079" depart="432.60" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car1080" depart="433.00" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car1081" depart="433.40" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car1082" depart="433.80" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car1083" depart="434.20" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car1084" depart="434.60" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car1085" depart="435.00" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car1086" depart="435.40" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car1087" depart="435.80" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car1088" depart="436.20" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="car1089" depart="436.60" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1090" depart="437.00" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to3_0 n3_0to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car1091" depart="437.40" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car1092" depart="437.80" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car1093" depart="438.20" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car1094" depart="438.60" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car1095" depart="439.00" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car1096" depart="439.40" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2 n4_2to3_2"/>
    </vehicle>
    <vehicle id="car1097" depart="439.80" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car1098" depart="440.20" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car1099" depart="440.60" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car1100" depart="441.00" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car1101" depart="441.40" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car1102" depart="441.80" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car1103" depart="442.20" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1104" depart="442.60" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car1105" depart="443.00" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="car1106" depart="443.40" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="car1107" depart="443.80" departLane="best" departSpeed="max">
        <route edges="n2_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car1108" depart="444.20" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car1109" depart="444.60" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car1110" depart="445.00" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car1111" depart="445.40" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car1112" depart="445.80" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="car1113" depart="446.20" departLane="best" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car1114" depart="446.60" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car1115" depart="447.00" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car1116" depart="447.40" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1117" depart="447.80" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car1118" depart="448.20" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car1119" depart="448.60" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car1120" depart="449.00" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car1121" depart="449.40" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1122" depart="449.80" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car1123" depart="450.20" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car1124" depart="450.60" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="car1125" depart="451.00" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car1126" depart="451.40" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car1127" depart="451.80" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car1128" depart="452.20" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car1129" depart="452.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car1130" depart="453.00" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car1131" depart="453.40" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1132" depart="453.80" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car1133" depart="454.20" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car1134" depart="454.60" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car1135" depart="455.00" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to2_4 n2_4to2_3"/>
    </vehicle>
    <vehicle id="car1136" depart="455.40" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car1137" depart="455.80" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car1138" depart="456.20" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car1139" depart="456.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car1140" depart="457.00" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car1141" depart="457.40" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1142" depart="457.80" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car1143" depart="458.20" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car1144" depart="458.60" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car1145" depart="459.00" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car1146" depart="459.40" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car1147" depart="459.80" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car1148" depart="460.20" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car1149" depart="460.60" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car1150" depart="461.00" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car1151" depart="461.40" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car1152" depart="461.80" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1153" depart="462.20" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car1154" depart="462.60" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car1155" depart="463.00" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car1156" depart="463.40" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car1157" depart="463.80" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to2_1"/>
    </vehicle>
    <vehicle id="car1158" depart="464.20" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car1159" depart="464.60" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car1160" depart="465.00" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car1161" depart="465.40" departLane="best" departSpeed="max">
        <route edges="n2_2to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car1162" depart="465.80" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car1163" depart="466.20" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car1164" depart="466.60" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car1165" depart="467.00" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car1166" depart="467.40" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1167" depart="467.80" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car1168" depart="468.20" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car1169" depart="468.60" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car1170" depart="469.00" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car1171" depart="469.40" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car1172" depart="469.80" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car1173" depart="470.20" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car1174" depart="470.60" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car1175" depart="471.00" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car1176" depart="471.40" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1177" depart="471.80" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car1178" depart="472.20" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car1179" depart="472.60" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car1180" depart="473.00" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car1181" depart="473.40" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car1182" depart="473.80" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car1183" depart="474.20" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car1184" depart="474.60" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="car1185" depart="475.00" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car1186" depart="475.40" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car1187" depart="475.80" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car1188" depart="476.20" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car1189" depart="476.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car1190" depart="477.00" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car1191" depart="477.40" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car1192" depart="477.80" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="car1193" depart="478.20" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car1194" depart="478.60" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car1195" depart="479.00" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car1196" depart="479.40" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car1197" depart="479.80" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car1198" depart="480.20" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car1199" depart="480.60" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car1200" depart="481.00" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car1201" depart="481.40" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car1202" depart="481.80" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="car1203" depart="482.20" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car1204" depart="482.60" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car1205" depart="483.00" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2"/>
    </vehicle>
    <vehicle id="car1206" depart="483.40" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1207" depart="483.80" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car1208" depart="484.20" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car1209" depart="484.60" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car1210" depart="485.00" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_3 n0_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car1211" depart="485.40" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car1212" depart="485.80" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car1213" depart="486.20" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car1214" depart="486.60" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car1215" depart="487.00" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car1216" depart="487.40" departLane="best" departSpeed="max">
        <route edges="n2_2to2_3 n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car1217" depart="487.80" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="car1218" depart="488.20" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_4 n1_4to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car1219" depart="488.60" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car1220" depart="489.00" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car1221" depart="489.40" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car1222" depart="489.80" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1223" depart="490.20" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car1224" depart="490.60" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car1225" depart="491.00" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car1226" depart="491.40" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car1227" depart="491.80" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car1228" depart="492.20" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car1229" depart="492.60" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car1230" depart="493.00" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car1231" depart="493.40" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car1232" depart="493.80" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car1233" depart="494.20" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car1234" depart="494.60" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car1235" depart="495.00" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1236" depart="495.40" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="car1237" depart="495.80" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car1238" depart="496.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car1239" depart="496.60" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to3_1 n3_1to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car1240" depart="497.00" departLane="best" departSpeed="max">
        <route edges="n2_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car1241" depart="497.40" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car1242" depart="497.80" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car1243" depart="498.20" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car1244" depart="498.60" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car1245" depart="499.00" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car1246" depart="499.40" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car1247" depart="499.80" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car1248" depart="500.20" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car1249" depart="500.60" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car1250" depart="501.00" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car1251" depart="501.40" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car1252" depart="501.80" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car1253" depart="502.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car1254" depart="502.60" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car1255" depart="503.00" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car1256" depart="503.40" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car1257" depart="503.80" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car1258" depart="504.20" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car1259" depart="504.60" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car1260" depart="505.00" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car1261" depart="505.40" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car1262" depart="505.80" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car1263" depart="506.20" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car1264" depart="506.60" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="car1265" depart="507.00" departLane="best" departSpeed="max">
        <route edges="n2_2to2_3 n2_3to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car1266" depart="507.40" departLane="best" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0 n2_0to2_1"/>
    </vehicle>
    <vehicle id="car1267" depart="507.80" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2 n4_2to3_2"/>
    </vehicle>
    <vehicle id="car1268" depart="508.20" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car1269" depart="508.60" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car1270" depart="509.00" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car1271" depart="509.40" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car1272" depart="509.80" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car1273" depart="510.20" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="car1274" depart="510.60" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car1275" depart="511.00" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car1276" depart="511.40" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car1277" depart="511.80" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car1278" depart="512.20" departLane="best" departSpeed="max">
        <route edges="n2_2to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1279" depart="512.60" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car1280" depart="513.00" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car1281" depart="513.40" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car1282" depart="513.80" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1283" depart="514.20" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car1284" depart="514.60" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to0_2 n0_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car1285" depart="515.00" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1286" depart="515.40" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car1287" depart="515.80" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car1288" depart="516.20" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car1289" depart="516.60" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="car1290" depart="517.00" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car1291" depart="517.40" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car1292" depart="517.80" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car1293" depart="518.20" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car1294" depart="518.60" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car1295" depart="519.00" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to1_1 n1_1to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car1296" depart="519.40" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car1297" depart="519.80" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car1298" depart="520.20" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1299" depart="520.60" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car1300" depart="521.00" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car1301" depart="521.40" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car1302" depart="521.80" departLane="best" departSpeed="max">
        <route edges="n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car1303" depart="522.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car1304" depart="522.60" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car1305" depart="523.00" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car1306" depart="523.40" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1307" depart="523.80" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car1308" depart="524.20" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car1309" depart="524.60" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to3_1 n3_1to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1310" depart="525.00" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car1311" depart="525.40" departLane="best" departSpeed="max">
        <route edges="n1_1to1_2 n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car1312" depart="525.80" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car1313" depart="526.20" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1314" depart="526.60" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car1315" depart="527.00" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to2_1"/>
    </vehicle>
    <vehicle id="car1316" depart="527.40" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="car1317" depart="527.80" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car1318" depart="528.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car1319" depart="528.60" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car1320" depart="529.00" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car1321" depart="529.40" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car1322" depart="529.80" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car1323" depart="530.20" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car1324" depart="530.60" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car1325" depart="531.00" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to3_0 n3_0to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1326" depart="531.40" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car1327" depart="531.80" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car1328" depart="532.20" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1329" depart="532.60" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car1330" depart="533.00" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car1331" depart="533.40" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car1332" depart="533.80" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car1333" depart="534.20" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car1334" depart="534.60" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car1335" depart="535.00" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to2_4 n2_4to2_3"/>
    </vehicle>
    <vehicle id="car1336" depart="535.40" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car1337" depart="535.80" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car1338" depart="536.20" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car1339" depart="536.60" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1340" depart="537.00" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car1341" depart="537.40" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car1342" depart="537.80" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car1343" depart="538.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car1344" depart="538.60" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car1345" depart="539.00" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car1346" depart="539.40" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car1347" depart="539.80" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1348" depart="540.20" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car1349" depart="540.60" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car1350" depart="541.00" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car1351" depart="541.40" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car1352" depart="541.80" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to4_1 n4_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car1353" depart="542.20" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1354" depart="542.60" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car1355" depart="543.00" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car1356" depart="543.40" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car1357" depart="543.80" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car1358" depart="544.20" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car1359" depart="544.60" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car1360" depart="545.00" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car1361" depart="545.40" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car1362" depart="545.80" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car1363" depart="546.20" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1364" depart="546.60" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car1365" depart="547.00" departLane="best" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car1366" depart="547.40" departLane="best" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car1367" depart="547.80" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car1368" depart="548.20" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car1369" depart="548.60" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car1370" depart="549.00" departLane="best" departSpeed="max">
        <route edges="n2_2to2_3 n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car1371" depart="549.40" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car1372" depart="549.80" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1373" depart="550.20" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1374" depart="550.60" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car1375" depart="551.00" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car1376" depart="551.40" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car1377" depart="551.80" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car1378" depart="552.20" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car1379" depart="552.60" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car1380" depart="553.00" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car1381" depart="553.40" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car1382" depart="553.80" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1383" depart="554.20" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car1384" depart="554.60" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car1385" depart="555.00" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car1386" depart="555.40" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car1387" depart="555.80" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car1388" depart="556.20" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car1389" depart="556.60" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car1390" depart="557.00" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car1391" depart="557.40" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car1392" depart="557.80" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car1393" depart="558.20" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car1394" depart="558.60" departLane="best" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car1395" depart="559.00" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car1396" depart="559.40" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car1397" depart="559.80" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car1398" depart="560.20" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car1399" depart="560.60" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="car1400" depart="561.00" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car1401" depart="561.40" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car1402" depart="561.80" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="car1403" depart="562.20" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car1404" depart="562.60" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car1405" depart="563.00" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car1406" depart="563.40" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car1407" depart="563.80" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car1408" depart="564.20" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car1409" depart="564.60" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car1410" depart="565.00" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car1411" depart="565.40" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car1412" depart="565.80" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car1413" depart="566.20" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car1414" depart="566.60" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car1415" depart="567.00" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car1416" depart="567.40" departLane="best" departSpeed="max">
        <route edges="n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1417" depart="567.80" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car1418" depart="568.20" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car1419" depart="568.60" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car1420" depart="569.00" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car1421" depart="569.40" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0 n2_0to2_1"/>
    </vehicle>
    <vehicle id="car1422" depart="569.80" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car1423" depart="570.20" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car1424" depart="570.60" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car1425" depart="571.00" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car1426" depart="571.40" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car1427" depart="571.80" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car1428" depart="572.20" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car1429" depart="572.60" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car1430" depart="573.00" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car1431" depart="573.40" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car1432" depart="573.80" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car1433" depart="574.20" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car1434" depart="574.60" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car1435" depart="575.00" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car1436" depart="575.40" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car1437" depart="575.80" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car1438" depart="576.20" departLane="best" departSpeed="max">
        <route edges="n2_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car1439" depart="576.60" departLane="best" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car1440" depart="577.00" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car1441" depart="577.40" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car1442" depart="577.80" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car1443" depart="578.20" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car1444" depart="578.60" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car1445" depart="579.00" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to3_1 n3_1to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car1446" depart="579.40" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car1447" depart="579.80" departLane="best" departSpeed="max">
        <route edges="n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car1448" depart="580.20" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1449" depart="580.60" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1450" depart="581.00" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car1451" depart="581.40" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car1452" depart="581.80" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car1453" depart="582.20" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car1454" depart="582.60" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car1455" depart="583.00" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car1456" depart="583.40" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car1457" depart="583.80" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to0_3 n0_3to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car1458" depart="584.20" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to1_3 n1_3to0_3 n0_3to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car1459" depart="584.60" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car1460" depart="585.00" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car1461" depart="585.40" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1462" depart="585.80" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car1463" depart="586.20" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car1464" depart="586.60" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_1 n1_1to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car1465" depart="587.00" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1466" depart="587.40" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car1467" depart="587.80" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1468" depart="588.20" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car1469" depart="588.60" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car1470" depart="589.00" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car1471" depart="589.40" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car1472" depart="589.80" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car1473" depart="590.20" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car1474" depart="590.60" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="car1475" depart="591.00" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car1476" depart="591.40" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car1477" depart="591.80" departLane="best" departSpeed="max">
        <route edges="n2_2to3_2 n3_2to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car1478" depart="592.20" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car1479" depart="592.60" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car1480" depart="593.00" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1481" depart="593.40" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car1482" depart="593.80" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car1483" depart="594.20" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car1484" depart="594.60" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car1485" depart="595.00" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car1486" depart="595.40" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car1487" depart="595.80" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car1488" depart="596.20" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car1489" depart="596.60" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car1490" depart="597.00" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car1491" depart="597.40" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1492" depart="597.80" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to0_2 n0_2to1_2 n1_2to1_1 n1_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car1493" depart="598.20" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car1494" depart="598.60" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car1495" depart="599.00" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car1496" depart="599.40" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car1497" depart="599.80" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to3_1 n3_1to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car1498" depart="600.20" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car1499" depart="600.60" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car1500" depart="601.00" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car1501" depart="601.40" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car1502" depart="601.80" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="car1503" depart="602.20" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car1504" depart="602.60" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car1505" depart="603.00" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="car1506" depart="603.40" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1507" depart="603.80" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car1508" depart="604.20" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car1509" depart="604.60" departLane="best" departSpeed="max">
        <route edges="n1_1to1_2 n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car1510" depart="605.00" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car1511" depart="605.40" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1512" depart="605.80" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car1513" depart="606.20" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to3_3 n3_3to3_4 n3_4to2_4 n2_4to2_3"/>
    </vehicle>
    <vehicle id="car1514" depart="606.60" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car1515" depart="607.00" departLane="best" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car1516" depart="607.40" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car1517" depart="607.80" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car1518" depart="608.20" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car1519" depart="608.60" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car1520" depart="609.00" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car1521" depart="609.40" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to1_3 n1_3to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="car1522" depart="609.80" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car1523" depart="610.20" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car1524" depart="610.60" departLane="best" departSpeed="max">
        <route edges="n2_2to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car1525" depart="611.00" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car1526" depart="611.40" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1527" depart="611.80" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car1528" depart="612.20" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to3_1 n3_1to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car1529" depart="612.60" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car1530" depart="613.00" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car1531" depart="613.40" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="car1532" depart="613.80" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car1533" depart="614.20" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car1534" depart="614.60" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car1535" depart="615.00" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car1536" depart="615.40" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car1537" depart="615.80" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car1538" depart="616.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car1539" depart="616.60" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car1540" depart="617.00" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1541" depart="617.40" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to1_1 n1_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car1542" depart="617.80" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car1543" depart="618.20" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1544" depart="618.60" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car1545" depart="619.00" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1546" depart="619.40" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car1547" depart="619.80" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car1548" depart="620.20" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car1549" depart="620.60" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car1550" depart="621.00" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car1551" depart="621.40" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car1552" depart="621.80" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car1553" depart="622.20" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car1554" depart="622.60" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car1555" depart="623.00" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car1556" depart="623.40" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car1557" depart="623.80" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to2_1 n2_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car1558" depart="624.20" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car1559" depart="624.60" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car1560" depart="625.00" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car1561" depart="625.40" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car1562" depart="625.80" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car1563" depart="626.20" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car1564" depart="626.60" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car1565" depart="627.00" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car1566" depart="627.40" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car1567" depart="627.80" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car1568" depart="628.20" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="car1569" depart="628.60" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car1570" depart="629.00" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car1571" depart="629.40" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car1572" depart="629.80" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car1573" depart="630.20" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car1574" depart="630.60" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car1575" depart="631.00" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car1576" depart="631.40" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car1577" depart="631.80" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car1578" depart="632.20" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car1579" depart="632.60" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car1580" depart="633.00" departLane="best" departSpeed="max">
        <route edges="n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car1581" depart="633.40" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car1582" depart="633.80" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car1583" depart="634.20" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car1584" depart="634.60" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car1585" depart="635.00" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car1586" depart="635.40" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="car1587" depart="635.80" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car1588" depart="636.20" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car1589" depart="636.60" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1590" depart="637.00" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car1591" depart="637.40" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car1592" depart="637.80" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car1593" depart="638.20" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1594" depart="638.60" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car1595" depart="639.00" departLane="best" departSpeed="max">
        <route edges="n2_2to3_2 n3_2to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car1596" depart="639.40" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car1597" depart="639.80" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car1598" depart="640.20" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car1599" depart="640.60" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car1600" depart="641.00" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to1_2 n1_2to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="car1601" depart="641.40" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1602" depart="641.80" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car1603" depart="642.20" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car1604" depart="642.60" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car1605" depart="643.00" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1606" depart="643.40" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car1607" depart="643.80" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car1608" depart="644.20" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="car1609" depart="644.60" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car1610" depart="645.00" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car1611" depart="645.40" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="car1612" depart="645.80" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car1613" depart="646.20" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to3_1 n3_1to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car1614" depart="646.60" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car1615" depart="647.00" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car1616" depart="647.40" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car1617" depart="647.80" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car1618" depart="648.20" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car1619" depart="648.60" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to1_0 n1_0to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car1620" depart="649.00" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car1621" depart="649.40" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car1622" depart="649.80" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car1623" depart="650.20" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car1624" depart="650.60" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1625" depart="651.00" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car1626" depart="651.40" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car1627" depart="651.80" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car1628" depart="652.20" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1629" depart="652.60" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car1630" depart="653.00" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3"/>
    </vehicle>
    <vehicle id="car1631" depart="653.40" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car1632" depart="653.80" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car1633" depart="654.20" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car1634" depart="654.60" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car1635" depart="655.00" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car1636" depart="655.40" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car1637" depart="655.80" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car1638" depart="656.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car1639" depart="656.60" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car1640" depart="657.00" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1641" depart="657.40" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car1642" depart="657.80" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car1643" depart="658.20" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car1644" depart="658.60" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car1645" depart="659.00" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car1646" depart="659.40" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car1647" depart="659.80" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car1648" depart="660.20" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car1649" depart="660.60" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1650" depart="661.00" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car1651" depart="661.40" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car1652" depart="661.80" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car1653" depart="662.20" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car1654" depart="662.60" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1655" depart="663.00" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car1656" depart="663.40" departLane="best" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to2_4 n2_4to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car1657" depart="663.80" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car1658" depart="664.20" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car1659" depart="664.60" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car1660" depart="665.00" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car1661" depart="665.40" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car1662" depart="665.80" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car1663" depart="666.20" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car1664" depart="666.60" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car1665" depart="667.00" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car1666" depart="667.40" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car1667" depart="667.80" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car1668" depart="668.20" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car1669" depart="668.60" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car1670" depart="669.00" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car1671" depart="669.40" departLane="best" departSpeed="max">
        <route edges="n2_2to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car1672" depart="669.80" departLane="best" departSpeed="max">
        <route edges="n2_2to3_2 n3_2to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car1673" depart="670.20" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car1674" depart="670.60" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car1675" depart="671.00" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car1676" depart="671.40" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to2_4 n2_4to2_3"/>
    </vehicle>
    <vehicle id="car1677" depart="671.80" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car1678" depart="672.20" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="car1679" depart="672.60" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car1680" depart="673.00" departLane="best" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car1681" depart="673.40" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car1682" depart="673.80" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car1683" depart="674.20" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car1684" depart="674.60" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="car1685" depart="675.00" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_2 n0_2to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car1686" depart="675.40" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car1687" depart="675.80" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car1688" depart="676.20" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car1689" depart="676.60" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car1690" depart="677.00" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1691" depart="677.40" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car1692" depart="677.80" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car1693" depart="678.20" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car1694" depart="678.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="car1695" depart="679.00" departLane="best" departSpeed="max">
        <route edges="n2_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car1696" depart="679.40" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car1697" depart="679.80" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car1698" depart="680.20" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1699" depart="680.60" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to4_0 n4_0to4_1 n4_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car1700" depart="681.00" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car1701" depart="681.40" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to0_2 n0_2to1_2 n1_2to1_1 n1_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car1702" depart="681.80" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car1703" depart="682.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car1704" depart="682.60" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car1705" depart="683.00" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car1706" depart="683.40" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car1707" depart="683.80" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car1708" depart="684.20" departLane="best" departSpeed="max">
        <route edges="n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car1709" depart="684.60" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car1710" depart="685.00" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car1711" depart="685.40" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car1712" depart="685.80" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car1713" depart="686.20" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car1714" depart="686.60" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car1715" depart="687.00" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car1716" depart="687.40" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car1717" depart="687.80" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car1718" depart="688.20" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to3_0 n3_0to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car1719" depart="688.60" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car1720" depart="689.00" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car1721" depart="689.40" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car1722" depart="689.80" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to2_4 n2_4to1_4 n1_4to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car1723" depart="690.20" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0 n2_0to2_1"/>
    </vehicle>
    <vehicle id="car1724" depart="690.60" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car1725" depart="691.00" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="car1726" depart="691.40" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="car1727" depart="691.80" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car1728" depart="692.20" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car1729" depart="692.60" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car1730" depart="693.00" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car1731" depart="693.40" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car1732" depart="693.80" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car1733" depart="694.20" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car1734" depart="694.60" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car1735" depart="695.00" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car1736" depart="695.40" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car1737" depart="695.80" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car1738" depart="696.20" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car1739" depart="696.60" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car1740" depart="697.00" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car1741" depart="697.40" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1742" depart="697.80" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car1743" depart="698.20" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car1744" depart="698.60" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car1745" depart="699.00" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car1746" depart="699.40" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car1747" depart="699.80" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car1748" depart="700.20" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car1749" depart="700.60" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car1750" depart="701.00" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car1751" depart="701.40" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car1752" depart="701.80" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car1753" depart="702.20" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car1754" depart="702.60" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car1755" depart="703.00" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="car1756" depart="703.40" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car1757" depart="703.80" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car1758" depart="704.20" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car1759" depart="704.60" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car1760" depart="705.00" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car1761" depart="705.40" departLane="best" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car1762" depart="705.80" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car1763" depart="706.20" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1764" depart="706.60" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car1765" depart="707.00" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1766" depart="707.40" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car1767" depart="707.80" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car1768" depart="708.20" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car1769" depart="708.60" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="car1770" depart="709.00" departLane="best" departSpeed="max">
        <route edges="n2_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car1771" depart="709.40" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car1772" depart="709.80" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car1773" depart="710.20" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1774" depart="710.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car1775" depart="711.00" departLane="best" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to0_4 n0_4to0_3 n0_3to0_2 n0_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car1776" depart="711.40" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car1777" depart="711.80" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car1778" depart="712.20" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car1779" depart="712.60" departLane="best" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1780" depart="713.00" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="car1781" depart="713.40" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to4_0 n4_0to4_1 n4_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1782" depart="713.80" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car1783" depart="714.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car1784" depart="714.60" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car1785" depart="715.00" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car1786" depart="715.40" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1787" depart="715.80" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1788" depart="716.20" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car1789" depart="716.60" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car1790" depart="717.00" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car1791" depart="717.40" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car1792" depart="717.80" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car1793" depart="718.20" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car1794" depart="718.60" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car1795" depart="719.00" departLane="best" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to0_4 n0_4to0_3 n0_3to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car1796" depart="719.40" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car1797" depart="719.80" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car1798" depart="720.20" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car1799" depart="720.60" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1800" depart="721.00" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car1801" depart="721.40" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car1802" depart="721.80" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car1803" depart="722.20" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1804" depart="722.60" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to3_2 n3_2to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car1805" depart="723.00" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car1806" depart="723.40" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car1807" depart="723.80" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car1808" depart="724.20" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car1809" depart="724.60" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car1810" depart="725.00" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car1811" depart="725.40" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car1812" depart="725.80" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to3_1 n3_1to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1813" depart="726.20" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1814" depart="726.60" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car1815" depart="727.00" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car1816" depart="727.40" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car1817" depart="727.80" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car1818" depart="728.20" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car1819" depart="728.60" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car1820" depart="729.00" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car1821" depart="729.40" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car1822" depart="729.80" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car1823" depart="730.20" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car1824" depart="730.60" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car1825" depart="731.00" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car1826" depart="731.40" departLane="best" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car1827" depart="731.80" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car1828" depart="732.20" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1829" depart="732.60" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car1830" depart="733.00" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1831" depart="733.40" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car1832" depart="733.80" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car1833" depart="734.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car1834" depart="734.60" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car1835" depart="735.00" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car1836" depart="735.40" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car1837" depart="735.80" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car1838" depart="736.20" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1839" depart="736.60" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1840" depart="737.00" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car1841" depart="737.40" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1842" depart="737.80" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car1843" depart="738.20" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car1844" depart="738.60" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car1845" depart="739.00" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car1846" depart="739.40" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car1847" depart="739.80" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car1848" depart="740.20" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1849" depart="740.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="car1850" depart="741.00" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car1851" depart="741.40" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car1852" depart="741.80" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to1_1 n1_1to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car1853" depart="742.20" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car1854" depart="742.60" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car1855" depart="743.00" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1856" depart="743.40" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car1857" depart="743.80" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car1858" depart="744.20" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car1859" depart="744.60" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car1860" depart="745.00" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car1861" depart="745.40" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car1862" depart="745.80" departLane="best" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to0_4 n0_4to0_3 n0_3to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car1863" depart="746.20" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car1864" depart="746.60" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car1865" depart="747.00" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car1866" depart="747.40" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car1867" depart="747.80" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car1868" depart="748.20" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car1869" depart="748.60" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="car1870" depart="749.00" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car1871" depart="749.40" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car1872" depart="749.80" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car1873" depart="750.20" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car1874" depart="750.60" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car1875" depart="751.00" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car1876" depart="751.40" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car1877" depart="751.80" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car1878" depart="752.20" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car1879" depart="752.60" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car1880" depart="753.00" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car1881" depart="753.40" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car1882" depart="753.80" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to3_3 n3_3to3_4 n3_4to2_4 n2_4to2_3"/>
    </vehicle>
    <vehicle id="car1883" depart="754.20" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car1884" depart="754.60" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car1885" depart="755.00" departLane="best" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car1886" depart="755.40" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car1887" depart="755.80" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car1888" depart="756.20" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1889" depart="756.60" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car1890" depart="757.00" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car1891" depart="757.40" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car1892" depart="757.80" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car1893" depart="758.20" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car1894" depart="758.60" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car1895" depart="759.00" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1896" depart="759.40" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car1897" depart="759.80" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car1898" depart="760.20" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car1899" depart="760.60" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car1900" depart="761.00" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car1901" depart="761.40" departLane="best" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to0_4 n0_4to0_3 n0_3to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car1902" depart="761.80" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="car1903" depart="762.20" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car1904" depart="762.60" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car1905" depart="763.00" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to3_2 n3_2to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car1906" depart="763.40" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car1907" depart="763.80" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car1908" depart="764.20" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car1909" depart="764.60" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car1910" depart="765.00" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car1911" depart="765.40" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car1912" depart="765.80" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car1913" depart="766.20" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car1914" depart="766.60" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car1915" depart="767.00" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to0_2 n0_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car1916" depart="767.40" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car1917" depart="767.80" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car1918" depart="768.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="car1919" depart="768.60" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car1920" depart="769.00" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car1921" depart="769.40" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car1922" depart="769.80" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car1923" depart="770.20" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car1924" depart="770.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car1925" depart="771.00" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1926" depart="771.40" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car1927" depart="771.80" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car1928" depart="772.20" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car1929" depart="772.60" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car1930" depart="773.00" departLane="best" departSpeed="max">
        <route edges="n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car1931" depart="773.40" departLane="best" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car1932" depart="773.80" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car1933" depart="774.20" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car1934" depart="774.60" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to1_1 n1_1to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car1935" depart="775.00" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car1936" depart="775.40" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car1937" depart="775.80" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to0_2 n0_2to1_2 n1_2to1_1 n1_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car1938" depart="776.20" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car1939" depart="776.60" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car1940" depart="777.00" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car1941" depart="777.40" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car1942" depart="777.80" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car1943" depart="778.20" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car1944" depart="778.60" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car1945" depart="779.00" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to0_2 n0_2to1_2 n1_2to1_1 n1_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car1946" depart="779.40" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car1947" depart="779.80" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car1948" depart="780.20" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_4 n3_4to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car1949" depart="780.60" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to3_0 n3_0to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car1950" depart="781.00" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car1951" depart="781.40" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to2_1"/>
    </vehicle>
    <vehicle id="car1952" depart="781.80" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car1953" depart="782.20" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car1954" depart="782.60" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to0_3 n0_3to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="car1955" depart="783.00" departLane="best" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car1956" depart="783.40" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car1957" depart="783.80" departLane="best" departSpeed="max">
        <route edges="n2_2to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car1958" depart="784.20" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car1959" depart="784.60" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car1960" depart="785.00" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car1961" depart="785.40" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car1962" depart="785.80" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car1963" depart="786.20" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car1964" depart="786.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car1965" depart="787.00" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car1966" depart="787.40" departLane="best" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car1967" depart="787.80" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car1968" depart="788.20" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car1969" depart="788.60" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car1970" depart="789.00" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car1971" depart="789.40" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car1972" depart="789.80" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car1973" depart="790.20" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car1974" depart="790.60" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1975" depart="791.00" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car1976" depart="791.40" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car1977" depart="791.80" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car1978" depart="792.20" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car1979" depart="792.60" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car1980" depart="793.00" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car1981" depart="793.40" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car1982" depart="793.80" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car1983" depart="794.20" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car1984" depart="794.60" departLane="best" departSpeed="max">
        <route edges="n2_2to3_2 n3_2to3_3 n3_3to3_4 n3_4to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car1985" depart="795.00" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car1986" depart="795.40" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car1987" depart="795.80" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2"/>
    </vehicle>
    <vehicle id="car1988" depart="796.20" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="car1989" depart="796.60" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car1990" depart="797.00" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to0_1 n0_1to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car1991" depart="797.40" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1992" depart="797.80" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car1993" depart="798.20" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car1994" depart="798.60" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="car1995" depart="799.00" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car1996" depart="799.40" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="car1997" depart="799.80" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car1998" depart="800.20" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car1999" depart="800.60" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car2000" depart="801.00" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car2001" depart="801.40" departLane="best" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car2002" depart="801.80" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car2003" depart="802.20" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car2004" depart="802.60" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car2005" depart="803.00" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car2006" depart="803.40" departLane="best" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to0_2 n0_2to0_1 n0_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car2007" depart="803.80" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car2008" depart="804.20" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="car2009" depart="804.60" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car2010" depart="805.00" departLane="best" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to4_0 n4_0to4_1 n4_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="car2011" depart="805.40" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car2012" depart="805.80" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2"/>
    </vehicle>
    <vehicle id="car2013" depart="806.20" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car2014" depart="806.60" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car2015" depart="807.00" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car2016" depart="807.40" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car2017" depart="807.80" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car2018" depart="808.20" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car2019" depart="808.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3 n0_3to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car2020" depart="809.00" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car2021" depart="809.40" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car2022" depart="809.80" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car2023" depart="810.20" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car2024" depart="810.60" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car2025" depart="811.00" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="car2026" depart="811.40" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car2027" depart="811.80" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car2028" depart="812.20" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car2029" depart="812.60" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="car2030" depart="813.00" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car2031" depart="813.40" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car2032" depart="813.80" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4 n2_4to2_3"/>
    </vehicle>
    <vehicle id="car2033" depart="814.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car2034" depart="814.60" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car2035" depart="815.00" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to2_4 n2_4to1_4 n1_4to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car2036" depart="815.40" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to3_3 n3_3to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car2037" depart="815.80" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car2038" depart="816.20" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car2039" depart="816.60" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car2040" depart="817.00" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car2041" depart="817.40" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_3 n1_3to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car2042" depart="817.80" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car2043" depart="818.20" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car2044" depart="818.60" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car2045" depart="819.00" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car2046" depart="819.40" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car2047" depart="819.80" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car2048" depart="820.20" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="car2049" depart="820.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car2050" depart="821.00" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car2051" depart="821.40" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car2052" depart="821.80" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1 n1_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car2053" depart="822.20" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car2054" depart="822.60" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car2055" depart="823.00" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car2056" depart="823.40" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car2057" depart="823.80" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car2058" depart="824.20" departLane="best" departSpeed="max">
        <route edges="n2_2to2_3 n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car2059" depart="824.60" departLane="best" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car2060" depart="825.00" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="car2061" depart="825.40" departLane="best" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car2062" depart="825.80" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car2063" depart="826.20" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car2064" depart="826.60" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car2065" depart="827.00" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to2_4 n2_4to2_3"/>
    </vehicle>
    <vehicle id="car2066" depart="827.40" departLane="best" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="car2067" depart="827.80" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car2068" depart="828.20" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car2069" depart="828.60" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car2070" depart="829.00" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car2071" depart="829.40" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car2072" depart="829.80" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="car2073" depart="830.20" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car2074" depart="830.60" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to2_1"/>
    </vehicle>
    <vehicle id="car2075" depart="831.00" departLane="best" departSpeed="max">
        <route edges="n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car2076" depart="831.40" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="car2077" depart="831.80" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car2078" depart="832.20" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car2079" depart="832.60" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car2080" depart="833.00" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car2081" depart="833.40" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="car2082" depart="833.80" departLane="best" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car2083" depart="834.20" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="car2084" depart="834.60" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car2085" depart="835.00" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car2086" depart="835.40" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car2087" depart="835.80" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="car2088" depart="836.20" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car2089" depart="836.60" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="car2090" depart="837.00" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car2091" depart="837.40" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car2092" depart="837.80" departLane="best" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car2093" depart="838.20" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0 n2_0to2_1"/>
    </vehicle>
    <vehicle id="car2094" depart="838.60" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car2095" depart="839.00" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car2096" depart="839.40" departLane="best" departSpeed="max">
        <route edges="n2_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car2097" depart="839.80" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car2098" depart="840.20" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car2099" depart="840.60" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car2100" depart="841.00" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car2101" depart="841.40" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car2102" depart="841.80" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car2103" depart="842.20" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car2104" depart="842.60" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car2105" depart="843.00" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car2106" depart="843.40" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car2107" depart="843.80" departLane="best" departSpeed="max">
        <route edges="n2_2to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car2108" depart="844.20" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car2109" depart="844.60" departLane="best" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car2110" depart="845.00" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="car2111" depart="845.40" departLane="best" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car2112" depart="845.80" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car2113" depart="846.20" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car2114" depart="846.60" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car2115" depart="847.00" departLane="best" departSpeed="max">
        <route edges="n2_1to2_0 n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car2116" depart="847.40" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car2117" depart="847.80" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car2118" depart="848.20" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car2119" depart="848.60" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car2120" depart="849.00" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car2121" depart="849.40" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="car2122" depart="849.80" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car2123" depart="850.20" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="car2124" depart="850.60" departLane="best" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to1_4 n1_4to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car2125" depart="851.00" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car2126" depart="851.40" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car2127" depart="851.80" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_2 n4_2to3_2"/>
    </vehicle>
    <vehicle id="car2128" depart="852.20" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="car2129" depart="852.60" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="car2130" depart="853.00" departLane="best" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car2131" depart="853.40" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car2132" depart="853.80" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="car2133" depart="854.20" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car2134" depart="854.60" departLane="best" departSpeed="max">
        <route edges="n3_2to3_1 n3_1to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car2135" depart="855.00" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car2136" depart="855.40" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car2137" depart="855.80" departLane="best" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car2138" depart="856.20" departLane="best" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="car2139" depart="856.60" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car2140" depart="857.00" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car2141" depart="857.40" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0 n2_0to2_1"/>
    </vehicle>
    <vehicle id="car2142" depart="857.80" departLane="best" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car2143" depart="858.20" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car2144" depart="858.60" departLane="best" departSpeed="max">
        <route edges="n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car2145" depart="859.00" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car2146" depart="859.40" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car2147" depart="859.80" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car2148" depart="860.20" departLane="best" departSpeed="max">
        <route edges="n1_2to0_2 n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car2149" depart="860.60" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car2150" depart="861.00" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car2151" depart="861.40" departLane="best" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car2152" depart="861.80" departLane="best" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car2153" depart="862.20" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car2154" depart="862.60" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car2155" depart="863.00" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="car2156" depart="863.40" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car2157" depart="863.80" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="car2158" depart="864.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="car2159" depart="864.60" departLane="best" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car2160" depart="865.00" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car2161" depart="865.40" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car2162" depart="865.80" departLane="best" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car2163" depart="866.20" departLane="best" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car2164" depart="866.60" departLane="best" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car2165" depart="867.00" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="car2166" depart="867.40" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="car2167" depart="867.80" departLane="best" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="car2168" depart="868.20" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="car2169" depart="868.60" departLane="best" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car2170" depart="869.00" departLane="best" departSpeed="max">
        <route edges="n2_2to2_3 n2_3to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="car2171" depart="869.40" departLane="best" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car2172" depart="869.80" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="car2173" depart="870.20" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car2174" depart="870.60" departLane="best" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car2175" depart="871.00" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="car2176" depart="871.40" departLane="best" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_2"/>
    </vehicle>
    <vehicle id="car2177" depart="871.80" departLane="best" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car2178" depart="872.20" departLane="best" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="car2179" depart="872.60" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="car2180" depart="873.00" departLane="best" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car2181" depart="873.40" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="car2182" depart="873.80" departLane="best" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2"/>
    </vehicle>
    <vehicle id="car2183" depart="874.20" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="car2184" depart="874.60" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car2185" depart="875.00" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="car2186" depart="875.40" departLane="best" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="car2187" depart="875.80" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="car2188" depart="876.20" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to3_1 n3_1to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car2189" depart="876.60" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="car2190" depart="877.00" departLane="best" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to3_0 n3_0to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car2191" depart="877.40" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car2192" depart="877.80" departLane="best" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car2193" depart="878.20" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car2194" depart="878.60" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="car2195" depart="879.00" departLane="best" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to3_3 n3_3to3_4 n3_4to2_4 n2_4to2_3"/>
    </vehicle>
    <vehicle id="car2196" depart="879.40" departLane="best" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car2197" depart="879.80" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="car2198" depart="880.20" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car2199" depart="880.60" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="car2200" depart="881.00" departLane="best" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="car2201" depart="881.40" departLane="best" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="car2202" depart="881.80" departLane="best" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car2203" depart="882.20" departLane="best" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car2204" depart="882.60" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="car2205" depart="883.00" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car2206" depart="883.40" departLane="best" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="car2207" depart="883.80" departLane="best" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car2208" depart="884.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="car2209" depart="884.60" departLane="best" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="car2210" depart="885.00" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="car2211" depart="885.40" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car2212" depart="885.80" departLane="best" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="car2213" depart="886.20" departLane="best" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car2214" depart="886.60" departLane="best" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="car2215" depart="887.00" departLane="best" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="car2216" depart="887.40" departLane="best" departSpeed="max">
        <route edges="n0_1to0_2 n0_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="car2217" depart="887.80" departLane="best" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car2218" depart="888.20" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="car2219" depart="888.60" departLane="best" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2 n4_2to3_2"/>
    </vehicle>
    <vehicle id="car2220" depart="889.00" departLane="best" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="car2221" depart="889.40" departLane="best" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="car2222" depart="889.80" departLane="best" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="car2223" depart="890.20" departLane="best" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="car2224" depart="890.60" departLane="best" departSpeed="max">
        <route edges="n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="car2225" depart="891.00" departLane="best" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="car2226" depart="891.40" departLane="best" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="car2227" depart="891.80" departLane="best" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="car2228" depart="892.20" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="car2229" depart="892.60" departLane="best" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_1 n4_1to3_1"/>
    </vehicle>
    <vehicle id="car2230" depart="893.00" departLane="best" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="car2231" depart="893.40" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car2232" depart="893.80" departLane="best" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="car2233" depart="894.20" departLane="best" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="car2234" depart="894.60" departLane="best" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="car2235" depart="895.00" departLane="best" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car2236" depart="895.40" departLane="best" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="car2237" depart="895.80" departLane="best" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car2238" depart="896.20" departLane="best" departSpeed="max">
        <route edges="n1_4to0_4 n0_4to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0"/>
    </vehicle>
    <vehicle id="car2239" depart="896.60" departLane="best" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="car2240" depart="897.00" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="car2241" depart="897.40" departLane="best" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car2242" depart="897.80" departLane="best" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="car2243" depart="898.20" departLane="best" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="car2244" depart="898.60" departLane="best" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="car2245" depart="899.00" departLane="best" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="car2246" depart="899.40" departLane="best" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="car2247" depart="899.80" departLane="best" departSpeed="max">
        <route edges="n2_1to3_1 n3_1to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
</routes>
