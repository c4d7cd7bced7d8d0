<?xml version="1.0" encoding="UTF-8"?>
<!-- E<i> runs east (+x), -E<i> is its reverse: opposite pairs, so the oncoming
     lane -E<i>_1 is the left neighbour of E<i>_1 (opposites.guess). -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
       xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="E0"  from="n0" to="n1" type="street"/>
    <edge id="-E0" from="n1" to="n0" type="street"/>
    <edge id="E1"  from="n1" to="n2" type="street"/>
    <edge id="-E1" from="n2" to="n1" type="street"/>
    <edge id="E2"  from="n2" to="n3" type="street"/>
    <edge id="-E2" from="n3" to="n2" type="street"/>
    <edge id="E3"  from="n3" to="n4" type="street"/>
    <edge id="-E3" from="n4" to="n3" type="street"/>
</edges>
