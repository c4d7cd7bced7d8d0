<?xml version="1.0" encoding="UTF-8"?>
<!-- Curved two-lane rural road, about 1.1 km: a 250 m straight, a 50 deg left curve
     (R = 250 m), 150 m straight, a 70 deg right curve (R = 180 m), 250 m straight.
     Curves come from the edge shape points; nodes r1/r2 split the road. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
       xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="r0" x="0.00" y="0.00" type="dead_end"/>
    <node id="r1" x="441.51" y="89.30" type="priority"/>
    <node id="r2" x="737.38" y="257.65" type="priority"/>
    <node id="r3" x="972.30" y="172.15" type="dead_end"/>
</nodes>
