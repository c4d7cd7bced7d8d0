<?xml version="1.0" encoding="UTF-8"?>

<!-- Built by `python -m lexsumo.sumo.netbuild grid` from grid.netccfg with netconvert 1.28.0. Do not edit: edit the plain-XML sources and rebuild. -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,300.00,300.00" origBoundary="0.00,0.00,300.00,300.00" projParameter="!"/>

    <type id="main" priority="3" numLanes="1" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="street" priority="2" numLanes="1" speed="13.89" width="3.20" sidewalkWidth="2.00"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="-1.60,5.20 -1.18,2.22 0.10,0.10 2.22,-1.17 5.20,-1.60"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="5.20,1.60 3.62,1.82 2.50,2.50 1.82,3.62 1.60,5.20"/>
    </edge>
    <edge id=":A0_c0" function="crossing" crossingEdges="A0A1 A1A0">
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,3.20 -3.20,3.20" outlineShape="3.30,5.20 -3.30,5.20 -4.64,1.20 -4.91,2.02 -5.20,5.20 -3.40,5.20 -3.20,1.20 3.20,1.20 5.20,3.20 4.59,3.26 4.09,3.42 3.70,3.70 3.42,4.09 3.26,4.59"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="5.20,-3.20 5.20,-5.20 2.02,-4.91 -0.58,-4.04 -2.60,-2.60 -4.04,-0.58 -4.91,2.02 -5.20,5.20 -3.20,5.20 -2.97,2.63 -2.27,0.53 -1.10,-1.10 0.53,-2.27 2.63,-2.97"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="3.20,5.20 5.20,5.20 5.20,3.20 4.59,3.26 4.09,3.42 3.70,3.70 3.42,4.09 3.26,4.59"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="13.89" length="22.40" width="3.20" shape="-1.60,161.20 -1.60,138.80">
            <neigh lane=":A1_5_0"/>
        </lane>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian" speed="9.55" length="20.64" width="3.20" shape="-1.60,161.20 -0.80,155.60 1.60,151.60 5.60,149.20 11.20,148.40"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" width="3.20" shape="11.20,151.60 7.00,152.20 4.00,154.00 2.20,157.00 2.17,157.20"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian" speed="9.55" length="20.64" width="3.20" shape="11.20,151.60 5.60,150.80 1.60,148.40 -0.80,144.40 -1.60,138.80"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.20" shape="2.17,157.20 1.60,161.20"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" disallow="pedestrian" speed="8.33" length="15.48" width="3.20" shape="1.60,138.80 2.20,143.00 4.00,146.00 7.00,147.80 11.20,148.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.40" width="3.20" shape="1.60,138.80 1.60,161.20">
            <neigh lane=":A1_0_0"/>
        </lane>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1A2 A2A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,159.20 -3.20,159.20" outlineShape="3.20,161.20 -3.20,161.20 -3.20,157.20 3.94,157.20 3.42,158.76"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="9.20,146.80 9.20,153.20" outlineShape="11.20,146.70 11.20,153.30 8.76,153.42 7.20,153.94 7.20,146.06 8.76,146.58"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1A0 A0A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,140.80 3.20,140.80" outlineShape="-3.20,138.80 3.20,138.80 3.42,141.24 3.94,142.80 -3.20,142.80"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="-3.20,142.80 -3.20,138.80 -5.20,138.80 -5.20,161.20 -3.20,161.20 -3.20,157.20"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="3.20,161.20 5.20,161.20 11.20,155.20 11.20,153.20 8.76,153.42 6.76,154.09 5.20,155.20 4.09,156.76 3.42,158.76"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="11.20,146.80 11.20,144.80 5.20,138.80 3.20,138.80 3.42,141.24 4.09,143.24 5.20,144.80 6.76,145.91 8.76,146.58"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="5.20,301.60 2.22,301.18 0.10,299.90 -1.17,297.78 -1.60,294.80"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="1.60,294.80 1.82,296.38 2.50,297.50 3.62,298.17 5.20,298.40"/>
    </edge>
    <edge id=":A2_c0" function="crossing" crossingEdges="A2B2 B2A2">
        <lane id=":A2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,296.80 3.20,303.20" outlineShape="5.20,296.80 5.20,303.20 1.20,304.64 2.02,304.91 5.20,305.20 5.20,303.20 1.20,303.20 1.20,296.80 3.20,294.80 3.26,295.41 3.42,295.91 3.70,296.30 4.09,296.58 4.59,296.74"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="-3.20,294.80 -5.20,294.80 -4.91,297.98 -4.04,300.58 -2.60,302.60 -0.58,304.04 2.02,304.91 5.20,305.20 5.20,303.20 2.63,302.97 0.53,302.27 -1.10,301.10 -2.27,299.47 -2.97,297.37"/>
    </edge>
    <edge id=":A2_w1" function="walkingarea">
        <lane id=":A2_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="5.20,296.80 5.20,294.80 3.20,294.80 3.26,295.41 3.42,295.91 3.70,296.30 4.09,296.58 4.59,296.74"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" disallow="pedestrian" speed="8.33" length="15.48" width="3.20" shape="148.40,11.20 147.80,7.00 146.00,4.00 143.00,2.20 138.80,1.60"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" disallow="pedestrian" speed="9.55" length="20.64" width="3.20" shape="148.40,11.20 149.20,5.60 151.60,1.60 155.60,-0.80 161.20,-1.60"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" width="3.20" shape="161.20,1.60 157.00,2.20 154.00,4.00 152.20,7.00 152.17,7.20"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian" speed="13.89" length="22.40" width="3.20" shape="161.20,1.60 138.80,1.60">
            <neigh lane=":B0_4_0"/>
        </lane>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.20" shape="152.17,7.20 151.60,11.20"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" disallow="pedestrian" speed="13.89" length="22.40" width="3.20" shape="138.80,-1.60 161.20,-1.60">
            <neigh lane=":B0_3_0"/>
        </lane>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" width="3.20" shape="138.80,-1.60 143.76,-0.89"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" width="3.20" shape="143.76,-0.89 144.40,-0.80 148.40,1.60 150.80,5.60 151.60,11.20"/>
    </edge>
    <edge id=":B0_c0" function="crossing" crossingEdges="B0B1 B1B0">
        <lane id=":B0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="153.20,9.20 146.80,9.20" outlineShape="153.30,11.20 146.70,11.20 146.58,8.76 146.06,7.20 153.94,7.20 153.42,8.76"/>
    </edge>
    <edge id=":B0_c1" function="crossing" crossingEdges="B0C0 C0B0">
        <lane id=":B0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="159.20,-3.20 159.20,3.20" outlineShape="161.20,-3.20 161.20,3.20 158.76,3.42 157.20,3.94 157.20,-3.20"/>
    </edge>
    <edge id=":B0_c2" function="crossing" crossingEdges="B0A0 A0B0">
        <lane id=":B0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="140.80,3.20 140.80,-3.20" outlineShape="138.80,3.20 138.80,-3.20 142.80,-3.20 142.80,3.94 141.24,3.42"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="138.80,3.20 138.80,5.20 144.80,11.20 146.80,11.20 146.58,8.76 145.91,6.76 144.80,5.20 143.24,4.09 141.24,3.42"/>
    </edge>
    <edge id=":B0_w1" function="walkingarea">
        <lane id=":B0_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="153.20,11.20 155.20,11.20 161.20,5.20 161.20,3.20 158.76,3.42 156.76,4.09 155.20,5.20 154.09,6.76 153.42,8.76"/>
    </edge>
    <edge id=":B0_w2" function="walkingarea">
        <lane id=":B0_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="157.20,-3.20 161.20,-3.20 161.20,-5.20 138.80,-5.20 138.80,-3.20 142.80,-3.20"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" width="3.20" shape="148.40,161.20 147.80,157.00 146.00,154.00 143.00,152.20 142.80,152.17"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.40" width="3.20" shape="148.40,161.20 148.40,138.80">
            <neigh lane=":B1_7_0"/>
        </lane>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" width="3.20" shape="148.40,161.20 149.11,156.24"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.20" shape="142.80,152.17 138.80,151.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" width="3.20" shape="149.11,156.24 149.20,155.60 151.60,151.60 155.60,149.20 161.20,148.40"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" width="3.20" shape="161.20,151.60 157.00,152.20 154.00,154.00 152.20,157.00 152.17,157.20"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="13.89" length="22.40" width="3.20" shape="161.20,151.60 138.80,151.60">
            <neigh lane=":B1_10_0"/>
        </lane>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" width="3.20" shape="161.20,151.60 156.24,150.89"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.20" shape="152.17,157.20 151.60,161.20"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" width="3.20" shape="156.24,150.89 155.60,150.80 151.60,148.40 149.20,144.40 148.40,138.80"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" width="3.20" shape="151.60,138.80 152.20,143.00 154.00,146.00 157.00,147.80 157.20,147.83"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="13.89" length="22.40" width="3.20" shape="151.60,138.80 151.60,161.20">
            <neigh lane=":B1_1_0"/>
        </lane>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" width="3.20" shape="151.60,138.80 150.89,143.76"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.20" shape="157.20,147.83 161.20,148.40"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" width="3.20" shape="150.89,143.76 150.80,144.40 148.40,148.40 144.40,150.80 138.80,151.60"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" width="3.20" shape="138.80,148.40 143.00,147.80 146.00,146.00 147.80,143.00 147.83,142.80"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" disallow="pedestrian" speed="13.89" length="22.40" width="3.20" shape="138.80,148.40 161.20,148.40">
            <neigh lane=":B1_4_0"/>
        </lane>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" width="3.20" shape="138.80,148.40 143.76,149.11"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.20" shape="147.83,142.80 148.40,138.80"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" width="3.20" shape="143.76,149.11 144.40,149.20 148.40,151.60 150.80,155.60 151.60,161.20"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1B2 B2B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="153.20,159.20 146.80,159.20" outlineShape="153.30,161.20 146.70,161.20 146.58,158.76 146.06,157.20 153.94,157.20 153.42,158.76"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="159.20,146.80 159.20,153.20" outlineShape="161.20,146.70 161.20,153.30 158.76,153.42 157.20,153.94 157.20,146.06 158.76,146.58"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1B0 B0B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="146.80,140.80 153.20,140.80" outlineShape="146.70,138.80 153.30,138.80 153.42,141.24 153.94,142.80 146.06,142.80 146.58,141.24"/>
    </edge>
    <edge id=":B1_c3" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="140.80,153.20 140.80,146.80" outlineShape="138.80,153.30 138.80,146.70 141.24,146.58 142.80,146.06 142.80,153.94 141.24,153.42"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="138.80,153.20 138.80,155.20 144.80,161.20 146.80,161.20 146.58,158.76 145.91,156.76 144.80,155.20 143.24,154.09 141.24,153.42"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="153.20,161.20 155.20,161.20 161.20,155.20 161.20,153.20 158.76,153.42 156.76,154.09 155.20,155.20 154.09,156.76 153.42,158.76"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="161.20,146.80 161.20,144.80 155.20,138.80 153.20,138.80 153.42,141.24 154.09,143.24 155.20,144.80 156.76,145.91 158.76,146.58"/>
    </edge>
    <edge id=":B1_w3" function="walkingarea">
        <lane id=":B1_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="146.80,138.80 144.80,138.80 138.80,144.80 138.80,146.80 141.24,146.58 143.24,145.91 144.80,144.80 145.91,143.24 146.58,141.24"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian" speed="13.89" length="22.40" width="3.20" shape="161.20,301.60 138.80,301.60">
            <neigh lane=":B2_5_0"/>
        </lane>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" width="3.20" shape="161.20,301.60 156.24,300.89"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" width="3.20" shape="156.24,300.89 155.60,300.80 151.60,298.40 149.20,294.40 148.40,288.80"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" disallow="pedestrian" speed="8.33" length="15.48" width="3.20" shape="151.60,288.80 152.20,293.00 154.00,296.00 157.00,297.80 161.20,298.40"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian" speed="9.55" length="20.64" width="3.20" shape="151.60,288.80 150.80,294.40 148.40,298.40 144.40,300.80 138.80,301.60"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" width="3.20" shape="138.80,298.40 143.00,297.80 146.00,296.00 147.80,293.00 147.83,292.80"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.40" width="3.20" shape="138.80,298.40 161.20,298.40">
            <neigh lane=":B2_0_0"/>
        </lane>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.20" shape="147.83,292.80 148.40,288.80"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2C2 C2B2">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="159.20,296.80 159.20,303.20" outlineShape="161.20,296.80 161.20,303.20 157.20,303.20 157.20,296.06 158.76,296.58"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2B1 B1B2">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="146.80,290.80 153.20,290.80" outlineShape="146.70,288.80 153.30,288.80 153.42,291.24 153.94,292.80 146.06,292.80 146.58,291.24"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2A2 A2B2">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="140.80,303.20 140.80,296.80" outlineShape="138.80,303.20 138.80,296.80 141.24,296.58 142.80,296.06 142.80,303.20"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="142.80,303.20 138.80,303.20 138.80,305.20 161.20,305.20 161.20,303.20 157.20,303.20"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="161.20,296.80 161.20,294.80 155.20,288.80 153.20,288.80 153.42,291.24 154.09,293.24 155.20,294.80 156.76,295.91 158.76,296.58"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="146.80,288.80 144.80,288.80 138.80,294.80 138.80,296.80 141.24,296.58 143.24,295.91 144.80,294.80 145.91,293.24 146.58,291.24"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="298.40,5.20 298.18,3.62 297.50,2.50 296.38,1.82 294.80,1.60"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="294.80,-1.60 297.78,-1.18 299.90,0.10 301.18,2.22 301.60,5.20"/>
    </edge>
    <edge id=":C0_c0" function="crossing" crossingEdges="C0C1 C1C0">
        <lane id=":C0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="303.20,3.20 296.80,3.20" outlineShape="303.20,5.20 296.80,5.20 294.80,3.20 294.80,5.20 296.80,5.20 296.80,1.20 303.20,1.20 304.64,1.20 304.04,-0.58 302.60,-2.60 300.58,-4.04 297.98,-4.91 294.80,-5.20 294.80,-3.20 297.37,-2.97 299.47,-2.27 301.10,-1.10 302.27,0.53 302.97,2.63"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="294.80,3.20 294.80,5.20 296.80,5.20 296.74,4.59 296.58,4.09 296.30,3.70 295.91,3.42 295.41,3.26"/>
    </edge>
    <edge id=":C0_w1" function="walkingarea">
        <lane id=":C0_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="303.20,5.20 305.20,5.20 304.91,2.02 304.04,-0.58 302.60,-2.60 300.58,-4.04 297.98,-4.91 294.80,-5.20 294.80,-3.20 297.37,-2.97 299.47,-2.27 301.10,-1.10 302.27,0.53 302.97,2.63"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="8.33" length="15.48" width="3.20" shape="298.40,161.20 297.80,157.00 296.00,154.00 293.00,152.20 288.80,151.60"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.40" width="3.20" shape="298.40,161.20 298.40,138.80">
            <neigh lane=":C1_2_0"/>
        </lane>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" disallow="pedestrian" speed="13.89" length="22.40" width="3.20" shape="301.60,138.80 301.60,161.20">
            <neigh lane=":C1_1_0"/>
        </lane>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="9.55" length="20.64" width="3.20" shape="301.60,138.80 300.80,144.40 298.40,148.40 294.40,150.80 288.80,151.60"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" width="3.20" shape="288.80,148.40 293.00,147.80 296.00,146.00 297.80,143.00 297.83,142.80"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="9.55" length="20.64" width="3.20" shape="288.80,148.40 294.40,149.20 298.40,151.60 300.80,155.60 301.60,161.20"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.20" shape="297.83,142.80 298.40,138.80"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1C2 C2C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="303.20,159.20 296.80,159.20" outlineShape="303.20,161.20 296.80,161.20 296.58,158.76 296.06,157.20 303.20,157.20"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1C0 C0C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="296.80,140.80 303.20,140.80" outlineShape="296.80,138.80 303.20,138.80 303.20,142.80 296.06,142.80 296.58,141.24"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="290.80,153.20 290.80,146.80" outlineShape="288.80,153.30 288.80,146.70 291.24,146.58 292.80,146.06 292.80,153.94 291.24,153.42"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="288.80,153.20 288.80,155.20 294.80,161.20 296.80,161.20 296.58,158.76 295.91,156.76 294.80,155.20 293.24,154.09 291.24,153.42"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="303.20,157.20 303.20,161.20 305.20,161.20 305.20,138.80 303.20,138.80 303.20,142.80"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="296.80,138.80 294.80,138.80 288.80,144.80 288.80,146.80 291.24,146.58 293.24,145.91 294.80,144.80 295.91,143.24 296.58,141.24"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" width="3.20" shape="301.60,294.80 301.18,297.78 299.90,299.90 297.78,301.18 294.80,301.60"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" width="3.20" shape="294.80,298.40 296.38,298.18 297.50,297.50 298.17,296.38 298.40,294.80"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2C1 C1C2">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="296.80,296.80 303.20,296.80" outlineShape="296.80,294.80 303.20,294.80 304.64,298.80 304.91,297.98 305.20,294.80 303.20,294.80 303.20,298.80 296.80,298.80 294.80,296.80 295.41,296.74 295.91,296.58 296.30,296.30 296.58,295.91 296.74,295.41"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="294.80,303.20 294.80,305.20 297.98,304.91 300.58,304.04 302.60,302.60 304.04,300.58 304.91,297.98 305.20,294.80 303.20,294.80 302.97,297.37 302.27,299.47 301.10,301.10 299.47,302.27 297.37,302.97"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="296.80,294.80 294.80,294.80 294.80,296.80 295.41,296.74 295.91,296.58 296.30,296.30 296.58,295.91 296.74,295.41"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="2" type="street">
        <lane id="A0A1_0" index="0" allow="pedestrian" speed="13.89" length="133.60" width="2.00" shape="4.20,5.20 4.20,138.80"/>
        <lane id="A0A1_1" index="1" disallow="pedestrian" speed="13.89" length="133.60" width="3.20" shape="1.60,5.20 1.60,138.80">
            <neigh lane="A1A0_1"/>
        </lane>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="2" type="street">
        <lane id="A0B0_0" index="0" allow="pedestrian" speed="13.89" length="133.60" width="2.00" shape="5.20,-4.20 138.80,-4.20"/>
        <lane id="A0B0_1" index="1" disallow="pedestrian" speed="13.89" length="133.60" width="3.20" shape="5.20,-1.60 138.80,-1.60">
            <neigh lane="B0A0_1"/>
        </lane>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="2" type="street">
        <lane id="A1A0_0" index="0" allow="pedestrian" speed="13.89" length="133.60" width="2.00" shape="-4.20,138.80 -4.20,5.20"/>
        <lane id="A1A0_1" index="1" disallow="pedestrian" speed="13.89" length="133.60" width="3.20" shape="-1.60,138.80 -1.60,5.20">
            <neigh lane="A0A1_1"/>
        </lane>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="2" type="street">
        <lane id="A1A2_0" index="0" allow="pedestrian" speed="13.89" length="133.60" width="2.00" shape="4.20,161.20 4.20,294.80"/>
        <lane id="A1A2_1" index="1" disallow="pedestrian" speed="13.89" length="133.60" width="3.20" shape="1.60,161.20 1.60,294.80">
            <neigh lane="A2A1_1"/>
        </lane>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="3" type="main">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="127.60" width="2.00" shape="11.20,145.80 138.80,145.80"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="13.89" length="127.60" width="3.20" shape="11.20,148.40 138.80,148.40">
            <neigh lane="B1A1_1"/>
        </lane>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="2" type="street">
        <lane id="A2A1_0" index="0" allow="pedestrian" speed="13.89" length="133.60" width="2.00" shape="-4.20,294.80 -4.20,161.20"/>
        <lane id="A2A1_1" index="1" disallow="pedestrian" speed="13.89" length="133.60" width="3.20" shape="-1.60,294.80 -1.60,161.20">
            <neigh lane="A1A2_1"/>
        </lane>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="2" type="street">
        <lane id="A2B2_0" index="0" allow="pedestrian" speed="13.89" length="133.60" width="2.00" shape="5.20,295.80 138.80,295.80"/>
        <lane id="A2B2_1" index="1" disallow="pedestrian" speed="13.89" length="133.60" width="3.20" shape="5.20,298.40 138.80,298.40">
            <neigh lane="B2A2_1"/>
        </lane>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="2" type="street">
        <lane id="B0A0_0" index="0" allow="pedestrian" speed="13.89" length="133.60" width="2.00" shape="138.80,4.20 5.20,4.20"/>
        <lane id="B0A0_1" index="1" disallow="pedestrian" speed="13.89" length="133.60" width="3.20" shape="138.80,1.60 5.20,1.60">
            <neigh lane="A0B0_1"/>
        </lane>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="2" type="street">
        <lane id="B0B1_0" index="0" allow="pedestrian" speed="13.89" length="127.60" width="2.00" shape="154.20,11.20 154.20,138.80"/>
        <lane id="B0B1_1" index="1" disallow="pedestrian" speed="13.89" length="127.60" width="3.20" shape="151.60,11.20 151.60,138.80">
            <neigh lane="B1B0_1"/>
        </lane>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="2" type="street">
        <lane id="B0C0_0" index="0" allow="pedestrian" speed="13.89" length="133.60" width="2.00" shape="161.20,-4.20 294.80,-4.20"/>
        <lane id="B0C0_1" index="1" disallow="pedestrian" speed="13.89" length="133.60" width="3.20" shape="161.20,-1.60 294.80,-1.60">
            <neigh lane="C0B0_1"/>
        </lane>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="3" type="main">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="127.60" width="2.00" shape="138.80,154.20 11.20,154.20"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="13.89" length="127.60" width="3.20" shape="138.80,151.60 11.20,151.60">
            <neigh lane="A1B1_1"/>
        </lane>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="2" type="street">
        <lane id="B1B0_0" index="0" allow="pedestrian" speed="13.89" length="127.60" width="2.00" shape="145.80,138.80 145.80,11.20"/>
        <lane id="B1B0_1" index="1" disallow="pedestrian" speed="13.89" length="127.60" width="3.20" shape="148.40,138.80 148.40,11.20">
            <neigh lane="B0B1_1"/>
        </lane>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="2" type="street">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="13.89" length="127.60" width="2.00" shape="154.20,161.20 154.20,288.80"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian" speed="13.89" length="127.60" width="3.20" shape="151.60,161.20 151.60,288.80">
            <neigh lane="B2B1_1"/>
        </lane>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="3" type="main">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.89" length="127.60" width="2.00" shape="161.20,145.80 288.80,145.80"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="13.89" length="127.60" width="3.20" shape="161.20,148.40 288.80,148.40">
            <neigh lane="C1B1_1"/>
        </lane>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="2" type="street">
        <lane id="B2A2_0" index="0" allow="pedestrian" speed="13.89" length="133.60" width="2.00" shape="138.80,304.20 5.20,304.20"/>
        <lane id="B2A2_1" index="1" disallow="pedestrian" speed="13.89" length="133.60" width="3.20" shape="138.80,301.60 5.20,301.60">
            <neigh lane="A2B2_1"/>
        </lane>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="2" type="street">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="13.89" length="127.60" width="2.00" shape="145.80,288.80 145.80,161.20"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian" speed="13.89" length="127.60" width="3.20" shape="148.40,288.80 148.40,161.20">
            <neigh lane="B1B2_1"/>
        </lane>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="2" type="street">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="13.89" length="133.60" width="2.00" shape="161.20,295.80 294.80,295.80"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian" speed="13.89" length="133.60" width="3.20" shape="161.20,298.40 294.80,298.40">
            <neigh lane="C2B2_1"/>
        </lane>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="2" type="street">
        <lane id="C0B0_0" index="0" allow="pedestrian" speed="13.89" length="133.60" width="2.00" shape="294.80,4.20 161.20,4.20"/>
        <lane id="C0B0_1" index="1" disallow="pedestrian" speed="13.89" length="133.60" width="3.20" shape="294.80,1.60 161.20,1.60">
            <neigh lane="B0C0_1"/>
        </lane>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="2" type="street">
        <lane id="C0C1_0" index="0" allow="pedestrian" speed="13.89" length="133.60" width="2.00" shape="304.20,5.20 304.20,138.80"/>
        <lane id="C0C1_1" index="1" disallow="pedestrian" speed="13.89" length="133.60" width="3.20" shape="301.60,5.20 301.60,138.80">
            <neigh lane="C1C0_1"/>
        </lane>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="3" type="main">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.89" length="127.60" width="2.00" shape="288.80,154.20 161.20,154.20"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="13.89" length="127.60" width="3.20" shape="288.80,151.60 161.20,151.60">
            <neigh lane="B1C1_1"/>
        </lane>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="2" type="street">
        <lane id="C1C0_0" index="0" allow="pedestrian" speed="13.89" length="133.60" width="2.00" shape="295.80,138.80 295.80,5.20"/>
        <lane id="C1C0_1" index="1" disallow="pedestrian" speed="13.89" length="133.60" width="3.20" shape="298.40,138.80 298.40,5.20">
            <neigh lane="C0C1_1"/>
        </lane>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="2" type="street">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="13.89" length="133.60" width="2.00" shape="304.20,161.20 304.20,294.80"/>
        <lane id="C1C2_1" index="1" disallow="pedestrian" speed="13.89" length="133.60" width="3.20" shape="301.60,161.20 301.60,294.80">
            <neigh lane="C2C1_1"/>
        </lane>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="2" type="street">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="13.89" length="133.60" width="2.00" shape="294.80,304.20 161.20,304.20"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian" speed="13.89" length="133.60" width="3.20" shape="294.80,301.60 161.20,301.60">
            <neigh lane="B2C2_1"/>
        </lane>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="2" type="street">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="13.89" length="133.60" width="2.00" shape="295.80,294.80 295.80,161.20"/>
        <lane id="C2C1_1" index="1" disallow="pedestrian" speed="13.89" length="133.60" width="3.20" shape="298.40,294.80 298.40,161.20">
            <neigh lane="C1C2_1"/>
        </lane>
    </edge>

    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="22" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="22" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
    </tlLogic>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1 :A0_w1_0" intLanes=":A0_0_0 :A0_1_0 :A0_c0_0" shape="-5.20,5.20 5.20,5.20 5.20,-5.20 2.02,-4.91 -0.58,-4.04 -2.60,-2.60 -4.04,-0.58 -4.91,2.02" radius="6.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="150.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1 :A1_w1_0 :A1_w2_0 :A1_w0_0" intLanes=":A1_0_0 :A1_1_0 :A1_6_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_c0_0 :A1_c1_0 :A1_c2_0" shape="-5.20,161.20 5.20,161.20 5.87,157.87 6.70,156.70 7.87,155.87 9.37,155.37 11.20,155.20 11.20,144.80 7.87,144.13 6.70,143.30 5.87,142.13 5.37,140.63 5.20,138.80 -5.20,138.80" radius="6.00">
        <request index="0" response="000001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000000" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="0"/>
        <request index="5" response="000001100" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="300.00" incLanes="B2A2_0 B2A2_1 A1A2_0 A1A2_1 :A2_w1_0" intLanes=":A2_0_0 :A2_1_0 :A2_c0_0" shape="5.20,305.20 5.20,294.80 -5.20,294.80 -4.91,297.98 -4.04,300.58 -2.60,302.60 -0.58,304.04 2.02,304.91" radius="6.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="150.00" y="0.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1 :B0_w1_0 :B0_w2_0 :B0_w0_0" intLanes=":B0_0_0 :B0_1_0 :B0_6_0 :B0_3_0 :B0_4_0 :B0_7_0 :B0_c0_0 :B0_c1_0 :B0_c2_0" shape="144.80,11.20 155.20,11.20 155.87,7.87 156.70,6.70 157.87,5.87 159.37,5.37 161.20,5.20 161.20,-5.20 138.80,-5.20 138.80,5.20 142.13,5.87 143.30,6.70 144.13,7.87 144.63,9.37" radius="6.00">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="000000000" foes="110100011" cont="0"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="150.00" y="150.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1 :B1_w1_0 :B1_w2_0 :B1_w3_0 :B1_w0_0" intLanes=":B1_12_0 :B1_1_0 :B1_13_0 :B1_14_0 :B1_4_0 :B1_15_0 :B1_16_0 :B1_7_0 :B1_17_0 :B1_18_0 :B1_10_0 :B1_19_0 :B1_c0_0 :B1_c1_0 :B1_c2_0 :B1_c3_0" shape="144.80,161.20 155.20,161.20 155.87,157.87 156.70,156.70 157.87,155.87 159.37,155.37 161.20,155.20 161.20,144.80 157.87,144.13 156.70,143.30 155.87,142.13 155.37,140.63 155.20,138.80 144.80,138.80 144.13,142.13 143.30,143.30 142.13,144.13 140.63,144.63 138.80,144.80 138.80,155.20 142.13,155.87 143.30,156.70 144.13,157.87 144.63,159.37" radius="6.00">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000100000101" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011100000100" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000101000100" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000100011100" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="150.00" y="300.00" incLanes="C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1 :B2_w1_0 :B2_w2_0 :B2_w0_0" intLanes=":B2_0_0 :B2_6_0 :B2_2_0 :B2_3_0 :B2_7_0 :B2_5_0 :B2_c0_0 :B2_c1_0 :B2_c2_0" shape="161.20,305.20 161.20,294.80 157.87,294.13 156.70,293.30 155.87,292.13 155.37,290.63 155.20,288.80 144.80,288.80 144.13,292.13 143.30,293.30 142.13,294.13 140.63,294.63 138.80,294.80 138.80,305.20" radius="6.00">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="300.00" y="0.00" incLanes="C1C0_0 C1C0_1 B0C0_0 B0C0_1 :C0_w1_0" intLanes=":C0_0_0 :C0_1_0 :C0_c0_0" shape="294.80,5.20 305.20,5.20 304.91,2.02 304.04,-0.58 302.60,-2.60 300.58,-4.04 297.98,-4.91 294.80,-5.20" radius="6.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="C1" type="priority" x="300.00" y="150.00" incLanes="C2C1_0 C2C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1 :C1_w1_0 :C1_w2_0 :C1_w0_0" intLanes=":C1_0_0 :C1_1_0 :C1_2_0 :C1_3_0 :C1_6_0 :C1_5_0 :C1_c0_0 :C1_c1_0 :C1_c2_0" shape="294.80,161.20 305.20,161.20 305.20,138.80 294.80,138.80 294.13,142.13 293.30,143.30 292.13,144.13 290.63,144.63 288.80,144.80 288.80,155.20 292.13,155.87 293.30,156.70 294.13,157.87 294.63,159.37" radius="6.00">
        <request index="0" response="100000000" foes="101001000" cont="0"/>
        <request index="1" response="000110000" foes="011111000" cont="0"/>
        <request index="2" response="000100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="001000000" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="300.00" y="300.00" incLanes="C1C2_0 C1C2_1 B2C2_0 B2C2_1 :C2_w1_0" intLanes=":C2_0_0 :C2_1_0 :C2_c0_0" shape="305.20,294.80 294.80,294.80 294.80,305.20 297.98,304.91 300.58,304.04 302.60,302.60 304.04,300.58 304.91,297.98" radius="6.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>

    <junction id=":A1_6_0" type="internal" x="2.17" y="157.20" incLanes=":A1_2_0" intLanes=":A1_5_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":B0_6_0" type="internal" x="152.17" y="7.20" incLanes=":B0_2_0" intLanes=":B0_5_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_7_0" type="internal" x="143.76" y="-0.89" incLanes=":B0_5_0 C0B0_1" intLanes=":B0_1_0 :B0_2_0 :B0_3_0 :B0_c0_0 :B0_c2_0"/>
    <junction id=":B1_12_0" type="internal" x="142.80" y="152.17" incLanes=":B1_0_0" intLanes=":B1_4_0 :B1_8_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B1_13_0" type="internal" x="149.11" y="156.24" incLanes=":B1_2_0 B0B1_1" intLanes=":B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_10_0 :B1_11_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_14_0" type="internal" x="152.17" y="157.20" incLanes=":B1_3_0" intLanes=":B1_7_0 :B1_11_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_15_0" type="internal" x="156.24" y="150.89" incLanes=":B1_5_0 A1B1_1" intLanes=":B1_1_0 :B1_2_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_16_0" type="internal" x="157.20" y="147.83" incLanes=":B1_6_0" intLanes=":B1_2_0 :B1_10_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_17_0" type="internal" x="150.89" y="143.76" incLanes=":B1_8_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_4_0 :B1_5_0 :B1_10_0 :B1_11_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_18_0" type="internal" x="147.83" y="142.80" incLanes=":B1_9_0" intLanes=":B1_1_0 :B1_5_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_19_0" type="internal" x="143.76" y="149.11" incLanes=":B1_11_0 C1B1_1" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_7_0 :B1_8_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B2_6_0" type="internal" x="156.24" y="300.89" incLanes=":B2_1_0 A2B2_1" intLanes=":B2_3_0 :B2_4_0 :B2_5_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_7_0" type="internal" x="147.83" y="292.80" incLanes=":B2_4_0" intLanes=":B2_1_0 :B2_c1_0 :B2_c2_0"/>
    <junction id=":C1_6_0" type="internal" x="297.83" y="142.80" incLanes=":C1_4_0" intLanes=":C1_1_0 :C1_c1_0 :C1_c2_0"/>

    <connection from="A0A1" to="A1B1" fromLane="1" toLane="1" via=":A1_4_0" dir="r" state="m"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_5_0" dir="s" state="m"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_4_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_5_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="1" via=":A2_1_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_9_0" tl="B1" linkIndex="9" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_10_0" tl="B1" linkIndex="10" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_0" dir="s" state="m"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_1_0" dir="l" state="m"/>
    <connection from="A2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_4_0" dir="r" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_5_0" dir="s" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_1_0" dir="r" state="m"/>
    <connection from="B0B1" to="B1C1" fromLane="1" toLane="1" via=":B1_6_0" tl="B1" linkIndex="6" dir="r" state="o"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="s" state="o"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_8_0" tl="B1" linkIndex="8" dir="l" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_1_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_2_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_3_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_1_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_2_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_3_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_4_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_5_0" dir="l" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_0" dir="l" state="M"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_2_0" tl="B1" linkIndex="2" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_0" dir="r" state="m"/>
    <connection from="C0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_2_0" dir="r" state="m"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_3_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_2_0" dir="s" state="m"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_3_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_5_0" tl="B1" linkIndex="5" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_0" dir="r" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_0" dir="l" state="M"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_0_0" dir="s" state="M"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="1" toLane="1" via=":C1_0_0" dir="r" state="m"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_0" dir="s" state="m"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_1" to="A0A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_1" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_2" to="A1A2" fromLane="0" toLane="1" via=":A1_6_0" dir="r" state="m"/>
    <connection from=":A1_6" to="A1A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_3" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_4" to="A1B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_5" to="A1A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_1" to="A2B2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_2" to="B0B1" fromLane="0" toLane="1" via=":B0_6_0" dir="r" state="m"/>
    <connection from=":B0_6" to="B0B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_3" to="B0A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_4" to="B0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0B1" fromLane="0" toLane="1" via=":B0_7_0" dir="l" state="m"/>
    <connection from=":B0_7" to="B0B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="1" via=":B1_12_0" dir="r" state="m"/>
    <connection from=":B1_12" to="B1A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="1" via=":B1_13_0" dir="l" state="m"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="1" via=":B1_14_0" dir="r" state="m"/>
    <connection from=":B1_14" to="B1B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_4" to="B1A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_5" to="B1B0" fromLane="0" toLane="1" via=":B1_15_0" dir="l" state="m"/>
    <connection from=":B1_15" to="B1B0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_6" to="B1C1" fromLane="0" toLane="1" via=":B1_16_0" dir="r" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_7" to="B1B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_8" to="B1A1" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1A1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_9" to="B1B0" fromLane="0" toLane="1" via=":B1_18_0" dir="r" state="m"/>
    <connection from=":B1_18" to="B1B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="1" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="1" via=":B2_6_0" dir="l" state="m"/>
    <connection from=":B2_6" to="B2B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_3" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B1" fromLane="0" toLane="1" via=":B2_7_0" dir="r" state="m"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_5" to="B2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_1" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_2" to="C1C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C0" fromLane="0" toLane="1" via=":C1_6_0" dir="r" state="m"/>
    <connection from=":C1_6" to="C1C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_5" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="1" dir="r" state="M"/>

    <connection from=":A0_c0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w1" to=":A0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A0_w1" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0A0" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c0" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c2" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to=":A1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w1" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w2" to=":A1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w2" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0A1" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c0" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A2" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w1" to=":A2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A2_w1" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A2" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c1" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c2" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to=":B0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B0_w0" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w1" to=":B0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B0_w1" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0B0" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w2" to=":B0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B0_w2" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0B0" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c0" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c2" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c3" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to=":B1_c3" fromLane="0" toLane="0" tl="B1" linkIndex="15" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" tl="B1" linkIndex="12" dir="s" state="M"/>
    <connection from=":B1_w1" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" tl="B1" linkIndex="13" dir="s" state="M"/>
    <connection from=":B1_w2" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0B1" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w3" to=":B1_c2" fromLane="0" toLane="0" tl="B1" linkIndex="14" dir="s" state="M"/>
    <connection from=":B1_w3" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c0" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c1" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to=":B2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w1" to=":B2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w1" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w2" to=":B2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w2" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2B2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w1" to=":C0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C0_w1" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0C0" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c0" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c2" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to=":C1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w0" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w1" to=":C1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w1" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0C1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w2" to=":C1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w2" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c0" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w1" to=":C2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C2_w1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
