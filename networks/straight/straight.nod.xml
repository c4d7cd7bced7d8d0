<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's straight road: 400 m along +x, split into four 100 m edges by
     priority nodes so that routes continue past each edge's end. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
       xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="n0" x="0.0"   y="0.0" type="dead_end"/>
    <node id="n1" x="100.0" y="0.0" type="priority"/>
    <node id="n2" x="200.0" y="0.0" type="priority"/>
    <node id="n3" x="300.0" y="0.0" type="priority"/>
    <node id="n4" x="400.0" y="0.0" type="dead_end"/>
</nodes>
