<?xml version="1.0" encoding="UTF-8"?>
<!-- Zebra crossings (pedestrian priority) over each arm at its ring node. -->
<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
             xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">
    <crossing node="rN" edges="Nin Nout" priority="1"/>
    <crossing node="rE" edges="Ein Eout" priority="1"/>
    <crossing node="rS" edges="Sin Sout" priority="1"/>
    <crossing node="rW" edges="Win Wout" priority="1"/>
</connections>
