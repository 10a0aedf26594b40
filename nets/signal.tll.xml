<?xml version="1.0" encoding="UTF-8"?>
<!-- Fixed signal program of junction "crossing" (40 s cycle). Link indices 0-1 come from
     cross_in, 2-3 from the approach (the ego's road). The approach is green for the first
     15 s, so an ego arriving after ~18 s meets yellow then red and must stop; it gets
     green again at t = 40 s. -->
<tlLogics>
    <tlLogic id="crossing" type="static" programID="0" offset="0">
        <phase duration="15" state="rrGG"/>
        <phase duration="3"  state="rryy"/>
        <phase duration="1"  state="rrrr"/>
        <phase duration="17" state="GGrr"/>
        <phase duration="3"  state="yyrr"/>
        <phase duration="1"  state="rrrr"/>
    </tlLogic>
</tlLogics>
