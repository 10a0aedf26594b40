<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 05:59:28.846689 by randomTrips.py UNKNOWN
<configuration>
    <begin value="0.1"/>
    <end value="1.1"/>
    <net-file value="../nets/scurve-traffic.net.xml"/>
    <period value="0.015"/>
    <random-departpos value="True"/>
    <route-file value="scurve-traffic.prefill.rou.xml"/>
    <trip-attributes value="departLane=&quot;random&quot; departSpeed=&quot;max&quot; speedFactor=&quot;normc(1.2,0.1,0.8,1.5)&quot; lcKeepRight=&quot;5&quot;"/>
    <output-trip-file value="/tmp/tmp.8zflioHUce/scurve-traffic.prefill.rou.xml.trips.xml"/>
    <prefix value="pre"/>
    <vehicle-class value="passenger"/>
</configuration>
-->

<!-- generated on 2026-12-12 05:59:28 by Eclipse SUMO duarouter Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="../nets/scurve-traffic.net.xml"/>
        <route-files value="/tmp/tmp.8zflioHUce/scurve-traffic.prefill.rou.xml.trips.xml"/>
    </input>

    <output>
        <output-file value="scurve-traffic.prefill.rou.xml"/>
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
    <vType id="pre_passenger" speedFactor="normc(1.20,0.10,0.80,1.50)" vClass="passenger" lcKeepRight="5"/>
    <vehicle id="pre1" type="pre_passenger" depart="0.12" departLane="random" departPos="69.65" departSpeed="max">
        <route edges="entry2 s2"/>
    </vehicle>
    <vehicle id="pre3" type="pre_passenger" depart="0.15" departLane="random" departPos="52.02" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="pre5" type="pre_passenger" depart="0.18" departLane="random" departPos="146.89" departSpeed="max">
        <route edges="s1 s2 exit3"/>
    </vehicle>
    <vehicle id="pre7" type="pre_passenger" depart="0.21" departLane="random" departPos="38.76" departSpeed="max">
        <route edges="s1 s2 exit3"/>
    </vehicle>
    <vehicle id="pre8" type="pre_passenger" depart="0.22" departLane="random" departPos="43.38" departSpeed="max">
        <route edges="s2 exit3"/>
    </vehicle>
    <vehicle id="pre9" type="pre_passenger" depart="0.24" departLane="random" departPos="62.14" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="pre10" type="pre_passenger" depart="0.25" departLane="random" departPos="250.78" departSpeed="max">
        <route edges="s2"/>
    </vehicle>
    <vehicle id="pre11" type="pre_passenger" depart="0.27" departLane="random" departPos="258.18" departSpeed="max">
        <route edges="s2 exit3"/>
    </vehicle>
    <vehicle id="pre12" type="pre_passenger" depart="0.28" departLane="random" departPos="403.00" departSpeed="max">
        <route edges="s2"/>
    </vehicle>
    <vehicle id="pre13" type="pre_passenger" depart="0.30" departLane="random" departPos="11.42" departSpeed="max">
        <route edges="s1 s2"/>
    </vehicle>
    <vehicle id="pre14" type="pre_passenger" depart="0.31" departLane="random" departPos="8.21" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="pre16" type="pre_passenger" depart="0.34" departLane="random" departPos="92.28" departSpeed="max">
        <route edges="s1 s2 exit3"/>
    </vehicle>
    <vehicle id="pre17" type="pre_passenger" depart="0.36" departLane="random" departPos="96.41" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="pre18" type="pre_passenger" depart="0.37" departLane="random" departPos="42.66" departSpeed="max">
        <route edges="s1 s2"/>
    </vehicle>
    <vehicle id="pre20" type="pre_passenger" depart="0.40" departLane="random" departPos="260.47" departSpeed="max">
        <route edges="s2"/>
    </vehicle>
    <vehicle id="pre21" type="pre_passenger" depart="0.42" departLane="random" departPos="193.43" departSpeed="max">
        <route edges="s1 s2 s3"/>
    </vehicle>
    <vehicle id="pre23" type="pre_passenger" depart="0.45" departLane="random" departPos="459.31" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="pre24" type="pre_passenger" depart="0.46" departLane="random" departPos="306.54" departSpeed="max">
        <route edges="s2 exit3"/>
    </vehicle>
    <vehicle id="pre25" type="pre_passenger" depart="0.48" departLane="random" departPos="223.52" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="pre26" type="pre_passenger" depart="0.49" departLane="random" departPos="273.45" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="pre27" type="pre_passenger" depart="0.51" departLane="random" departPos="437.35" departSpeed="max">
        <route edges="s0 s1"/>
    </vehicle>
    <vehicle id="pre28" type="pre_passenger" depart="0.52" departLane="random" departPos="485.92" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="pre30" type="pre_passenger" depart="0.55" departLane="random" departPos="81.53" departSpeed="max">
        <route edges="entry2 s2"/>
    </vehicle>
    <vehicle id="pre31" type="pre_passenger" depart="0.57" departLane="random" departPos="185.89" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="pre34" type="pre_passenger" depart="0.61" departLane="random" departPos="66.51" departSpeed="max">
        <route edges="s1"/>
    </vehicle>
    <vehicle id="pre36" type="pre_passenger" depart="0.64" departLane="random" departPos="426.65" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="pre37" type="pre_passenger" depart="0.66" departLane="random" departPos="87.02" departSpeed="max">
        <route edges="s0 s1"/>
    </vehicle>
    <vehicle id="pre38" type="pre_passenger" depart="0.67" departLane="random" departPos="139.58" departSpeed="max">
        <route edges="s2 s3"/>
    </vehicle>
    <vehicle id="pre39" type="pre_passenger" depart="0.69" departLane="random" departPos="38.10" departSpeed="max">
        <route edges="s1 s2"/>
    </vehicle>
    <vehicle id="pre42" type="pre_passenger" depart="0.73" departLane="random" departPos="90.45" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="pre43" type="pre_passenger" depart="0.75" departLane="random" departPos="27.09" departSpeed="max">
        <route edges="s2 exit3"/>
    </vehicle>
    <vehicle id="pre44" type="pre_passenger" depart="0.76" departLane="random" departPos="40.06" departSpeed="max">
        <route edges="s2 s3"/>
    </vehicle>
    <vehicle id="pre45" type="pre_passenger" depart="0.78" departLane="random" departPos="370.50" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="pre47" type="pre_passenger" depart="0.81" departLane="random" departPos="217.47" departSpeed="max">
        <route edges="s1 s2 exit3"/>
    </vehicle>
    <vehicle id="pre48" type="pre_passenger" depart="0.82" departLane="random" departPos="262.70" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="pre49" type="pre_passenger" depart="0.84" departLane="random" departPos="77.70" departSpeed="max">
        <route edges="s1 s2 exit3"/>
    </vehicle>
    <vehicle id="pre50" type="pre_passenger" depart="0.85" departLane="random" departPos="204.89" departSpeed="max">
        <route edges="s2"/>
    </vehicle>
    <vehicle id="pre52" type="pre_passenger" depart="0.88" departLane="random" departPos="112.09" departSpeed="max">
        <route edges="s0 s1"/>
    </vehicle>
    <vehicle id="pre54" type="pre_passenger" depart="0.91" departLane="random" departPos="88.48" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="pre55" type="pre_passenger" depart="0.93" departLane="random" departPos="68.86" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="pre57" type="pre_passenger" depart="0.96" departLane="random" departPos="195.58" departSpeed="max">
        <route edges="s1"/>
    </vehicle>
    <vehicle id="pre59" type="pre_passenger" depart="0.99" departLane="random" departPos="227.50" departSpeed="max">
        <route edges="s0 s1"/>
    </vehicle>
    <vehicle id="pre60" type="pre_passenger" depart="1.00" departLane="random" departPos="245.32" departSpeed="max">
        <route edges="s1 s2"/>
    </vehicle>
    <vehicle id="pre62" type="pre_passenger" depart="1.03" departLane="random" departPos="88.96" departSpeed="max">
        <route edges="s2 exit3"/>
    </vehicle>
    <vehicle id="pre63" type="pre_passenger" depart="1.05" departLane="random" departPos="135.68" departSpeed="max">
        <route edges="s0 s1"/>
    </vehicle>
    <vehicle id="pre64" type="pre_passenger" depart="1.06" departLane="random" departPos="45.61" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="pre66" type="pre_passenger" depart="1.09" departLane="random" departPos="453.18" departSpeed="max">
        <route edges="s2 s3"/>
    </vehicle>
</routes>
