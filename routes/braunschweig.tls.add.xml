<?xml version="1.0" encoding="UTF-8"?>
<!-- The only signalised junction of the Braunschweig net. SUMO's bs3d game ships four
     programs that each hold one green phase for 1000 s until the player switches to
     another; this fixed-time program (loaded last, so SUMO runs it) cycles through the
     games' four green phases instead: 86 s cycle, 3 s yellow, 2 s all red between the
     two directions. -->
<additional>
    <tlLogic id="cluster_104171179_28142770_28298581_28298587" type="static" programID="inlane" offset="0">
        <phase duration="25" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="10" state="rrrrrrrrGGrrrrrrrrGG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrryy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="25" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="10" state="rrrGGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrryyrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
</additional>
