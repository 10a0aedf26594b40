<?xml version="1.0" encoding="UTF-8"?>
<!-- The two signalised junctions of the A10KW net. SUMO's A10KW game ships programs that
     each hold one green phase for 10000 s until the player switches to another; these
     fixed-time programs (loaded last, so SUMO runs them) cycle through the game's
     programs in the order their own yellow phases imply (program k+1 starts with the
     yellow of program k's greens): each game green phase (25 s for through traffic, 10 s
     for a left-turn phase), then the next program's 4 s yellow and 2 s all red. -->
<additional>
    <!-- Where the motorway ramp 222448597#0 (the ego's) meets the primary road. -->
    <tlLogic id="GS_cluster_1643085231_21432440_32500280_32500282" type="static" programID="inlane" offset="0">
        <phase duration="25" state="rrrrGGrrrrrrrGGGr"/>
        <phase duration="4"  state="rrrryyrrrrrrryyyr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrr"/>
        <phase duration="10" state="rrrrrrGrrrrrrrrrG"/>
        <phase duration="4"  state="rrrrrryrrrrrrrrry"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrr"/>
        <phase duration="25" state="GGGGGrrrrrrrrrrrr"/>
        <phase duration="4"  state="yyyyyrrrrrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrr"/>
        <phase duration="25" state="rrrrrrrrGGGGrGrrr"/>
        <phase duration="4"  state="rrrrrrrryyyyryrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <!-- On the primary road 256366921#0 (the ego's) into town. -->
    <tlLogic id="GS_cluster_21432412_32500298" type="static" programID="inlane" offset="0">
        <phase duration="25" state="GGGGGrrrr"/>
        <phase duration="4"  state="yyyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrr"/>
        <phase duration="10" state="rrrrrGrrr"/>
        <phase duration="4"  state="rrrrryrrr"/>
        <phase duration="2"  state="rrrrrrrrr"/>
        <phase duration="25" state="GrrrrrGGG"/>
        <phase duration="4"  state="yrrrrryyy"/>
        <phase duration="2"  state="rrrrrrrrr"/>
    </tlLogic>
</additional>
