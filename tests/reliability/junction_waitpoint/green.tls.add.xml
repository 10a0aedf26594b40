<?xml version="1.0" encoding="UTF-8"?>
<!-- The cluster junction red for everyone for 30 s, then phase 6 held (waitpoint.tls.add.xml):
     link 7 (straight from 142575674#3) green, link 18 (the left turn from -52081075#2
     across it) permissive green. The ego and the left-turner both wait at their lines
     and start at the same green. -->
<additional>
    <tlLogic id="GS_cluster_1704693650_1866350919_38920778_671564358" type="static" programID="scene" offset="0">
        <phase duration="30" state="rrrrrrrrrrrrrrrrrrrrGGrGGrG"/>
        <phase duration="1000" state="rrrrrrgGggrrrrrrgGggGGrGGrG"/>
    </tlLogic>
</additional>
