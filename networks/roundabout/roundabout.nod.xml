<?xml version="1.0" encoding="UTF-8"?>
<!-- Four-arm roundabout centred on the origin: ring nodes rN rE rS rW on the
     R = 25 m circle, arm ends N E S W 125 m from the centre. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
       xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="N" x="0.0" y="125.0" type="priority"/>
    <node id="E" x="125.0" y="0.0" type="priority"/>
    <node id="S" x="0.0" y="-125.0" type="priority"/>
    <node id="W" x="-125.0" y="0.0" type="priority"/>
    <node id="rN" x="0.0" y="25.0" type="priority"/>
    <node id="rE" x="25.0" y="0.0" type="priority"/>
    <node id="rS" x="0.0" y="-25.0" type="priority"/>
    <node id="rW" x="-25.0" y="0.0" type="priority"/>
</nodes>
