<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 05:59:29.165796 by randomTrips.py UNKNOWN
<configuration>
    <begin value="1"/>
    <end value="600"/>
    <fringe-factor value="10"/>
    <net-file value="../nets/scurve-traffic.net.xml"/>
    <period value="0.7"/>
    <route-file value="scurve-traffic.traffic.rou.xml"/>
    <trip-attributes value="departLane=&quot;random&quot; departSpeed=&quot;max&quot; speedFactor=&quot;normc(1.2,0.1,0.8,1.5)&quot; lcKeepRight=&quot;5&quot;"/>
    <output-trip-file value="/tmp/tmp.8zflioHUce/scurve-traffic.traffic.rou.xml.trips.xml"/>
    <prefix value="car"/>
    <vehicle-class value="passenger"/>
</configuration>
-->

<!-- generated on 2026-12-12 05:59:29 by Eclipse SUMO duarouter Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="../nets/scurve-traffic.net.xml"/>
        <route-files value="/tmp/tmp.8zflioHUce/scurve-traffic.traffic.rou.xml.trips.xml"/>
    </input>

    <output>
        <output-file value="scurve-traffic.traffic.rou.xml"/>
        <alternatives-output value="NUL"/>
    </output>

    <time>
        <begin value="1"/>
        <end value="600"/>
    </time>

    <report>
        <no-warnings value="true"/>
        <ignore-errors value="true"/>
        <no-step-log value="true"/>
    </report>

