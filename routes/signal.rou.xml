<?xml version="1.0" encoding="UTF-8"?>
<!-- Curvy approach to a signalised crossing: the ego enters at 10 m/s, takes three
     R = 50 m bends and reaches the stop line of junction "crossing" (291 m ahead) after
     its green ended at t = 15 s: it meets yellow, then red, and must stop until t = 40 s.
     A light flow crosses from north to south while the ego waits. -->
<routes>
    <!-- Same ego as routes/uturn.rou.xml (see routes/README.md for the choices). -->
    <vType id="ego_type" vClass="passenger" length="5" width="1.8" minGap="2.5"
           accel="2.0" decel="4.0" emergencyDecel="9" sigma="0" tau="1"
           speedFactor="1" speedDev="0" maxSpeed="30"/>
    <vType id="car" vClass="passenger" length="4.5" width="1.8"/>
    <route id="ego_route" edges="approach exit"/>
    <route id="cross_route" edges="cross_in cross_out"/>
    <vehicle id="ego" type="ego_type" route="ego_route" depart="0" departLane="0"
             departPos="0" departSpeed="10">
        <param key="inlane.vref" value="13.89"/>
    </vehicle>
    <flow id="cross" type="car" route="cross_route" begin="0" end="120" period="5"
          departLane="best" departSpeed="max"/>
</routes>
