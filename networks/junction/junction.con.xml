<?xml version="1.0" encoding="UTF-8"?>
<!-- Lane use at C (lane 0 is the sidewalk): main road lane 1 right + through, lane 2
     through, lane 3 left only; side road lane 1 right + through, lane 2 left only. -->
<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
             xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">
    <connection from="WC" to="CS" fromLane="1" toLane="1"/>
    <connection from="WC" to="CE" fromLane="1" toLane="1"/>
    <connection from="WC" to="CE" fromLane="2" toLane="2"/>
    <connection from="WC" to="CN" fromLane="3" toLane="1"/>
    <connection from="EC" to="CN" fromLane="1" toLane="1"/>
    <connection from="EC" to="CW" fromLane="1" toLane="1"/>
    <connection from="EC" to="CW" fromLane="2" toLane="2"/>
    <connection from="EC" to="CS" fromLane="3" toLane="1"/>
    <connection from="SC" to="CE" fromLane="1" toLane="1"/>
    <connection from="SC" to="CN" fromLane="1" toLane="1"/>
    <connection from="SC" to="CW" fromLane="2" toLane="2"/>
    <connection from="NC" to="CW" fromLane="1" toLane="1"/>
    <connection from="NC" to="CS" fromLane="1" toLane="1"/>
    <connection from="NC" to="CE" fromLane="2" toLane="2"/>
</connections>
