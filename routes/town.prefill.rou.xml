<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 06:00:45.979088 by randomTrips.py UNKNOWN
<configuration>
    <begin value="0.1"/>
    <end value="1.1"/>
    <min-distance value="300.0"/>
    <net-file value="../nets/town.net.xml"/>
    <period value="0.005"/>
    <random-departpos value="True"/>
    <route-file value="town.prefill.rou.xml"/>
    <trip-attributes value="departLane=&quot;best&quot; departSpeed=&quot;max&quot;"/>
    <output-trip-file value="/tmp/tmp.99RY54lC52/town.prefill.rou.xml.trips.xml"/>
    <prefix value="pre"/>
</configuration>
-->

<!-- generated on 2026-12-12 06:00:45 by Eclipse SUMO duarouter Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="../nets/town.net.xml"/>
        <route-files value="/tmp/tmp.99RY54lC52/town.prefill.rou.xml.trips.xml"/>
    </input>

    <output>
        <output-file value="town.prefill.rou.xml"/>
        <alternatives-output value="NUL"/>
    </output>

    <time>
        <begin value="0.1"/>
        <end value="1.1"/>
    </time>

    <report>
        <no-warnings value="true"/>
        <ignore-errors value="true"/>
        <no-step-log value="true"/>
    </report>

</configuration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vehicle id="pre0" depart="0.10" departLane="best" departPos="32.89" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="pre1" depart="0.11" departLane="best" departPos="87.59" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="pre2" depart="0.11" departLane="best" departPos="53.96" departSpeed="max">
        <route edges="n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="pre3" depart="0.12" departLane="best" departPos="21.20" departSpeed="max">
        <route edges="n2_2to2_3 n2_3to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="pre4" depart="0.12" departLane="best" departPos="26.36" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="pre5" depart="0.13" departLane="best" departPos="90.14" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="pre6" depart="0.13" departLane="best" departPos="12.37" departSpeed="max">
        <route edges="n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="pre7" depart="0.14" departLane="best" departPos="79.69" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="pre8" depart="0.14" departLane="best" departPos="44.58" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="pre9" depart="0.15" departLane="best" departPos="97.11" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="pre10" depart="0.15" departLane="best" departPos="88.64" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="pre11" depart="0.16" departLane="best" departPos="43.55" departSpeed="max">
        <route edges="n1_2to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="pre12" depart="0.16" departLane="best" departPos="40.79" departSpeed="max">
        <route edges="n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="pre13" depart="0.17" departLane="best" departPos="96.35" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="pre14" depart="0.17" departLane="best" departPos="152.49" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="pre15" depart="0.18" departLane="best" departPos="81.88" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="pre16" depart="0.18" departLane="best" departPos="27.46" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="pre17" depart="0.19" departLane="best" departPos="39.63" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="pre18" depart="0.19" departLane="best" departPos="142.89" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_0 n2_0to1_0"/>
    </vehicle>
    <vehicle id="pre19" depart="0.20" departLane="best" departPos="34.50" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="pre20" depart="0.20" departLane="best" departPos="59.76" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="pre21" depart="0.21" departLane="best" departPos="65.95" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="pre22" depart="0.21" departLane="best" departPos="109.05" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="pre23" depart="0.22" departLane="best" departPos="51.08" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="pre24" depart="0.22" departLane="best" departPos="150.47" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="pre25" depart="0.23" departLane="best" departPos="90.67" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to3_1 n3_1to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="pre26" depart="0.23" departLane="best" departPos="34.08" departSpeed="max">
        <route edges="n3_1to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="pre27" depart="0.24" departLane="best" departPos="52.00" departSpeed="max">
        <route edges="n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="pre28" depart="0.24" departLane="best" departPos="131.93" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="pre29" depart="0.25" departLane="best" departPos="112.75" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1"/>
    </vehicle>
    <vehicle id="pre30" depart="0.25" departLane="best" departPos="76.49" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="pre31" depart="0.26" departLane="best" departPos="75.55" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="pre32" depart="0.26" departLane="best" departPos="0.08" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to2_3 n2_3to1_3"/>
    </vehicle>
    <vehicle id="pre33" depart="0.27" departLane="best" departPos="110.80" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="pre34" depart="0.27" departLane="best" departPos="38.66" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="pre35" depart="0.28" departLane="best" departPos="128.00" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to4_1 n4_1to4_0"/>
    </vehicle>
    <vehicle id="pre36" depart="0.28" departLane="best" departPos="112.70" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="pre37" depart="0.29" departLane="best" departPos="93.39" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="pre38" depart="0.29" departLane="best" departPos="72.18" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="pre39" depart="0.30" departLane="best" departPos="45.31" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="pre40" depart="0.30" departLane="best" departPos="67.88" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to4_0"/>
    </vehicle>
    <vehicle id="pre41" depart="0.31" departLane="best" departPos="31.22" departSpeed="max">
        <route edges="n2_2to3_2 n3_2to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="pre42" depart="0.31" departLane="best" departPos="33.69" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1 n2_1to2_0 n2_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="pre43" depart="0.32" departLane="best" departPos="98.45" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="pre44" depart="0.32" departLane="best" departPos="121.08" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="pre45" depart="0.33" departLane="best" departPos="116.33" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to2_2 n2_2to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="pre46" depart="0.33" departLane="best" departPos="12.79" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="pre47" depart="0.34" departLane="best" departPos="105.20" departSpeed="max">
        <route edges="n2_1to3_1 n3_1to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="pre48" depart="0.34" departLane="best" departPos="53.75" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3 n0_3to0_2 n0_2to1_2"/>
    </vehicle>
    <vehicle id="pre49" depart="0.35" departLane="best" departPos="29.28" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="pre50" depart="0.35" departLane="best" departPos="33.44" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="pre51" depart="0.36" departLane="best" departPos="110.14" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to2_1 n2_1to2_0"/>
    </vehicle>
    <vehicle id="pre52" depart="0.36" departLane="best" departPos="156.89" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to0_2 n0_2to0_1 n0_1to1_1"/>
    </vehicle>
    <vehicle id="pre53" depart="0.37" departLane="best" departPos="22.19" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="pre54" depart="0.37" departLane="best" departPos="50.39" departSpeed="max">
        <route edges="n2_2to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="pre55" depart="0.38" departLane="best" departPos="133.18" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to2_4"/>
    </vehicle>
    <vehicle id="pre56" depart="0.38" departLane="best" departPos="68.69" departSpeed="max">
        <route edges="n1_2to1_1 n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="pre57" depart="0.39" departLane="best" departPos="133.24" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="pre58" depart="0.39" departLane="best" departPos="24.30" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="pre59" depart="0.40" departLane="best" departPos="72.75" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="pre60" depart="0.40" departLane="best" departPos="6.12" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="pre61" depart="0.41" departLane="best" departPos="120.88" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="pre62" depart="0.41" departLane="best" departPos="36.90" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1 n3_1to3_2"/>
    </vehicle>
    <vehicle id="pre63" depart="0.42" departLane="best" departPos="31.12" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1 n4_1to4_2"/>
    </vehicle>
    <vehicle id="pre64" depart="0.42" departLane="best" departPos="65.77" departSpeed="max">
        <route edges="n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="pre65" depart="0.43" departLane="best" departPos="139.86" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="pre66" depart="0.43" departLane="best" departPos="32.29" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="pre67" depart="0.44" departLane="best" departPos="67.99" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="pre68" depart="0.44" departLane="best" departPos="39.03" departSpeed="max">
        <route edges="n0_2to0_1 n0_1to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="pre69" depart="0.45" departLane="best" departPos="19.83" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="pre70" depart="0.45" departLane="best" departPos="81.78" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="pre71" depart="0.46" departLane="best" departPos="1.04" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="pre72" depart="0.46" departLane="best" departPos="90.71" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to2_2"/>
    </vehicle>
    <vehicle id="pre73" depart="0.47" departLane="best" departPos="14.54" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3 n0_3to1_3"/>
    </vehicle>
    <vehicle id="pre74" depart="0.47" departLane="best" departPos="37.50" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="pre75" depart="0.48" departLane="best" departPos="26.91" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to3_1"/>
    </vehicle>
    <vehicle id="pre76" depart="0.48" departLane="best" departPos="62.38" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="pre77" depart="0.49" departLane="best" departPos="11.56" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to3_1 n3_1to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="pre78" depart="0.49" departLane="best" departPos="0.47" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="pre79" depart="0.50" departLane="best" departPos="38.07" departSpeed="max">
        <route edges="n3_3to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to3_1"/>
    </vehicle>
    <vehicle id="pre80" depart="0.50" departLane="best" departPos="53.69" departSpeed="max">
        <route edges="n3_2to4_2 n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="pre81" depart="0.51" departLane="best" departPos="114.03" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="pre82" depart="0.51" departLane="best" departPos="19.80" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="pre83" depart="0.52" departLane="best" departPos="121.73" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_4"/>
    </vehicle>
    <vehicle id="pre84" depart="0.52" departLane="best" departPos="121.11" departSpeed="max">
        <route edges="n0_4to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="pre85" depart="0.53" departLane="best" departPos="92.59" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0 n0_0to1_0"/>
    </vehicle>
    <vehicle id="pre86" depart="0.53" departLane="best" departPos="122.59" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="pre87" depart="0.54" departLane="best" departPos="30.69" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to2_4"/>
    </vehicle>
    <vehicle id="pre88" depart="0.54" departLane="best" departPos="119.46" departSpeed="max">
        <route edges="n3_3to3_4 n3_4to2_4 n2_4to1_4 n1_4to0_4 n0_4to0_3 n0_3to0_2"/>
    </vehicle>
    <vehicle id="pre89" depart="0.55" departLane="best" departPos="102.73" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to3_1 n3_1to2_1 n2_1to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="pre90" depart="0.55" departLane="best" departPos="119.80" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3"/>
    </vehicle>
    <vehicle id="pre91" depart="0.56" departLane="best" departPos="120.35" departSpeed="max">
        <route edges="n1_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="pre92" depart="0.56" departLane="best" departPos="99.51" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="pre93" depart="0.57" departLane="best" departPos="74.61" departSpeed="max">
        <route edges="n2_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4 n4_4to3_4"/>
    </vehicle>
    <vehicle id="pre94" depart="0.57" departLane="best" departPos="122.21" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="pre95" depart="0.58" departLane="best" departPos="34.38" departSpeed="max">
        <route edges="n1_0to1_1 n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="pre96" depart="0.58" departLane="best" departPos="100.31" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="pre97" depart="0.59" departLane="best" departPos="60.99" departSpeed="max">
        <route edges="n1_3to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="pre98" depart="0.59" departLane="best" departPos="69.52" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="pre99" depart="0.60" departLane="best" departPos="8.93" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="pre100" depart="0.60" departLane="best" departPos="40.05" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to1_3 n1_3to1_4"/>
    </vehicle>
    <vehicle id="pre101" depart="0.61" departLane="best" departPos="90.66" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="pre102" depart="0.61" departLane="best" departPos="37.70" departSpeed="max">
        <route edges="n4_2to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0"/>
    </vehicle>
    <vehicle id="pre103" depart="0.62" departLane="best" departPos="30.71" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to1_0 n1_0to0_0 n0_0to0_1"/>
    </vehicle>
    <vehicle id="pre104" depart="0.62" departLane="best" departPos="86.03" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4"/>
    </vehicle>
    <vehicle id="pre105" depart="0.63" departLane="best" departPos="116.64" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="pre106" depart="0.63" departLane="best" departPos="10.70" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to1_0 n1_0to0_0"/>
    </vehicle>
    <vehicle id="pre107" depart="0.64" departLane="best" departPos="114.78" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="pre108" depart="0.64" departLane="best" departPos="25.41" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="pre109" depart="0.65" departLane="best" departPos="73.26" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="pre110" depart="0.65" departLane="best" departPos="49.68" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="pre111" depart="0.66" departLane="best" departPos="99.43" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="pre112" depart="0.66" departLane="best" departPos="24.22" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="pre113" depart="0.67" departLane="best" departPos="96.07" departSpeed="max">
        <route edges="n4_0to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="pre114" depart="0.67" departLane="best" departPos="75.97" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to4_0 n4_0to4_1 n4_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="pre115" depart="0.68" departLane="best" departPos="58.41" departSpeed="max">
        <route edges="n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="pre116" depart="0.68" departLane="best" departPos="38.63" departSpeed="max">
        <route edges="n2_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2"/>
    </vehicle>
    <vehicle id="pre117" depart="0.69" departLane="best" departPos="87.58" departSpeed="max">
        <route edges="n0_4to0_3 n0_3to0_2 n0_2to0_1 n0_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="pre118" depart="0.69" departLane="best" departPos="56.60" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="pre119" depart="0.70" departLane="best" departPos="22.14" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to2_1 n2_1to2_0 n2_0to3_0"/>
    </vehicle>
    <vehicle id="pre120" depart="0.70" departLane="best" departPos="78.18" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to3_2"/>
    </vehicle>
    <vehicle id="pre121" depart="0.71" departLane="best" departPos="97.29" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4"/>
    </vehicle>
    <vehicle id="pre122" depart="0.71" departLane="best" departPos="73.10" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="pre123" depart="0.72" departLane="best" departPos="29.00" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0"/>
    </vehicle>
    <vehicle id="pre124" depart="0.72" departLane="best" departPos="44.17" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="pre125" depart="0.73" departLane="best" departPos="19.67" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to1_1 n1_1to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="pre126" depart="0.73" departLane="best" departPos="52.70" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to1_1 n1_1to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="pre127" depart="0.74" departLane="best" departPos="95.29" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="pre128" depart="0.74" departLane="best" departPos="7.54" departSpeed="max">
        <route edges="n0_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to2_1 n2_1to2_2"/>
    </vehicle>
    <vehicle id="pre129" depart="0.75" departLane="best" departPos="48.91" departSpeed="max">
        <route edges="n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="pre130" depart="0.75" departLane="best" departPos="154.17" departSpeed="max">
        <route edges="n0_0to1_0 n1_0to1_1 n1_1to1_2 n1_2to1_3 n1_3to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="pre131" depart="0.76" departLane="best" departPos="92.01" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="pre132" depart="0.76" departLane="best" departPos="148.37" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to3_2 n3_2to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="pre133" depart="0.77" departLane="best" departPos="27.81" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to3_3"/>
    </vehicle>
    <vehicle id="pre134" depart="0.77" departLane="best" departPos="115.26" departSpeed="max">
        <route edges="n1_0to0_0 n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="pre135" depart="0.78" departLane="best" departPos="121.92" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to3_4 n3_4to3_3"/>
    </vehicle>
    <vehicle id="pre136" depart="0.78" departLane="best" departPos="42.95" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to0_1 n0_1to0_0"/>
    </vehicle>
    <vehicle id="pre137" depart="0.79" departLane="best" departPos="86.30" departSpeed="max">
        <route edges="n0_2to0_3 n0_3to1_3 n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="pre138" depart="0.79" departLane="best" departPos="117.07" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to3_2"/>
    </vehicle>
    <vehicle id="pre139" depart="0.80" departLane="best" departPos="130.02" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="pre140" depart="0.80" departLane="best" departPos="66.49" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to1_4 n1_4to1_3"/>
    </vehicle>
    <vehicle id="pre141" depart="0.81" departLane="best" departPos="96.85" departSpeed="max">
        <route edges="n1_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_1 n4_1to4_0 n4_0to3_0"/>
    </vehicle>
    <vehicle id="pre142" depart="0.81" departLane="best" departPos="87.51" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="pre143" depart="0.82" departLane="best" departPos="58.22" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="pre144" depart="0.82" departLane="best" departPos="39.26" departSpeed="max">
        <route edges="n3_2to3_3 n3_3to4_3 n4_3to4_4"/>
    </vehicle>
    <vehicle id="pre145" depart="0.83" departLane="best" departPos="63.79" departSpeed="max">
        <route edges="n3_4to2_4 n2_4to2_3 n2_3to2_2"/>
    </vehicle>
    <vehicle id="pre146" depart="0.83" departLane="best" departPos="35.27" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to3_3"/>
    </vehicle>
    <vehicle id="pre147" depart="0.84" departLane="best" departPos="10.90" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4"/>
    </vehicle>
    <vehicle id="pre148" depart="0.84" departLane="best" departPos="58.42" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to1_0 n1_0to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="pre149" depart="0.85" departLane="best" departPos="23.48" departSpeed="max">
        <route edges="n0_1to0_0 n0_0to1_0 n1_0to2_0 n2_0to3_0 n3_0to4_0 n4_0to4_1"/>
    </vehicle>
    <vehicle id="pre150" depart="0.85" departLane="best" departPos="46.04" departSpeed="max">
        <route edges="n1_1to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="pre151" depart="0.86" departLane="best" departPos="34.73" departSpeed="max">
        <route edges="n4_1to4_0 n4_0to3_0 n3_0to3_1 n3_1to3_2 n3_2to2_2"/>
    </vehicle>
    <vehicle id="pre152" depart="0.86" departLane="best" departPos="11.05" departSpeed="max">
        <route edges="n0_0to0_1 n0_1to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="pre153" depart="0.87" departLane="best" departPos="95.82" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="pre154" depart="0.87" departLane="best" departPos="14.00" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to4_3"/>
    </vehicle>
    <vehicle id="pre155" depart="0.88" departLane="best" departPos="39.63" departSpeed="max">
        <route edges="n1_1to1_0 n1_0to2_0 n2_0to2_1 n2_1to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="pre156" depart="0.88" departLane="best" departPos="79.44" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="pre157" depart="0.89" departLane="best" departPos="43.47" departSpeed="max">
        <route edges="n2_1to1_1 n1_1to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="pre158" depart="0.89" departLane="best" departPos="34.91" departSpeed="max">
        <route edges="n3_2to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="pre159" depart="0.90" departLane="best" departPos="15.11" departSpeed="max">
        <route edges="n0_3to0_4 n0_4to1_4 n1_4to1_3 n1_3to1_2 n1_2to1_1 n1_1to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="pre160" depart="0.90" departLane="best" departPos="37.78" departSpeed="max">
        <route edges="n4_4to3_4 n3_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2"/>
    </vehicle>
    <vehicle id="pre161" depart="0.91" departLane="best" departPos="31.32" departSpeed="max">
        <route edges="n0_3to0_2 n0_2to0_1 n0_1to0_0 n0_0to1_0 n1_0to2_0"/>
    </vehicle>
    <vehicle id="pre162" depart="0.91" departLane="best" departPos="114.75" departSpeed="max">
        <route edges="n2_3to1_3 n1_3to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="pre163" depart="0.92" departLane="best" departPos="19.83" departSpeed="max">
        <route edges="n2_3to2_4 n2_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="pre164" depart="0.92" departLane="best" departPos="100.40" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_1"/>
    </vehicle>
    <vehicle id="pre165" depart="0.93" departLane="best" departPos="65.30" departSpeed="max">
        <route edges="n2_3to3_3 n3_3to3_2 n3_2to2_2 n2_2to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="pre166" depart="0.93" departLane="best" departPos="103.54" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2"/>
    </vehicle>
    <vehicle id="pre167" depart="0.94" departLane="best" departPos="76.60" departSpeed="max">
        <route edges="n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="pre168" depart="0.94" departLane="best" departPos="76.08" departSpeed="max">
        <route edges="n0_1to1_1 n1_1to1_2 n1_2to1_3 n1_3to1_4 n1_4to0_4 n0_4to0_3"/>
    </vehicle>
    <vehicle id="pre169" depart="0.95" departLane="best" departPos="17.76" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_4 n0_4to1_4 n1_4to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="pre170" depart="0.95" departLane="best" departPos="65.92" departSpeed="max">
        <route edges="n3_3to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to2_1 n2_1to1_1 n1_1to1_2"/>
    </vehicle>
    <vehicle id="pre171" depart="0.96" departLane="best" departPos="38.42" departSpeed="max">
        <route edges="n4_0to4_1 n4_1to3_1 n3_1to3_2 n3_2to3_3 n3_3to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="pre172" depart="0.96" departLane="best" departPos="98.99" departSpeed="max">
        <route edges="n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4"/>
    </vehicle>
    <vehicle id="pre173" depart="0.97" departLane="best" departPos="26.58" departSpeed="max">
        <route edges="n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1 n1_1to0_1"/>
    </vehicle>
    <vehicle id="pre174" depart="0.97" departLane="best" departPos="27.16" departSpeed="max">
        <route edges="n3_1to2_1 n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4 n0_4to1_4"/>
    </vehicle>
    <vehicle id="pre175" depart="0.98" departLane="best" departPos="72.64" departSpeed="max">
        <route edges="n4_2to4_3 n4_3to3_3 n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to1_1"/>
    </vehicle>
    <vehicle id="pre176" depart="0.98" departLane="best" departPos="22.18" departSpeed="max">
        <route edges="n3_4to4_4 n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_1"/>
    </vehicle>
    <vehicle id="pre177" depart="0.99" departLane="best" departPos="85.32" departSpeed="max">
        <route edges="n1_3to0_3 n0_3to0_2 n0_2to1_2 n1_2to2_2 n2_2to3_2 n3_2to4_2"/>
    </vehicle>
    <vehicle id="pre178" depart="0.99" departLane="best" departPos="86.50" departSpeed="max">
        <route edges="n1_2to2_2 n2_2to2_3 n2_3to1_3 n1_3to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="pre179" depart="1.00" departLane="best" departPos="57.60" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to4_3 n4_3to3_3"/>
    </vehicle>
    <vehicle id="pre180" depart="1.00" departLane="best" departPos="6.00" departSpeed="max">
        <route edges="n2_2to2_1 n2_1to1_1 n1_1to1_2 n1_2to0_2 n0_2to0_3"/>
    </vehicle>
    <vehicle id="pre181" depart="1.01" departLane="best" departPos="149.57" departSpeed="max">
        <route edges="n2_4to1_4 n1_4to1_3 n1_3to2_3 n2_3to3_3 n3_3to4_3 n4_3to4_2"/>
    </vehicle>
    <vehicle id="pre182" depart="1.01" departLane="best" departPos="5.13" departSpeed="max">
        <route edges="n3_1to3_0 n3_0to2_0 n2_0to2_1 n2_1to2_2 n2_2to1_2 n1_2to1_1"/>
    </vehicle>
    <vehicle id="pre183" depart="1.02" departLane="best" departPos="96.65" departSpeed="max">
        <route edges="n3_3to2_3 n2_3to2_2 n2_2to2_1 n2_1to3_1"/>
    </vehicle>
    <vehicle id="pre184" depart="1.02" departLane="best" departPos="74.85" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to4_0 n4_0to3_0 n3_0to2_0 n2_0to1_0 n1_0to1_1"/>
    </vehicle>
    <vehicle id="pre185" depart="1.03" departLane="best" departPos="43.99" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to1_3 n1_3to2_3"/>
    </vehicle>
    <vehicle id="pre186" depart="1.03" departLane="best" departPos="44.04" departSpeed="max">
        <route edges="n1_3to1_4 n1_4to2_4 n2_4to2_3 n2_3to2_2 n2_2to3_2 n3_2to3_1 n3_1to4_1"/>
    </vehicle>
    <vehicle id="pre187" depart="1.03" departLane="best" departPos="79.83" departSpeed="max">
        <route edges="n4_3to4_4 n4_4to3_4 n3_4to3_3 n3_3to3_2 n3_2to3_1 n3_1to3_0 n3_0to2_0 n2_0to2_1"/>
    </vehicle>
    <vehicle id="pre188" depart="1.04" departLane="best" departPos="84.07" departSpeed="max">
        <route edges="n4_4to4_3 n4_3to4_2 n4_2to3_2 n3_2to3_1 n3_1to2_1"/>
    </vehicle>
    <vehicle id="pre189" depart="1.04" departLane="best" departPos="25.99" departSpeed="max">
        <route edges="n3_0to3_1 n3_1to3_2 n3_2to3_3 n3_3to2_3"/>
    </vehicle>
    <vehicle id="pre190" depart="1.05" departLane="best" departPos="46.90" departSpeed="max">
        <route edges="n2_3to2_2 n2_2to3_2 n3_2to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="pre191" depart="1.05" departLane="best" departPos="112.00" departSpeed="max">
        <route edges="n3_1to4_1 n4_1to4_2 n4_2to3_2 n3_2to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="pre192" depart="1.06" departLane="best" departPos="20.93" departSpeed="max">
        <route edges="n2_4to3_4 n3_4to3_3 n3_3to2_3 n2_3to1_3 n1_3to1_2 n1_2to1_1 n1_1to2_1"/>
    </vehicle>
    <vehicle id="pre193" depart="1.06" departLane="best" departPos="120.50" departSpeed="max">
        <route edges="n0_2to1_2 n1_2to2_2 n2_2to2_3 n2_3to2_4 n2_4to3_4 n3_4to4_4 n4_4to4_3"/>
    </vehicle>
    <vehicle id="pre194" depart="1.07" departLane="best" departPos="125.35" departSpeed="max">
        <route edges="n2_1to2_2 n2_2to1_2 n1_2to0_2 n0_2to0_3 n0_3to0_4"/>
    </vehicle>
    <vehicle id="pre195" depart="1.07" departLane="best" departPos="50.36" departSpeed="max">
        <route edges="n1_1to2_1 n2_1to2_2 n2_2to2_3 n2_3to2_4"/>
    </vehicle>
    <vehicle id="pre196" depart="1.08" departLane="best" departPos="112.44" departSpeed="max">
        <route edges="n4_2to4_1 n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to2_3"/>
    </vehicle>
    <vehicle id="pre197" depart="1.08" departLane="best" departPos="90.88" departSpeed="max">
        <route edges="n4_1to3_1 n3_1to3_2 n3_2to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
    <vehicle id="pre198" depart="1.09" departLane="best" departPos="67.96" departSpeed="max">
        <route edges="n2_0to3_0 n3_0to4_0 n4_0to4_1 n4_1to4_2 n4_2to4_3"/>
    </vehicle>
    <vehicle id="pre199" depart="1.09" departLane="best" departPos="40.82" departSpeed="max">
        <route edges="n3_4to3_3 n3_3to2_3 n2_3to2_2 n2_2to1_2 n1_2to1_3"/>
    </vehicle>
</routes>
