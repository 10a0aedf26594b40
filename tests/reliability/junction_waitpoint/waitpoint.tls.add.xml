<?xml version="1.0" encoding="UTF-8"?>
<!-- The cluster junction's phase 6 held for the whole run: link 7 (straight from
     142575674#3) green, link 18 (the left turn from -52081075#2 across it) permissive
     green, so the left-turner waits at its internal wait point for link 7's traffic. -->
<additional>
    <tlLogic id="GS_cluster_1704693650_1866350919_38920778_671564358" type="static" programID="scene" offset="0">
        <phase duration="1000" state="rrrrrrgGggrrrrrrgGggGGrGGrG"/>
    </tlLogic>
</additional>
