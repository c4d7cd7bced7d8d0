<?xml version="1.0" encoding="UTF-8"?>
<!-- Four 100 m arms X in / X out (X = N, E, S, W: towards / away from the ring node rX)
     and the one-lane ring (R = 25 m, counter-clockwise: rE -> rN -> rW -> rS -> rE, edge
     id <from><to>); the <roundabout> gives the circulating traffic priority. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
       xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="Nin" from="N" to="rN" type="arm"/>
    <edge id="Nout" from="rN" to="N" type="arm"/>
    <edge id="Ein" from="E" to="rE" type="arm"/>
    <edge id="Eout" from="rE" to="E" type="arm"/>
    <edge id="Sin" from="S" to="rS" type="arm"/>
    <edge id="Sout" from="rS" to="S" type="arm"/>
    <edge id="Win" from="W" to="rW" type="arm"/>
    <edge id="Wout" from="rW" to="W" type="arm"/>
    <edge id="rErN" from="rE" to="rN" type="ring" shape="25.00,0.00 24.15,6.47 21.65,12.50 17.68,17.68 12.50,21.65 6.47,24.15 0.00,25.00" />
    <edge id="rNrW" from="rN" to="rW" type="ring" shape="0.00,25.00 -6.47,24.15 -12.50,21.65 -17.68,17.68 -21.65,12.50 -24.15,6.47 -25.00,0.00" />
    <edge id="rWrS" from="rW" to="rS" type="ring" shape="-25.00,0.00 -24.15,-6.47 -21.65,-12.50 -17.68,-17.68 -12.50,-21.65 -6.47,-24.15 -0.00,-25.00" />
    <edge id="rSrE" from="rS" to="rE" type="ring" shape="-0.00,-25.00 6.47,-24.15 12.50,-21.65 17.68,-17.68 21.65,-12.50 24.15,-6.47 25.00,-0.00" />
    <roundabout nodes="rE rN rW rS" edges="rErN rNrW rWrS rSrE"/>
</edges>