</configuration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car_passenger" speedFactor="normc(1.20,0.10,0.80,1.50)" vClass="passenger" lcKeepRight="5"/>
    <vehicle id="car0" type="car_passenger" depart="1.00" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car2" type="car_passenger" depart="2.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2"/>
    </vehicle>
    <vehicle id="car3" type="car_passenger" depart="3.10" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car5" type="car_passenger" depart="4.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car7" type="car_passenger" depart="5.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car8" type="car_passenger" depart="6.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car9" type="car_passenger" depart="7.30" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car10" type="car_passenger" depart="8.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car12" type="car_passenger" depart="9.40" departLane="random" departSpeed="max">
        <route edges="s2 exit3"/>
    </vehicle>
    <vehicle id="car14" type="car_passenger" depart="10.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car15" type="car_passenger" depart="11.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car16" type="car_passenger" depart="12.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car17" type="car_passenger" depart="12.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car18" type="car_passenger" depart="13.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car19" type="car_passenger" depart="14.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car20" type="car_passenger" depart="15.00" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car24" type="car_passenger" depart="17.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car26" type="car_passenger" depart="19.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car27" type="car_passenger" depart="19.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car28" type="car_passenger" depart="20.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car29" type="car_passenger" depart="21.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car31" type="car_passenger" depart="22.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2"/>
    </vehicle>
    <vehicle id="car32" type="car_passenger" depart="23.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car35" type="car_passenger" depart="25.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car36" type="car_passenger" depart="26.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car37" type="car_passenger" depart="26.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car38" type="car_passenger" depart="27.60" departLane="random" departSpeed="max">
        <route edges="s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car40" type="car_passenger" depart="29.00" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car41" type="car_passenger" depart="29.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car43" type="car_passenger" depart="31.10" departLane="random" departSpeed="max">
        <route edges="s2 exit3"/>
    </vehicle>
    <vehicle id="car46" type="car_passenger" depart="33.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car47" type="car_passenger" depart="33.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car48" type="car_passenger" depart="34.60" departLane="random" departSpeed="max">
        <route edges="s2 exit3"/>
    </vehicle>
    <vehicle id="car49" type="car_passenger" depart="35.30" departLane="random" departSpeed="max">
        <route edges="s2 s3"/>
    </vehicle>
    <vehicle id="car50" type="car_passenger" depart="36.00" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car51" type="car_passenger" depart="36.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car53" type="car_passenger" depart="38.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car54" type="car_passenger" depart="38.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car55" type="car_passenger" depart="39.50" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car56" type="car_passenger" depart="40.20" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car57" type="car_passenger" depart="40.90" departLane="random" departSpeed="max">
        <route edges="s1 s2 s3"/>
    </vehicle>
    <vehicle id="car59" type="car_passenger" depart="42.30" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car60" type="car_passenger" depart="43.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car61" type="car_passenger" depart="43.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car62" type="car_passenger" depart="44.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car63" type="car_passenger" depart="45.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car64" type="car_passenger" depart="45.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car66" type="car_passenger" depart="47.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car67" type="car_passenger" depart="47.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car68" type="car_passenger" depart="48.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car69" type="car_passenger" depart="49.30" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car70" type="car_passenger" depart="50.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car71" type="car_passenger" depart="50.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car73" type="car_passenger" depart="52.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car76" type="car_passenger" depart="54.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car78" type="car_passenger" depart="55.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car81" type="car_passenger" depart="57.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car82" type="car_passenger" depart="58.40" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car83" type="car_passenger" depart="59.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2"/>
    </vehicle>
    <vehicle id="car85" type="car_passenger" depart="60.50" departLane="random" departSpeed="max">
        <route edges="s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car86" type="car_passenger" depart="61.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car87" type="car_passenger" depart="61.90" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car88" type="car_passenger" depart="62.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car89" type="car_passenger" depart="63.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car90" type="car_passenger" depart="64.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2"/>
    </vehicle>
    <vehicle id="car92" type="car_passenger" depart="65.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car93" type="car_passenger" depart="66.10" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car94" type="car_passenger" depart="66.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car96" type="car_passenger" depart="68.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car97" type="car_passenger" depart="68.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car98" type="car_passenger" depart="69.60" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car99" type="car_passenger" depart="70.30" departLane="random" departSpeed="max">
        <route edges="s2 s3"/>
    </vehicle>
    <vehicle id="car100" type="car_passenger" depart="71.00" departLane="random" departSpeed="max">
        <route edges="s2 s3"/>
    </vehicle>
    <vehicle id="car101" type="car_passenger" depart="71.70" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car102" type="car_passenger" depart="72.40" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car104" type="car_passenger" depart="73.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car105" type="car_passenger" depart="74.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car106" type="car_passenger" depart="75.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car107" type="car_passenger" depart="75.90" departLane="random" departSpeed="max">
        <route edges="s2 s3"/>
    </vehicle>
    <vehicle id="car108" type="car_passenger" depart="76.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car110" type="car_passenger" depart="78.00" departLane="random" departSpeed="max">
        <route edges="s2 exit3"/>
    </vehicle>
    <vehicle id="car111" type="car_passenger" depart="78.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car112" type="car_passenger" depart="79.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car113" type="car_passenger" depart="80.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car114" type="car_passenger" depart="80.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car116" type="car_passenger" depart="82.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2"/>
    </vehicle>
    <vehicle id="car118" type="car_passenger" depart="83.60" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car119" type="car_passenger" depart="84.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car120" type="car_passenger" depart="85.00" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car121" type="car_passenger" depart="85.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car122" type="car_passenger" depart="86.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car123" type="car_passenger" depart="87.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car124" type="car_passenger" depart="87.80" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car125" type="car_passenger" depart="88.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car126" type="car_passenger" depart="89.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car127" type="car_passenger" depart="89.90" departLane="random" departSpeed="max">
        <route edges="s2 s3"/>
    </vehicle>
    <vehicle id="car129" type="car_passenger" depart="91.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car130" type="car_passenger" depart="92.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car132" type="car_passenger" depart="93.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car133" type="car_passenger" depart="94.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car134" type="car_passenger" depart="94.80" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car135" type="car_passenger" depart="95.50" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car136" type="car_passenger" depart="96.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car138" type="car_passenger" depart="97.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car139" type="car_passenger" depart="98.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car140" type="car_passenger" depart="99.00" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car141" type="car_passenger" depart="99.70" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car142" type="car_passenger" depart="100.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car143" type="car_passenger" depart="101.10" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car145" type="car_passenger" depart="102.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car146" type="car_passenger" depart="103.20" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car147" type="car_passenger" depart="103.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car149" type="car_passenger" depart="105.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car150" type="car_passenger" depart="106.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car151" type="car_passenger" depart="106.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car153" type="car_passenger" depart="108.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car154" type="car_passenger" depart="108.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car155" type="car_passenger" depart="109.50" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car157" type="car_passenger" depart="110.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car158" type="car_passenger" depart="111.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car159" type="car_passenger" depart="112.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car160" type="car_passenger" depart="113.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car161" type="car_passenger" depart="113.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car162" type="car_passenger" depart="114.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car163" type="car_passenger" depart="115.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car164" type="car_passenger" depart="115.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car165" type="car_passenger" depart="116.50" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car166" type="car_passenger" depart="117.20" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car167" type="car_passenger" depart="117.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car168" type="car_passenger" depart="118.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car169" type="car_passenger" depart="119.30" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car170" type="car_passenger" depart="120.00" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car172" type="car_passenger" depart="121.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car174" type="car_passenger" depart="122.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car175" type="car_passenger" depart="123.50" departLane="random" departSpeed="max">
        <route edges="s2 exit3"/>
    </vehicle>
    <vehicle id="car179" type="car_passenger" depart="126.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car180" type="car_passenger" depart="127.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car181" type="car_passenger" depart="127.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car182" type="car_passenger" depart="128.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car183" type="car_passenger" depart="129.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car184" type="car_passenger" depart="129.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car185" type="car_passenger" depart="130.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car186" type="car_passenger" depart="131.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2"/>
    </vehicle>
    <vehicle id="car188" type="car_passenger" depart="132.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car189" type="car_passenger" depart="133.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car190" type="car_passenger" depart="134.00" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car191" type="car_passenger" depart="134.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car193" type="car_passenger" depart="136.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car194" type="car_passenger" depart="136.80" departLane="random" departSpeed="max">
        <route edges="s1 s2"/>
    </vehicle>
    <vehicle id="car195" type="car_passenger" depart="137.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car196" type="car_passenger" depart="138.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car198" type="car_passenger" depart="139.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car199" type="car_passenger" depart="140.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car201" type="car_passenger" depart="141.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car202" type="car_passenger" depart="142.40" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car203" type="car_passenger" depart="143.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car204" type="car_passenger" depart="143.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car205" type="car_passenger" depart="144.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car206" type="car_passenger" depart="145.20" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car208" type="car_passenger" depart="146.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car209" type="car_passenger" depart="147.30" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car211" type="car_passenger" depart="148.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car212" type="car_passenger" depart="149.40" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car213" type="car_passenger" depart="150.10" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car214" type="car_passenger" depart="150.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car215" type="car_passenger" depart="151.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car216" type="car_passenger" depart="152.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car217" type="car_passenger" depart="152.90" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car218" type="car_passenger" depart="153.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car219" type="car_passenger" depart="154.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car220" type="car_passenger" depart="155.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car221" type="car_passenger" depart="155.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car222" type="car_passenger" depart="156.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car223" type="car_passenger" depart="157.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car224" type="car_passenger" depart="157.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car225" type="car_passenger" depart="158.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car226" type="car_passenger" depart="159.20" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car228" type="car_passenger" depart="160.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car229" type="car_passenger" depart="161.30" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car231" type="car_passenger" depart="162.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car232" type="car_passenger" depart="163.40" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car233" type="car_passenger" depart="164.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car234" type="car_passenger" depart="164.80" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car235" type="car_passenger" depart="165.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car237" type="car_passenger" depart="166.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car238" type="car_passenger" depart="167.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car239" type="car_passenger" depart="168.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car241" type="car_passenger" depart="169.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car242" type="car_passenger" depart="170.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car243" type="car_passenger" depart="171.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car244" type="car_passenger" depart="171.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car247" type="car_passenger" depart="173.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2"/>
    </vehicle>
    <vehicle id="car249" type="car_passenger" depart="175.30" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car250" type="car_passenger" depart="176.00" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car251" type="car_passenger" depart="176.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car253" type="car_passenger" depart="178.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car254" type="car_passenger" depart="178.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car255" type="car_passenger" depart="179.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car256" type="car_passenger" depart="180.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car257" type="car_passenger" depart="180.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car259" type="car_passenger" depart="182.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car260" type="car_passenger" depart="183.00" departLane="random" departSpeed="max">
        <route edges="s2 exit3"/>
    </vehicle>
    <vehicle id="car261" type="car_passenger" depart="183.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car262" type="car_passenger" depart="184.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car265" type="car_passenger" depart="186.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2"/>
    </vehicle>
    <vehicle id="car266" type="car_passenger" depart="187.20" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car267" type="car_passenger" depart="187.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car268" type="car_passenger" depart="188.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car269" type="car_passenger" depart="189.30" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car270" type="car_passenger" depart="190.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car272" type="car_passenger" depart="191.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2"/>
    </vehicle>
    <vehicle id="car273" type="car_passenger" depart="192.10" departLane="random" departSpeed="max">
        <route edges="s2 exit3"/>
    </vehicle>
    <vehicle id="car274" type="car_passenger" depart="192.80" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car275" type="car_passenger" depart="193.50" departLane="random" departSpeed="max">
        <route edges="s0 s1"/>
    </vehicle>
    <vehicle id="car276" type="car_passenger" depart="194.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car277" type="car_passenger" depart="194.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car278" type="car_passenger" depart="195.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car279" type="car_passenger" depart="196.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car280" type="car_passenger" depart="197.00" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car281" type="car_passenger" depart="197.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car282" type="car_passenger" depart="198.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car283" type="car_passenger" depart="199.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car284" type="car_passenger" depart="199.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car285" type="car_passenger" depart="200.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car286" type="car_passenger" depart="201.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car287" type="car_passenger" depart="201.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car288" type="car_passenger" depart="202.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car289" type="car_passenger" depart="203.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car290" type="car_passenger" depart="204.00" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car291" type="car_passenger" depart="204.70" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car292" type="car_passenger" depart="205.40" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car293" type="car_passenger" depart="206.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car295" type="car_passenger" depart="207.50" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car296" type="car_passenger" depart="208.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car297" type="car_passenger" depart="208.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car298" type="car_passenger" depart="209.60" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car299" type="car_passenger" depart="210.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car300" type="car_passenger" depart="211.00" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car301" type="car_passenger" depart="211.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car302" type="car_passenger" depart="212.40" departLane="random" departSpeed="max">
        <route edges="s0 s1"/>
    </vehicle>
    <vehicle id="car303" type="car_passenger" depart="213.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car305" type="car_passenger" depart="214.50" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car306" type="car_passenger" depart="215.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car307" type="car_passenger" depart="215.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car308" type="car_passenger" depart="216.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car309" type="car_passenger" depart="217.30" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car312" type="car_passenger" depart="219.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car314" type="car_passenger" depart="220.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car315" type="car_passenger" depart="221.50" departLane="random" departSpeed="max">
        <route edges="s2 exit3"/>
    </vehicle>
    <vehicle id="car319" type="car_passenger" depart="224.30" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car320" type="car_passenger" depart="225.00" departLane="random" departSpeed="max">
        <route edges="s2 exit3"/>
    </vehicle>
    <vehicle id="car321" type="car_passenger" depart="225.70" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car322" type="car_passenger" depart="226.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car323" type="car_passenger" depart="227.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car324" type="car_passenger" depart="227.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car326" type="car_passenger" depart="229.20" departLane="random" departSpeed="max">
        <route edges="s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car327" type="car_passenger" depart="229.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car330" type="car_passenger" depart="232.00" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car332" type="car_passenger" depart="233.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car333" type="car_passenger" depart="234.10" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car334" type="car_passenger" depart="234.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car335" type="car_passenger" depart="235.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car337" type="car_passenger" depart="236.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car338" type="car_passenger" depart="237.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car340" type="car_passenger" depart="239.00" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car342" type="car_passenger" depart="240.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car343" type="car_passenger" depart="241.10" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car344" type="car_passenger" depart="241.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car345" type="car_passenger" depart="242.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car346" type="car_passenger" depart="243.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car347" type="car_passenger" depart="243.90" departLane="random" departSpeed="max">
        <route edges="s0 s1"/>
    </vehicle>
    <vehicle id="car348" type="car_passenger" depart="244.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car349" type="car_passenger" depart="245.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car350" type="car_passenger" depart="246.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car351" type="car_passenger" depart="246.70" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car353" type="car_passenger" depart="248.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car355" type="car_passenger" depart="249.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car356" type="car_passenger" depart="250.20" departLane="random" departSpeed="max">
        <route edges="s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car357" type="car_passenger" depart="250.90" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car358" type="car_passenger" depart="251.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car360" type="car_passenger" depart="253.00" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car361" type="car_passenger" depart="253.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car362" type="car_passenger" depart="254.40" departLane="random" departSpeed="max">
        <route edges="s1 s2 s3"/>
    </vehicle>
    <vehicle id="car363" type="car_passenger" depart="255.10" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car364" type="car_passenger" depart="255.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car365" type="car_passenger" depart="256.50" departLane="random" departSpeed="max">
        <route edges="s0 s1"/>
    </vehicle>
    <vehicle id="car367" type="car_passenger" depart="257.90" departLane="random" departSpeed="max">
        <route edges="s0 s1"/>
    </vehicle>
    <vehicle id="car368" type="car_passenger" depart="258.60" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car369" type="car_passenger" depart="259.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car370" type="car_passenger" depart="260.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car371" type="car_passenger" depart="260.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car372" type="car_passenger" depart="261.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car373" type="car_passenger" depart="262.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car374" type="car_passenger" depart="262.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car375" type="car_passenger" depart="263.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car376" type="car_passenger" depart="264.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car377" type="car_passenger" depart="264.90" departLane="random" departSpeed="max">
        <route edges="s2"/>
    </vehicle>
    <vehicle id="car378" type="car_passenger" depart="265.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car379" type="car_passenger" depart="266.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car380" type="car_passenger" depart="267.00" departLane="random" departSpeed="max">
        <route edges="s0 s1"/>
    </vehicle>
    <vehicle id="car381" type="car_passenger" depart="267.70" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car382" type="car_passenger" depart="268.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car383" type="car_passenger" depart="269.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car384" type="car_passenger" depart="269.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car385" type="car_passenger" depart="270.50" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car386" type="car_passenger" depart="271.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car387" type="car_passenger" depart="271.90" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car388" type="car_passenger" depart="272.60" departLane="random" departSpeed="max">
        <route edges="s2 s3"/>
    </vehicle>
    <vehicle id="car389" type="car_passenger" depart="273.30" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car390" type="car_passenger" depart="274.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car391" type="car_passenger" depart="274.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car392" type="car_passenger" depart="275.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car394" type="car_passenger" depart="276.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car395" type="car_passenger" depart="277.50" departLane="random" departSpeed="max">
        <route edges="s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car396" type="car_passenger" depart="278.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car397" type="car_passenger" depart="278.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car398" type="car_passenger" depart="279.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car399" type="car_passenger" depart="280.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car401" type="car_passenger" depart="281.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car402" type="car_passenger" depart="282.40" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car403" type="car_passenger" depart="283.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car404" type="car_passenger" depart="283.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car405" type="car_passenger" depart="284.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car406" type="car_passenger" depart="285.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car407" type="car_passenger" depart="285.90" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car408" type="car_passenger" depart="286.60" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car409" type="car_passenger" depart="287.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car410" type="car_passenger" depart="288.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car411" type="car_passenger" depart="288.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car412" type="car_passenger" depart="289.40" departLane="random" departSpeed="max">
        <route edges="s2 exit3"/>
    </vehicle>
    <vehicle id="car413" type="car_passenger" depart="290.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car414" type="car_passenger" depart="290.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car415" type="car_passenger" depart="291.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car416" type="car_passenger" depart="292.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car417" type="car_passenger" depart="292.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car418" type="car_passenger" depart="293.60" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car419" type="car_passenger" depart="294.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car420" type="car_passenger" depart="295.00" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car421" type="car_passenger" depart="295.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car422" type="car_passenger" depart="296.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car423" type="car_passenger" depart="297.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car424" type="car_passenger" depart="297.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car425" type="car_passenger" depart="298.50" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car427" type="car_passenger" depart="299.90" departLane="random" departSpeed="max">
        <route edges="s1 s2 s3"/>
    </vehicle>
    <vehicle id="car428" type="car_passenger" depart="300.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car430" type="car_passenger" depart="302.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car431" type="car_passenger" depart="302.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car432" type="car_passenger" depart="303.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car433" type="car_passenger" depart="304.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car434" type="car_passenger" depart="304.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car435" type="car_passenger" depart="305.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car437" type="car_passenger" depart="306.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car438" type="car_passenger" depart="307.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car439" type="car_passenger" depart="308.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car441" type="car_passenger" depart="309.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car442" type="car_passenger" depart="310.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2"/>
    </vehicle>
    <vehicle id="car443" type="car_passenger" depart="311.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car444" type="car_passenger" depart="311.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car445" type="car_passenger" depart="312.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car446" type="car_passenger" depart="313.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car447" type="car_passenger" depart="313.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car448" type="car_passenger" depart="314.60" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car449" type="car_passenger" depart="315.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car451" type="car_passenger" depart="316.70" departLane="random" departSpeed="max">
        <route edges="s2"/>
    </vehicle>
    <vehicle id="car452" type="car_passenger" depart="317.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car453" type="car_passenger" depart="318.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car454" type="car_passenger" depart="318.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car455" type="car_passenger" depart="319.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car456" type="car_passenger" depart="320.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car457" type="car_passenger" depart="320.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car458" type="car_passenger" depart="321.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car459" type="car_passenger" depart="322.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car460" type="car_passenger" depart="323.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car461" type="car_passenger" depart="323.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car462" type="car_passenger" depart="324.40" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car463" type="car_passenger" depart="325.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car464" type="car_passenger" depart="325.80" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car465" type="car_passenger" depart="326.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car467" type="car_passenger" depart="327.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car468" type="car_passenger" depart="328.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car469" type="car_passenger" depart="329.30" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car470" type="car_passenger" depart="330.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car471" type="car_passenger" depart="330.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car474" type="car_passenger" depart="332.80" departLane="random" departSpeed="max">
        <route edges="s2 s3"/>
    </vehicle>
    <vehicle id="car475" type="car_passenger" depart="333.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car476" type="car_passenger" depart="334.20" departLane="random" departSpeed="max">
        <route edges="s2 s3"/>
    </vehicle>
    <vehicle id="car477" type="car_passenger" depart="334.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car478" type="car_passenger" depart="335.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car479" type="car_passenger" depart="336.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2"/>
    </vehicle>
    <vehicle id="car480" type="car_passenger" depart="337.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car481" type="car_passenger" depart="337.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car483" type="car_passenger" depart="339.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car484" type="car_passenger" depart="339.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car486" type="car_passenger" depart="341.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car487" type="car_passenger" depart="341.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car488" type="car_passenger" depart="342.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car489" type="car_passenger" depart="343.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car490" type="car_passenger" depart="344.00" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car491" type="car_passenger" depart="344.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car492" type="car_passenger" depart="345.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car493" type="car_passenger" depart="346.10" departLane="random" departSpeed="max">
        <route edges="s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car494" type="car_passenger" depart="346.80" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car496" type="car_passenger" depart="348.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car498" type="car_passenger" depart="349.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car499" type="car_passenger" depart="350.30" departLane="random" departSpeed="max">
        <route edges="s1 s2 s3"/>
    </vehicle>
    <vehicle id="car500" type="car_passenger" depart="351.00" departLane="random" departSpeed="max">
        <route edges="entry2 s2"/>
    </vehicle>
    <vehicle id="car501" type="car_passenger" depart="351.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car502" type="car_passenger" depart="352.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car504" type="car_passenger" depart="353.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car505" type="car_passenger" depart="354.50" departLane="random" departSpeed="max">
        <route edges="s0 s1"/>
    </vehicle>
    <vehicle id="car506" type="car_passenger" depart="355.20" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car507" type="car_passenger" depart="355.90" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car508" type="car_passenger" depart="356.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car509" type="car_passenger" depart="357.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car511" type="car_passenger" depart="358.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car512" type="car_passenger" depart="359.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car513" type="car_passenger" depart="360.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car516" type="car_passenger" depart="362.20" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car517" type="car_passenger" depart="362.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car518" type="car_passenger" depart="363.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car520" type="car_passenger" depart="365.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car521" type="car_passenger" depart="365.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car522" type="car_passenger" depart="366.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car523" type="car_passenger" depart="367.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car525" type="car_passenger" depart="368.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car526" type="car_passenger" depart="369.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car528" type="car_passenger" depart="370.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car529" type="car_passenger" depart="371.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car531" type="car_passenger" depart="372.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car533" type="car_passenger" depart="374.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car534" type="car_passenger" depart="374.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car535" type="car_passenger" depart="375.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car536" type="car_passenger" depart="376.20" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car537" type="car_passenger" depart="376.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car538" type="car_passenger" depart="377.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car539" type="car_passenger" depart="378.30" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car541" type="car_passenger" depart="379.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car543" type="car_passenger" depart="381.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2"/>
    </vehicle>
    <vehicle id="car546" type="car_passenger" depart="383.20" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car547" type="car_passenger" depart="383.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car548" type="car_passenger" depart="384.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car549" type="car_passenger" depart="385.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car551" type="car_passenger" depart="386.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2"/>
    </vehicle>
    <vehicle id="car552" type="car_passenger" depart="387.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car553" type="car_passenger" depart="388.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car554" type="car_passenger" depart="388.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car555" type="car_passenger" depart="389.50" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car556" type="car_passenger" depart="390.20" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car557" type="car_passenger" depart="390.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car558" type="car_passenger" depart="391.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car559" type="car_passenger" depart="392.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car560" type="car_passenger" depart="393.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car561" type="car_passenger" depart="393.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car562" type="car_passenger" depart="394.40" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car563" type="car_passenger" depart="395.10" departLane="random" departSpeed="max">
        <route edges="s1 s2 s3"/>
    </vehicle>
    <vehicle id="car565" type="car_passenger" depart="396.50" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car567" type="car_passenger" depart="397.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car569" type="car_passenger" depart="399.30" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car570" type="car_passenger" depart="400.00" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car571" type="car_passenger" depart="400.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car572" type="car_passenger" depart="401.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car573" type="car_passenger" depart="402.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car575" type="car_passenger" depart="403.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car576" type="car_passenger" depart="404.20" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car577" type="car_passenger" depart="404.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car579" type="car_passenger" depart="406.30" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car581" type="car_passenger" depart="407.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car582" type="car_passenger" depart="408.40" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car583" type="car_passenger" depart="409.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car586" type="car_passenger" depart="411.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car587" type="car_passenger" depart="411.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car588" type="car_passenger" depart="412.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car589" type="car_passenger" depart="413.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car590" type="car_passenger" depart="414.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car591" type="car_passenger" depart="414.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car593" type="car_passenger" depart="416.10" departLane="random" departSpeed="max">
        <route edges="s1 s2 s3"/>
    </vehicle>
    <vehicle id="car594" type="car_passenger" depart="416.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car595" type="car_passenger" depart="417.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car597" type="car_passenger" depart="418.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car598" type="car_passenger" depart="419.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car600" type="car_passenger" depart="421.00" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car601" type="car_passenger" depart="421.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car603" type="car_passenger" depart="423.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car604" type="car_passenger" depart="423.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car605" type="car_passenger" depart="424.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car606" type="car_passenger" depart="425.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car607" type="car_passenger" depart="425.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car608" type="car_passenger" depart="426.60" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car610" type="car_passenger" depart="428.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car611" type="car_passenger" depart="428.70" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car612" type="car_passenger" depart="429.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car613" type="car_passenger" depart="430.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car614" type="car_passenger" depart="430.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car615" type="car_passenger" depart="431.50" departLane="random" departSpeed="max">
        <route edges="s0 s1"/>
    </vehicle>
    <vehicle id="car616" type="car_passenger" depart="432.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car617" type="car_passenger" depart="432.90" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car618" type="car_passenger" depart="433.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car620" type="car_passenger" depart="435.00" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car621" type="car_passenger" depart="435.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car622" type="car_passenger" depart="436.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car623" type="car_passenger" depart="437.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car624" type="car_passenger" depart="437.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car625" type="car_passenger" depart="438.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car626" type="car_passenger" depart="439.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car627" type="car_passenger" depart="439.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car628" type="car_passenger" depart="440.60" departLane="random" departSpeed="max">
        <route edges="s0 s1"/>
    </vehicle>
    <vehicle id="car629" type="car_passenger" depart="441.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car631" type="car_passenger" depart="442.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car632" type="car_passenger" depart="443.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car633" type="car_passenger" depart="444.10" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car634" type="car_passenger" depart="444.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car635" type="car_passenger" depart="445.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car636" type="car_passenger" depart="446.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car637" type="car_passenger" depart="446.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car638" type="car_passenger" depart="447.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car639" type="car_passenger" depart="448.30" departLane="random" departSpeed="max">
        <route edges="s0 s1"/>
    </vehicle>
    <vehicle id="car641" type="car_passenger" depart="449.70" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car642" type="car_passenger" depart="450.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2"/>
    </vehicle>
    <vehicle id="car643" type="car_passenger" depart="451.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car644" type="car_passenger" depart="451.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car645" type="car_passenger" depart="452.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car646" type="car_passenger" depart="453.20" departLane="random" departSpeed="max">
        <route edges="s2 s3"/>
    </vehicle>
    <vehicle id="car647" type="car_passenger" depart="453.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car649" type="car_passenger" depart="455.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car650" type="car_passenger" depart="456.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2"/>
    </vehicle>
    <vehicle id="car651" type="car_passenger" depart="456.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car652" type="car_passenger" depart="457.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car653" type="car_passenger" depart="458.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car654" type="car_passenger" depart="458.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car656" type="car_passenger" depart="460.20" departLane="random" departSpeed="max">
        <route edges="s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car658" type="car_passenger" depart="461.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car659" type="car_passenger" depart="462.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car660" type="car_passenger" depart="463.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car661" type="car_passenger" depart="463.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car662" type="car_passenger" depart="464.40" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car664" type="car_passenger" depart="465.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car665" type="car_passenger" depart="466.50" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car666" type="car_passenger" depart="467.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car667" type="car_passenger" depart="467.90" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car669" type="car_passenger" depart="469.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car670" type="car_passenger" depart="470.00" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car671" type="car_passenger" depart="470.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car672" type="car_passenger" depart="471.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car673" type="car_passenger" depart="472.10" departLane="random" departSpeed="max">
        <route edges="s1 s2 s3"/>
    </vehicle>
    <vehicle id="car674" type="car_passenger" depart="472.80" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car675" type="car_passenger" depart="473.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car676" type="car_passenger" depart="474.20" departLane="random" departSpeed="max">
        <route edges="s2 s3"/>
    </vehicle>
    <vehicle id="car677" type="car_passenger" depart="474.90" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car679" type="car_passenger" depart="476.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car680" type="car_passenger" depart="477.00" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car681" type="car_passenger" depart="477.70" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car682" type="car_passenger" depart="478.40" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car683" type="car_passenger" depart="479.10" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car684" type="car_passenger" depart="479.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car685" type="car_passenger" depart="480.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car687" type="car_passenger" depart="481.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car688" type="car_passenger" depart="482.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car690" type="car_passenger" depart="484.00" departLane="random" departSpeed="max">
        <route edges="s1 s2 s3"/>
    </vehicle>
    <vehicle id="car691" type="car_passenger" depart="484.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car693" type="car_passenger" depart="486.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car694" type="car_passenger" depart="486.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car697" type="car_passenger" depart="488.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car698" type="car_passenger" depart="489.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car701" type="car_passenger" depart="491.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car702" type="car_passenger" depart="492.40" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car703" type="car_passenger" depart="493.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car704" type="car_passenger" depart="493.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car706" type="car_passenger" depart="495.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car707" type="car_passenger" depart="495.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car708" type="car_passenger" depart="496.60" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car710" type="car_passenger" depart="498.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car711" type="car_passenger" depart="498.70" departLane="random" departSpeed="max">
        <route edges="s2 exit3"/>
    </vehicle>
    <vehicle id="car712" type="car_passenger" depart="499.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car713" type="car_passenger" depart="500.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car715" type="car_passenger" depart="501.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car716" type="car_passenger" depart="502.20" departLane="random" departSpeed="max">
        <route edges="s0 s1"/>
    </vehicle>
    <vehicle id="car717" type="car_passenger" depart="502.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car719" type="car_passenger" depart="504.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car720" type="car_passenger" depart="505.00" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car721" type="car_passenger" depart="505.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car722" type="car_passenger" depart="506.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car723" type="car_passenger" depart="507.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car724" type="car_passenger" depart="507.80" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car726" type="car_passenger" depart="509.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car727" type="car_passenger" depart="509.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car728" type="car_passenger" depart="510.60" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car729" type="car_passenger" depart="511.30" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car730" type="car_passenger" depart="512.00" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car731" type="car_passenger" depart="512.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car732" type="car_passenger" depart="513.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car733" type="car_passenger" depart="514.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car734" type="car_passenger" depart="514.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car735" type="car_passenger" depart="515.50" departLane="random" departSpeed="max">
        <route edges="s2 exit3"/>
    </vehicle>
    <vehicle id="car736" type="car_passenger" depart="516.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car737" type="car_passenger" depart="516.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car738" type="car_passenger" depart="517.60" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car739" type="car_passenger" depart="518.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car740" type="car_passenger" depart="519.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car741" type="car_passenger" depart="519.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2"/>
    </vehicle>
    <vehicle id="car742" type="car_passenger" depart="520.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car743" type="car_passenger" depart="521.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car745" type="car_passenger" depart="522.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car747" type="car_passenger" depart="523.90" departLane="random" departSpeed="max">
        <route edges="s2 s3"/>
    </vehicle>
    <vehicle id="car749" type="car_passenger" depart="525.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car750" type="car_passenger" depart="526.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car751" type="car_passenger" depart="526.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car752" type="car_passenger" depart="527.40" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car753" type="car_passenger" depart="528.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car754" type="car_passenger" depart="528.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car755" type="car_passenger" depart="529.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car756" type="car_passenger" depart="530.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car757" type="car_passenger" depart="530.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car758" type="car_passenger" depart="531.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car761" type="car_passenger" depart="533.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car762" type="car_passenger" depart="534.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car764" type="car_passenger" depart="535.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car765" type="car_passenger" depart="536.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car766" type="car_passenger" depart="537.20" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car767" type="car_passenger" depart="537.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car768" type="car_passenger" depart="538.60" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car769" type="car_passenger" depart="539.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2"/>
    </vehicle>
    <vehicle id="car770" type="car_passenger" depart="540.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car772" type="car_passenger" depart="541.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car773" type="car_passenger" depart="542.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car774" type="car_passenger" depart="542.80" departLane="random" departSpeed="max">
        <route edges="s1"/>
    </vehicle>
    <vehicle id="car775" type="car_passenger" depart="543.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car777" type="car_passenger" depart="544.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car778" type="car_passenger" depart="545.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car779" type="car_passenger" depart="546.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car780" type="car_passenger" depart="547.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car782" type="car_passenger" depart="548.40" departLane="random" departSpeed="max">
        <route edges="s2 s3"/>
    </vehicle>
    <vehicle id="car783" type="car_passenger" depart="549.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car784" type="car_passenger" depart="549.80" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car786" type="car_passenger" depart="551.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2"/>
    </vehicle>
    <vehicle id="car787" type="car_passenger" depart="551.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car788" type="car_passenger" depart="552.60" departLane="random" departSpeed="max">
        <route edges="s0 s1"/>
    </vehicle>
    <vehicle id="car789" type="car_passenger" depart="553.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car790" type="car_passenger" depart="554.00" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car793" type="car_passenger" depart="556.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car794" type="car_passenger" depart="556.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car795" type="car_passenger" depart="557.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car797" type="car_passenger" depart="558.90" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car798" type="car_passenger" depart="559.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car799" type="car_passenger" depart="560.30" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car801" type="car_passenger" depart="561.70" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car802" type="car_passenger" depart="562.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car803" type="car_passenger" depart="563.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car805" type="car_passenger" depart="564.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car806" type="car_passenger" depart="565.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car808" type="car_passenger" depart="566.60" departLane="random" departSpeed="max">
        <route edges="s0 s1"/>
    </vehicle>
    <vehicle id="car809" type="car_passenger" depart="567.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car810" type="car_passenger" depart="568.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car811" type="car_passenger" depart="568.70" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car813" type="car_passenger" depart="570.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car814" type="car_passenger" depart="570.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car815" type="car_passenger" depart="571.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car816" type="car_passenger" depart="572.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car818" type="car_passenger" depart="573.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car819" type="car_passenger" depart="574.30" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car822" type="car_passenger" depart="576.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car823" type="car_passenger" depart="577.10" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car824" type="car_passenger" depart="577.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car825" type="car_passenger" depart="578.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car826" type="car_passenger" depart="579.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car827" type="car_passenger" depart="579.90" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car829" type="car_passenger" depart="581.30" departLane="random" departSpeed="max">
        <route edges="s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car832" type="car_passenger" depart="583.40" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car833" type="car_passenger" depart="584.10" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car834" type="car_passenger" depart="584.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car835" type="car_passenger" depart="585.50" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car836" type="car_passenger" depart="586.20" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car837" type="car_passenger" depart="586.90" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car838" type="car_passenger" depart="587.60" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car839" type="car_passenger" depart="588.30" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car840" type="car_passenger" depart="589.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
    <vehicle id="car841" type="car_passenger" depart="589.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car842" type="car_passenger" depart="590.40" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car843" type="car_passenger" depart="591.10" departLane="random" departSpeed="max">
        <route edges="s2 exit3"/>
    </vehicle>
    <vehicle id="car844" type="car_passenger" depart="591.80" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car845" type="car_passenger" depart="592.50" departLane="random" departSpeed="max">
        <route edges="s1 s2 s3"/>
    </vehicle>
    <vehicle id="car846" type="car_passenger" depart="593.20" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car847" type="car_passenger" depart="593.90" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car848" type="car_passenger" depart="594.60" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car849" type="car_passenger" depart="595.30" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car850" type="car_passenger" depart="596.00" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 exit3"/>
    </vehicle>
    <vehicle id="car851" type="car_passenger" depart="596.70" departLane="random" departSpeed="max">
        <route edges="entry2 s2 exit3"/>
    </vehicle>
    <vehicle id="car852" type="car_passenger" depart="597.40" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car853" type="car_passenger" depart="598.10" departLane="random" departSpeed="max">
        <route edges="s0 exit1"/>
    </vehicle>
    <vehicle id="car854" type="car_passenger" depart="598.80" departLane="random" departSpeed="max">
        <route edges="entry2 s2 s3"/>
    </vehicle>
    <vehicle id="car855" type="car_passenger" depart="599.50" departLane="random" departSpeed="max">
        <route edges="s0 s1 s2 s3"/>
    </vehicle>
</routes>
