<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 06:00:05 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town.nod.xml"/>
        <edge-files value="town.edg.xml"/>
    </input>

    <output>
        <output-file value="town.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <building_defaults>
        <default.junctions.radius value="4"/>
    </building_defaults>

    <tls_building>
        <tls.default-type value="static"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.limit-turn-speed value="-1"/>
    </junctions>

    <report>
        <verbose value="false"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-8.44,-14.76,612.47,595.94" origBoundary="-8.44,-14.76,612.47,595.94" projParameter="!"/>

    <edge id=":n0_0_0" function="internal">
        <lane id=":n0_0_0_0" index="0" speed="13.89" length="2.44" shape="7.12,-12.61 6.47,-12.53 5.98,-12.26 5.66,-11.80 5.51,-11.16"/>
    </edge>
    <edge id=":n0_0_1" function="internal">
        <lane id=":n0_0_1_0" index="0" speed="13.89" length="7.32" shape="2.32,-11.44 2.77,-13.37 3.73,-14.75 5.19,-15.56 7.16,-15.81"/>
    </edge>
    <edge id=":n0_1_0" function="internal">
        <lane id=":n0_1_0_0" index="0" speed="13.89" length="9.09" shape="150.38,-6.31 147.91,-6.09 146.11,-5.12 144.98,-3.40 144.52,-0.94"/>
    </edge>
    <edge id=":n0_1_1" function="internal">
        <lane id=":n0_1_1_0" index="0" speed="13.89" length="14.46" shape="150.38,-6.31 135.93,-6.81"/>
    </edge>
    <edge id=":n0_1_2" function="internal">
        <lane id=":n0_1_2_0" index="0" speed="13.89" length="14.59" shape="135.98,-10.01 150.56,-9.50"/>
    </edge>
    <edge id=":n0_1_3" function="internal">
        <lane id=":n0_1_3_0" index="0" speed="13.89" length="4.24" shape="135.98,-10.01 139.87,-9.39 140.12,-9.23"/>
    </edge>
    <edge id=":n0_1_6" function="internal">
        <lane id=":n0_1_6_0" index="0" speed="13.89" length="10.07" shape="140.12,-9.23 142.59,-7.67 144.14,-4.86 144.52,-0.94"/>
    </edge>
    <edge id=":n0_1_4" function="internal">
        <lane id=":n0_1_4_0" index="0" speed="13.89" length="9.03" shape="141.33,-1.08 141.08,-3.56 140.10,-5.33 138.39,-6.42 135.93,-6.81"/>
    </edge>
    <edge id=":n0_1_5" function="internal">
        <lane id=":n0_1_5_0" index="0" speed="13.89" length="14.28" shape="141.33,-1.08 142.05,-4.95 143.83,-7.64 146.67,-9.16 150.56,-9.50"/>
    </edge>
    <edge id=":n0_2_0" function="internal">
        <lane id=":n0_2_0_0" index="0" speed="13.89" length="9.05" shape="316.94,5.89 314.70,6.47 313.05,7.70 312.01,9.56 311.58,12.07"/>
    </edge>
    <edge id=":n0_2_1" function="internal">
        <lane id=":n0_2_1_0" index="0" speed="13.89" length="19.95" shape="316.94,5.89 312.43,6.17 306.98,6.24 301.52,6.11 297.01,5.79"/>
    </edge>
    <edge id=":n0_2_2" function="internal">
        <lane id=":n0_2_2_0" index="0" speed="13.89" length="19.27" shape="297.37,2.61 301.77,2.93 306.99,3.06 312.21,2.99 316.62,2.71"/>
    </edge>
    <edge id=":n0_2_3" function="internal">
        <lane id=":n0_2_3_0" index="0" speed="13.89" length="16.10" shape="297.37,2.61 302.33,3.67 305.82,5.57 307.83,8.32 308.38,11.92"/>
    </edge>
    <edge id=":n0_2_4" function="internal">
        <lane id=":n0_2_4_0" index="0" speed="13.89" length="8.62" shape="301.99,11.62 301.77,9.29 300.87,7.54 299.28,6.37 297.01,5.79"/>
    </edge>
    <edge id=":n0_2_5" function="internal">
        <lane id=":n0_2_5_0" index="0" speed="13.89" length="16.04" shape="305.19,11.77 306.04,8.23 308.23,5.54 311.75,3.70 316.62,2.71"/>
    </edge>
    <edge id=":n0_3_0" function="internal">
        <lane id=":n0_3_0_0" index="0" speed="13.89" length="10.49" shape="468.44,-11.04 466.04,-10.52 464.17,-9.16 462.82,-6.96 461.99,-3.92"/>
    </edge>
    <edge id=":n0_3_1" function="internal">
        <lane id=":n0_3_1_0" index="0" speed="13.89" length="14.77" shape="468.44,-11.04 464.73,-10.85 461.07,-10.55 457.42,-10.17 453.73,-9.72"/>
    </edge>
    <edge id=":n0_3_2" function="internal">
        <lane id=":n0_3_2_0" index="0" speed="13.89" length="15.07" shape="453.31,-12.89 457.05,-13.35 460.80,-13.74 464.56,-14.04 468.32,-14.24"/>
    </edge>
    <edge id=":n0_3_3" function="internal">
        <lane id=":n0_3_3_0" index="0" speed="13.89" length="4.44" shape="453.31,-12.89 457.75,-12.84"/>
    </edge>
    <edge id=":n0_3_6" function="internal">
        <lane id=":n0_3_6_0" index="0" speed="13.89" length="11.02" shape="457.75,-12.84 460.68,-11.33 462.09,-8.36 461.99,-3.92"/>
    </edge>
    <edge id=":n0_3_4" function="internal">
        <lane id=":n0_3_4_0" index="0" speed="13.89" length="9.09" shape="458.83,-4.45 458.89,-7.05 458.06,-8.80 456.34,-9.69 453.73,-9.72"/>
    </edge>
    <edge id=":n0_3_5" function="internal">
        <lane id=":n0_3_5_0" index="0" speed="13.89" length="14.92" shape="458.83,-4.45 460.01,-8.62 461.99,-11.64 464.76,-13.51 468.32,-14.24"/>
    </edge>
    <edge id=":n0_4_0" function="internal">
        <lane id=":n0_4_0_0" index="0" speed="13.89" length="2.48" shape="596.18,-11.02 596.06,-11.68 595.76,-12.16 595.27,-12.45 594.60,-12.56"/>
    </edge>
    <edge id=":n0_4_1" function="internal">
        <lane id=":n0_4_1_0" index="0" speed="13.89" length="7.44" shape="594.66,-15.76 596.66,-15.44 598.11,-14.57 599.01,-13.14 599.38,-11.14"/>
    </edge>
    <edge id=":n1_0_0" function="internal">
        <lane id=":n1_0_0_0" index="0" speed="13.89" length="15.60" shape="-9.01,157.70 -9.40,153.88 -9.54,149.93 -9.45,145.97 -9.13,142.14"/>
    </edge>
    <edge id=":n1_0_1" function="internal">
        <lane id=":n1_0_1_0" index="0" speed="13.89" length="4.32" shape="-9.01,157.70 -8.96,153.72 -8.81,153.41"/>
    </edge>
    <edge id=":n1_0_6" function="internal">
        <lane id=":n1_0_6_0" index="0" speed="13.89" length="10.49" shape="-8.81,153.41 -7.56,150.76 -4.80,148.83 -0.70,147.94"/>
    </edge>
    <edge id=":n1_0_2" function="internal">
        <lane id=":n1_0_2_0" index="0" speed="13.89" length="9.44" shape="-0.45,151.13 -3.10,151.70 -4.88,152.91 -5.80,154.76 -5.84,157.26"/>
    </edge>
    <edge id=":n1_0_3" function="internal">
        <lane id=":n1_0_3_0" index="0" speed="13.89" length="14.99" shape="-0.45,151.13 -4.67,150.86 -7.52,149.27 -9.01,146.36 -9.13,142.14"/>
    </edge>
    <edge id=":n1_0_4" function="internal">
        <lane id=":n1_0_4_0" index="0" speed="13.89" length="9.06" shape="-5.95,142.50 -5.88,145.06 -4.98,146.82 -3.25,147.78 -0.70,147.94"/>
    </edge>
    <edge id=":n1_0_5" function="internal">
        <lane id=":n1_0_5_0" index="0" speed="13.89" length="14.80" shape="-5.95,142.50 -6.27,146.21 -6.37,149.89 -6.23,153.57 -5.84,157.26"/>
    </edge>
    <edge id=":n1_1_0" function="internal">
        <lane id=":n1_1_0_0" index="0" speed="13.89" length="9.32" shape="134.65,148.59 134.14,146.01 132.99,144.21 131.18,143.19 128.71,142.94"/>
    </edge>
    <edge id=":n1_1_1" function="internal">
        <lane id=":n1_1_1_0" index="0" speed="13.89" length="14.75" shape="134.65,148.59 134.29,133.84"/>
    </edge>
    <edge id=":n1_1_2" function="internal">
        <lane id=":n1_1_2_0" index="0" speed="13.89" length="4.43" shape="134.65,148.59 134.99,144.55 135.17,144.22"/>
    </edge>
    <edge id=":n1_1_12" function="internal">
        <lane id=":n1_1_12_0" index="0" speed="13.89" length="10.16" shape="135.17,144.22 136.56,141.72 139.36,140.09 143.39,139.68"/>
    </edge>
    <edge id=":n1_1_3" function="internal">
        <lane id=":n1_1_3_0" index="0" speed="13.89" length="9.04" shape="143.26,142.88 140.76,143.13 139.03,144.14 138.05,145.89 137.84,148.40"/>
    </edge>
    <edge id=":n1_1_4" function="internal">
        <lane id=":n1_1_4_0" index="0" speed="13.89" length="14.56" shape="143.26,142.88 139.59,142.76 135.99,142.74 132.39,142.79 128.71,142.94"/>
    </edge>
    <edge id=":n1_1_5" function="internal">
        <lane id=":n1_1_5_0" index="0" speed="13.89" length="4.15" shape="143.26,142.88 139.30,142.17 139.20,142.11"/>
    </edge>
    <edge id=":n1_1_13" function="internal">
        <lane id=":n1_1_13_0" index="0" speed="13.89" length="10.29" shape="139.20,142.11 136.48,140.43 134.81,137.65 134.29,133.84"/>
    </edge>
    <edge id=":n1_1_6" function="internal">
        <lane id=":n1_1_6_0" index="0" speed="13.89" length="9.38" shape="137.49,133.88 137.83,136.32 138.93,138.11 140.78,139.22 143.39,139.68"/>
    </edge>
    <edge id=":n1_1_7" function="internal">
        <lane id=":n1_1_7_0" index="0" speed="13.89" length="14.52" shape="137.49,133.88 137.84,148.40"/>
    </edge>
    <edge id=":n1_1_8" function="internal">
        <lane id=":n1_1_8_0" index="0" speed="13.89" length="3.84" shape="137.49,133.88 136.90,137.67"/>
    </edge>
    <edge id=":n1_1_14" function="internal">
        <lane id=":n1_1_14_0" index="0" speed="13.89" length="10.35" shape="136.90,137.67 135.24,140.45 132.51,142.21 128.71,142.94"/>
    </edge>
    <edge id=":n1_1_9" function="internal">
        <lane id=":n1_1_9_0" index="0" speed="13.89" length="9.27" shape="128.55,139.75 131.03,139.27 132.82,138.12 133.91,136.31 134.29,133.84"/>
    </edge>
    <edge id=":n1_1_10" function="internal">
        <lane id=":n1_1_10_0" index="0" speed="13.89" length="14.85" shape="128.55,139.75 132.27,139.60 135.97,139.54 139.67,139.57 143.39,139.68"/>
    </edge>
    <edge id=":n1_1_11" function="internal">
        <lane id=":n1_1_11_0" index="0" speed="13.89" length="4.10" shape="128.55,139.75 132.41,140.12 132.61,140.22"/>
    </edge>
    <edge id=":n1_1_15" function="internal">
        <lane id=":n1_1_15_0" index="0" speed="13.89" length="10.35" shape="132.61,140.22 135.25,141.68 137.06,144.44 137.84,148.40"/>
    </edge>
    <edge id=":n1_2_0" function="internal">
        <lane id=":n1_2_0_0" index="0" speed="13.89" length="10.20" shape="300.15,159.08 299.62,156.26 298.40,154.20 296.50,152.90 293.92,152.36"/>
    </edge>
    <edge id=":n1_2_1" function="internal">
        <lane id=":n1_2_1_0" index="0" speed="13.89" length="15.19" shape="300.15,159.08 299.87,143.76"/>
        <lane id=":n1_2_1_1" index="1" speed="13.89" length="15.19" shape="303.35,158.89 303.07,143.84"/>
    </edge>
    <edge id=":n1_2_3" function="internal">
        <lane id=":n1_2_3_0" index="0" speed="13.89" length="4.03" shape="303.35,158.89 303.87,154.89"/>
    </edge>
    <edge id=":n1_2_14" function="internal">
        <lane id=":n1_2_14_0" index="0" speed="13.89" length="13.05" shape="303.87,154.89 305.99,152.00 309.70,150.22 315.01,149.54"/>
    </edge>
    <edge id=":n1_2_4" function="internal">
        <lane id=":n1_2_4_0" index="0" speed="13.89" length="9.05" shape="315.07,152.74 312.61,153.14 310.90,154.24 309.94,156.03 309.73,158.51"/>
    </edge>
    <edge id=":n1_2_5" function="internal">
        <lane id=":n1_2_5_0" index="0" speed="13.89" length="21.16" shape="315.07,152.74 293.92,152.36"/>
    </edge>
    <edge id=":n1_2_6" function="internal">
        <lane id=":n1_2_6_0" index="0" speed="13.89" length="6.09" shape="315.07,152.74 309.74,152.27 309.06,151.98"/>
    </edge>
    <edge id=":n1_2_15" function="internal">
        <lane id=":n1_2_15_0" index="0" speed="13.89" length="11.00" shape="309.06,151.98 305.97,150.64 303.74,147.82 303.07,143.84"/>
    </edge>
    <edge id=":n1_2_7" function="internal">
        <lane id=":n1_2_7_0" index="0" speed="13.89" length="9.04" shape="309.47,143.98 309.77,146.46 310.79,148.21 312.54,149.23 315.01,149.54"/>
    </edge>
    <edge id=":n1_2_8" function="internal">
        <lane id=":n1_2_8_0" index="0" speed="13.89" length="14.66" shape="309.47,143.98 309.73,158.51"/>
        <lane id=":n1_2_8_1" index="1" speed="13.89" length="14.66" shape="306.27,143.91 306.54,158.70"/>
    </edge>
    <edge id=":n1_2_10" function="internal">
        <lane id=":n1_2_10_0" index="0" speed="13.89" length="3.16" shape="306.27,143.91 305.61,147.00"/>
    </edge>
    <edge id=":n1_2_16" function="internal">
        <lane id=":n1_2_16_0" index="0" speed="13.89" length="13.93" shape="305.61,147.00 305.42,147.86 303.08,150.59 299.24,152.09 293.92,152.36"/>
    </edge>
    <edge id=":n1_2_11" function="internal">
        <lane id=":n1_2_11_0" index="0" speed="13.89" length="9.09" shape="294.10,149.17 296.58,148.95 298.36,147.97 299.46,146.24 299.87,143.76"/>
    </edge>
    <edge id=":n1_2_12" function="internal">
        <lane id=":n1_2_12_0" index="0" speed="13.89" length="20.92" shape="294.10,149.17 315.01,149.54"/>
    </edge>
    <edge id=":n1_2_13" function="internal">
        <lane id=":n1_2_13_0" index="0" speed="13.89" length="5.00" shape="294.10,149.17 299.03,149.96"/>
    </edge>
    <edge id=":n1_2_17" function="internal">
        <lane id=":n1_2_17_0" index="0" speed="13.89" length="12.37" shape="299.03,149.96 299.34,150.01 303.17,151.88 305.56,154.78 306.54,158.70"/>
    </edge>
    <edge id=":n1_3_0" function="internal">
        <lane id=":n1_3_0_0" index="0" speed="13.89" length="10.91" shape="450.06,153.11 447.03,153.90 444.83,155.32 443.46,157.35 442.93,160.00"/>
    </edge>
    <edge id=":n1_3_1" function="internal">
        <lane id=":n1_3_1_0" index="0" speed="13.89" length="15.80" shape="450.06,153.11 446.22,153.58 442.21,153.92 438.19,154.12 434.32,154.15"/>
    </edge>
    <edge id=":n1_3_2" function="internal">
        <lane id=":n1_3_2_0" index="0" speed="13.89" length="4.58" shape="450.06,153.11 445.63,153.10 445.50,153.03"/>
    </edge>
    <edge id=":n1_3_12" function="internal">
        <lane id=":n1_3_12_0" index="0" speed="13.89" length="10.87" shape="445.50,153.03 442.69,151.61 441.25,148.65 441.31,144.22"/>
    </edge>
    <edge id=":n1_3_3" function="internal">
        <lane id=":n1_3_3_0" index="0" speed="13.89" length="9.09" shape="444.47,144.71 444.44,147.32 445.28,149.06 447.01,149.94 449.62,149.94"/>
    </edge>
    <edge id=":n1_3_4" function="internal">
        <lane id=":n1_3_4_0" index="0" speed="13.89" length="15.37" shape="444.47,144.71 443.93,148.48 443.48,152.34 443.14,156.20 442.93,160.00"/>
    </edge>
    <edge id=":n1_3_5" function="internal">
        <lane id=":n1_3_5_0" index="0" speed="13.89" length="4.47" shape="444.47,144.71 443.28,148.90 443.21,149.00"/>
    </edge>
    <edge id=":n1_3_13" function="internal">
        <lane id=":n1_3_13_0" index="0" speed="13.89" length="10.89" shape="443.21,149.00 441.19,151.87 438.20,153.62 434.32,154.15"/>
    </edge>
    <edge id=":n1_3_6" function="internal">
        <lane id=":n1_3_6_0" index="0" speed="13.89" length="10.70" shape="434.37,150.95 437.01,150.57 439.04,149.32 440.48,147.20 441.31,144.22"/>
    </edge>
    <edge id=":n1_3_7" function="internal">
        <lane id=":n1_3_7_0" index="0" speed="13.89" length="15.29" shape="434.37,150.95 438.17,150.93 442.01,150.74 445.85,150.40 449.62,149.94"/>
    </edge>
    <edge id=":n1_3_8" function="internal">
        <lane id=":n1_3_8_0" index="0" speed="13.89" length="3.92" shape="434.37,150.95 438.25,151.58"/>
    </edge>
    <edge id=":n1_3_14" function="internal">
        <lane id=":n1_3_14_0" index="0" speed="13.89" length="10.35" shape="438.25,151.58 440.96,153.29 442.52,156.10 442.93,160.00"/>
    </edge>
    <edge id=":n1_3_9" function="internal">
        <lane id=":n1_3_9_0" index="0" speed="13.89" length="9.03" shape="439.73,159.88 439.47,157.41 438.49,155.63 436.77,154.55 434.32,154.15"/>
    </edge>
    <edge id=":n1_3_10" function="internal">
        <lane id=":n1_3_10_0" index="0" speed="13.89" length="15.75" shape="439.73,159.88 439.95,156.02 440.30,152.03 440.77,148.05 441.31,144.22"/>
    </edge>
    <edge id=":n1_3_11" function="internal">
        <lane id=":n1_3_11_0" index="0" speed="13.89" length="4.16" shape="439.73,159.88 440.47,156.03 440.61,155.83"/>
    </edge>
    <edge id=":n1_3_15" function="internal">
        <lane id=":n1_3_15_0" index="0" speed="13.89" length="11.26" shape="440.61,155.83 442.37,153.10 445.42,151.06 449.62,149.94"/>
    </edge>
    <edge id=":n1_4_0" function="internal">
        <lane id=":n1_4_0_0" index="0" speed="13.89" length="9.04" shape="607.81,142.79 607.41,140.30 606.30,138.63 604.49,137.78 601.97,137.74"/>
    </edge>
    <edge id=":n1_4_1" function="internal">
        <lane id=":n1_4_1_0" index="0" speed="13.89" length="14.57" shape="607.81,142.79 607.71,139.11 607.52,135.51 607.23,131.92 606.85,128.26"/>
    </edge>
    <edge id=":n1_4_2" function="internal">
        <lane id=":n1_4_2_0" index="0" speed="13.89" length="14.89" shape="610.02,127.88 610.41,131.59 610.71,135.29 610.90,139.00 611.01,142.73"/>
    </edge>
    <edge id=":n1_4_3" function="internal">
        <lane id=":n1_4_3_0" index="0" speed="13.89" length="4.10" shape="610.02,127.88 609.91,131.76 609.81,131.96"/>
    </edge>
    <edge id=":n1_4_6" function="internal">
        <lane id=":n1_4_6_0" index="0" speed="13.89" length="10.38" shape="609.81,131.96 608.53,134.69 605.88,136.69 601.97,137.74"/>
    </edge>
    <edge id=":n1_4_4" function="internal">
        <lane id=":n1_4_4_0" index="0" speed="13.89" length="9.36" shape="601.57,134.56 604.12,133.88 605.86,132.61 606.76,130.73 606.85,128.26"/>
    </edge>
    <edge id=":n1_4_5" function="internal">
        <lane id=":n1_4_5_0" index="0" speed="13.89" length="14.63" shape="601.57,134.56 605.64,134.63 608.57,136.01 610.36,138.71 611.01,142.73"/>
    </edge>
    <edge id=":n2_0_0" function="internal">
        <lane id=":n2_0_0_0" index="0" speed="13.89" length="20.42" shape="7.84,316.08 6.43,295.70"/>
    </edge>
    <edge id=":n2_0_1" function="internal">
        <lane id=":n2_0_1_0" index="0" speed="13.89" length="16.91" shape="7.84,316.08 8.25,310.96 9.79,307.14 12.45,304.61 16.24,303.38"/>
    </edge>
    <edge id=":n2_0_2" function="internal">
        <lane id=":n2_0_2_0" index="0" speed="13.89" length="9.70" shape="17.08,309.73 14.39,310.43 12.48,311.71 11.36,313.56 11.04,315.99"/>
    </edge>
    <edge id=":n2_0_3" function="internal">
        <lane id=":n2_0_3_0" index="0" speed="13.89" length="16.98" shape="16.66,306.56 12.68,306.32 9.65,304.44 7.57,300.90 6.43,295.70"/>
    </edge>
    <edge id=":n2_0_4" function="internal">
        <lane id=":n2_0_4_0" index="0" speed="13.89" length="9.03" shape="9.61,295.35 10.23,297.76 11.47,299.37 13.33,300.19 15.82,300.21"/>
    </edge>
    <edge id=":n2_0_5" function="internal">
        <lane id=":n2_0_5_0" index="0" speed="13.89" length="20.69" shape="9.61,295.35 11.04,315.99"/>
    </edge>
    <edge id=":n2_1_0" function="internal">
        <lane id=":n2_1_0_0" index="0" speed="13.89" length="9.04" shape="143.63,300.50 143.27,298.00 142.18,296.32 140.38,295.45 137.86,295.40"/>
    </edge>
    <edge id=":n2_1_1" function="internal">
        <lane id=":n2_1_1_0" index="0" speed="13.89" length="20.98" shape="143.63,300.50 143.54,295.81 143.31,290.01 143.00,284.21 142.65,279.54"/>
    </edge>
    <edge id=":n2_1_2" function="internal">
        <lane id=":n2_1_2_0" index="0" speed="13.89" length="5.47" shape="143.63,300.50 144.17,295.06"/>
    </edge>
    <edge id=":n2_1_14" function="internal">
        <lane id=":n2_1_14_0" index="0" speed="13.89" length="11.74" shape="144.17,295.06 145.80,291.16 148.54,288.82 152.37,288.02"/>
    </edge>
    <edge id=":n2_1_3" function="internal">
        <lane id=":n2_1_3_0" index="0" speed="13.89" length="9.39" shape="152.41,294.42 149.97,294.81 148.22,295.95 147.18,297.85 146.83,300.49"/>
    </edge>
    <edge id=":n2_1_4" function="internal">
        <lane id=":n2_1_4_0" index="0" speed="13.89" length="14.79" shape="152.41,294.42 148.08,294.46 145.12,294.59 142.16,294.88 137.86,295.40"/>
        <lane id=":n2_1_4_1" index="1" speed="13.89" length="14.79" shape="152.39,291.22 147.95,291.26 144.91,291.39 141.88,291.69 137.47,292.22"/>
    </edge>
    <edge id=":n2_1_6" function="internal">
        <lane id=":n2_1_6_0" index="0" speed="13.89" length="3.71" shape="152.39,291.22 148.74,290.54"/>
    </edge>
    <edge id=":n2_1_15" function="internal">
        <lane id=":n2_1_15_0" index="0" speed="13.89" length="13.21" shape="148.74,290.54 148.54,290.51 145.64,288.32 143.67,284.67 142.65,279.54"/>
    </edge>
    <edge id=":n2_1_7" function="internal">
        <lane id=":n2_1_7_0" index="0" speed="13.89" length="9.59" shape="145.84,279.24 146.44,281.70 147.73,283.44 149.70,284.48 152.35,284.82"/>
    </edge>
    <edge id=":n2_1_8" function="internal">
        <lane id=":n2_1_8_0" index="0" speed="13.89" length="21.27" shape="145.84,279.24 146.19,283.96 146.51,289.86 146.74,295.76 146.83,300.49"/>
    </edge>
    <edge id=":n2_1_9" function="internal">
        <lane id=":n2_1_9_0" index="0" speed="13.89" length="5.66" shape="145.84,279.24 145.73,284.49 145.59,284.88"/>
    </edge>
    <edge id=":n2_1_16" function="internal">
        <lane id=":n2_1_16_0" index="0" speed="13.89" length="11.78" shape="145.59,284.88 144.30,288.40 141.55,290.98 137.47,292.22"/>
    </edge>
    <edge id=":n2_1_10" function="internal">
        <lane id=":n2_1_10_0" index="0" speed="13.89" length="9.84" shape="136.69,285.87 139.49,285.18 141.42,283.89 142.48,282.01 142.65,279.54"/>
    </edge>
    <edge id=":n2_1_11" function="internal">
        <lane id=":n2_1_11_0" index="0" speed="13.89" length="15.53" shape="136.69,285.87 141.32,285.31 144.50,285.00 147.69,284.87 152.35,284.82"/>
        <lane id=":n2_1_11_1" index="1" speed="13.89" length="15.53" shape="137.08,289.05 141.60,288.50 144.70,288.20 147.82,288.07 152.37,288.02"/>
    </edge>
    <edge id=":n2_1_13" function="internal">
        <lane id=":n2_1_13_0" index="0" speed="13.89" length="3.92" shape="137.08,289.05 140.99,289.29"/>
    </edge>
    <edge id=":n2_1_17" function="internal">
        <lane id=":n2_1_17_0" index="0" speed="13.89" length="13.63" shape="140.99,289.29 141.34,289.31 144.38,291.31 146.21,295.04 146.83,300.49"/>
    </edge>
    <edge id=":n2_2_0" function="internal">
        <lane id=":n2_2_0_0" index="0" speed="13.89" length="10.62" shape="324.14,299.47 321.47,300.00 319.47,301.33 318.15,303.45 317.51,306.38"/>
    </edge>
    <edge id=":n2_2_1" function="internal">
        <lane id=":n2_2_1_0" index="0" speed="13.89" length="21.37" shape="324.14,299.47 302.68,299.71"/>
        <lane id=":n2_2_1_1" index="1" speed="13.89" length="21.37" shape="324.01,296.28 302.73,296.51"/>
    </edge>
    <edge id=":n2_2_3" function="internal">
        <lane id=":n2_2_3_0" index="0" speed="13.89" length="5.24" shape="324.01,296.28 318.80,295.71"/>
    </edge>
    <edge id=":n2_2_16" function="internal">
        <lane id=":n2_2_16_0" index="0" speed="13.89" length="14.51" shape="318.80,295.71 314.96,293.52 312.49,289.70 311.39,284.27"/>
    </edge>
    <edge id=":n2_2_4" function="internal">
        <lane id=":n2_2_4_0" index="0" speed="13.89" length="9.63" shape="317.77,283.84 318.30,286.57 319.48,288.49 321.29,289.59 323.75,289.88"/>
    </edge>
    <edge id=":n2_2_5" function="internal">
        <lane id=":n2_2_5_0" index="0" speed="13.89" length="22.33" shape="317.77,283.84 318.14,290.17 318.23,295.12 318.03,300.06 317.51,306.38"/>
        <lane id=":n2_2_5_1" index="1" speed="13.89" length="22.33" shape="314.58,284.05 314.95,290.31 315.04,295.08 314.84,299.85 314.33,306.09"/>
    </edge>
    <edge id=":n2_2_7" function="internal">
        <lane id=":n2_2_7_0" index="0" speed="13.89" length="5.22" shape="314.58,284.05 314.18,289.26"/>
    </edge>
    <edge id=":n2_2_17" function="internal">
        <lane id=":n2_2_17_0" index="0" speed="13.89" length="14.78" shape="314.18,289.26 314.16,289.59 312.04,293.51 308.23,295.82 302.73,296.51"/>
    </edge>
    <edge id=":n2_2_8" function="internal">
        <lane id=":n2_2_8_0" index="0" speed="13.89" length="9.04" shape="302.84,290.11 305.33,289.80 307.05,288.76 308.00,286.98 308.19,284.48"/>
    </edge>
    <edge id=":n2_2_9" function="internal">
        <lane id=":n2_2_9_0" index="0" speed="13.89" length="21.00" shape="302.84,290.11 323.75,289.88"/>
        <lane id=":n2_2_9_1" index="1" speed="13.89" length="21.00" shape="302.79,293.31 323.88,293.08"/>
    </edge>
    <edge id=":n2_2_11" function="internal">
        <lane id=":n2_2_11_0" index="0" speed="13.89" length="4.20" shape="302.79,293.31 306.93,293.98"/>
    </edge>
    <edge id=":n2_2_18" function="internal">
        <lane id=":n2_2_18_0" index="0" speed="13.89" length="15.78" shape="306.93,293.98 308.26,294.19 312.01,296.62 314.03,300.58 314.33,306.09"/>
    </edge>
    <edge id=":n2_2_12" function="internal">
        <lane id=":n2_2_12_0" index="0" speed="13.89" length="9.10" shape="307.95,305.51 307.82,303.01 306.89,301.21 305.18,300.11 302.68,299.71"/>
    </edge>
    <edge id=":n2_2_13" function="internal">
        <lane id=":n2_2_13_0" index="0" speed="13.89" length="21.32" shape="307.95,305.51 308.47,299.43 308.66,295.00 308.57,290.58 308.19,284.48"/>
        <lane id=":n2_2_13_1" index="1" speed="13.89" length="21.32" shape="311.14,305.80 311.65,299.64 311.85,295.04 311.76,290.44 311.39,284.27"/>
    </edge>
    <edge id=":n2_2_15" function="internal">
        <lane id=":n2_2_15_0" index="0" speed="13.89" length="5.11" shape="311.14,305.80 312.26,300.82"/>
    </edge>
    <edge id=":n2_2_19" function="internal">
        <lane id=":n2_2_19_0" index="0" speed="13.89" length="14.88" shape="312.26,300.82 312.35,300.42 314.88,296.50 318.72,294.05 323.88,293.08"/>
    </edge>
    <edge id=":n2_3_0" function="internal">
        <lane id=":n2_3_0_0" index="0" speed="13.89" length="9.56" shape="437.24,299.10 436.63,296.41 435.40,294.57 433.54,293.59 431.05,293.47"/>
    </edge>
    <edge id=":n2_3_1" function="internal">
        <lane id=":n2_3_1_0" index="0" speed="13.89" length="21.51" shape="437.24,299.10 436.91,294.35 436.65,288.36 436.51,282.37 436.55,277.61"/>
    </edge>
    <edge id=":n2_3_2" function="internal">
        <lane id=":n2_3_2_0" index="0" speed="13.89" length="6.02" shape="437.24,299.10 437.34,293.49 437.49,293.12"/>
    </edge>
    <edge id=":n2_3_14" function="internal">
        <lane id=":n2_3_14_0" index="0" speed="13.89" length="11.92" shape="437.49,293.12 438.89,289.61 441.89,287.46 446.33,287.05"/>
    </edge>
    <edge id=":n2_3_3" function="internal">
        <lane id=":n2_3_3_0" index="0" speed="13.89" length="9.06" shape="445.76,293.42 443.22,293.56 441.48,294.51 440.55,296.25 440.43,298.80"/>
    </edge>
    <edge id=":n2_3_4" function="internal">
        <lane id=":n2_3_4_0" index="0" speed="13.89" length="15.07" shape="445.76,293.42 441.40,293.05 438.40,292.90 435.41,293.03 431.05,293.47"/>
        <lane id=":n2_3_4_1" index="1" speed="13.89" length="15.07" shape="446.05,290.24 441.50,289.84 438.37,289.69 435.24,289.83 430.70,290.29"/>
    </edge>
    <edge id=":n2_3_6" function="internal">
        <lane id=":n2_3_6_0" index="0" speed="13.89" length="4.26" shape="446.05,290.24 441.92,289.17"/>
    </edge>
    <edge id=":n2_3_15" function="internal">
        <lane id=":n2_3_15_0" index="0" speed="13.89" length="13.52" shape="441.92,289.17 441.73,289.12 438.71,286.64 436.98,282.80 436.55,277.61"/>
    </edge>
    <edge id=":n2_3_7" function="internal">
        <lane id=":n2_3_7_0" index="0" speed="13.89" length="10.34" shape="439.75,277.72 440.10,280.17 441.36,282.01 443.53,283.24 446.61,283.86"/>
    </edge>
    <edge id=":n2_3_8" function="internal">
        <lane id=":n2_3_8_0" index="0" speed="13.89" length="21.10" shape="439.75,277.72 439.71,282.42 439.84,288.27 440.09,294.11 440.43,298.80"/>
    </edge>
    <edge id=":n2_3_9" function="internal">
        <lane id=":n2_3_9_0" index="0" speed="13.89" length="5.19" shape="439.75,277.72 439.03,282.86"/>
    </edge>
    <edge id=":n2_3_16" function="internal">
        <lane id=":n2_3_16_0" index="0" speed="13.89" length="11.88" shape="439.03,282.86 437.28,286.67 434.50,289.15 430.70,290.29"/>
    </edge>
    <edge id=":n2_3_10" function="internal">
        <lane id=":n2_3_10_0" index="0" speed="13.89" length="10.07" shape="430.00,283.93 432.79,283.27 434.81,282.00 436.06,280.11 436.55,277.61"/>
    </edge>
    <edge id=":n2_3_11" function="internal">
        <lane id=":n2_3_11_0" index="0" speed="13.89" length="16.34" shape="430.00,283.93 434.92,283.43 438.30,283.28 441.69,283.44 446.61,283.86"/>
        <lane id=":n2_3_11_1" index="1" speed="13.89" length="16.34" shape="430.35,287.11 435.08,286.63 438.33,286.49 441.59,286.64 446.33,287.05"/>
    </edge>
    <edge id=":n2_3_13" function="internal">
        <lane id=":n2_3_13_0" index="0" speed="13.89" length="3.74" shape="430.35,287.11 434.08,287.45"/>
    </edge>
    <edge id=":n2_3_17" function="internal">
        <lane id=":n2_3_17_0" index="0" speed="13.89" length="13.75" shape="434.08,287.45 434.31,287.47 437.30,289.54 439.34,293.32 440.43,298.80"/>
    </edge>
    <edge id=":n2_4_0" function="internal">
        <lane id=":n2_4_0_0" index="0" speed="13.89" length="10.53" shape="609.30,313.16 608.74,310.76 607.33,308.95 605.07,307.71 601.95,307.05"/>
    </edge>
    <edge id=":n2_4_1" function="internal">
        <lane id=":n2_4_1_0" index="0" speed="13.89" length="20.87" shape="609.30,313.16 608.64,292.30"/>
    </edge>
    <edge id=":n2_4_2" function="internal">
        <lane id=":n2_4_2_0" index="0" speed="13.89" length="20.77" shape="611.84,292.24 612.50,313.00"/>
    </edge>
    <edge id=":n2_4_3" function="internal">
        <lane id=":n2_4_3_0" index="0" speed="13.89" length="17.56" shape="611.84,292.24 611.32,297.71 609.56,301.47 606.55,303.52 602.29,303.86"/>
    </edge>
    <edge id=":n2_4_4" function="internal">
        <lane id=":n2_4_4_0" index="0" speed="13.89" length="9.05" shape="602.96,297.50 605.48,297.40 607.27,296.50 608.32,294.80 608.64,292.30"/>
    </edge>
    <edge id=":n2_4_5" function="internal">
        <lane id=":n2_4_5_0" index="0" speed="13.89" length="17.43" shape="602.62,300.68 606.74,301.82 609.76,304.25 611.68,307.98 612.50,313.00"/>
    </edge>
    <edge id=":n3_0_0" function="internal">
        <lane id=":n3_0_0_0" index="0" speed="13.89" length="9.03" shape="16.27,458.62 13.81,458.91 11.99,459.90 10.83,461.58 10.31,463.96"/>
    </edge>
    <edge id=":n3_0_1" function="internal">
        <lane id=":n3_0_1_0" index="0" speed="13.89" length="14.04" shape="16.27,458.62 12.48,458.01 9.78,456.33 8.16,453.60 7.63,449.79"/>
    </edge>
    <edge id=":n3_0_2" function="internal">
        <lane id=":n3_0_2_0" index="0" speed="13.89" length="8.93" shape="10.83,449.80 11.17,452.22 12.20,453.96 13.92,455.03 16.33,455.42"/>
    </edge>
    <edge id=":n3_0_3" function="internal">
        <lane id=":n3_0_3_0" index="0" speed="13.89" length="14.17" shape="10.83,449.80 10.31,463.96"/>
    </edge>
    <edge id=":n3_0_4" function="internal">
        <lane id=":n3_0_4_0" index="0" speed="13.89" length="13.95" shape="7.11,463.73 7.63,449.79"/>
    </edge>
    <edge id=":n3_0_5" function="internal">
        <lane id=":n3_0_5_0" index="0" speed="13.89" length="3.78" shape="7.11,463.73 7.92,460.04"/>
    </edge>
    <edge id=":n3_0_6" function="internal">
        <lane id=":n3_0_6_0" index="0" speed="13.89" length="10.21" shape="7.92,460.04 9.72,457.42 12.53,455.88 16.33,455.42"/>
    </edge>
    <edge id=":n3_1_0" function="internal">
        <lane id=":n3_1_0_0" index="0" speed="13.89" length="10.40" shape="158.88,464.75 156.11,465.49 154.09,466.86 152.80,468.87 152.25,471.51"/>
    </edge>
    <edge id=":n3_1_1" function="internal">
        <lane id=":n3_1_1_0" index="0" speed="13.89" length="15.26" shape="158.88,464.75 155.11,465.17 151.28,465.43 147.44,465.53 143.65,465.44"/>
    </edge>
    <edge id=":n3_1_2" function="internal">
        <lane id=":n3_1_2_0" index="0" speed="13.89" length="4.38" shape="158.88,464.75 154.77,464.71 154.53,464.60"/>
    </edge>
    <edge id=":n3_1_12" function="internal">
        <lane id=":n3_1_12_0" index="0" speed="13.89" length="10.33" shape="154.53,464.60 151.83,463.34 150.06,460.62 149.45,456.55"/>
    </edge>
    <edge id=":n3_1_3" function="internal">
        <lane id=":n3_1_3_0" index="0" speed="13.89" length="9.05" shape="152.65,456.54 153.02,459.03 154.12,460.71 155.92,461.55 158.45,461.58"/>
    </edge>
    <edge id=":n3_1_4" function="internal">
        <lane id=":n3_1_4_0" index="0" speed="13.89" length="14.98" shape="152.65,456.54 152.25,471.51"/>
    </edge>
    <edge id=":n3_1_5" function="internal">
        <lane id=":n3_1_5_0" index="0" speed="13.89" length="4.50" shape="152.65,456.54 152.11,460.59 151.90,460.94"/>
    </edge>
    <edge id=":n3_1_13" function="internal">
        <lane id=":n3_1_13_0" index="0" speed="13.89" length="10.12" shape="151.90,460.94 150.43,463.43 147.61,465.04 143.65,465.44"/>
    </edge>
    <edge id=":n3_1_6" function="internal">
        <lane id=":n3_1_6_0" index="0" speed="13.89" length="9.26" shape="143.80,462.25 146.29,461.99 148.05,460.96 149.11,459.14 149.45,456.55"/>
    </edge>
    <edge id=":n3_1_7" function="internal">
        <lane id=":n3_1_7_0" index="0" speed="13.89" length="14.68" shape="143.80,462.25 147.50,462.33 151.14,462.25 154.77,462.00 158.45,461.58"/>
    </edge>
    <edge id=":n3_1_8" function="internal">
        <lane id=":n3_1_8_0" index="0" speed="13.89" length="3.97" shape="143.80,462.25 147.70,462.98"/>
    </edge>
    <edge id=":n3_1_14" function="internal">
        <lane id=":n3_1_14_0" index="0" speed="13.89" length="10.38" shape="147.70,462.98 150.41,464.77 151.92,467.62 152.25,471.51"/>
    </edge>
    <edge id=":n3_1_9" function="internal">
        <lane id=":n3_1_9_0" index="0" speed="13.89" length="9.14" shape="149.06,471.32 148.85,468.85 147.88,467.05 146.14,465.91 143.65,465.44"/>
    </edge>
    <edge id=":n3_1_10" function="internal">
        <lane id=":n3_1_10_0" index="0" speed="13.89" length="14.78" shape="149.06,471.32 149.45,456.55"/>
    </edge>
    <edge id=":n3_1_11" function="internal">
        <lane id=":n3_1_11_0" index="0" speed="13.89" length="3.89" shape="149.06,471.32 149.84,467.51"/>
    </edge>
    <edge id=":n3_1_15" function="internal">
        <lane id=":n3_1_15_0" index="0" speed="13.89" length="10.97" shape="149.84,467.51 151.66,464.62 154.53,462.64 158.45,461.58"/>
    </edge>
    <edge id=":n3_2_0" function="internal">
        <lane id=":n3_2_0_0" index="0" speed="13.89" length="9.49" shape="306.91,453.57 304.37,453.85 302.53,454.91 301.40,456.75 300.98,459.36"/>
    </edge>
    <edge id=":n3_2_1" function="internal">
        <lane id=":n3_2_1_0" index="0" speed="13.89" length="21.12" shape="306.91,453.57 302.21,453.47 296.35,453.47 290.50,453.56 285.80,453.72"/>
    </edge>
    <edge id=":n3_2_2" function="internal">
        <lane id=":n3_2_2_0" index="0" speed="13.89" length="5.39" shape="306.91,453.57 301.58,452.78"/>
    </edge>
    <edge id=":n3_2_14" function="internal">
        <lane id=":n3_2_14_0" index="0" speed="13.89" length="11.83" shape="301.58,452.78 297.91,450.89 295.90,447.90 295.56,443.81"/>
    </edge>
    <edge id=":n3_2_3" function="internal">
        <lane id=":n3_2_3_0" index="0" speed="13.89" length="9.04" shape="301.92,444.48 302.02,446.97 302.91,448.79 304.58,449.92 307.03,450.37"/>
    </edge>
    <edge id=":n3_2_4" function="internal">
        <lane id=":n3_2_4_0" index="0" speed="13.89" length="15.05" shape="301.92,444.48 300.98,459.36"/>
        <lane id=":n3_2_4_1" index="1" speed="13.89" length="15.05" shape="298.74,444.14 297.78,459.29"/>
    </edge>
    <edge id=":n3_2_6" function="internal">
        <lane id=":n3_2_6_0" index="0" speed="13.89" length="3.27" shape="298.74,444.14 297.82,447.28"/>
    </edge>
    <edge id=":n3_2_15" function="internal">
        <lane id=":n3_2_15_0" index="0" speed="13.89" length="14.44" shape="297.82,447.28 297.58,448.10 295.04,451.01 291.11,452.88 285.80,453.72"/>
    </edge>
    <edge id=":n3_2_7" function="internal">
        <lane id=":n3_2_7_0" index="0" speed="13.89" length="10.77" shape="285.63,450.52 288.32,449.96 290.34,448.60 291.69,446.44 292.37,443.48"/>
    </edge>
    <edge id=":n3_2_8" function="internal">
        <lane id=":n3_2_8_0" index="0" speed="13.89" length="21.41" shape="285.63,450.52 290.38,450.36 296.33,450.28 302.28,450.28 307.03,450.37"/>
    </edge>
    <edge id=":n3_2_9" function="internal">
        <lane id=":n3_2_9_0" index="0" speed="13.89" length="5.86" shape="285.63,450.52 291.03,450.83 291.45,451.00"/>
    </edge>
    <edge id=":n3_2_16" function="internal">
        <lane id=":n3_2_16_0" index="0" speed="13.89" length="11.43" shape="291.45,451.00 294.85,452.39 297.10,455.21 297.78,459.29"/>
    </edge>
    <edge id=":n3_2_10" function="internal">
        <lane id=":n3_2_10_0" index="0" speed="13.89" length="9.04" shape="291.38,459.14 291.08,456.66 290.05,454.92 288.29,453.94 285.80,453.72"/>
    </edge>
    <edge id=":n3_2_11" function="internal">
        <lane id=":n3_2_11_0" index="0" speed="13.89" length="15.56" shape="291.38,459.14 292.37,443.48"/>
        <lane id=":n3_2_11_1" index="1" speed="13.89" length="15.56" shape="294.58,459.22 295.56,443.81"/>
    </edge>
    <edge id=":n3_2_13" function="internal">
        <lane id=":n3_2_13_0" index="0" speed="13.89" length="4.14" shape="294.58,459.22 295.44,455.17"/>
    </edge>
    <edge id=":n3_2_17" function="internal">
        <lane id=":n3_2_17_0" index="0" speed="13.89" length="13.24" shape="295.44,455.17 297.80,452.35 301.67,450.75 307.03,450.37"/>
    </edge>
    <edge id=":n3_3_0" function="internal">
        <lane id=":n3_3_0_0" index="0" speed="13.89" length="9.95" shape="466.88,454.87 464.38,455.35 462.48,456.57 461.16,458.53 460.45,461.22"/>
    </edge>
    <edge id=":n3_3_1" function="internal">
        <lane id=":n3_3_1_0" index="0" speed="13.89" length="14.85" shape="466.88,454.87 452.03,454.83"/>
    </edge>
    <edge id=":n3_3_2" function="internal">
        <lane id=":n3_3_2_0" index="0" speed="13.89" length="4.23" shape="466.88,454.87 463.13,454.45 462.74,454.23"/>
    </edge>
    <edge id=":n3_3_12" function="internal">
        <lane id=":n3_3_12_0" index="0" speed="13.89" length="10.36" shape="462.74,454.23 460.29,452.84 458.35,450.03 457.32,446.03"/>
    </edge>
    <edge id=":n3_3_3" function="internal">
        <lane id=":n3_3_3_0" index="0" speed="13.89" length="9.73" shape="460.49,445.63 461.18,448.36 462.45,450.28 464.31,451.38 466.75,451.67"/>
    </edge>
    <edge id=":n3_3_4" function="internal">
        <lane id=":n3_3_4_0" index="0" speed="13.89" length="15.63" shape="460.49,445.63 460.85,449.46 460.96,453.43 460.83,457.39 460.45,461.22"/>
    </edge>
    <edge id=":n3_3_5" function="internal">
        <lane id=":n3_3_5_0" index="0" speed="13.89" length="4.52" shape="460.49,445.63 460.42,449.81 460.27,450.12"/>
    </edge>
    <edge id=":n3_3_13" function="internal">
        <lane id=":n3_3_13_0" index="0" speed="13.89" length="10.35" shape="460.27,450.12 458.98,452.73 456.19,454.41 452.03,454.83"/>
    </edge>
    <edge id=":n3_3_6" function="internal">
        <lane id=":n3_3_6_0" index="0" speed="13.89" length="9.05" shape="452.17,451.63 454.70,451.38 456.40,450.36 457.27,448.58 457.32,446.03"/>
    </edge>
    <edge id=":n3_3_7" function="internal">
        <lane id=":n3_3_7_0" index="0" speed="13.89" length="14.58" shape="452.17,451.63 466.75,451.67"/>
    </edge>
    <edge id=":n3_3_8" function="internal">
        <lane id=":n3_3_8_0" index="0" speed="13.89" length="3.98" shape="452.17,451.63 456.08,452.35"/>
    </edge>
    <edge id=":n3_3_14" function="internal">
        <lane id=":n3_3_14_0" index="0" speed="13.89" length="10.79" shape="456.08,452.35 456.26,452.38 459.01,454.23 460.40,457.18 460.45,461.22"/>
    </edge>
    <edge id=":n3_3_9" function="internal">
        <lane id=":n3_3_9_0" index="0" speed="13.89" length="9.26" shape="457.28,460.79 457.24,458.28 456.36,456.45 454.62,455.30 452.03,454.83"/>
    </edge>
    <edge id=":n3_3_10" function="internal">
        <lane id=":n3_3_10_0" index="0" speed="13.89" length="14.79" shape="457.28,460.79 457.66,457.09 457.79,453.41 457.67,449.74 457.32,446.03"/>
    </edge>
    <edge id=":n3_3_11" function="internal">
        <lane id=":n3_3_11_0" index="0" speed="13.89" length="4.00" shape="457.28,460.79 458.32,456.93"/>
    </edge>
    <edge id=":n3_3_15" function="internal">
        <lane id=":n3_3_15_0" index="0" speed="13.89" length="10.48" shape="458.32,456.93 460.25,454.12 463.06,452.37 466.75,451.67"/>
    </edge>
    <edge id=":n3_4_0" function="internal">
        <lane id=":n3_4_0_0" index="0" speed="13.89" length="14.40" shape="612.58,445.10 612.33,459.50"/>
    </edge>
    <edge id=":n3_4_1" function="internal">
        <lane id=":n3_4_1_0" index="0" speed="13.89" length="4.07" shape="612.58,445.10 611.95,448.97 611.87,449.10"/>
    </edge>
    <edge id=":n3_4_6" function="internal">
        <lane id=":n3_4_6_0" index="0" speed="13.89" length="10.17" shape="611.87,449.10 610.24,451.68 607.45,453.26 603.56,453.69"/>
    </edge>
    <edge id=":n3_4_2" function="internal">
        <lane id=":n3_4_2_0" index="0" speed="13.89" length="9.03" shape="603.66,450.49 606.12,450.22 607.90,449.22 608.98,447.50 609.38,445.05"/>
    </edge>
    <edge id=":n3_4_3" function="internal">
        <lane id=":n3_4_3_0" index="0" speed="13.89" length="14.21" shape="603.66,450.49 607.51,451.16 610.24,452.88 611.84,455.66 612.33,459.50"/>
    </edge>
    <edge id=":n3_4_4" function="internal">
        <lane id=":n3_4_4_0" index="0" speed="13.89" length="9.11" shape="609.13,459.45 608.82,456.99 607.78,455.22 606.03,454.12 603.56,453.69"/>
    </edge>
    <edge id=":n3_4_5" function="internal">
        <lane id=":n3_4_5_0" index="0" speed="13.89" length="14.40" shape="609.13,459.45 609.38,445.05"/>
    </edge>
    <edge id=":n4_0_0" function="internal">
        <lane id=":n4_0_0_0" index="0" speed="13.89" length="7.54" shape="9.19,588.03 7.16,587.70 5.70,586.81 4.81,585.34 4.49,583.31"/>
    </edge>
    <edge id=":n4_0_1" function="internal">
        <lane id=":n4_0_1_0" index="0" speed="13.89" length="2.51" shape="7.69,583.26 7.79,583.93 8.09,584.42 8.58,584.72 9.26,584.83"/>
    </edge>
    <edge id=":n4_1_0" function="internal">
        <lane id=":n4_1_0_0" index="0" speed="13.89" length="14.73" shape="149.39,595.14 134.66,594.93"/>
    </edge>
    <edge id=":n4_1_1" function="internal">
        <lane id=":n4_1_1_0" index="0" speed="13.89" length="4.40" shape="149.39,595.14 145.37,594.64 145.07,594.45"/>
    </edge>
    <edge id=":n4_1_6" function="internal">
        <lane id=":n4_1_6_0" index="0" speed="13.89" length="10.16" shape="145.07,594.45 142.61,592.96 141.09,590.10 140.82,586.06"/>
    </edge>
    <edge id=":n4_1_2" function="internal">
        <lane id=":n4_1_2_0" index="0" speed="13.89" length="9.04" shape="144.01,586.31 144.18,588.81 145.12,590.59 146.84,591.63 149.33,591.94"/>
    </edge>
    <edge id=":n4_1_3" function="internal">
        <lane id=":n4_1_3_0" index="0" speed="13.89" length="14.42" shape="144.01,586.31 143.16,590.24 141.32,592.99 138.49,594.55 134.66,594.93"/>
    </edge>
    <edge id=":n4_1_4" function="internal">
        <lane id=":n4_1_4_0" index="0" speed="13.89" length="9.36" shape="134.81,591.74 137.27,591.48 139.09,590.45 140.27,588.65 140.82,586.06"/>
    </edge>
    <edge id=":n4_1_5" function="internal">
        <lane id=":n4_1_5_0" index="0" speed="13.89" length="14.52" shape="134.81,591.74 149.33,591.94"/>
    </edge>
    <edge id=":n4_2_0" function="internal">
        <lane id=":n4_2_0_0" index="0" speed="13.89" length="20.81" shape="298.06,593.47 277.25,593.73"/>
    </edge>
    <edge id=":n4_2_1" function="internal">
        <lane id=":n4_2_1_0" index="0" speed="13.89" length="17.27" shape="298.06,593.47 292.68,592.94 288.93,591.22 286.79,588.31 286.28,584.21"/>
    </edge>
    <edge id=":n4_2_2" function="internal">
        <lane id=":n4_2_2_0" index="0" speed="13.89" length="9.04" shape="292.67,584.62 292.87,587.12 293.83,588.89 295.55,589.94 298.03,590.27"/>
    </edge>
    <edge id=":n4_2_3" function="internal">
        <lane id=":n4_2_3_0" index="0" speed="13.89" length="17.18" shape="289.47,584.42 288.49,588.43 286.13,591.32 282.38,593.08 277.25,593.73"/>
    </edge>
    <edge id=":n4_2_4" function="internal">
        <lane id=":n4_2_4_0" index="0" speed="13.89" length="9.84" shape="277.20,590.53 279.62,590.09 281.41,588.86 282.57,586.83 283.09,584.01"/>
    </edge>
    <edge id=":n4_2_5" function="internal">
        <lane id=":n4_2_5_0" index="0" speed="13.89" length="20.83" shape="277.20,590.53 298.03,590.27"/>
    </edge>
    <edge id=":n4_3_0" function="internal">
        <lane id=":n4_3_0_0" index="0" speed="13.89" length="14.60" shape="446.03,594.80 431.43,594.98"/>
    </edge>
    <edge id=":n4_3_1" function="internal">
        <lane id=":n4_3_1_0" index="0" speed="13.89" length="4.27" shape="446.03,594.80 441.79,594.27"/>
    </edge>
    <edge id=":n4_3_6" function="internal">
        <lane id=":n4_3_6_0" index="0" speed="13.89" length="10.81" shape="441.79,594.27 439.05,592.49 437.79,589.47 438.02,585.21"/>
    </edge>
    <edge id=":n4_3_2" function="internal">
        <lane id=":n4_3_2_0" index="0" speed="13.89" length="9.06" shape="441.16,585.84 441.02,588.40 441.78,590.21 443.43,591.28 445.97,591.60"/>
    </edge>
    <edge id=":n4_3_3" function="internal">
        <lane id=":n4_3_3_0" index="0" speed="13.89" length="14.62" shape="441.16,585.84 439.87,589.82 437.82,592.67 435.01,594.39 431.43,594.98"/>
    </edge>
    <edge id=":n4_3_4" function="internal">
        <lane id=":n4_3_4_0" index="0" speed="13.89" length="10.19" shape="431.41,591.78 433.81,591.35 435.72,590.12 437.12,588.07 438.02,585.21"/>
    </edge>
    <edge id=":n4_3_5" function="internal">
        <lane id=":n4_3_5_0" index="0" speed="13.89" length="14.56" shape="431.41,591.78 445.97,591.60"/>
    </edge>
    <edge id=":n4_4_0" function="internal">
        <lane id=":n4_4_0_0" index="0" speed="13.89" length="7.53" shape="605.90,592.99 605.46,594.99 604.48,596.40 602.97,597.21 600.93,597.42"/>
    </edge>
    <edge id=":n4_4_1" function="internal">
        <lane id=":n4_4_1_0" index="0" speed="13.89" length="2.51" shape="601.05,594.22 601.73,594.15 602.24,593.88 602.56,593.41 602.71,592.74"/>
    </edge>

    <edge id="n0_0to0_1" from="n0_0" to="n0_1" priority="-1" shape="4.18,-14.25 32.70,-13.90 66.57,-9.42 143.25,-8.30">
        <lane id="n0_0to0_1_0" index="0" speed="13.89" length="129.12" shape="7.16,-15.81 32.82,-15.50 66.69,-11.02 135.98,-10.01"/>
    </edge>
    <edge id="n0_0to1_0" from="n0_0" to="n1_0" priority="-1" shape="4.18,-14.25 2.98,-0.75 -0.70,29.66 -4.62,116.98 -8.44,150.16">
        <lane id="n0_0to1_0_0" index="0" speed="13.89" length="154.18" shape="5.51,-11.16 4.57,-0.58 0.90,29.79 -3.02,117.11 -5.95,142.50"/>
    </edge>
    <edge id="n0_1to0_0" from="n0_1" to="n0_0" priority="-1" shape="143.25,-8.30 66.57,-9.42 32.70,-13.90 4.18,-14.25">
        <lane id="n0_1to0_0_0" index="0" speed="13.89" length="129.11" shape="135.93,-6.81 66.45,-7.82 32.58,-12.30 7.12,-12.61"/>
    </edge>
    <edge id="n0_1to0_2" from="n0_1" to="n0_2" priority="-1" shape="143.25,-8.30 183.66,-6.10 259.04,-0.04 307.09,5.30">
        <lane id="n0_1to0_2_0" index="0" speed="13.89" length="147.34" shape="150.56,-9.50 183.77,-7.70 259.19,-1.63 297.37,2.61"/>
    </edge>
    <edge id="n0_1to1_1" from="n0_1" to="n1_1" priority="-1" shape="143.25,-8.30 142.38,11.19 140.98,59.15 136.44,91.44 135.80,140.97">
        <lane id="n0_1to1_1_0" index="0" speed="13.89" length="135.17" shape="144.52,-0.94 143.98,11.25 142.58,59.29 138.04,91.56 137.49,133.88"/>
    </edge>
    <edge id="n0_2to0_1" from="n0_2" to="n0_1" priority="-1" shape="307.09,5.30 259.04,-0.04 183.66,-6.10 143.25,-8.30">
        <lane id="n0_2to0_1_0" index="0" speed="13.89" length="147.16" shape="297.01,5.79 258.89,1.55 183.55,-4.50 150.38,-6.31"/>
    </edge>
    <edge id="n0_2to0_3" from="n0_2" to="n0_3" priority="-1" shape="307.09,5.30 366.26,-0.81 425.99,-7.68 461.77,-12.39">
        <lane id="n0_2to0_3_0" index="0" speed="13.89" length="137.59" shape="316.62,2.71 366.09,-2.40 425.79,-9.27 453.31,-12.89"/>
    </edge>
    <edge id="n0_2to1_2" from="n0_2" to="n1_2" priority="-1" shape="307.09,5.30 306.00,28.55 306.16,79.51 304.50,151.35">
        <lane id="n0_2to1_2_0" index="0" speed="13.89" length="131.99" shape="311.58,12.07 310.80,28.65 310.96,79.56 309.47,143.98"/>
        <lane id="n0_2to1_2_1" index="1" speed="13.89" length="131.99" shape="308.38,11.92 307.60,28.58 307.76,79.53 306.27,143.91"/>
    </edge>
    <edge id="n0_3to0_2" from="n0_3" to="n0_2" priority="-1" shape="461.77,-12.39 425.99,-7.68 366.26,-0.81 307.09,5.30">
        <lane id="n0_3to0_2_0" index="0" speed="13.89" length="137.68" shape="453.73,-9.72 426.19,-6.09 366.43,0.78 316.94,5.89"/>
    </edge>
    <edge id="n0_3to0_4" from="n0_3" to="n0_4" priority="-1" shape="461.77,-12.39 510.55,-14.23 523.44,-14.08 557.53,-14.76 597.66,-14.11">
        <lane id="n0_3to0_4_0" index="0" speed="13.89" length="126.38" shape="468.32,-14.24 510.53,-15.83 523.43,-15.68 557.53,-16.36 594.66,-15.76"/>
    </edge>
    <edge id="n0_3to1_3" from="n0_3" to="n1_3" priority="-1" shape="461.77,-12.39 458.84,5.26 458.47,22.55 448.98,85.41 447.24,116.60 441.61,152.68">
        <lane id="n0_3to1_3_0" index="0" speed="13.89" length="149.87" shape="461.99,-3.92 460.44,5.41 460.07,22.69 450.57,85.57 448.83,116.77 444.47,144.71"/>
    </edge>
    <edge id="n0_4to0_3" from="n0_4" to="n0_3" priority="-1" shape="597.66,-14.11 557.53,-14.76 523.44,-14.08 510.55,-14.23 461.77,-12.39">
        <lane id="n0_4to0_3_0" index="0" speed="13.89" length="126.21" shape="594.60,-12.56 557.53,-13.16 523.45,-12.48 510.57,-12.63 468.44,-11.04"/>
    </edge>
    <edge id="n0_4to1_4" from="n0_4" to="n1_4" priority="-1" shape="597.66,-14.11 599.96,45.82 605.03,62.07 604.64,96.07 609.28,135.19">
        <lane id="n0_4to1_4_0" index="0" speed="13.89" length="140.07" shape="599.38,-11.14 601.55,45.55 606.63,61.84 606.24,95.98 610.02,127.88"/>
    </edge>
    <edge id="n1_0to0_0" from="n1_0" to="n0_0" priority="-1" shape="-8.44,150.16 -4.62,116.98 -0.70,29.66 2.98,-0.75 4.18,-14.25">
        <lane id="n1_0to0_0_0" index="0" speed="13.89" length="154.10" shape="-9.13,142.14 -6.22,116.85 -2.30,29.53 1.39,-0.92 2.32,-11.44"/>
    </edge>
    <edge id="n1_0to1_1" from="n1_0" to="n1_1" priority="-1" shape="-8.44,150.16 45.21,145.89 114.10,142.11 135.80,140.97">
        <lane id="n1_0to1_1_0" index="0" speed="13.89" length="129.52" shape="-0.70,147.94 45.10,144.29 114.01,140.51 128.55,139.75"/>
    </edge>
    <edge id="n1_0to2_0" from="n1_0" to="n2_0" priority="-1" shape="-8.44,150.16 -2.47,193.21 -3.19,215.34 5.88,276.10 9.17,305.94">
        <lane id="n1_0to2_0_0" index="0" speed="13.89" length="139.24" shape="-5.84,157.26 -0.87,193.13 -1.59,215.25 7.47,275.89 9.61,295.35"/>
    </edge>
    <edge id="n1_1to0_1" from="n1_1" to="n0_1" priority="-1" shape="135.80,140.97 136.44,91.44 140.98,59.15 142.38,11.19 143.25,-8.30">
        <lane id="n1_1to0_1_0" index="0" speed="13.89" length="135.27" shape="134.29,133.84 134.84,91.32 139.38,59.01 140.78,11.13 141.33,-1.08"/>
    </edge>
    <edge id="n1_1to1_0" from="n1_1" to="n1_0" priority="-1" shape="135.80,140.97 114.10,142.11 45.21,145.89 -8.44,150.16">
        <lane id="n1_1to1_0_0" index="0" speed="13.89" length="129.43" shape="128.71,142.94 114.19,143.71 45.32,147.49 -0.45,151.13"/>
    </edge>
    <edge id="n1_1to1_2" from="n1_1" to="n1_2" priority="-1" shape="135.80,140.97 168.72,142.31 200.79,145.25 234.37,147.44 304.50,151.35">
        <lane id="n1_1to1_2_0" index="0" speed="13.89" length="151.02" shape="143.39,139.68 168.83,140.71 200.92,143.65 234.47,145.84 294.10,149.17"/>
    </edge>
    <edge id="n1_1to2_1" from="n1_1" to="n2_1" priority="-1" shape="135.80,140.97 138.92,193.94 137.60,208.61 145.21,289.66">
        <lane id="n1_1to2_1_0" index="0" speed="13.89" length="131.30" shape="137.84,148.40 140.52,193.96 139.21,208.61 145.84,279.24"/>
    </edge>
    <edge id="n1_2to0_2" from="n1_2" to="n0_2" priority="-1" shape="304.50,151.35 306.16,79.51 306.00,28.55 307.09,5.30">
        <lane id="n1_2to0_2_0" index="0" speed="13.89" length="132.14" shape="299.87,143.76 301.36,79.46 301.20,28.45 301.99,11.62"/>
        <lane id="n1_2to0_2_1" index="1" speed="13.89" length="132.14" shape="303.07,143.84 304.56,79.49 304.40,28.52 305.19,11.77"/>
    </edge>
    <edge id="n1_2to1_1" from="n1_2" to="n1_1" priority="-1" shape="304.50,151.35 234.37,147.44 200.79,145.25 168.72,142.31 135.80,140.97">
        <lane id="n1_2to1_1_0" index="0" speed="13.89" length="150.97" shape="293.92,152.36 234.27,149.04 200.66,146.85 168.61,143.91 143.26,142.88"/>
    </edge>
    <edge id="n1_2to1_3" from="n1_2" to="n1_3" priority="-1" shape="304.50,151.35 334.47,150.75 441.61,152.68">
        <lane id="n1_2to1_3_0" index="0" speed="13.89" length="119.38" shape="315.01,149.54 334.47,149.15 434.37,150.95"/>
    </edge>
    <edge id="n1_2to2_2" from="n1_2" to="n2_2" priority="-1" shape="304.50,151.35 308.05,211.01 313.72,295.10">
        <lane id="n1_2to2_2_0" index="0" speed="13.89" length="125.60" shape="309.73,158.51 312.84,210.71 317.77,283.84"/>
        <lane id="n1_2to2_2_1" index="1" speed="13.89" length="125.60" shape="306.54,158.70 309.65,210.91 314.58,284.05"/>
    </edge>
    <edge id="n1_3to0_3" from="n1_3" to="n0_3" priority="-1" shape="441.61,152.68 447.24,116.60 448.98,85.41 458.47,22.55 458.84,5.26 461.77,-12.39">
        <lane id="n1_3to0_3_0" index="0" speed="13.89" length="149.90" shape="441.31,144.22 445.65,116.43 447.39,85.25 456.87,22.41 457.24,5.11 458.83,-4.45"/>
    </edge>
    <edge id="n1_3to1_2" from="n1_3" to="n1_2" priority="-1" shape="441.61,152.68 334.47,150.75 304.50,151.35">
        <lane id="n1_3to1_2_0" index="0" speed="13.89" length="119.26" shape="434.32,154.15 334.47,152.35 315.07,152.74"/>
    </edge>
    <edge id="n1_3to1_4" from="n1_3" to="n1_4" priority="-1" shape="441.61,152.68 476.77,147.75 490.90,145.97 557.30,141.83 609.28,135.19">
        <lane id="n1_3to1_4_0" index="0" speed="13.89" length="152.81" shape="449.62,149.94 476.56,146.16 490.75,144.38 557.15,140.24 601.57,134.56"/>
    </edge>
    <edge id="n1_3to2_3" from="n1_3" to="n2_3" priority="-1" shape="441.61,152.68 440.75,174.97 439.48,240.71 437.78,287.90">
        <lane id="n1_3to2_3_0" index="0" speed="13.89" length="117.77" shape="442.93,160.00 442.35,175.02 441.08,240.75 439.75,277.72"/>
    </edge>
    <edge id="n1_4to0_4" from="n1_4" to="n0_4" priority="-1" shape="609.28,135.19 604.64,96.07 605.03,62.07 599.96,45.82 597.66,-14.11">
        <lane id="n1_4to0_4_0" index="0" speed="13.89" length="140.32" shape="606.85,128.26 603.04,96.16 603.43,62.30 598.37,46.09 596.18,-11.02"/>
    </edge>
    <edge id="n1_4to1_3" from="n1_4" to="n1_3" priority="-1" shape="609.28,135.19 557.30,141.83 490.90,145.97 476.77,147.75 441.61,152.68">
        <lane id="n1_4to1_3_0" index="0" speed="13.89" length="152.77" shape="601.97,137.74 557.45,143.42 491.05,147.56 476.98,149.34 450.06,153.11"/>
    </edge>
    <edge id="n1_4to2_4" from="n1_4" to="n2_4" priority="-1" shape="609.28,135.19 610.20,189.15 608.16,213.37 610.14,286.67 610.42,303.11">
        <lane id="n1_4to2_4_0" index="0" speed="13.89" length="149.63" shape="611.01,142.73 611.80,189.20 609.76,213.42 611.74,286.63 611.84,292.24"/>
    </edge>
    <edge id="n2_0to1_0" from="n2_0" to="n1_0" priority="-1" shape="9.17,305.94 5.88,276.10 -3.19,215.34 -2.47,193.21 -8.44,150.16">
        <lane id="n2_0to1_0_0" index="0" speed="13.89" length="139.15" shape="6.43,295.70 4.29,276.31 -4.79,215.43 -4.07,193.29 -9.01,157.70"/>
    </edge>
    <edge id="n2_0to2_1" from="n2_0" to="n2_1" priority="-1" shape="9.17,305.94 22.24,304.20 121.21,292.61 145.21,289.66">
        <lane id="n2_0to2_1_0" index="0" speed="13.89" length="121.70" shape="15.82,300.21 21.64,299.44 120.64,287.84 136.69,285.87"/>
        <lane id="n2_0to2_1_1" index="1" speed="13.89" length="121.70" shape="16.24,303.38 22.04,302.61 121.02,291.02 137.08,289.05"/>
    </edge>
    <edge id="n2_0to3_0" from="n2_0" to="n3_0" priority="-1" shape="9.17,305.94 10.53,356.32 9.53,375.04 9.31,423.16 9.21,456.89">
        <lane id="n2_0to3_0_0" index="0" speed="13.89" length="133.85" shape="11.04,315.99 12.13,356.34 11.13,375.09 10.91,423.17 10.83,449.80"/>
    </edge>
    <edge id="n2_1to1_1" from="n2_1" to="n1_1" priority="-1" shape="145.21,289.66 137.60,208.61 138.92,193.94 135.80,140.97">
        <lane id="n2_1to1_1_0" index="0" speed="13.89" length="131.41" shape="142.65,279.54 135.99,208.61 137.32,193.92 134.65,148.59"/>
    </edge>
    <edge id="n2_1to2_0" from="n2_1" to="n2_0" priority="-1" shape="145.21,289.66 121.21,292.61 22.24,304.20 9.17,305.94">
        <lane id="n2_1to2_0_0" index="0" speed="13.89" length="121.64" shape="137.86,295.40 121.78,297.38 22.84,308.96 17.08,309.73"/>
        <lane id="n2_1to2_0_1" index="1" speed="13.89" length="121.64" shape="137.47,292.22 121.40,294.20 22.44,305.79 16.66,306.56"/>
    </edge>
    <edge id="n2_1to2_2" from="n2_1" to="n2_2" priority="-1" shape="145.21,289.66 198.28,289.33 273.02,294.41 313.72,295.10">
        <lane id="n2_1to2_2_0" index="0" speed="13.89" length="150.63" shape="152.35,284.82 198.43,284.53 273.22,289.61 302.84,290.11"/>
        <lane id="n2_1to2_2_1" index="1" speed="13.89" length="150.63" shape="152.37,288.02 198.33,287.73 273.09,292.81 302.79,293.31"/>
    </edge>
    <edge id="n2_1to3_1" from="n2_1" to="n3_1" priority="-1" shape="145.21,289.66 145.33,348.14 150.94,434.39 151.09,464.19">
        <lane id="n2_1to3_1_0" index="0" speed="13.89" length="156.23" shape="146.83,300.49 146.93,348.09 152.54,434.33 152.65,456.54"/>
    </edge>
    <edge id="n2_2to1_2" from="n2_2" to="n1_2" priority="-1" shape="313.72,295.10 308.05,211.01 304.50,151.35">
        <lane id="n2_2to1_2_0" index="0" speed="13.89" length="125.65" shape="308.19,284.48 303.26,211.31 300.15,159.08"/>
        <lane id="n2_2to1_2_1" index="1" speed="13.89" length="125.65" shape="311.39,284.27 306.45,211.11 303.35,158.89"/>
    </edge>
    <edge id="n2_2to2_1" from="n2_2" to="n2_1" priority="-1" shape="313.72,295.10 273.02,294.41 198.28,289.33 145.21,289.66">
        <lane id="n2_2to2_1_0" index="0" speed="13.89" length="150.48" shape="302.68,299.71 272.82,299.21 198.13,294.13 152.41,294.42"/>
        <lane id="n2_2to2_1_1" index="1" speed="13.89" length="150.48" shape="302.73,296.51 272.95,296.01 198.23,290.93 152.39,291.22"/>
    </edge>
    <edge id="n2_2to2_3" from="n2_2" to="n2_3" priority="-1" shape="313.72,295.10 337.04,294.14 357.01,292.30 407.86,291.20 437.78,287.90">
        <lane id="n2_2to2_3_0" index="0" speed="13.89" length="106.61" shape="323.75,289.88 336.72,289.35 356.74,287.50 407.54,286.41 430.00,283.93"/>
        <lane id="n2_2to2_3_1" index="1" speed="13.89" length="106.61" shape="323.88,293.08 336.93,292.54 356.92,290.70 407.75,289.60 430.35,287.11"/>
    </edge>
    <edge id="n2_2to3_2" from="n2_2" to="n3_2" priority="-1" shape="313.72,295.10 312.11,312.77 300.75,409.29 296.36,451.56">
        <lane id="n2_2to3_2_0" index="0" speed="13.89" length="138.95" shape="317.51,306.38 316.88,313.27 305.52,409.82 301.92,444.48"/>
        <lane id="n2_2to3_2_1" index="1" speed="13.89" length="138.95" shape="314.33,306.09 313.70,312.94 302.34,409.47 298.74,444.14"/>
    </edge>
    <edge id="n2_3to1_3" from="n2_3" to="n1_3" priority="-1" shape="437.78,287.90 439.48,240.71 440.75,174.97 441.61,152.68">
        <lane id="n2_3to1_3_0" index="0" speed="13.89" length="117.78" shape="436.55,277.61 437.88,240.67 439.15,174.92 439.73,159.88"/>
    </edge>
    <edge id="n2_3to2_2" from="n2_3" to="n2_2" priority="-1" shape="437.78,287.90 407.86,291.20 357.01,292.30 337.04,294.14 313.72,295.10">
        <lane id="n2_3to2_2_0" index="0" speed="13.89" length="107.05" shape="431.05,293.47 408.18,295.99 357.28,297.10 337.36,298.93 324.14,299.47"/>
        <lane id="n2_3to2_2_1" index="1" speed="13.89" length="107.05" shape="430.70,290.29 407.97,292.80 357.10,293.90 337.15,295.74 324.01,296.28"/>
    </edge>
    <edge id="n2_3to2_4" from="n2_3" to="n2_4" priority="-1" shape="437.78,287.90 460.86,289.94 486.70,293.82 574.90,299.37 610.42,303.11">
        <lane id="n2_3to2_4_0" index="0" speed="13.89" length="157.00" shape="446.61,283.86 461.43,285.17 487.21,289.04 575.30,294.59 602.96,297.50"/>
        <lane id="n2_3to2_4_1" index="1" speed="13.89" length="157.00" shape="446.33,287.05 461.05,288.35 486.87,292.23 575.03,297.78 602.62,300.68"/>
    </edge>
    <edge id="n2_3to3_3" from="n2_3" to="n3_3" priority="-1" shape="437.78,287.90 441.21,323.90 445.31,351.99 450.98,383.00 459.88,453.56">
        <lane id="n2_3to3_3_0" index="0" speed="13.89" length="148.26" shape="440.43,298.80 442.80,323.71 446.89,351.73 452.56,382.76 460.49,445.63"/>
    </edge>
    <edge id="n2_4to1_4" from="n2_4" to="n1_4" priority="-1" shape="610.42,303.11 610.14,286.67 608.16,213.37 610.20,189.15 609.28,135.19">
        <lane id="n2_4to1_4_0" index="0" speed="13.89" length="149.63" shape="608.64,292.30 608.54,286.71 606.56,213.32 608.60,189.10 607.81,142.79"/>
    </edge>
    <edge id="n2_4to2_3" from="n2_4" to="n2_3" priority="-1" shape="610.42,303.11 574.90,299.37 486.70,293.82 460.86,289.94 437.78,287.90">
        <lane id="n2_4to2_3_0" index="0" speed="13.89" length="156.89" shape="601.95,307.05 574.50,304.15 486.19,298.60 460.29,294.71 445.76,293.42"/>
        <lane id="n2_4to2_3_1" index="1" speed="13.89" length="156.89" shape="602.29,303.86 574.77,300.96 486.53,295.41 460.67,291.53 446.05,290.24"/>
    </edge>
    <edge id="n2_4to3_4" from="n2_4" to="n3_4" priority="-1" shape="610.42,303.11 612.47,345.80 611.25,429.35 610.85,452.32">
        <lane id="n2_4to3_4_0" index="0" speed="13.89" length="132.15" shape="612.50,313.00 614.07,345.77 612.85,429.37 612.58,445.10"/>
    </edge>
    <edge id="n3_0to2_0" from="n3_0" to="n2_0" priority="-1" shape="9.21,456.89 9.31,423.16 9.53,375.04 10.53,356.32 9.17,305.94">
        <lane id="n3_0to2_0_0" index="0" speed="13.89" length="133.76" shape="7.63,449.79 7.71,423.15 7.93,374.99 8.93,356.30 7.84,316.08"/>
    </edge>
    <edge id="n3_0to3_1" from="n3_0" to="n3_1" priority="-1" shape="9.21,456.89 49.68,457.62 128.13,463.11 151.09,464.19">
        <lane id="n3_0to3_1_0" index="0" speed="13.89" length="127.69" shape="16.33,455.42 49.75,456.02 128.22,461.51 143.80,462.25"/>
    </edge>
    <edge id="n3_0to4_0" from="n3_0" to="n4_0" priority="-1" shape="9.21,456.89 6.07,500.50 8.21,519.41 5.68,559.90 6.14,586.37">
        <lane id="n3_0to4_0_0" index="0" speed="13.89" length="119.60" shape="10.31,463.96 7.68,500.47 9.82,519.37 7.28,559.94 7.69,583.26"/>
    </edge>
    <edge id="n3_1to2_1" from="n3_1" to="n2_1" priority="-1" shape="151.09,464.19 150.94,434.39 145.33,348.14 145.21,289.66">
        <lane id="n3_1to2_1_0" index="0" speed="13.89" length="156.24" shape="149.45,456.55 149.34,434.45 143.73,348.19 143.63,300.50"/>
    </edge>
    <edge id="n3_1to3_0" from="n3_1" to="n3_0" priority="-1" shape="151.09,464.19 128.13,463.11 49.68,457.62 9.21,456.89">
        <lane id="n3_1to3_0_0" index="0" speed="13.89" length="127.59" shape="143.65,465.44 128.04,464.71 49.61,459.22 16.27,458.62"/>
    </edge>
    <edge id="n3_1to3_2" from="n3_1" to="n3_2" priority="-1" shape="151.09,464.19 187.31,459.27 226.29,455.25 296.36,451.56">
        <lane id="n3_1to3_2_0" index="0" speed="13.89" length="127.73" shape="158.45,461.58 187.12,457.68 226.17,453.65 285.63,450.52"/>
    </edge>
    <edge id="n3_1to4_1" from="n3_1" to="n4_1" priority="-1" shape="151.09,464.19 149.85,484.85 148.99,500.10 141.84,593.68">
        <lane id="n3_1to4_1_0" index="0" speed="13.89" length="115.09" shape="152.25,471.51 151.45,484.94 150.59,500.21 144.01,586.31"/>
    </edge>
    <edge id="n3_2to2_2" from="n3_2" to="n2_2" priority="-1" shape="296.36,451.56 300.75,409.29 312.11,312.77 313.72,295.10">
        <lane id="n3_2to2_2_0" index="0" speed="13.89" length="138.87" shape="292.37,443.48 295.98,408.76 307.34,312.27 307.95,305.51"/>
        <lane id="n3_2to2_2_1" index="1" speed="13.89" length="138.87" shape="295.56,443.81 299.16,409.11 310.52,312.60 311.14,305.80"/>
    </edge>
    <edge id="n3_2to3_1" from="n3_2" to="n3_1" priority="-1" shape="296.36,451.56 226.29,455.25 187.31,459.27 151.09,464.19">
        <lane id="n3_2to3_1_0" index="0" speed="13.89" length="127.47" shape="285.80,453.72 226.41,456.85 187.50,460.86 158.88,464.75"/>
    </edge>
    <edge id="n3_2to3_3" from="n3_2" to="n3_3" priority="-1" shape="296.36,451.56 350.27,453.65 387.99,450.51 459.88,453.56">
        <lane id="n3_2to3_3_0" index="0" speed="13.89" length="145.35" shape="307.03,450.37 350.23,452.05 387.96,448.91 452.17,451.63"/>
    </edge>
    <edge id="n3_2to4_2" from="n3_2" to="n4_2" priority="-1" shape="296.36,451.56 295.26,498.99 289.34,561.31 287.39,591.98">
        <lane id="n3_2to4_2_0" index="0" speed="13.89" length="125.53" shape="300.98,459.36 300.05,499.27 294.13,561.69 292.67,584.62"/>
        <lane id="n3_2to4_2_1" index="1" speed="13.89" length="125.53" shape="297.78,459.29 296.86,499.08 290.94,561.44 289.47,584.42"/>
    </edge>
    <edge id="n3_3to2_3" from="n3_3" to="n2_3" priority="-1" shape="459.88,453.56 450.98,383.00 445.31,351.99 441.21,323.90 437.78,287.90">
        <lane id="n3_3to2_3_0" index="0" speed="13.89" length="148.35" shape="457.32,446.03 449.40,383.24 443.73,352.25 439.62,324.09 437.24,299.10"/>
    </edge>
    <edge id="n3_3to3_2" from="n3_3" to="n3_2" priority="-1" shape="459.88,453.56 387.99,450.51 350.27,453.65 296.36,451.56">
        <lane id="n3_3to3_2_0" index="0" speed="13.89" length="145.34" shape="452.03,454.83 388.02,452.11 350.31,455.25 306.91,453.57"/>
    </edge>
    <edge id="n3_3to3_4" from="n3_3" to="n3_4" priority="-1" shape="459.88,453.56 517.21,451.16 570.95,451.06 610.85,452.32">
        <lane id="n3_3to3_4_0" index="0" speed="13.89" length="136.97" shape="466.75,451.67 517.18,449.56 570.97,449.46 603.66,450.49"/>
    </edge>
    <edge id="n3_3to4_3" from="n3_3" to="n4_3" priority="-1" shape="459.88,453.56 456.50,478.33 445.63,555.24 438.03,593.34">
        <lane id="n3_3to4_3_0" index="0" speed="13.89" length="126.14" shape="460.45,461.22 458.08,478.55 447.21,555.51 441.16,585.84"/>
    </edge>
    <edge id="n3_4to2_4" from="n3_4" to="n2_4" priority="-1" shape="610.85,452.32 611.25,429.35 612.47,345.80 610.42,303.11">
        <lane id="n3_4to2_4_0" index="0" speed="13.89" length="131.94" shape="609.38,445.05 609.65,429.32 610.87,345.83 609.30,313.16"/>
    </edge>
    <edge id="n3_4to3_3" from="n3_4" to="n3_3" priority="-1" shape="610.85,452.32 570.95,451.06 517.21,451.16 459.88,453.56">
        <lane id="n3_4to3_3_0" index="0" speed="13.89" length="136.73" shape="603.56,453.69 570.93,452.66 517.24,452.76 466.88,454.87"/>
    </edge>
    <edge id="n3_4to4_4" from="n3_4" to="n4_4" priority="-1" shape="610.85,452.32 609.90,509.29 609.15,529.66 604.07,595.94">
        <lane id="n3_4to4_4_0" index="0" speed="13.89" length="133.70" shape="612.33,459.50 611.50,509.33 610.75,529.75 605.90,592.99"/>
    </edge>
    <edge id="n4_0to3_0" from="n4_0" to="n3_0" priority="-1" shape="6.14,586.37 5.68,559.90 8.21,519.41 6.07,500.50 9.21,456.89">
        <lane id="n4_0to3_0_0" index="0" speed="13.89" length="119.88" shape="4.49,583.31 4.08,559.86 6.60,519.45 4.46,500.53 7.11,463.73"/>
    </edge>
    <edge id="n4_0to4_1" from="n4_0" to="n4_1" priority="-1" shape="6.14,586.37 54.45,587.30 107.05,591.99 141.84,593.68">
        <lane id="n4_0to4_1_0" index="0" speed="13.89" length="125.81" shape="9.26,584.83 54.54,585.70 107.16,590.39 134.81,591.74"/>
    </edge>
    <edge id="n4_1to3_1" from="n4_1" to="n3_1" priority="-1" shape="141.84,593.68 148.99,500.10 149.85,484.85 151.09,464.19">
        <lane id="n4_1to3_1_0" index="0" speed="13.89" length="115.04" shape="140.82,586.06 147.39,499.99 148.25,484.76 149.06,471.32"/>
    </edge>
    <edge id="n4_1to4_0" from="n4_1" to="n4_0" priority="-1" shape="141.84,593.68 107.05,591.99 54.45,587.30 6.14,586.37">
        <lane id="n4_1to4_0_0" index="0" speed="13.89" length="125.71" shape="134.66,594.93 106.94,593.59 54.36,588.90 9.19,588.03"/>
    </edge>
    <edge id="n4_1to4_2" from="n4_1" to="n4_2" priority="-1" shape="141.84,593.68 195.45,592.70 224.52,592.91 287.39,591.98">
        <lane id="n4_1to4_2_0" index="0" speed="13.89" length="127.89" shape="149.33,591.94 195.44,591.10 224.51,591.31 277.20,590.53"/>
    </edge>
    <edge id="n4_2to3_2" from="n4_2" to="n3_2" priority="-1" shape="287.39,591.98 289.34,561.31 295.26,498.99 296.36,451.56">
        <lane id="n4_2to3_2_0" index="0" speed="13.89" length="125.27" shape="283.09,584.01 284.55,560.93 290.47,498.71 291.38,459.14"/>
        <lane id="n4_2to3_2_1" index="1" speed="13.89" length="125.27" shape="286.28,584.21 287.74,561.18 293.66,498.90 294.58,459.22"/>
    </edge>
    <edge id="n4_2to4_1" from="n4_2" to="n4_1" priority="-1" shape="287.39,591.98 224.52,592.91 195.45,592.70 141.84,593.68">
        <lane id="n4_2to4_1_0" index="0" speed="13.89" length="127.87" shape="277.25,593.73 224.53,594.51 195.46,594.30 149.39,595.14"/>
    </edge>
    <edge id="n4_2to4_3" from="n4_2" to="n4_3" priority="-1" shape="287.39,591.98 307.45,591.78 407.01,593.51 438.03,593.34">
        <lane id="n4_2to4_3_0" index="0" speed="13.89" length="133.40" shape="298.03,590.27 307.46,590.18 407.02,591.91 431.41,591.78"/>
    </edge>
    <edge id="n4_3to3_3" from="n4_3" to="n3_3" priority="-1" shape="438.03,593.34 445.63,555.24 456.50,478.33 459.88,453.56">
        <lane id="n4_3to3_3_0" index="0" speed="13.89" length="125.94" shape="438.02,585.21 444.05,554.97 454.92,478.11 457.28,460.79"/>
    </edge>
    <edge id="n4_3to4_2" from="n4_3" to="n4_2" priority="-1" shape="438.03,593.34 407.01,593.51 307.45,591.78 287.39,591.98">
        <lane id="n4_3to4_2_0" index="0" speed="13.89" length="133.39" shape="431.43,594.98 407.00,595.11 307.44,593.38 298.06,593.47"/>
    </edge>
    <edge id="n4_3to4_4" from="n4_3" to="n4_4" priority="-1" shape="438.03,593.34 473.92,592.71 504.14,593.61 567.08,594.49 604.07,595.94">
        <lane id="n4_3to4_4_0" index="0" speed="13.89" length="155.13" shape="445.97,591.60 473.93,591.11 504.18,592.01 567.12,592.89 601.05,594.22"/>
    </edge>
    <edge id="n4_4to3_4" from="n4_4" to="n3_4" priority="-1" shape="604.07,595.94 609.15,529.66 609.90,509.29 610.85,452.32">
        <lane id="n4_4to3_4_0" index="0" speed="13.89" length="133.50" shape="602.71,592.74 607.55,529.57 608.30,509.25 609.13,459.45"/>
    </edge>
    <edge id="n4_4to4_3" from="n4_4" to="n4_3" priority="-1" shape="604.07,595.94 567.08,594.49 504.14,593.61 473.92,592.71 438.03,593.34">
        <lane id="n4_4to4_3_0" index="0" speed="13.89" length="154.95" shape="600.93,597.42 567.04,596.09 504.10,595.21 473.91,594.31 446.03,594.80"/>
    </edge>

    <tlLogic id="n1_1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="n1_2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="42" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyy"/>
    </tlLogic>
    <tlLogic id="n1_3" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="n2_1" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n2_2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="n2_3" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n3_1" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
    </tlLogic>
    <tlLogic id="n3_2" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n3_3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>

    <junction id="n0_0" type="priority" x="4.18" y="-14.25" incLanes="n0_1to0_0_0 n1_0to0_0_0" intLanes=":n0_0_0_0 :n0_0_1_0" shape="7.10,-11.01 7.18,-17.41 3.83,-16.80 2.61,-15.99 1.68,-14.85 1.06,-13.38 0.73,-11.58" radius="3.71">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n0_1" type="priority" x="143.25" y="-8.30" incLanes="n0_2to0_1_0 n0_0to0_1_0 n1_1to0_1_0" intLanes=":n0_1_0_0 :n0_1_1_0 :n0_1_2_0 :n0_1_6_0 :n0_1_4_0 :n0_1_5_0" shape="150.30,-4.71 150.64,-11.10 136.00,-11.61 135.91,-5.21 138.11,-4.73 138.86,-4.16 139.38,-3.38 139.67,-2.38 139.73,-1.15 146.12,-0.87 146.67,-3.10 147.26,-3.86 148.06,-4.38 149.07,-4.67" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="n0_2" type="priority" x="307.09" y="5.30" incLanes="n0_3to0_2_0 n0_1to0_2_0 n1_2to0_2_0 n1_2to0_2_1" intLanes=":n0_2_0_0 :n0_2_1_0 :n0_2_2_0 :n0_2_3_0 :n0_2_4_0 :n0_2_5_0" shape="317.11,7.48 316.45,1.12 312.44,1.52 309.46,1.75 306.99,1.82 304.53,1.72 301.55,1.46 297.54,1.02 296.84,7.38 298.89,8.03 299.59,8.63 300.07,9.41 300.34,10.39 300.39,11.54 313.18,12.14 313.70,9.72 314.26,8.84 315.01,8.17 315.96,7.72" radius="3.75">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100010" foes="100010" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="n0_3" type="priority" x="461.77" y="-12.39" incLanes="n0_4to0_3_0 n0_2to0_3_0 n1_3to0_3_0" intLanes=":n0_3_0_0 :n0_3_1_0 :n0_3_2_0 :n0_3_6_0 :n0_3_4_0 :n0_3_5_0" shape="468.50,-9.44 468.26,-15.84 465.02,-15.71 462.63,-15.58 460.66,-15.42 458.70,-15.21 456.32,-14.90 453.10,-14.48 453.94,-8.13 456.07,-7.98 456.75,-7.54 457.17,-6.84 457.34,-5.90 457.25,-4.71 463.56,-3.66 464.53,-6.80 465.26,-7.92 466.17,-8.73 467.25,-9.24" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="n0_4" type="priority" x="597.66" y="-14.11" incLanes="n1_4to0_4_0 n0_3to0_4_0" intLanes=":n0_4_0_0 :n0_4_1_0" shape="594.58,-10.96 600.97,-11.20 600.17,-14.58 599.28,-15.77 598.07,-16.63 596.54,-17.16 594.68,-17.36" radius="3.79">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n1_0" type="priority" x="-8.44" y="150.16" incLanes="n2_0to1_0_0 n1_1to1_0_0 n0_0to1_0_0" intLanes=":n1_0_0_0 :n1_0_6_0 :n1_0_2_0 :n1_0_3_0 :n1_0_4_0 :n1_0_5_0" shape="-10.59,157.92 -4.25,157.04 -4.06,154.80 -3.55,153.98 -2.75,153.36 -1.68,152.94 -0.32,152.72 -0.83,146.34 -2.99,146.08 -3.70,145.59 -4.17,144.86 -4.39,143.89 -4.36,142.69 -10.72,141.96 -11.10,145.34 -11.33,147.86 -11.41,149.95 -11.32,152.03 -11.05,154.54" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="n1_1" type="traffic_light" x="135.80" y="140.97" incLanes="n2_1to1_1_0 n1_2to1_1_0 n0_1to1_1_0 n1_0to1_1_0" intLanes=":n1_1_0_0 :n1_1_1_0 :n1_1_12_0 :n1_1_3_0 :n1_1_4_0 :n1_1_13_0 :n1_1_6_0 :n1_1_7_0 :n1_1_14_0 :n1_1_9_0 :n1_1_10_0 :n1_1_15_0" shape="133.05,148.68 139.44,148.30 139.75,146.10 140.26,145.35 141.00,144.83 141.98,144.54 143.20,144.47 143.46,138.08 141.01,137.53 140.16,136.94 139.55,136.14 139.20,135.13 139.09,133.90 132.69,133.82 132.20,136.13 131.61,136.96 130.79,137.57 129.74,137.97 128.46,138.15 128.80,144.54 131.05,144.91 131.86,145.47 132.46,146.29 132.86,147.36" radius="4.00">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="n1_2" type="traffic_light" x="304.50" y="151.35" incLanes="n2_2to1_2_0 n2_2to1_2_1 n1_3to1_2_0 n0_2to1_2_0 n0_2to1_2_1 n1_1to1_2_0" intLanes=":n1_2_0_0 :n1_2_1_0 :n1_2_1_1 :n1_2_14_0 :n1_2_4_0 :n1_2_5_0 :n1_2_15_0 :n1_2_7_0 :n1_2_8_0 :n1_2_8_1 :n1_2_16_0 :n1_2_11_0 :n1_2_12_0 :n1_2_17_0" shape="298.55,159.17 311.33,158.41 311.65,156.18 312.16,155.40 312.90,154.83 313.89,154.47 315.11,154.34 314.98,147.94 312.77,147.54 312.00,147.00 311.46,146.23 311.15,145.24 311.07,144.02 298.27,143.73 297.78,145.96 297.21,146.72 296.42,147.24 295.41,147.53 294.19,147.57 293.83,153.96 296.32,154.65 297.23,155.39 297.90,156.39 298.34,157.65" radius="4.00">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="10001111000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="10" response="10000001000111" foes="11000001100111" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011110001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="n1_3" type="traffic_light" x="441.61" y="152.68" incLanes="n1_4to1_3_0 n0_3to1_3_0 n1_2to1_3_0 n2_3to1_3_0" intLanes=":n1_3_0_0 :n1_3_1_0 :n1_3_12_0 :n1_3_3_0 :n1_3_4_0 :n1_3_13_0 :n1_3_6_0 :n1_3_7_0 :n1_3_14_0 :n1_3_9_0 :n1_3_10_0 :n1_3_15_0" shape="450.29,154.69 449.40,148.36 447.27,148.23 446.58,147.79 446.15,147.09 445.97,146.15 446.05,144.96 439.73,143.97 438.76,147.00 437.97,148.05 436.98,148.79 435.79,149.22 434.40,149.35 434.29,155.75 436.49,156.23 437.25,156.80 437.77,157.59 438.07,158.59 438.13,159.82 444.53,160.06 445.25,157.43 446.06,156.43 447.17,155.64 448.58,155.06" radius="4.00">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="111100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100011100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="n1_4" type="priority" x="609.28" y="135.19" incLanes="n2_4to1_4_0 n0_4to1_4_0 n1_3to1_4_0" intLanes=":n1_4_0_0 :n1_4_1_0 :n1_4_2_0 :n1_4_6_0 :n1_4_4_0 :n1_4_5_0" shape="606.21,142.82 612.61,142.71 612.55,139.50 612.49,137.13 612.40,135.18 612.24,133.23 611.99,130.88 611.61,127.69 605.26,128.45 605.03,130.71 604.52,131.56 603.74,132.22 602.68,132.69 601.36,132.98 602.17,139.32 604.39,139.49 605.17,139.94 605.73,140.65 606.08,141.61" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="n2_0" type="priority" x="9.17" y="305.94" incLanes="n3_0to2_0_0 n2_1to2_0_0 n2_1to2_0_1 n1_0to2_0_0" intLanes=":n2_0_0_0 :n2_0_1_0 :n2_0_2_0 :n2_0_3_0 :n2_0_4_0 :n2_0_5_0" shape="6.24,316.12 12.64,315.95 13.11,313.66 13.75,312.79 14.66,312.11 15.84,311.62 17.30,311.31 15.61,298.63 13.35,298.48 12.52,298.03 11.89,297.33 11.45,296.38 11.20,295.18 4.84,295.88" radius="4.00">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="n2_1" type="traffic_light" x="145.21" y="289.66" incLanes="n3_1to2_1_0 n2_2to2_1_0 n2_2to2_1_1 n1_1to2_1_0 n2_0to2_1_0 n2_0to2_1_1" intLanes=":n2_1_0_0 :n2_1_1_0 :n2_1_14_0 :n2_1_3_0 :n2_1_4_0 :n2_1_4_1 :n2_1_15_0 :n2_1_7_0 :n2_1_8_0 :n2_1_16_0 :n2_1_10_0 :n2_1_11_0 :n2_1_11_1 :n2_1_17_0" shape="142.03,300.50 148.43,300.49 148.87,298.01 149.43,297.15 150.20,296.52 151.20,296.15 152.42,296.02 152.34,283.22 149.79,282.77 148.85,282.20 148.15,281.40 147.68,280.36 147.43,279.10 141.06,279.69 140.72,281.97 140.11,282.83 139.20,283.50 137.99,283.99 136.49,284.28 138.05,296.99 140.26,297.16 141.03,297.62 141.59,298.33 141.92,299.29" radius="4.00">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="n2_2" type="traffic_light" x="313.72" y="295.10" incLanes="n2_3to2_2_0 n2_3to2_2_1 n1_2to2_2_0 n1_2to2_2_1 n2_1to2_2_0 n2_1to2_2_1 n3_2to2_2_0 n3_2to2_2_1" intLanes=":n2_2_0_0 :n2_2_1_0 :n2_2_1_1 :n2_2_16_0 :n2_2_4_0 :n2_2_5_0 :n2_2_5_1 :n2_2_17_0 :n2_2_8_0 :n2_2_9_0 :n2_2_9_1 :n2_2_18_0 :n2_2_12_0 :n2_2_13_0 :n2_2_13_1 :n2_2_19_0" shape="324.21,301.07 323.68,288.28 321.43,287.85 320.61,287.23 319.99,286.33 319.58,285.17 319.37,283.73 306.60,284.59 306.30,286.80 305.80,287.57 305.06,288.11 304.08,288.42 302.87,288.52 302.65,301.31 304.87,301.79 305.61,302.36 306.11,303.15 306.36,304.15 306.36,305.37 319.11,306.53 319.89,303.58 320.62,302.53 321.59,301.76 322.78,301.28" radius="4.00">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="n2_3" type="traffic_light" x="437.78" y="287.90" incLanes="n3_3to2_3_0 n2_4to2_3_0 n2_4to2_3_1 n1_3to2_3_0 n2_2to2_3_0 n2_2to2_3_1" intLanes=":n2_3_0_0 :n2_3_1_0 :n2_3_14_0 :n2_3_3_0 :n2_3_4_0 :n2_3_4_1 :n2_3_15_0 :n2_3_7_0 :n2_3_8_0 :n2_3_16_0 :n2_3_10_0 :n2_3_11_0 :n2_3_11_1 :n2_3_17_0" shape="435.65,299.26 442.02,298.65 442.25,296.47 442.73,295.75 443.45,295.27 444.42,295.02 445.62,295.02 446.75,282.27 443.68,281.55 442.63,280.90 441.88,280.06 441.46,279.02 441.35,277.78 434.95,277.55 434.31,279.97 433.59,280.87 432.61,281.56 431.35,282.05 429.83,282.34 431.23,295.06 433.49,295.33 434.32,295.89 434.96,296.73 435.40,297.85" radius="4.00">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="n2_4" type="priority" x="610.42" y="303.11" incLanes="n3_4to2_4_0 n1_4to2_4_0 n2_3to2_4_0 n2_3to2_4_1" intLanes=":n2_4_0_0 :n2_4_1_0 :n2_4_2_0 :n2_4_3_0 :n2_4_4_0 :n2_4_5_0" shape="607.70,313.23 614.10,312.93 613.43,292.22 607.04,292.33 606.63,294.50 606.09,295.22 605.33,295.69 604.34,295.92 603.13,295.91 601.79,308.64 604.99,309.42 606.13,310.09 606.96,310.95 607.48,312.00" radius="4.00">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100010" foes="100010" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="n3_0" type="priority" x="9.21" y="456.89" incLanes="n3_1to3_0_0 n2_0to3_0_0 n4_0to3_0_0" intLanes=":n3_0_0_0 :n3_0_1_0 :n3_0_2_0 :n3_0_3_0 :n3_0_4_0 :n3_0_6_0" shape="16.24,460.22 16.36,453.82 14.17,453.34 13.41,452.78 12.86,452.00 12.54,451.01 12.43,449.81 6.03,449.79 5.52,463.61 11.90,464.07 12.51,461.90 13.13,461.14 13.96,460.61 15.00,460.30" radius="3.94">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="n3_1" type="traffic_light" x="151.09" y="464.19" incLanes="n3_2to3_1_0 n2_1to3_1_0 n3_0to3_1_0 n4_1to3_1_0" intLanes=":n3_1_0_0 :n3_1_1_0 :n3_1_12_0 :n3_1_3_0 :n3_1_4_0 :n3_1_13_0 :n3_1_6_0 :n3_1_7_0 :n3_1_14_0 :n3_1_9_0 :n3_1_10_0 :n3_1_15_0" shape="159.10,466.33 158.24,459.99 156.03,459.84 155.26,459.39 154.70,458.69 154.37,457.74 154.25,456.53 147.85,456.56 147.42,458.91 146.87,459.72 146.09,460.28 145.10,460.59 143.88,460.65 143.58,467.04 145.84,467.59 146.61,468.18 147.14,468.99 147.42,470.00 147.46,471.23 153.85,471.61 154.56,468.98 155.30,467.99 156.30,467.22 157.57,466.67" radius="4.00">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="111100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100011100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="n3_2" type="traffic_light" x="296.36" y="451.56" incLanes="n3_3to3_2_0 n2_2to3_2_0 n2_2to3_2_1 n3_1to3_2_0 n4_2to3_2_0 n4_2to3_2_1" intLanes=":n3_2_0_0 :n3_2_1_0 :n3_2_14_0 :n3_2_3_0 :n3_2_4_0 :n3_2_4_1 :n3_2_15_0 :n3_2_7_0 :n3_2_8_0 :n3_2_16_0 :n3_2_10_0 :n3_2_11_0 :n3_2_11_1 :n3_2_17_0" shape="306.85,455.17 307.10,448.77 304.92,448.25 304.20,447.66 303.73,446.87 303.50,445.86 303.51,444.64 290.78,443.32 289.95,446.32 289.19,447.40 288.21,448.19 286.99,448.70 285.55,448.93 285.88,455.32 288.09,455.64 288.85,456.16 289.39,456.91 289.70,457.89 289.78,459.10 302.58,459.40 303.10,456.98 303.70,456.15 304.52,455.57 305.57,455.24" radius="4.00">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="n3_3" type="traffic_light" x="459.88" y="453.56" incLanes="n3_4to3_3_0 n2_3to3_3_0 n3_2to3_3_0 n4_3to3_3_0" intLanes=":n3_3_0_0 :n3_3_1_0 :n3_3_12_0 :n3_3_3_0 :n3_3_4_0 :n3_3_13_0 :n3_3_6_0 :n3_3_7_0 :n3_3_14_0 :n3_3_9_0 :n3_3_10_0 :n3_3_15_0" shape="466.95,456.47 466.68,450.07 464.40,449.63 463.53,449.00 462.86,448.08 462.38,446.90 462.08,445.43 455.73,446.23 455.56,448.42 455.11,449.17 454.40,449.69 453.44,449.97 452.23,450.03 451.96,456.43 454.28,456.97 455.03,457.55 455.52,458.35 455.74,459.36 455.69,460.57 462.03,461.44 462.87,458.75 463.59,457.80 464.51,457.10 465.63,456.65" radius="4.00">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="n3_4" type="priority" x="610.85" y="452.32" incLanes="n2_4to3_4_0 n3_3to3_4_0 n4_4to3_4_0" intLanes=":n3_4_0_0 :n3_4_6_0 :n3_4_2_0 :n3_4_3_0 :n3_4_4_0 :n3_4_5_0" shape="614.18,445.13 607.78,445.02 607.29,447.23 606.72,447.99 605.94,448.52 604.93,448.82 603.71,448.89 603.51,455.29 605.77,455.81 606.56,456.39 607.11,457.18 607.44,458.19 607.53,459.42 613.93,459.53" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="n4_0" type="priority" x="6.14" y="586.37" incLanes="n4_1to4_0_0 n3_0to4_0_0" intLanes=":n4_0_0_0 :n4_0_1_0" shape="9.16,589.63 9.29,583.23 2.89,583.34 3.63,586.78 4.51,588.00 5.72,588.88 7.27,589.42" radius="3.86">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n4_1" type="priority" x="141.84" y="593.68" incLanes="n4_2to4_1_0 n3_1to4_1_0 n4_0to4_1_0" intLanes=":n4_1_0_0 :n4_1_6_0 :n4_1_2_0 :n4_1_3_0 :n4_1_4_0 :n4_1_5_0" shape="149.42,596.74 149.30,590.34 147.11,589.94 146.37,589.40 145.88,588.64 145.62,587.64 145.60,586.43 139.22,585.94 138.59,588.36 137.97,589.19 137.15,589.76 136.12,590.08 134.89,590.14 134.58,596.53" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="n4_2" type="priority" x="287.39" y="591.98" incLanes="n4_3to4_2_0 n3_2to4_2_0 n3_2to4_2_1 n4_1to4_2_0" intLanes=":n4_2_0_0 :n4_2_1_0 :n4_2_2_0 :n4_2_3_0 :n4_2_4_0 :n4_2_5_0" shape="298.07,595.07 298.01,588.67 295.82,588.25 295.07,587.71 294.57,586.94 294.30,585.94 294.26,584.72 281.49,583.91 280.87,586.67 280.25,587.65 279.43,588.35 278.41,588.77 277.18,588.93 277.27,595.33" radius="4.00">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="n4_3" type="priority" x="438.03" y="593.34" incLanes="n4_4to4_3_0 n3_3to4_3_0 n4_2to4_3_0" intLanes=":n4_3_0_0 :n4_3_6_0 :n4_3_2_0 :n4_3_3_0 :n4_3_4_0 :n4_3_5_0" shape="446.06,596.40 445.94,590.00 443.81,589.60 443.14,589.07 442.74,588.32 442.60,587.34 442.73,586.15 436.45,584.90 435.42,587.82 434.66,588.85 433.74,589.58 432.65,590.02 431.40,590.18 431.44,596.58" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="n4_4" type="priority" x="604.07" y="595.94" incLanes="n3_4to4_4_0 n4_3to4_4_0" intLanes=":n4_4_0_0 :n4_4_1_0" shape="607.50,593.11 601.11,592.62 600.86,599.02 604.34,598.47 605.60,597.66 606.55,596.50 607.18,594.98" radius="3.85">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":n0_1_6_0" type="internal" x="140.12" y="-9.23" incLanes=":n0_1_3_0 n0_2to0_1_0" intLanes=":n0_1_0_0 :n0_1_1_0 :n0_1_5_0"/>
    <junction id=":n0_3_6_0" type="internal" x="457.75" y="-12.84" incLanes=":n0_3_3_0 n0_4to0_3_0" intLanes=":n0_3_0_0 :n0_3_1_0 :n0_3_5_0"/>
    <junction id=":n1_0_6_0" type="internal" x="-8.81" y="153.41" incLanes=":n1_0_1_0 n0_0to1_0_0" intLanes=":n1_0_3_0 :n1_0_4_0 :n1_0_5_0"/>
    <junction id=":n1_1_12_0" type="internal" x="135.17" y="144.22" incLanes=":n1_1_2_0 n0_1to1_1_0" intLanes=":n1_1_4_0 :n1_1_5_0 :n1_1_6_0 :n1_1_7_0 :n1_1_10_0 :n1_1_11_0"/>
    <junction id=":n1_1_13_0" type="internal" x="139.20" y="142.11" incLanes=":n1_1_5_0 n1_0to1_1_0" intLanes=":n1_1_1_0 :n1_1_2_0 :n1_1_7_0 :n1_1_8_0 :n1_1_9_0 :n1_1_10_0"/>
    <junction id=":n1_1_14_0" type="internal" x="136.90" y="137.67" incLanes=":n1_1_8_0 n2_1to1_1_0" intLanes=":n1_1_0_0 :n1_1_1_0 :n1_1_4_0 :n1_1_5_0 :n1_1_10_0 :n1_1_11_0"/>
    <junction id=":n1_1_15_0" type="internal" x="132.61" y="140.22" incLanes=":n1_1_11_0 n1_2to1_1_0" intLanes=":n1_1_1_0 :n1_1_2_0 :n1_1_3_0 :n1_1_4_0 :n1_1_7_0 :n1_1_8_0"/>
    <junction id=":n1_2_14_0" type="internal" x="303.87" y="154.89" incLanes=":n1_2_3_0 n0_2to1_2_0 n0_2to1_2_1" intLanes=":n1_2_5_0 :n1_2_6_0 :n1_2_7_0 :n1_2_8_0 :n1_2_8_1 :n1_2_12_0 :n1_2_13_0"/>
    <junction id=":n1_2_15_0" type="internal" x="309.06" y="151.98" incLanes=":n1_2_6_0 n1_1to1_2_0" intLanes=":n1_2_1_0 :n1_2_1_1 :n1_2_3_0 :n1_2_8_0 :n1_2_8_1 :n1_2_10_0 :n1_2_11_0 :n1_2_12_0"/>
    <junction id=":n1_2_16_0" type="internal" x="305.61" y="147.00" incLanes=":n1_2_10_0 n2_2to1_2_0 n2_2to1_2_1" intLanes=":n1_2_0_0 :n1_2_1_0 :n1_2_1_1 :n1_2_5_0 :n1_2_6_0 :n1_2_12_0 :n1_2_13_0"/>
    <junction id=":n1_2_17_0" type="internal" x="299.03" y="149.96" incLanes=":n1_2_13_0 n1_3to1_2_0" intLanes=":n1_2_1_0 :n1_2_1_1 :n1_2_3_0 :n1_2_4_0 :n1_2_5_0 :n1_2_8_0 :n1_2_8_1 :n1_2_10_0"/>
    <junction id=":n1_3_12_0" type="internal" x="445.50" y="153.03" incLanes=":n1_3_2_0 n1_2to1_3_0" intLanes=":n1_3_4_0 :n1_3_5_0 :n1_3_6_0 :n1_3_7_0 :n1_3_10_0 :n1_3_11_0"/>
    <junction id=":n1_3_13_0" type="internal" x="443.21" y="149.00" incLanes=":n1_3_5_0 n2_3to1_3_0" intLanes=":n1_3_1_0 :n1_3_2_0 :n1_3_7_0 :n1_3_8_0 :n1_3_9_0 :n1_3_10_0"/>
    <junction id=":n1_3_14_0" type="internal" x="438.25" y="151.58" incLanes=":n1_3_8_0 n1_4to1_3_0" intLanes=":n1_3_0_0 :n1_3_1_0 :n1_3_4_0 :n1_3_5_0 :n1_3_10_0 :n1_3_11_0"/>
    <junction id=":n1_3_15_0" type="internal" x="440.61" y="155.83" incLanes=":n1_3_11_0 n0_3to1_3_0" intLanes=":n1_3_1_0 :n1_3_2_0 :n1_3_3_0 :n1_3_4_0 :n1_3_7_0 :n1_3_8_0"/>
    <junction id=":n1_4_6_0" type="internal" x="609.81" y="131.96" incLanes=":n1_4_3_0 n2_4to1_4_0" intLanes=":n1_4_0_0 :n1_4_1_0 :n1_4_5_0"/>
    <junction id=":n2_1_14_0" type="internal" x="144.17" y="295.06" incLanes=":n2_1_2_0 n1_1to2_1_0" intLanes=":n2_1_4_0 :n2_1_4_1 :n2_1_6_0 :n2_1_7_0 :n2_1_8_0 :n2_1_11_0 :n2_1_11_1 :n2_1_13_0"/>
    <junction id=":n2_1_15_0" type="internal" x="148.74" y="290.54" incLanes=":n2_1_6_0 n2_0to2_1_0 n2_0to2_1_1" intLanes=":n2_1_1_0 :n2_1_2_0 :n2_1_8_0 :n2_1_9_0 :n2_1_10_0 :n2_1_11_0 :n2_1_11_1"/>
    <junction id=":n2_1_16_0" type="internal" x="145.59" y="284.88" incLanes=":n2_1_9_0 n3_1to2_1_0" intLanes=":n2_1_0_0 :n2_1_1_0 :n2_1_4_0 :n2_1_4_1 :n2_1_6_0 :n2_1_11_0 :n2_1_11_1 :n2_1_13_0"/>
    <junction id=":n2_1_17_0" type="internal" x="140.99" y="289.29" incLanes=":n2_1_13_0 n2_2to2_1_0 n2_2to2_1_1" intLanes=":n2_1_1_0 :n2_1_2_0 :n2_1_3_0 :n2_1_4_0 :n2_1_4_1 :n2_1_8_0 :n2_1_9_0"/>
    <junction id=":n2_2_16_0" type="internal" x="318.80" y="295.71" incLanes=":n2_2_3_0 n2_1to2_2_0 n2_1to2_2_1" intLanes=":n2_2_5_0 :n2_2_5_1 :n2_2_7_0 :n2_2_8_0 :n2_2_9_0 :n2_2_9_1 :n2_2_13_0 :n2_2_13_1 :n2_2_15_0"/>
    <junction id=":n2_2_17_0" type="internal" x="314.18" y="289.26" incLanes=":n2_2_7_0 n3_2to2_2_0 n3_2to2_2_1" intLanes=":n2_2_1_0 :n2_2_1_1 :n2_2_3_0 :n2_2_9_0 :n2_2_9_1 :n2_2_11_0 :n2_2_12_0 :n2_2_13_0 :n2_2_13_1"/>
    <junction id=":n2_2_18_0" type="internal" x="306.93" y="293.98" incLanes=":n2_2_11_0 n2_3to2_2_0 n2_3to2_2_1" intLanes=":n2_2_0_0 :n2_2_1_0 :n2_2_1_1 :n2_2_5_0 :n2_2_5_1 :n2_2_7_0 :n2_2_13_0 :n2_2_13_1 :n2_2_15_0"/>
    <junction id=":n2_2_19_0" type="internal" x="312.26" y="300.82" incLanes=":n2_2_15_0 n1_2to2_2_0 n1_2to2_2_1" intLanes=":n2_2_1_0 :n2_2_1_1 :n2_2_3_0 :n2_2_4_0 :n2_2_5_0 :n2_2_5_1 :n2_2_9_0 :n2_2_9_1 :n2_2_11_0"/>
    <junction id=":n2_3_14_0" type="internal" x="437.49" y="293.12" incLanes=":n2_3_2_0 n1_3to2_3_0" intLanes=":n2_3_4_0 :n2_3_4_1 :n2_3_6_0 :n2_3_7_0 :n2_3_8_0 :n2_3_11_0 :n2_3_11_1 :n2_3_13_0"/>
    <junction id=":n2_3_15_0" type="internal" x="441.92" y="289.17" incLanes=":n2_3_6_0 n2_2to2_3_0 n2_2to2_3_1" intLanes=":n2_3_1_0 :n2_3_2_0 :n2_3_8_0 :n2_3_9_0 :n2_3_10_0 :n2_3_11_0 :n2_3_11_1"/>
    <junction id=":n2_3_16_0" type="internal" x="439.03" y="282.86" incLanes=":n2_3_9_0 n3_3to2_3_0" intLanes=":n2_3_0_0 :n2_3_1_0 :n2_3_4_0 :n2_3_4_1 :n2_3_6_0 :n2_3_11_0 :n2_3_11_1 :n2_3_13_0"/>
    <junction id=":n2_3_17_0" type="internal" x="434.08" y="287.45" incLanes=":n2_3_13_0 n2_4to2_3_0 n2_4to2_3_1" intLanes=":n2_3_1_0 :n2_3_2_0 :n2_3_3_0 :n2_3_4_0 :n2_3_4_1 :n2_3_8_0 :n2_3_9_0"/>
    <junction id=":n3_0_6_0" type="internal" x="7.92" y="460.04" incLanes=":n3_0_5_0 n2_0to3_0_0" intLanes=":n3_0_1_0 :n3_0_2_0 :n3_0_3_0"/>
    <junction id=":n3_1_12_0" type="internal" x="154.53" y="464.60" incLanes=":n3_1_2_0 n3_0to3_1_0" intLanes=":n3_1_4_0 :n3_1_5_0 :n3_1_6_0 :n3_1_7_0 :n3_1_10_0 :n3_1_11_0"/>
    <junction id=":n3_1_13_0" type="internal" x="151.90" y="460.94" incLanes=":n3_1_5_0 n4_1to3_1_0" intLanes=":n3_1_1_0 :n3_1_2_0 :n3_1_7_0 :n3_1_8_0 :n3_1_9_0 :n3_1_10_0"/>
    <junction id=":n3_1_14_0" type="internal" x="147.70" y="462.98" incLanes=":n3_1_8_0 n3_2to3_1_0" intLanes=":n3_1_0_0 :n3_1_1_0 :n3_1_4_0 :n3_1_5_0 :n3_1_10_0 :n3_1_11_0"/>
    <junction id=":n3_1_15_0" type="internal" x="149.84" y="467.51" incLanes=":n3_1_11_0 n2_1to3_1_0" intLanes=":n3_1_1_0 :n3_1_2_0 :n3_1_3_0 :n3_1_4_0 :n3_1_7_0 :n3_1_8_0"/>
    <junction id=":n3_2_14_0" type="internal" x="301.58" y="452.78" incLanes=":n3_2_2_0 n3_1to3_2_0" intLanes=":n3_2_4_0 :n3_2_4_1 :n3_2_6_0 :n3_2_7_0 :n3_2_8_0 :n3_2_11_0 :n3_2_11_1 :n3_2_13_0"/>
    <junction id=":n3_2_15_0" type="internal" x="297.82" y="447.28" incLanes=":n3_2_6_0 n4_2to3_2_0 n4_2to3_2_1" intLanes=":n3_2_1_0 :n3_2_2_0 :n3_2_8_0 :n3_2_9_0 :n3_2_10_0 :n3_2_11_0 :n3_2_11_1"/>
    <junction id=":n3_2_16_0" type="internal" x="291.45" y="451.00" incLanes=":n3_2_9_0 n3_3to3_2_0" intLanes=":n3_2_0_0 :n3_2_1_0 :n3_2_4_0 :n3_2_4_1 :n3_2_6_0 :n3_2_11_0 :n3_2_11_1 :n3_2_13_0"/>
    <junction id=":n3_2_17_0" type="internal" x="295.44" y="455.17" incLanes=":n3_2_13_0 n2_2to3_2_0 n2_2to3_2_1" intLanes=":n3_2_1_0 :n3_2_2_0 :n3_2_3_0 :n3_2_4_0 :n3_2_4_1 :n3_2_8_0 :n3_2_9_0"/>
    <junction id=":n3_3_12_0" type="internal" x="462.74" y="454.23" incLanes=":n3_3_2_0 n3_2to3_3_0" intLanes=":n3_3_4_0 :n3_3_5_0 :n3_3_6_0 :n3_3_7_0 :n3_3_10_0 :n3_3_11_0"/>
    <junction id=":n3_3_13_0" type="internal" x="460.27" y="450.12" incLanes=":n3_3_5_0 n4_3to3_3_0" intLanes=":n3_3_1_0 :n3_3_2_0 :n3_3_7_0 :n3_3_8_0 :n3_3_9_0 :n3_3_10_0"/>
    <junction id=":n3_3_14_0" type="internal" x="456.08" y="452.35" incLanes=":n3_3_8_0 n3_4to3_3_0" intLanes=":n3_3_0_0 :n3_3_1_0 :n3_3_4_0 :n3_3_5_0 :n3_3_10_0 :n3_3_11_0"/>
    <junction id=":n3_3_15_0" type="internal" x="458.32" y="456.93" incLanes=":n3_3_11_0 n2_3to3_3_0" intLanes=":n3_3_1_0 :n3_3_2_0 :n3_3_3_0 :n3_3_4_0 :n3_3_7_0 :n3_3_8_0"/>
    <junction id=":n3_4_6_0" type="internal" x="611.87" y="449.10" incLanes=":n3_4_1_0 n4_4to3_4_0" intLanes=":n3_4_3_0 :n3_4_4_0 :n3_4_5_0"/>
    <junction id=":n4_1_6_0" type="internal" x="145.07" y="594.45" incLanes=":n4_1_1_0 n4_0to4_1_0" intLanes=":n4_1_3_0 :n4_1_4_0 :n4_1_5_0"/>
    <junction id=":n4_3_6_0" type="internal" x="441.79" y="594.27" incLanes=":n4_3_1_0 n4_2to4_3_0" intLanes=":n4_3_3_0 :n4_3_4_0 :n4_3_5_0"/>

    <connection from="n0_0to0_1" to="n0_1to0_2" fromLane="0" toLane="0" via=":n0_1_2_0" dir="s" state="M"/>
    <connection from="n0_0to0_1" to="n0_1to1_1" fromLane="0" toLane="0" via=":n0_1_3_0" dir="l" state="m"/>
    <connection from="n0_0to1_0" to="n1_0to1_1" fromLane="0" toLane="0" via=":n1_0_4_0" dir="r" state="M"/>
    <connection from="n0_0to1_0" to="n1_0to2_0" fromLane="0" toLane="0" via=":n1_0_5_0" dir="s" state="M"/>
    <connection from="n0_1to0_0" to="n0_0to1_0" fromLane="0" toLane="0" via=":n0_0_0_0" dir="r" state="M"/>
    <connection from="n0_1to0_2" to="n0_2to0_3" fromLane="0" toLane="0" via=":n0_2_2_0" dir="s" state="m"/>
    <connection from="n0_1to0_2" to="n0_2to1_2" fromLane="0" toLane="1" via=":n0_2_3_0" dir="l" state="m"/>
    <connection from="n0_1to1_1" to="n1_1to1_2" fromLane="0" toLane="0" via=":n1_1_6_0" tl="n1_1" linkIndex="6" dir="r" state="O"/>
    <connection from="n0_1to1_1" to="n1_1to2_1" fromLane="0" toLane="0" via=":n1_1_7_0" tl="n1_1" linkIndex="7" dir="s" state="O"/>
    <connection from="n0_1to1_1" to="n1_1to1_0" fromLane="0" toLane="0" via=":n1_1_8_0" tl="n1_1" linkIndex="8" dir="l" state="o"/>
    <connection from="n0_2to0_1" to="n0_1to1_1" fromLane="0" toLane="0" via=":n0_1_0_0" dir="r" state="M"/>
    <connection from="n0_2to0_1" to="n0_1to0_0" fromLane="0" toLane="0" via=":n0_1_1_0" dir="s" state="M"/>
    <connection from="n0_2to0_3" to="n0_3to0_4" fromLane="0" toLane="0" via=":n0_3_2_0" dir="s" state="M"/>
    <connection from="n0_2to0_3" to="n0_3to1_3" fromLane="0" toLane="0" via=":n0_3_3_0" dir="l" state="m"/>
    <connection from="n0_2to1_2" to="n1_2to1_3" fromLane="0" toLane="0" via=":n1_2_7_0" tl="n1_2" linkIndex="7" dir="r" state="O"/>
    <connection from="n0_2to1_2" to="n1_2to2_2" fromLane="0" toLane="0" via=":n1_2_8_0" tl="n1_2" linkIndex="8" dir="s" state="O"/>
    <connection from="n0_2to1_2" to="n1_2to2_2" fromLane="1" toLane="1" via=":n1_2_8_1" tl="n1_2" linkIndex="9" dir="s" state="O"/>
    <connection from="n0_2to1_2" to="n1_2to1_1" fromLane="1" toLane="0" via=":n1_2_10_0" tl="n1_2" linkIndex="10" dir="l" state="o"/>
    <connection from="n0_3to0_2" to="n0_2to1_2" fromLane="0" toLane="0" via=":n0_2_0_0" dir="r" state="M"/>
    <connection from="n0_3to0_2" to="n0_2to0_1" fromLane="0" toLane="0" via=":n0_2_1_0" dir="s" state="m"/>
    <connection from="n0_3to0_4" to="n0_4to1_4" fromLane="0" toLane="0" via=":n0_4_1_0" dir="l" state="M"/>
    <connection from="n0_3to1_3" to="n1_3to1_4" fromLane="0" toLane="0" via=":n1_3_3_0" tl="n1_3" linkIndex="3" dir="r" state="O"/>
    <connection from="n0_3to1_3" to="n1_3to2_3" fromLane="0" toLane="0" via=":n1_3_4_0" tl="n1_3" linkIndex="4" dir="s" state="O"/>
    <connection from="n0_3to1_3" to="n1_3to1_2" fromLane="0" toLane="0" via=":n1_3_5_0" tl="n1_3" linkIndex="5" dir="l" state="o"/>
    <connection from="n0_4to0_3" to="n0_3to1_3" fromLane="0" toLane="0" via=":n0_3_0_0" dir="r" state="M"/>
    <connection from="n0_4to0_3" to="n0_3to0_2" fromLane="0" toLane="0" via=":n0_3_1_0" dir="s" state="M"/>
    <connection from="n0_4to1_4" to="n1_4to2_4" fromLane="0" toLane="0" via=":n1_4_2_0" dir="s" state="M"/>
    <connection from="n0_4to1_4" to="n1_4to1_3" fromLane="0" toLane="0" via=":n1_4_3_0" dir="l" state="m"/>
    <connection from="n1_0to0_0" to="n0_0to0_1" fromLane="0" toLane="0" via=":n0_0_1_0" dir="l" state="M"/>
    <connection from="n1_0to1_1" to="n1_1to0_1" fromLane="0" toLane="0" via=":n1_1_9_0" tl="n1_1" linkIndex="9" dir="r" state="o"/>
    <connection from="n1_0to1_1" to="n1_1to1_2" fromLane="0" toLane="0" via=":n1_1_10_0" tl="n1_1" linkIndex="10" dir="s" state="o"/>
    <connection from="n1_0to1_1" to="n1_1to2_1" fromLane="0" toLane="0" via=":n1_1_11_0" tl="n1_1" linkIndex="11" dir="l" state="o"/>
    <connection from="n1_0to2_0" to="n2_0to2_1" fromLane="0" toLane="0" via=":n2_0_4_0" dir="r" state="M"/>
    <connection from="n1_0to2_0" to="n2_0to3_0" fromLane="0" toLane="0" via=":n2_0_5_0" dir="s" state="m"/>
    <connection from="n1_1to0_1" to="n0_1to0_0" fromLane="0" toLane="0" via=":n0_1_4_0" dir="r" state="m"/>
    <connection from="n1_1to0_1" to="n0_1to0_2" fromLane="0" toLane="0" via=":n0_1_5_0" dir="l" state="m"/>
    <connection from="n1_1to1_0" to="n1_0to2_0" fromLane="0" toLane="0" via=":n1_0_2_0" dir="r" state="m"/>
    <connection from="n1_1to1_0" to="n1_0to0_0" fromLane="0" toLane="0" via=":n1_0_3_0" dir="l" state="m"/>
    <connection from="n1_1to1_2" to="n1_2to0_2" fromLane="0" toLane="0" via=":n1_2_11_0" tl="n1_2" linkIndex="11" dir="r" state="o"/>
    <connection from="n1_1to1_2" to="n1_2to1_3" fromLane="0" toLane="0" via=":n1_2_12_0" tl="n1_2" linkIndex="12" dir="s" state="o"/>
    <connection from="n1_1to1_2" to="n1_2to2_2" fromLane="0" toLane="1" via=":n1_2_13_0" tl="n1_2" linkIndex="13" dir="l" state="o"/>
    <connection from="n1_1to2_1" to="n2_1to2_2" fromLane="0" toLane="0" via=":n2_1_7_0" tl="n2_1" linkIndex="7" dir="r" state="o"/>
    <connection from="n1_1to2_1" to="n2_1to3_1" fromLane="0" toLane="0" via=":n2_1_8_0" tl="n2_1" linkIndex="8" dir="s" state="o"/>
    <connection from="n1_1to2_1" to="n2_1to2_0" fromLane="0" toLane="1" via=":n2_1_9_0" tl="n2_1" linkIndex="9" dir="l" state="o"/>
    <connection from="n1_2to0_2" to="n0_2to0_1" fromLane="0" toLane="0" via=":n0_2_4_0" dir="r" state="M"/>
    <connection from="n1_2to0_2" to="n0_2to0_3" fromLane="1" toLane="0" via=":n0_2_5_0" dir="l" state="M"/>
    <connection from="n1_2to1_1" to="n1_1to2_1" fromLane="0" toLane="0" via=":n1_1_3_0" tl="n1_1" linkIndex="3" dir="r" state="o"/>
    <connection from="n1_2to1_1" to="n1_1to1_0" fromLane="0" toLane="0" via=":n1_1_4_0" tl="n1_1" linkIndex="4" dir="s" state="o"/>
    <connection from="n1_2to1_1" to="n1_1to0_1" fromLane="0" toLane="0" via=":n1_1_5_0" tl="n1_1" linkIndex="5" dir="l" state="o"/>
    <connection from="n1_2to1_3" to="n1_3to0_3" fromLane="0" toLane="0" via=":n1_3_6_0" tl="n1_3" linkIndex="6" dir="r" state="o"/>
    <connection from="n1_2to1_3" to="n1_3to1_4" fromLane="0" toLane="0" via=":n1_3_7_0" tl="n1_3" linkIndex="7" dir="s" state="o"/>
    <connection from="n1_2to1_3" to="n1_3to2_3" fromLane="0" toLane="0" via=":n1_3_8_0" tl="n1_3" linkIndex="8" dir="l" state="o"/>
    <connection from="n1_2to2_2" to="n2_2to2_3" fromLane="0" toLane="0" via=":n2_2_4_0" tl="n2_2" linkIndex="4" dir="r" state="o"/>
    <connection from="n1_2to2_2" to="n2_2to3_2" fromLane="0" toLane="0" via=":n2_2_5_0" tl="n2_2" linkIndex="5" dir="s" state="o"/>
    <connection from="n1_2to2_2" to="n2_2to3_2" fromLane="1" toLane="1" via=":n2_2_5_1" tl="n2_2" linkIndex="6" dir="s" state="o"/>
    <connection from="n1_2to2_2" to="n2_2to2_1" fromLane="1" toLane="1" via=":n2_2_7_0" tl="n2_2" linkIndex="7" dir="l" state="o"/>
    <connection from="n1_3to0_3" to="n0_3to0_2" fromLane="0" toLane="0" via=":n0_3_4_0" dir="r" state="m"/>
    <connection from="n1_3to0_3" to="n0_3to0_4" fromLane="0" toLane="0" via=":n0_3_5_0" dir="l" state="m"/>
    <connection from="n1_3to1_2" to="n1_2to2_2" fromLane="0" toLane="0" via=":n1_2_4_0" tl="n1_2" linkIndex="4" dir="r" state="o"/>
    <connection from="n1_3to1_2" to="n1_2to1_1" fromLane="0" toLane="0" via=":n1_2_5_0" tl="n1_2" linkIndex="5" dir="s" state="o"/>
    <connection from="n1_3to1_2" to="n1_2to0_2" fromLane="0" toLane="1" via=":n1_2_6_0" tl="n1_2" linkIndex="6" dir="l" state="o"/>
    <connection from="n1_3to1_4" to="n1_4to0_4" fromLane="0" toLane="0" via=":n1_4_4_0" dir="r" state="m"/>
    <connection from="n1_3to1_4" to="n1_4to2_4" fromLane="0" toLane="0" via=":n1_4_5_0" dir="l" state="m"/>
    <connection from="n1_3to2_3" to="n2_3to2_4" fromLane="0" toLane="0" via=":n2_3_7_0" tl="n2_3" linkIndex="7" dir="r" state="o"/>
    <connection from="n1_3to2_3" to="n2_3to3_3" fromLane="0" toLane="0" via=":n2_3_8_0" tl="n2_3" linkIndex="8" dir="s" state="o"/>
    <connection from="n1_3to2_3" to="n2_3to2_2" fromLane="0" toLane="1" via=":n2_3_9_0" tl="n2_3" linkIndex="9" dir="l" state="o"/>
    <connection from="n1_4to0_4" to="n0_4to0_3" fromLane="0" toLane="0" via=":n0_4_0_0" dir="r" state="M"/>
    <connection from="n1_4to1_3" to="n1_3to2_3" fromLane="0" toLane="0" via=":n1_3_0_0" tl="n1_3" linkIndex="0" dir="r" state="o"/>
    <connection from="n1_4to1_3" to="n1_3to1_2" fromLane="0" toLane="0" via=":n1_3_1_0" tl="n1_3" linkIndex="1" dir="s" state="o"/>
    <connection from="n1_4to1_3" to="n1_3to0_3" fromLane="0" toLane="0" via=":n1_3_2_0" tl="n1_3" linkIndex="2" dir="l" state="o"/>
    <connection from="n1_4to2_4" to="n2_4to3_4" fromLane="0" toLane="0" via=":n2_4_2_0" dir="s" state="m"/>
    <connection from="n1_4to2_4" to="n2_4to2_3" fromLane="0" toLane="1" via=":n2_4_3_0" dir="l" state="m"/>
    <connection from="n2_0to1_0" to="n1_0to0_0" fromLane="0" toLane="0" via=":n1_0_0_0" dir="s" state="M"/>
    <connection from="n2_0to1_0" to="n1_0to1_1" fromLane="0" toLane="0" via=":n1_0_1_0" dir="l" state="m"/>
    <connection from="n2_0to2_1" to="n2_1to1_1" fromLane="0" toLane="0" via=":n2_1_10_0" tl="n2_1" linkIndex="10" dir="r" state="O"/>
    <connection from="n2_0to2_1" to="n2_1to2_2" fromLane="0" toLane="0" via=":n2_1_11_0" tl="n2_1" linkIndex="11" dir="s" state="O"/>
    <connection from="n2_0to2_1" to="n2_1to2_2" fromLane="1" toLane="1" via=":n2_1_11_1" tl="n2_1" linkIndex="12" dir="s" state="O"/>
    <connection from="n2_0to2_1" to="n2_1to3_1" fromLane="1" toLane="0" via=":n2_1_13_0" tl="n2_1" linkIndex="13" dir="l" state="o"/>
    <connection from="n2_0to3_0" to="n3_0to3_1" fromLane="0" toLane="0" via=":n3_0_2_0" dir="r" state="M"/>
    <connection from="n2_0to3_0" to="n3_0to4_0" fromLane="0" toLane="0" via=":n3_0_3_0" dir="s" state="M"/>
    <connection from="n2_1to1_1" to="n1_1to1_0" fromLane="0" toLane="0" via=":n1_1_0_0" tl="n1_1" linkIndex="0" dir="r" state="O"/>
    <connection from="n2_1to1_1" to="n1_1to0_1" fromLane="0" toLane="0" via=":n1_1_1_0" tl="n1_1" linkIndex="1" dir="s" state="O"/>
    <connection from="n2_1to1_1" to="n1_1to1_2" fromLane="0" toLane="0" via=":n1_1_2_0" tl="n1_1" linkIndex="2" dir="l" state="o"/>
    <connection from="n2_1to2_0" to="n2_0to3_0" fromLane="0" toLane="0" via=":n2_0_2_0" dir="r" state="M"/>
    <connection from="n2_1to2_0" to="n2_0to1_0" fromLane="1" toLane="0" via=":n2_0_3_0" dir="l" state="M"/>
    <connection from="n2_1to2_2" to="n2_2to1_2" fromLane="0" toLane="0" via=":n2_2_8_0" tl="n2_2" linkIndex="8" dir="r" state="O"/>
    <connection from="n2_1to2_2" to="n2_2to2_3" fromLane="0" toLane="0" via=":n2_2_9_0" tl="n2_2" linkIndex="9" dir="s" state="O"/>
    <connection from="n2_1to2_2" to="n2_2to2_3" fromLane="1" toLane="1" via=":n2_2_9_1" tl="n2_2" linkIndex="10" dir="s" state="O"/>
    <connection from="n2_1to2_2" to="n2_2to3_2" fromLane="1" toLane="1" via=":n2_2_11_0" tl="n2_2" linkIndex="11" dir="l" state="o"/>
    <connection from="n2_1to3_1" to="n3_1to3_2" fromLane="0" toLane="0" via=":n3_1_3_0" tl="n3_1" linkIndex="3" dir="r" state="O"/>
    <connection from="n2_1to3_1" to="n3_1to4_1" fromLane="0" toLane="0" via=":n3_1_4_0" tl="n3_1" linkIndex="4" dir="s" state="O"/>
    <connection from="n2_1to3_1" to="n3_1to3_0" fromLane="0" toLane="0" via=":n3_1_5_0" tl="n3_1" linkIndex="5" dir="l" state="o"/>
    <connection from="n2_2to1_2" to="n1_2to1_1" fromLane="0" toLane="0" via=":n1_2_0_0" tl="n1_2" linkIndex="0" dir="r" state="O"/>
    <connection from="n2_2to1_2" to="n1_2to0_2" fromLane="0" toLane="0" via=":n1_2_1_0" tl="n1_2" linkIndex="1" dir="s" state="O"/>
    <connection from="n2_2to1_2" to="n1_2to0_2" fromLane="1" toLane="1" via=":n1_2_1_1" tl="n1_2" linkIndex="2" dir="s" state="O"/>
    <connection from="n2_2to1_2" to="n1_2to1_3" fromLane="1" toLane="0" via=":n1_2_3_0" tl="n1_2" linkIndex="3" dir="l" state="o"/>
    <connection from="n2_2to2_1" to="n2_1to3_1" fromLane="0" toLane="0" via=":n2_1_3_0" tl="n2_1" linkIndex="3" dir="r" state="O"/>
    <connection from="n2_2to2_1" to="n2_1to2_0" fromLane="0" toLane="0" via=":n2_1_4_0" tl="n2_1" linkIndex="4" dir="s" state="O"/>
    <connection from="n2_2to2_1" to="n2_1to2_0" fromLane="1" toLane="1" via=":n2_1_4_1" tl="n2_1" linkIndex="5" dir="s" state="O"/>
    <connection from="n2_2to2_1" to="n2_1to1_1" fromLane="1" toLane="0" via=":n2_1_6_0" tl="n2_1" linkIndex="6" dir="l" state="o"/>
    <connection from="n2_2to2_3" to="n2_3to1_3" fromLane="0" toLane="0" via=":n2_3_10_0" tl="n2_3" linkIndex="10" dir="r" state="O"/>
    <connection from="n2_2to2_3" to="n2_3to2_4" fromLane="0" toLane="0" via=":n2_3_11_0" tl="n2_3" linkIndex="11" dir="s" state="O"/>
    <connection from="n2_2to2_3" to="n2_3to2_4" fromLane="1" toLane="1" via=":n2_3_11_1" tl="n2_3" linkIndex="12" dir="s" state="O"/>
    <connection from="n2_2to2_3" to="n2_3to3_3" fromLane="1" toLane="0" via=":n2_3_13_0" tl="n2_3" linkIndex="13" dir="l" state="o"/>
    <connection from="n2_2to3_2" to="n3_2to3_3" fromLane="0" toLane="0" via=":n3_2_3_0" tl="n3_2" linkIndex="3" dir="r" state="O"/>
    <connection from="n2_2to3_2" to="n3_2to4_2" fromLane="0" toLane="0" via=":n3_2_4_0" tl="n3_2" linkIndex="4" dir="s" state="O"/>
    <connection from="n2_2to3_2" to="n3_2to4_2" fromLane="1" toLane="1" via=":n3_2_4_1" tl="n3_2" linkIndex="5" dir="s" state="O"/>
    <connection from="n2_2to3_2" to="n3_2to3_1" fromLane="1" toLane="0" via=":n3_2_6_0" tl="n3_2" linkIndex="6" dir="l" state="o"/>
    <connection from="n2_3to1_3" to="n1_3to1_2" fromLane="0" toLane="0" via=":n1_3_9_0" tl="n1_3" linkIndex="9" dir="r" state="O"/>
    <connection from="n2_3to1_3" to="n1_3to0_3" fromLane="0" toLane="0" via=":n1_3_10_0" tl="n1_3" linkIndex="10" dir="s" state="O"/>
    <connection from="n2_3to1_3" to="n1_3to1_4" fromLane="0" toLane="0" via=":n1_3_11_0" tl="n1_3" linkIndex="11" dir="l" state="o"/>
    <connection from="n2_3to2_2" to="n2_2to3_2" fromLane="0" toLane="0" via=":n2_2_0_0" tl="n2_2" linkIndex="0" dir="r" state="O"/>
    <connection from="n2_3to2_2" to="n2_2to2_1" fromLane="0" toLane="0" via=":n2_2_1_0" tl="n2_2" linkIndex="1" dir="s" state="O"/>
    <connection from="n2_3to2_2" to="n2_2to2_1" fromLane="1" toLane="1" via=":n2_2_1_1" tl="n2_2" linkIndex="2" dir="s" state="O"/>
    <connection from="n2_3to2_2" to="n2_2to1_2" fromLane="1" toLane="1" via=":n2_2_3_0" tl="n2_2" linkIndex="3" dir="l" state="o"/>
    <connection from="n2_3to2_4" to="n2_4to1_4" fromLane="0" toLane="0" via=":n2_4_4_0" dir="r" state="M"/>
    <connection from="n2_3to2_4" to="n2_4to3_4" fromLane="1" toLane="0" via=":n2_4_5_0" dir="l" state="M"/>
    <connection from="n2_3to3_3" to="n3_3to3_4" fromLane="0" toLane="0" via=":n3_3_3_0" tl="n3_3" linkIndex="3" dir="r" state="o"/>
    <connection from="n2_3to3_3" to="n3_3to4_3" fromLane="0" toLane="0" via=":n3_3_4_0" tl="n3_3" linkIndex="4" dir="s" state="o"/>
    <connection from="n2_3to3_3" to="n3_3to3_2" fromLane="0" toLane="0" via=":n3_3_5_0" tl="n3_3" linkIndex="5" dir="l" state="o"/>
    <connection from="n2_4to1_4" to="n1_4to1_3" fromLane="0" toLane="0" via=":n1_4_0_0" dir="r" state="M"/>
    <connection from="n2_4to1_4" to="n1_4to0_4" fromLane="0" toLane="0" via=":n1_4_1_0" dir="s" state="M"/>
    <connection from="n2_4to2_3" to="n2_3to3_3" fromLane="0" toLane="0" via=":n2_3_3_0" tl="n2_3" linkIndex="3" dir="r" state="O"/>
    <connection from="n2_4to2_3" to="n2_3to2_2" fromLane="0" toLane="0" via=":n2_3_4_0" tl="n2_3" linkIndex="4" dir="s" state="O"/>
    <connection from="n2_4to2_3" to="n2_3to2_2" fromLane="1" toLane="1" via=":n2_3_4_1" tl="n2_3" linkIndex="5" dir="s" state="O"/>
    <connection from="n2_4to2_3" to="n2_3to1_3" fromLane="1" toLane="0" via=":n2_3_6_0" tl="n2_3" linkIndex="6" dir="l" state="o"/>
    <connection from="n2_4to3_4" to="n3_4to4_4" fromLane="0" toLane="0" via=":n3_4_0_0" dir="s" state="M"/>
    <connection from="n2_4to3_4" to="n3_4to3_3" fromLane="0" toLane="0" via=":n3_4_1_0" dir="l" state="m"/>
    <connection from="n3_0to2_0" to="n2_0to1_0" fromLane="0" toLane="0" via=":n2_0_0_0" dir="s" state="m"/>
    <connection from="n3_0to2_0" to="n2_0to2_1" fromLane="0" toLane="1" via=":n2_0_1_0" dir="l" state="m"/>
    <connection from="n3_0to3_1" to="n3_1to2_1" fromLane="0" toLane="0" via=":n3_1_6_0" tl="n3_1" linkIndex="6" dir="r" state="o"/>
    <connection from="n3_0to3_1" to="n3_1to3_2" fromLane="0" toLane="0" via=":n3_1_7_0" tl="n3_1" linkIndex="7" dir="s" state="o"/>
    <connection from="n3_0to3_1" to="n3_1to4_1" fromLane="0" toLane="0" via=":n3_1_8_0" tl="n3_1" linkIndex="8" dir="l" state="o"/>
    <connection from="n3_0to4_0" to="n4_0to4_1" fromLane="0" toLane="0" via=":n4_0_1_0" dir="r" state="M"/>
    <connection from="n3_1to2_1" to="n2_1to2_0" fromLane="0" toLane="0" via=":n2_1_0_0" tl="n2_1" linkIndex="0" dir="r" state="o"/>
    <connection from="n3_1to2_1" to="n2_1to1_1" fromLane="0" toLane="0" via=":n2_1_1_0" tl="n2_1" linkIndex="1" dir="s" state="o"/>
    <connection from="n3_1to2_1" to="n2_1to2_2" fromLane="0" toLane="1" via=":n2_1_2_0" tl="n2_1" linkIndex="2" dir="l" state="o"/>
    <connection from="n3_1to3_0" to="n3_0to4_0" fromLane="0" toLane="0" via=":n3_0_0_0" dir="r" state="m"/>
    <connection from="n3_1to3_0" to="n3_0to2_0" fromLane="0" toLane="0" via=":n3_0_1_0" dir="l" state="m"/>
    <connection from="n3_1to3_2" to="n3_2to2_2" fromLane="0" toLane="0" via=":n3_2_7_0" tl="n3_2" linkIndex="7" dir="r" state="o"/>
    <connection from="n3_1to3_2" to="n3_2to3_3" fromLane="0" toLane="0" via=":n3_2_8_0" tl="n3_2" linkIndex="8" dir="s" state="o"/>
    <connection from="n3_1to3_2" to="n3_2to4_2" fromLane="0" toLane="1" via=":n3_2_9_0" tl="n3_2" linkIndex="9" dir="l" state="o"/>
    <connection from="n3_1to4_1" to="n4_1to4_2" fromLane="0" toLane="0" via=":n4_1_2_0" dir="r" state="m"/>
    <connection from="n3_1to4_1" to="n4_1to4_0" fromLane="0" toLane="0" via=":n4_1_3_0" dir="l" state="m"/>
    <connection from="n3_2to2_2" to="n2_2to2_1" fromLane="0" toLane="0" via=":n2_2_12_0" tl="n2_2" linkIndex="12" dir="r" state="o"/>
    <connection from="n3_2to2_2" to="n2_2to1_2" fromLane="0" toLane="0" via=":n2_2_13_0" tl="n2_2" linkIndex="13" dir="s" state="o"/>
    <connection from="n3_2to2_2" to="n2_2to1_2" fromLane="1" toLane="1" via=":n2_2_13_1" tl="n2_2" linkIndex="14" dir="s" state="o"/>
    <connection from="n3_2to2_2" to="n2_2to2_3" fromLane="1" toLane="1" via=":n2_2_15_0" tl="n2_2" linkIndex="15" dir="l" state="o"/>
    <connection from="n3_2to3_1" to="n3_1to4_1" fromLane="0" toLane="0" via=":n3_1_0_0" tl="n3_1" linkIndex="0" dir="r" state="o"/>
    <connection from="n3_2to3_1" to="n3_1to3_0" fromLane="0" toLane="0" via=":n3_1_1_0" tl="n3_1" linkIndex="1" dir="s" state="o"/>
    <connection from="n3_2to3_1" to="n3_1to2_1" fromLane="0" toLane="0" via=":n3_1_2_0" tl="n3_1" linkIndex="2" dir="l" state="o"/>
    <connection from="n3_2to3_3" to="n3_3to2_3" fromLane="0" toLane="0" via=":n3_3_6_0" tl="n3_3" linkIndex="6" dir="r" state="O"/>
    <connection from="n3_2to3_3" to="n3_3to3_4" fromLane="0" toLane="0" via=":n3_3_7_0" tl="n3_3" linkIndex="7" dir="s" state="O"/>
    <connection from="n3_2to3_3" to="n3_3to4_3" fromLane="0" toLane="0" via=":n3_3_8_0" tl="n3_3" linkIndex="8" dir="l" state="o"/>
    <connection from="n3_2to4_2" to="n4_2to4_3" fromLane="0" toLane="0" via=":n4_2_2_0" dir="r" state="M"/>
    <connection from="n3_2to4_2" to="n4_2to4_1" fromLane="1" toLane="0" via=":n4_2_3_0" dir="l" state="M"/>
    <connection from="n3_3to2_3" to="n2_3to2_2" fromLane="0" toLane="0" via=":n2_3_0_0" tl="n2_3" linkIndex="0" dir="r" state="o"/>
    <connection from="n3_3to2_3" to="n2_3to1_3" fromLane="0" toLane="0" via=":n2_3_1_0" tl="n2_3" linkIndex="1" dir="s" state="o"/>
    <connection from="n3_3to2_3" to="n2_3to2_4" fromLane="0" toLane="1" via=":n2_3_2_0" tl="n2_3" linkIndex="2" dir="l" state="o"/>
    <connection from="n3_3to3_2" to="n3_2to4_2" fromLane="0" toLane="0" via=":n3_2_0_0" tl="n3_2" linkIndex="0" dir="r" state="o"/>
    <connection from="n3_3to3_2" to="n3_2to3_1" fromLane="0" toLane="0" via=":n3_2_1_0" tl="n3_2" linkIndex="1" dir="s" state="o"/>
    <connection from="n3_3to3_2" to="n3_2to2_2" fromLane="0" toLane="1" via=":n3_2_2_0" tl="n3_2" linkIndex="2" dir="l" state="o"/>
    <connection from="n3_3to3_4" to="n3_4to2_4" fromLane="0" toLane="0" via=":n3_4_2_0" dir="r" state="m"/>
    <connection from="n3_3to3_4" to="n3_4to4_4" fromLane="0" toLane="0" via=":n3_4_3_0" dir="l" state="m"/>
    <connection from="n3_3to4_3" to="n4_3to4_4" fromLane="0" toLane="0" via=":n4_3_2_0" dir="r" state="m"/>
    <connection from="n3_3to4_3" to="n4_3to4_2" fromLane="0" toLane="0" via=":n4_3_3_0" dir="l" state="m"/>
    <connection from="n3_4to2_4" to="n2_4to2_3" fromLane="0" toLane="0" via=":n2_4_0_0" dir="r" state="M"/>
    <connection from="n3_4to2_4" to="n2_4to1_4" fromLane="0" toLane="0" via=":n2_4_1_0" dir="s" state="m"/>
    <connection from="n3_4to3_3" to="n3_3to4_3" fromLane="0" toLane="0" via=":n3_3_0_0" tl="n3_3" linkIndex="0" dir="r" state="O"/>
    <connection from="n3_4to3_3" to="n3_3to3_2" fromLane="0" toLane="0" via=":n3_3_1_0" tl="n3_3" linkIndex="1" dir="s" state="O"/>
    <connection from="n3_4to3_3" to="n3_3to2_3" fromLane="0" toLane="0" via=":n3_3_2_0" tl="n3_3" linkIndex="2" dir="l" state="o"/>
    <connection from="n3_4to4_4" to="n4_4to4_3" fromLane="0" toLane="0" via=":n4_4_0_0" dir="l" state="M"/>
    <connection from="n4_0to3_0" to="n3_0to2_0" fromLane="0" toLane="0" via=":n3_0_4_0" dir="s" state="M"/>
    <connection from="n4_0to3_0" to="n3_0to3_1" fromLane="0" toLane="0" via=":n3_0_5_0" dir="l" state="m"/>
    <connection from="n4_0to4_1" to="n4_1to3_1" fromLane="0" toLane="0" via=":n4_1_4_0" dir="r" state="M"/>
    <connection from="n4_0to4_1" to="n4_1to4_2" fromLane="0" toLane="0" via=":n4_1_5_0" dir="s" state="M"/>
    <connection from="n4_1to3_1" to="n3_1to3_0" fromLane="0" toLane="0" via=":n3_1_9_0" tl="n3_1" linkIndex="9" dir="r" state="O"/>
    <connection from="n4_1to3_1" to="n3_1to2_1" fromLane="0" toLane="0" via=":n3_1_10_0" tl="n3_1" linkIndex="10" dir="s" state="O"/>
    <connection from="n4_1to3_1" to="n3_1to3_2" fromLane="0" toLane="0" via=":n3_1_11_0" tl="n3_1" linkIndex="11" dir="l" state="o"/>
    <connection from="n4_1to4_0" to="n4_0to3_0" fromLane="0" toLane="0" via=":n4_0_0_0" dir="l" state="M"/>
    <connection from="n4_1to4_2" to="n4_2to3_2" fromLane="0" toLane="0" via=":n4_2_4_0" dir="r" state="M"/>
    <connection from="n4_1to4_2" to="n4_2to4_3" fromLane="0" toLane="0" via=":n4_2_5_0" dir="s" state="m"/>
    <connection from="n4_2to3_2" to="n3_2to3_1" fromLane="0" toLane="0" via=":n3_2_10_0" tl="n3_2" linkIndex="10" dir="r" state="O"/>
    <connection from="n4_2to3_2" to="n3_2to2_2" fromLane="0" toLane="0" via=":n3_2_11_0" tl="n3_2" linkIndex="11" dir="s" state="O"/>
    <connection from="n4_2to3_2" to="n3_2to2_2" fromLane="1" toLane="1" via=":n3_2_11_1" tl="n3_2" linkIndex="12" dir="s" state="O"/>
    <connection from="n4_2to3_2" to="n3_2to3_3" fromLane="1" toLane="0" via=":n3_2_13_0" tl="n3_2" linkIndex="13" dir="l" state="o"/>
    <connection from="n4_2to4_1" to="n4_1to4_0" fromLane="0" toLane="0" via=":n4_1_0_0" dir="s" state="M"/>
    <connection from="n4_2to4_1" to="n4_1to3_1" fromLane="0" toLane="0" via=":n4_1_1_0" dir="l" state="m"/>
    <connection from="n4_2to4_3" to="n4_3to3_3" fromLane="0" toLane="0" via=":n4_3_4_0" dir="r" state="M"/>
    <connection from="n4_2to4_3" to="n4_3to4_4" fromLane="0" toLane="0" via=":n4_3_5_0" dir="s" state="M"/>
    <connection from="n4_3to3_3" to="n3_3to3_2" fromLane="0" toLane="0" via=":n3_3_9_0" tl="n3_3" linkIndex="9" dir="r" state="o"/>
    <connection from="n4_3to3_3" to="n3_3to2_3" fromLane="0" toLane="0" via=":n3_3_10_0" tl="n3_3" linkIndex="10" dir="s" state="o"/>
    <connection from="n4_3to3_3" to="n3_3to3_4" fromLane="0" toLane="0" via=":n3_3_11_0" tl="n3_3" linkIndex="11" dir="l" state="o"/>
    <connection from="n4_3to4_2" to="n4_2to4_1" fromLane="0" toLane="0" via=":n4_2_0_0" dir="s" state="m"/>
    <connection from="n4_3to4_2" to="n4_2to3_2" fromLane="0" toLane="1" via=":n4_2_1_0" dir="l" state="m"/>
    <connection from="n4_3to4_4" to="n4_4to3_4" fromLane="0" toLane="0" via=":n4_4_1_0" dir="r" state="M"/>
    <connection from="n4_4to3_4" to="n3_4to3_3" fromLane="0" toLane="0" via=":n3_4_4_0" dir="r" state="M"/>
    <connection from="n4_4to3_4" to="n3_4to2_4" fromLane="0" toLane="0" via=":n3_4_5_0" dir="s" state="M"/>
    <connection from="n4_4to4_3" to="n4_3to4_2" fromLane="0" toLane="0" via=":n4_3_0_0" dir="s" state="M"/>
    <connection from="n4_4to4_3" to="n4_3to3_3" fromLane="0" toLane="0" via=":n4_3_1_0" dir="l" state="m"/>

    <connection from=":n0_0_0" to="n0_0to1_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_0_1" to="n0_0to0_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_1_0" to="n0_1to1_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_1_1" to="n0_1to0_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_1_2" to="n0_1to0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_1_3" to="n0_1to1_1" fromLane="0" toLane="0" via=":n0_1_6_0" dir="l" state="m"/>
    <connection from=":n0_1_6" to="n0_1to1_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_1_4" to="n0_1to0_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_1_5" to="n0_1to0_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_2_0" to="n0_2to1_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_2_1" to="n0_2to0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_2_2" to="n0_2to0_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_2_3" to="n0_2to1_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n0_2_4" to="n0_2to0_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_2_5" to="n0_2to0_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_3_0" to="n0_3to1_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_3_1" to="n0_3to0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_3_2" to="n0_3to0_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_3_3" to="n0_3to1_3" fromLane="0" toLane="0" via=":n0_3_6_0" dir="l" state="m"/>
    <connection from=":n0_3_6" to="n0_3to1_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_3_4" to="n0_3to0_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_3_5" to="n0_3to0_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_4_0" to="n0_4to0_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_4_1" to="n0_4to1_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_0_0" to="n1_0to0_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_0_1" to="n1_0to1_1" fromLane="0" toLane="0" via=":n1_0_6_0" dir="l" state="m"/>
    <connection from=":n1_0_6" to="n1_0to1_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_0_2" to="n1_0to2_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_0_3" to="n1_0to0_0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_0_4" to="n1_0to1_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_0_5" to="n1_0to2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_1_0" to="n1_1to1_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_1_1" to="n1_1to0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_1_2" to="n1_1to1_2" fromLane="0" toLane="0" via=":n1_1_12_0" dir="l" state="m"/>
    <connection from=":n1_1_12" to="n1_1to1_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_1_3" to="n1_1to2_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_1_4" to="n1_1to1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_1_5" to="n1_1to0_1" fromLane="0" toLane="0" via=":n1_1_13_0" dir="l" state="m"/>
    <connection from=":n1_1_13" to="n1_1to0_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_1_6" to="n1_1to1_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_1_7" to="n1_1to2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_1_8" to="n1_1to1_0" fromLane="0" toLane="0" via=":n1_1_14_0" dir="l" state="m"/>
    <connection from=":n1_1_14" to="n1_1to1_0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_1_9" to="n1_1to0_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_1_10" to="n1_1to1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_1_11" to="n1_1to2_1" fromLane="0" toLane="0" via=":n1_1_15_0" dir="l" state="m"/>
    <connection from=":n1_1_15" to="n1_1to2_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_2_0" to="n1_2to1_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_2_1" to="n1_2to0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_2_1" to="n1_2to0_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_2_3" to="n1_2to1_3" fromLane="0" toLane="0" via=":n1_2_14_0" dir="l" state="m"/>
    <connection from=":n1_2_14" to="n1_2to1_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_2_4" to="n1_2to2_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_2_5" to="n1_2to1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_2_6" to="n1_2to0_2" fromLane="0" toLane="1" via=":n1_2_15_0" dir="l" state="m"/>
    <connection from=":n1_2_15" to="n1_2to0_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_2_7" to="n1_2to1_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_2_8" to="n1_2to2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_2_8" to="n1_2to2_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_2_10" to="n1_2to1_1" fromLane="0" toLane="0" via=":n1_2_16_0" dir="l" state="m"/>
    <connection from=":n1_2_16" to="n1_2to1_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_2_11" to="n1_2to0_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_2_12" to="n1_2to1_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_2_13" to="n1_2to2_2" fromLane="0" toLane="1" via=":n1_2_17_0" dir="l" state="m"/>
    <connection from=":n1_2_17" to="n1_2to2_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_3_0" to="n1_3to2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_3_1" to="n1_3to1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_3_2" to="n1_3to0_3" fromLane="0" toLane="0" via=":n1_3_12_0" dir="l" state="m"/>
    <connection from=":n1_3_12" to="n1_3to0_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_3_3" to="n1_3to1_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_3_4" to="n1_3to2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_3_5" to="n1_3to1_2" fromLane="0" toLane="0" via=":n1_3_13_0" dir="l" state="m"/>
    <connection from=":n1_3_13" to="n1_3to1_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_3_6" to="n1_3to0_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_3_7" to="n1_3to1_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_3_8" to="n1_3to2_3" fromLane="0" toLane="0" via=":n1_3_14_0" dir="l" state="m"/>
    <connection from=":n1_3_14" to="n1_3to2_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_3_9" to="n1_3to1_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_3_10" to="n1_3to0_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_3_11" to="n1_3to1_4" fromLane="0" toLane="0" via=":n1_3_15_0" dir="l" state="m"/>
    <connection from=":n1_3_15" to="n1_3to1_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_4_0" to="n1_4to1_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_4_1" to="n1_4to0_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_4_2" to="n1_4to2_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_4_3" to="n1_4to1_3" fromLane="0" toLane="0" via=":n1_4_6_0" dir="l" state="m"/>
    <connection from=":n1_4_6" to="n1_4to1_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_4_4" to="n1_4to0_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_4_5" to="n1_4to2_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_0_0" to="n2_0to1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_0_1" to="n2_0to2_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_0_2" to="n2_0to3_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_0_3" to="n2_0to1_0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_0_4" to="n2_0to2_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_0_5" to="n2_0to3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_1_0" to="n2_1to2_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_1_1" to="n2_1to1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_1_2" to="n2_1to2_2" fromLane="0" toLane="1" via=":n2_1_14_0" dir="l" state="m"/>
    <connection from=":n2_1_14" to="n2_1to2_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_1_3" to="n2_1to3_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_1_4" to="n2_1to2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_1_4" to="n2_1to2_0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_1_6" to="n2_1to1_1" fromLane="0" toLane="0" via=":n2_1_15_0" dir="l" state="m"/>
    <connection from=":n2_1_15" to="n2_1to1_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_1_7" to="n2_1to2_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_1_8" to="n2_1to3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_1_9" to="n2_1to2_0" fromLane="0" toLane="1" via=":n2_1_16_0" dir="l" state="m"/>
    <connection from=":n2_1_16" to="n2_1to2_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_1_10" to="n2_1to1_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_1_11" to="n2_1to2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_1_11" to="n2_1to2_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_1_13" to="n2_1to3_1" fromLane="0" toLane="0" via=":n2_1_17_0" dir="l" state="m"/>
    <connection from=":n2_1_17" to="n2_1to3_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_2_0" to="n2_2to3_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_2_1" to="n2_2to2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_2_1" to="n2_2to2_1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_2_3" to="n2_2to1_2" fromLane="0" toLane="1" via=":n2_2_16_0" dir="l" state="m"/>
    <connection from=":n2_2_16" to="n2_2to1_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_2_4" to="n2_2to2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_2_5" to="n2_2to3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_2_5" to="n2_2to3_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_2_7" to="n2_2to2_1" fromLane="0" toLane="1" via=":n2_2_17_0" dir="l" state="m"/>
    <connection from=":n2_2_17" to="n2_2to2_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_2_8" to="n2_2to1_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_2_9" to="n2_2to2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_2_9" to="n2_2to2_3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_2_11" to="n2_2to3_2" fromLane="0" toLane="1" via=":n2_2_18_0" dir="l" state="m"/>
    <connection from=":n2_2_18" to="n2_2to3_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_2_12" to="n2_2to2_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_2_13" to="n2_2to1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_2_13" to="n2_2to1_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_2_15" to="n2_2to2_3" fromLane="0" toLane="1" via=":n2_2_19_0" dir="l" state="m"/>
    <connection from=":n2_2_19" to="n2_2to2_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_3_0" to="n2_3to2_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_3_1" to="n2_3to1_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_3_2" to="n2_3to2_4" fromLane="0" toLane="1" via=":n2_3_14_0" dir="l" state="m"/>
    <connection from=":n2_3_14" to="n2_3to2_4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_3_3" to="n2_3to3_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_3_4" to="n2_3to2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_3_4" to="n2_3to2_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_3_6" to="n2_3to1_3" fromLane="0" toLane="0" via=":n2_3_15_0" dir="l" state="m"/>
    <connection from=":n2_3_15" to="n2_3to1_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_3_7" to="n2_3to2_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_3_8" to="n2_3to3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_3_9" to="n2_3to2_2" fromLane="0" toLane="1" via=":n2_3_16_0" dir="l" state="m"/>
    <connection from=":n2_3_16" to="n2_3to2_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_3_10" to="n2_3to1_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_3_11" to="n2_3to2_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_3_11" to="n2_3to2_4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_3_13" to="n2_3to3_3" fromLane="0" toLane="0" via=":n2_3_17_0" dir="l" state="m"/>
    <connection from=":n2_3_17" to="n2_3to3_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_4_0" to="n2_4to2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_4_1" to="n2_4to1_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_4_2" to="n2_4to3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_4_3" to="n2_4to2_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_4_4" to="n2_4to1_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_4_5" to="n2_4to3_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_0_0" to="n3_0to4_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_0_1" to="n3_0to2_0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_0_2" to="n3_0to3_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_0_3" to="n3_0to4_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0_4" to="n3_0to2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0_5" to="n3_0to3_1" fromLane="0" toLane="0" via=":n3_0_6_0" dir="l" state="m"/>
    <connection from=":n3_0_6" to="n3_0to3_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_1_0" to="n3_1to4_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_1_1" to="n3_1to3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_1_2" to="n3_1to2_1" fromLane="0" toLane="0" via=":n3_1_12_0" dir="l" state="m"/>
    <connection from=":n3_1_12" to="n3_1to2_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_1_3" to="n3_1to3_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_1_4" to="n3_1to4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_1_5" to="n3_1to3_0" fromLane="0" toLane="0" via=":n3_1_13_0" dir="l" state="m"/>
    <connection from=":n3_1_13" to="n3_1to3_0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_1_6" to="n3_1to2_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_1_7" to="n3_1to3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_1_8" to="n3_1to4_1" fromLane="0" toLane="0" via=":n3_1_14_0" dir="l" state="m"/>
    <connection from=":n3_1_14" to="n3_1to4_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_1_9" to="n3_1to3_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_1_10" to="n3_1to2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_1_11" to="n3_1to3_2" fromLane="0" toLane="0" via=":n3_1_15_0" dir="l" state="m"/>
    <connection from=":n3_1_15" to="n3_1to3_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_2_0" to="n3_2to4_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_2_1" to="n3_2to3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_2_2" to="n3_2to2_2" fromLane="0" toLane="1" via=":n3_2_14_0" dir="l" state="m"/>
    <connection from=":n3_2_14" to="n3_2to2_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n3_2_3" to="n3_2to3_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_2_4" to="n3_2to4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_2_4" to="n3_2to4_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_2_6" to="n3_2to3_1" fromLane="0" toLane="0" via=":n3_2_15_0" dir="l" state="m"/>
    <connection from=":n3_2_15" to="n3_2to3_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_2_7" to="n3_2to2_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_2_8" to="n3_2to3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_2_9" to="n3_2to4_2" fromLane="0" toLane="1" via=":n3_2_16_0" dir="l" state="m"/>
    <connection from=":n3_2_16" to="n3_2to4_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n3_2_10" to="n3_2to3_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_2_11" to="n3_2to2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_2_11" to="n3_2to2_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_2_13" to="n3_2to3_3" fromLane="0" toLane="0" via=":n3_2_17_0" dir="l" state="m"/>
    <connection from=":n3_2_17" to="n3_2to3_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_3_0" to="n3_3to4_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_3_1" to="n3_3to3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_3_2" to="n3_3to2_3" fromLane="0" toLane="0" via=":n3_3_12_0" dir="l" state="m"/>
    <connection from=":n3_3_12" to="n3_3to2_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_3_3" to="n3_3to3_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_3_4" to="n3_3to4_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_3_5" to="n3_3to3_2" fromLane="0" toLane="0" via=":n3_3_13_0" dir="l" state="m"/>
    <connection from=":n3_3_13" to="n3_3to3_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_3_6" to="n3_3to2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_3_7" to="n3_3to3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_3_8" to="n3_3to4_3" fromLane="0" toLane="0" via=":n3_3_14_0" dir="l" state="m"/>
    <connection from=":n3_3_14" to="n3_3to4_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_3_9" to="n3_3to3_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_3_10" to="n3_3to2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_3_11" to="n3_3to3_4" fromLane="0" toLane="0" via=":n3_3_15_0" dir="l" state="m"/>
    <connection from=":n3_3_15" to="n3_3to3_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_4_0" to="n3_4to4_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_4_1" to="n3_4to3_3" fromLane="0" toLane="0" via=":n3_4_6_0" dir="l" state="m"/>
    <connection from=":n3_4_6" to="n3_4to3_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_4_2" to="n3_4to2_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_4_3" to="n3_4to4_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_4_4" to="n3_4to3_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_4_5" to="n3_4to2_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_0_0" to="n4_0to3_0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_0_1" to="n4_0to4_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_1_0" to="n4_1to4_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_1_1" to="n4_1to3_1" fromLane="0" toLane="0" via=":n4_1_6_0" dir="l" state="m"/>
    <connection from=":n4_1_6" to="n4_1to3_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_1_2" to="n4_1to4_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_1_3" to="n4_1to4_0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_1_4" to="n4_1to3_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_1_5" to="n4_1to4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_2_0" to="n4_2to4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_2_1" to="n4_2to3_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n4_2_2" to="n4_2to4_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_2_3" to="n4_2to4_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_2_4" to="n4_2to3_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_2_5" to="n4_2to4_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_3_0" to="n4_3to4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_3_1" to="n4_3to3_3" fromLane="0" toLane="0" via=":n4_3_6_0" dir="l" state="m"/>
    <connection from=":n4_3_6" to="n4_3to3_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_3_2" to="n4_3to4_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_3_3" to="n4_3to4_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_3_4" to="n4_3to3_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_3_5" to="n4_3to4_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_4_0" to="n4_4to4_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_4_1" to="n4_4to3_4" fromLane="0" toLane="0" dir="r" state="M"/>

</net>
