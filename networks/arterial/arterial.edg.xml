<?xml version="1.0" encoding="UTF-8"?>
<!-- M<i> runs east (+x) and S<i> north (+y); -M<i> / -S<i> are their reverses
     (opposite pairs: -M<i>_2 is the left neighbour of M<i>_2). -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
       xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="M0"  from="w0" to="w1" type="arterial"/>
    <edge id="-M0" from="w1" to="w0" type="arterial"/>
    <edge id="M1"  from="w1" to="c"  type="arterial"/>
    <edge id="-M1" from="c"  to="w1" type="arterial"/>
    <edge id="M2"  from="c"  to="e1" type="arterial"/>
    <edge id="-M2" from="e1" to="c"  type="arterial"/>
    <edge id="M3"  from="e1" to="e0" type="arterial"/>
    <edge id="-M3" from="e0" to="e1" type="arterial"/>
    <edge id="S0"  from="s0" to="c"  type="side"/>
    <edge id="-S0" from="c"  to="s0" type="side"/>
    <edge id="S1"  from="c"  to="n0" type="side"/>
    <edge id="-S1" from="n0" to="c"  type="side"/>
</edges>
