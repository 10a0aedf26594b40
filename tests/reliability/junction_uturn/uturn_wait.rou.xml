<?xml version="1.0" encoding="UTF-8"?>
<!-- The soak's collision (README, Reliability, "Soak") in isolation: osm-town's junction
     1560223636, where a U-turn from 142575704#11 (link 15, minor) waits at its internal
     junction point :1560223636_21_0 for the left turn from -38159999#5 (link 10, which
     has priority) and merges behind it into -142575704#11. The wait point lies so close
     to the left turn's path that SUMO's junction collision check finds every left turner
     passing a waiting U-turner in it: l0 makes u wait, then the ego turns left past it.
     SUMO-driven (controller sumo) or planner-driven, the ego collides with u the same way. -->
<routes>
    <vType id="car" vClass="passenger"/>
    <route id="left" edges="-38159999#6 -38159999#5 -142575704#11 -142575704#9"/>
    <route id="uturn" edges="142575704#11 -142575704#11"/>
    <vehicle id="l0" type="car" route="left" depart="0" departLane="1" departSpeed="max"/>
    <vehicle id="u" type="car" route="uturn" depart="0" departLane="1" departSpeed="max"/>
    <vehicle id="ego" type="car" route="left" depart="4.3" departLane="1" departSpeed="max"/>
</routes>
