<?xml version="1.0" encoding="UTF-8"?>
<!-- Signalised four-arm junction C at the origin: main road W (-150, 0) - E (150, 0),
     side road S (0, -120) - N (0, 120). -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
       xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="C" x="0.0" y="0.0" type="traffic_light" tlType="static"/>
    <node id="W" x="-150.0" y="0.0" type="priority"/>
    <node id="E" x="150.0" y="0.0" type="priority"/>
    <node id="S" x="0.0" y="-120.0" type="priority"/>
    <node id="N" x="0.0" y="120.0" type="priority"/>
</nodes>
