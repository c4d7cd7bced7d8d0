<?xml version="1.0" encoding="UTF-8"?>
<!-- Edge <from><to> joins two neighbouring junctions; each has its reverse
     <to><from> (opposite pairs: e.g. B0A0_1 is the left neighbour of A0B0_1).
     Row 1 (y = 150) is the main street (higher priority). -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
       xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="A0B0" from="A0" to="B0" type="street"/>
    <edge id="B0A0" from="B0" to="A0" type="street"/>
    <edge id="A0A1" from="A0" to="A1" type="street"/>
    <edge id="A1A0" from="A1" to="A0" type="street"/>
    <edge id="A1B1" from="A1" to="B1" type="main"/>
    <edge id="B1A1" from="B1" to="A1" type="main"/>
    <edge id="A1A2" from="A1" to="A2" type="street"/>
    <edge id="A2A1" from="A2" to="A1" type="street"/>
    <edge id="A2B2" from="A2" to="B2" type="street"/>
    <edge id="B2A2" from="B2" to="A2" type="street"/>
    <edge id="B0C0" from="B0" to="C0" type="street"/>
    <edge id="C0B0" from="C0" to="B0" type="street"/>
    <edge id="B0B1" from="B0" to="B1" type="street"/>
    <edge id="B1B0" from="B1" to="B0" type="street"/>
    <edge id="B1C1" from="B1" to="C1" type="main"/>
    <edge id="C1B1" from="C1" to="B1" type="main"/>
    <edge id="B1B2" from="B1" to="B2" type="street"/>
    <edge id="B2B1" from="B2" to="B1" type="street"/>
    <edge id="B2C2" from="B2" to="C2" type="street"/>
    <edge id="C2B2" from="C2" to="B2" type="street"/>
    <edge id="C0C1" from="C0" to="C1" type="street"/>
    <edge id="C1C0" from="C1" to="C0" type="street"/>
    <edge id="C1C2" from="C1" to="C2" type="street"/>
    <edge id="C2C1" from="C2" to="C1" type="street"/>
</edges>
