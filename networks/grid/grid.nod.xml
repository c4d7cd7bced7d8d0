<?xml version="1.0" encoding="UTF-8"?>
<!-- Small town grid: 3 x 3 junctions 150 m apart; node <column letter><row>
     (A0 at the origin, C2 at 300,300). The centre B1 is signalised, the others
     are priority junctions. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
       xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="A0" x="0.0" y="0.0" type="priority"/>
    <node id="A1" x="0.0" y="150.0" type="priority"/>
    <node id="A2" x="0.0" y="300.0" type="priority"/>
    <node id="B0" x="150.0" y="0.0" type="priority"/>
    <node id="B1" x="150.0" y="150.0" type="traffic_light" tlType="static"/>
    <node id="B2" x="150.0" y="300.0" type="priority"/>
    <node id="C0" x="300.0" y="0.0" type="priority"/>
    <node id="C1" x="300.0" y="150.0" type="priority"/>
    <node id="C2" x="300.0" y="300.0" type="priority"/>
</nodes>
