<?xml version="1.0" encoding="UTF-8"?>
<!-- Urban arterial: an 1100 m main road along +x through a signalised 4-way
     intersection "c" at the origin, crossed by a 400 m side street along +y.
     Priority nodes w1/e1 split the main road so that routes continue. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
       xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="w0" x="-550.0" y="0.0"    type="dead_end"/>
    <node id="w1" x="-150.0" y="0.0"    type="priority"/>
    <node id="c"  x="0.0"    y="0.0"    type="traffic_light" tlType="static"/>
    <node id="e1" x="150.0"  y="0.0"    type="priority"/>
    <node id="e0" x="550.0"  y="0.0"    type="dead_end"/>
    <node id="s0" x="0.0"    y="-200.0" type="dead_end"/>
    <node id="n0" x="0.0"    y="200.0"  type="dead_end"/>
</nodes>
