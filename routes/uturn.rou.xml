<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's U-turn: the ego enters at s = 0 at 15 m/s; the planner's v_ref is 20 m/s.
     s is the ego's front-bumper lane position on edge "uturn" (150 m); the run-out lets the
     run end 150 m after the U-turn (arrivalPos). -->
<routes>
    <!-- Ego: deterministic (sigma 0, speedFactor 1, speedDev 0); accel/decel at least the
         planner's bounds (2 and 4 m/s2) and emergencyDecel 9 so SUMO never clips a plan.
         maxSpeed is the paper's velocity bound. -->
    <vType id="ego_type" vClass="passenger" length="5" width="1.8" minGap="2.5"
           accel="2.0" decel="4.0" emergencyDecel="9" sigma="0" tau="1"
           speedFactor="1" speedDev="0" maxSpeed="30"/>
    <route id="ego_route" edges="uturn runout"/>
    <vehicle id="ego" type="ego_type" route="ego_route" depart="0" departLane="0"
             departPos="0" departSpeed="15" arrivalPos="150">
        <param key="inlane.vref" value="20"/>
    </vehicle>
</routes>
