<?xml version="1.0" encoding="UTF-8"?>

<!-- Built by `python -m lexsumo.sumo.netbuild junction` from junction.netccfg with netconvert 1.28.0. Do not edit: edit the plain-XML sources and rebuild. -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-150.00,-120.00,150.00,120.00" origBoundary="-150.00,-120.00,150.00,120.00" projParameter="!"/>

    <type id="main_in" priority="3" numLanes="3" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="main_out" priority="3" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="side_in" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="side_out" priority="2" numLanes="1" speed="13.89" width="3.20" sidewalkWidth="2.00"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" disallow="pedestrian" speed="8.98" length="14.06" width="3.20" shape="-4.80,17.60 -5.40,12.00 -7.20,8.00 -10.20,5.60 -10.40,5.56"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" disallow="pedestrian" speed="13.89" length="35.37" width="3.20" shape="-4.80,17.60 -4.30,7.18 -3.20,-1.87 -2.10,-9.99 -1.60,-17.60"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" disallow="pedestrian" speed="11.13" length="9.17" width="3.20" shape="-1.60,17.60 -0.60,9.20 -0.28,8.57"/>
    </edge>
    <edge id=":C_14" function="internal">
        <lane id=":C_14_0" index="0" disallow="pedestrian" speed="8.98" length="4.07" width="3.20" shape="-10.40,5.56 -14.40,4.80"/>
    </edge>
    <edge id=":C_15" function="internal">
        <lane id=":C_15_0" index="0" disallow="pedestrian" speed="11.13" length="19.26" width="3.20" shape="-0.28,8.57 2.40,3.20 7.40,-0.40 14.40,-1.60"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" disallow="pedestrian" speed="8.98" length="14.06" width="3.20" shape="14.40,8.00 8.80,8.60 4.80,10.40 2.40,13.40 2.36,13.60"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" disallow="pedestrian" speed="13.89" length="29.04" width="3.20" shape="14.40,8.00 5.83,7.50 0.00,6.40 -5.83,5.30 -14.40,4.80"/>
        <lane id=":C_4_1" index="1" disallow="pedestrian" speed="13.89" length="29.04" width="3.20" shape="14.40,4.80 5.83,4.30 0.00,3.20 -5.83,2.10 -14.40,1.60"/>
    </edge>
    <edge id=":C_6" function="internal">
        <lane id=":C_6_0" index="0" disallow="pedestrian" speed="11.13" length="6.29" width="3.20" shape="14.40,1.60 8.20,0.54"/>
    </edge>
    <edge id=":C_16" function="internal">
        <lane id=":C_16_0" index="0" disallow="pedestrian" speed="8.98" length="4.07" width="3.20" shape="2.36,13.60 1.60,17.60"/>
    </edge>
    <edge id=":C_17" function="internal">
        <lane id=":C_17_0" index="0" disallow="pedestrian" speed="11.13" length="22.14" width="3.20" shape="8.20,0.54 7.40,0.40 2.40,-3.20 -0.60,-9.20 -1.60,-17.60"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" disallow="pedestrian" speed="8.98" length="14.06" width="3.20" shape="4.80,-17.60 5.40,-12.00 7.20,-8.00 10.20,-5.60 10.40,-5.56"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" disallow="pedestrian" speed="13.89" length="35.37" width="3.20" shape="4.80,-17.60 4.30,-7.18 3.20,1.87 2.10,9.99 1.60,17.60"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" disallow="pedestrian" speed="11.13" length="9.17" width="3.20" shape="1.60,-17.60 0.60,-9.20 0.28,-8.57"/>
    </edge>
    <edge id=":C_18" function="internal">
        <lane id=":C_18_0" index="0" disallow="pedestrian" speed="8.98" length="4.07" width="3.20" shape="10.40,-5.56 14.40,-4.80"/>
    </edge>
    <edge id=":C_19" function="internal">
        <lane id=":C_19_0" index="0" disallow="pedestrian" speed="11.13" length="19.26" width="3.20" shape="0.28,-8.57 -2.40,-3.20 -7.40,0.40 -14.40,1.60"/>
    </edge>
    <edge id=":C_10" function="internal">
        <lane id=":C_10_0" index="0" disallow="pedestrian" speed="8.98" length="14.06" width="3.20" shape="-14.40,-8.00 -8.80,-8.60 -4.80,-10.40 -2.40,-13.40 -2.36,-13.60"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" disallow="pedestrian" speed="13.89" length="29.04" width="3.20" shape="-14.40,-8.00 -5.83,-7.50 -0.00,-6.40 5.83,-5.30 14.40,-4.80"/>
        <lane id=":C_11_1" index="1" disallow="pedestrian" speed="13.89" length="29.04" width="3.20" shape="-14.40,-4.80 -5.83,-4.30 -0.00,-3.20 5.83,-2.10 14.40,-1.60"/>
    </edge>
    <edge id=":C_13" function="internal">
        <lane id=":C_13_0" index="0" disallow="pedestrian" speed="11.13" length="6.29" width="3.20" shape="-14.40,-1.60 -8.20,-0.54"/>
    </edge>
    <edge id=":C_20" function="internal">
        <lane id=":C_20_0" index="0" disallow="pedestrian" speed="8.98" length="4.07" width="3.20" shape="-2.36,-13.60 -1.60,-17.60"/>
    </edge>
    <edge id=":C_21" function="internal">
        <lane id=":C_21_0" index="0" disallow="pedestrian" speed="11.13" length="22.14" width="3.20" shape="-8.20,-0.54 -7.40,-0.40 -2.40,3.20 0.60,9.20 1.60,17.60"/>
    </edge>
    <edge id=":C_c0" function="crossing" crossingEdges="CN NC">
        <lane id=":C_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="3.20,15.60 -6.40,15.60" outlineShape="3.20,17.60 -6.50,17.60 -6.40,17.60 -6.62,14.18 -6.76,13.60 4.24,13.60 3.51,15.16"/>
    </edge>
    <edge id=":C_c1" function="crossing" crossingEdges="CE EC">
        <lane id=":C_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="12.40,-6.40 12.40,9.60" outlineShape="14.40,-6.50 14.40,9.70 10.98,9.82 10.40,9.96 10.40,-7.44 11.96,-6.71"/>
    </edge>
    <edge id=":C_c2" function="crossing" crossingEdges="CS SC">
        <lane id=":C_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="-3.20,-15.60 6.40,-15.60" outlineShape="-3.20,-17.60 6.50,-17.60 6.40,-17.60 6.62,-14.18 6.76,-13.60 -4.24,-13.60 -3.51,-15.16"/>
    </edge>
    <edge id=":C_c3" function="crossing" crossingEdges="CW WC">
        <lane id=":C_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="-12.40,6.40 -12.40,-9.60" outlineShape="-14.40,6.50 -14.40,-9.70 -10.98,-9.82 -10.40,-9.96 -10.40,7.44 -11.96,6.71"/>
    </edge>
    <edge id=":C_w0" function="walkingarea">
        <lane id=":C_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.59" width="4.00" shape="-14.40,6.40 -14.40,8.40 -8.40,17.60 -6.40,17.60 -6.62,14.18 -7.29,11.38 -8.40,9.20 -9.96,7.64 -11.96,6.71"/>
    </edge>
    <edge id=":C_w1" function="walkingarea">
        <lane id=":C_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.59" width="4.00" shape="3.20,17.60 5.20,17.60 14.40,11.60 14.40,9.60 10.98,9.82 8.18,10.49 6.00,11.60 4.44,13.16 3.51,15.16"/>
    </edge>
    <edge id=":C_w2" function="walkingarea">
        <lane id=":C_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.59" width="4.00" shape="14.40,-6.40 14.40,-8.40 8.40,-17.60 6.40,-17.60 6.62,-14.18 7.29,-11.38 8.40,-9.20 9.96,-7.64 11.96,-6.71"/>
    </edge>
    <edge id=":C_w3" function="walkingarea">
        <lane id=":C_w3_0" index="0" allow="pedestrian" speed="2.78" length="8.59" width="4.00" shape="-3.20,-17.60 -5.20,-17.60 -14.40,-11.60 -14.40,-9.60 -10.98,-9.82 -8.18,-10.49 -6.00,-11.60 -4.44,-13.16 -3.51,-15.16"/>
    </edge>
    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="150.00,9.60 150.00,11.60 150.00,-8.40 150.00,-6.40"/>
    </edge>
    <edge id=":N_w0" function="walkingarea">
        <lane id=":N_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="-6.40,120.00 -8.40,120.00 5.20,120.00 3.20,120.00"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.60" width="2.00" shape="6.40,-120.00 8.40,-120.00 -5.20,-120.00 -3.20,-120.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="-150.00,-9.60 -150.00,-11.60 -150.00,8.40 -150.00,6.40"/>
    </edge>

    <edge id="CE" from="C" to="E" priority="3" type="main_out">
        <lane id="CE_0" index="0" allow="pedestrian" speed="13.89" length="135.60" width="2.00" shape="14.40,-7.40 150.00,-7.40"/>
        <lane id="CE_1" index="1" disallow="pedestrian" speed="13.89" length="135.60" width="3.20" shape="14.40,-4.80 150.00,-4.80"/>
        <lane id="CE_2" index="2" disallow="pedestrian" speed="13.89" length="135.60" width="3.20" shape="14.40,-1.60 150.00,-1.60">
            <neigh lane="EC_3"/>
        </lane>
    </edge>
    <edge id="CN" from="C" to="N" priority="2" type="side_out">
        <lane id="CN_0" index="0" allow="pedestrian" speed="13.89" length="102.40" width="2.00" shape="4.20,17.60 4.20,120.00"/>
        <lane id="CN_1" index="1" disallow="pedestrian" speed="13.89" length="102.40" width="3.20" shape="1.60,17.60 1.60,120.00">
            <neigh lane="NC_2"/>
        </lane>
    </edge>
    <edge id="CS" from="C" to="S" priority="2" type="side_out">
        <lane id="CS_0" index="0" allow="pedestrian" speed="13.89" length="102.40" width="2.00" shape="-4.20,-17.60 -4.20,-120.00"/>
        <lane id="CS_1" index="1" disallow="pedestrian" speed="13.89" length="102.40" width="3.20" shape="-1.60,-17.60 -1.60,-120.00">
            <neigh lane="SC_2"/>
        </lane>
    </edge>
    <edge id="CW" from="C" to="W" priority="3" type="main_out">
        <lane id="CW_0" index="0" allow="pedestrian" speed="13.89" length="135.60" width="2.00" shape="-14.40,7.40 -150.00,7.40"/>
        <lane id="CW_1" index="1" disallow="pedestrian" speed="13.89" length="135.60" width="3.20" shape="-14.40,4.80 -150.00,4.80"/>
        <lane id="CW_2" index="2" disallow="pedestrian" speed="13.89" length="135.60" width="3.20" shape="-14.40,1.60 -150.00,1.60">
            <neigh lane="WC_3"/>
        </lane>
    </edge>
    <edge id="EC" from="E" to="C" priority="3" type="main_in">
        <lane id="EC_0" index="0" allow="pedestrian" speed="13.89" length="135.60" width="2.00" shape="150.00,10.60 14.40,10.60"/>
        <lane id="EC_1" index="1" disallow="pedestrian" speed="13.89" length="135.60" width="3.20" shape="150.00,8.00 14.40,8.00"/>
        <lane id="EC_2" index="2" disallow="pedestrian" speed="13.89" length="135.60" width="3.20" shape="150.00,4.80 14.40,4.80"/>
        <lane id="EC_3" index="3" disallow="pedestrian" speed="13.89" length="135.60" width="3.20" shape="150.00,1.60 14.40,1.60">
            <neigh lane="CE_2"/>
        </lane>
    </edge>
    <edge id="NC" from="N" to="C" priority="2" type="side_in">
        <lane id="NC_0" index="0" allow="pedestrian" speed="13.89" length="102.40" width="2.00" shape="-7.40,120.00 -7.40,17.60"/>
        <lane id="NC_1" index="1" disallow="pedestrian" speed="13.89" length="102.40" width="3.20" shape="-4.80,120.00 -4.80,17.60"/>
        <lane id="NC_2" index="2" disallow="pedestrian" speed="13.89" length="102.40" width="3.20" shape="-1.60,120.00 -1.60,17.60">
            <neigh lane="CN_1"/>
        </lane>
    </edge>
    <edge id="SC" from="S" to="C" priority="2" type="side_in">
        <lane id="SC_0" index="0" allow="pedestrian" speed="13.89" length="102.40" width="2.00" shape="7.40,-120.00 7.40,-17.60"/>
        <lane id="SC_1" index="1" disallow="pedestrian" speed="13.89" length="102.40" width="3.20" shape="4.80,-120.00 4.80,-17.60"/>
        <lane id="SC_2" index="2" disallow="pedestrian" speed="13.89" length="102.40" width="3.20" shape="1.60,-120.00 1.60,-17.60">
            <neigh lane="CS_1"/>
        </lane>
    </edge>
    <edge id="WC" from="W" to="C" priority="3" type="main_in">
        <lane id="WC_0" index="0" allow="pedestrian" speed="13.89" length="135.60" width="2.00" shape="-150.00,-10.60 -14.40,-10.60"/>
        <lane id="WC_1" index="1" disallow="pedestrian" speed="13.89" length="135.60" width="3.20" shape="-150.00,-8.00 -14.40,-8.00"/>
        <lane id="WC_2" index="2" disallow="pedestrian" speed="13.89" length="135.60" width="3.20" shape="-150.00,-4.80 -14.40,-4.80"/>
        <lane id="WC_3" index="3" disallow="pedestrian" speed="13.89" length="135.60" width="3.20" shape="-150.00,-1.60 -14.40,-1.60">
            <neigh lane="CW_2"/>
        </lane>
    </edge>

    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="26" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyygrrryyygrrrr"/>
        <phase duration="8"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
        <phase duration="26" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrrrrrr"/>
        <phase duration="8"  state="rrGrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrrrrrr"/>
    </tlLogic>

    <junction id="C" type="traffic_light" x="0.00" y="0.00" incLanes="NC_0 NC_1 NC_2 EC_0 EC_1 EC_2 EC_3 SC_0 SC_1 SC_2 WC_0 WC_1 WC_2 WC_3 :C_w1_0 :C_w2_0 :C_w3_0 :C_w0_0" intLanes=":C_14_0 :C_1_0 :C_15_0 :C_16_0 :C_4_0 :C_4_1 :C_17_0 :C_18_0 :C_8_0 :C_19_0 :C_20_0 :C_11_0 :C_11_1 :C_21_0 :C_c0_0 :C_c1_0 :C_c2_0 :C_c3_0" shape="-8.40,17.60 5.20,17.60 6.22,14.27 7.50,13.10 9.29,12.27 11.59,11.77 14.40,11.60 14.40,-8.40 11.07,-9.42 9.90,-10.70 9.07,-12.49 8.57,-14.79 8.40,-17.60 -5.20,-17.60 -6.22,-14.27 -7.50,-13.10 -9.29,-12.27 -11.59,-11.77 -14.40,-11.60 -14.40,8.40 -11.07,9.42 -9.90,10.70 -9.07,12.49 -8.57,14.79" radius="6.00">
        <request index="0"  response="100100000000110000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111110001110000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001111100101110000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001100000000000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101000000000000101" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101000001000000100" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111000000100" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001111000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="110011100001110010" foes="110011100001110010" cont="1"/>
        <request index="10" response="110000000000000000" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001010000000" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001000000100" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001000111100" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="E" type="dead_end" x="150.00" y="0.00" incLanes="CE_0 CE_1 CE_2" intLanes="" shape="150.00,0.00 150.00,-8.40 150.00,0.00"/>
    <junction id="N" type="dead_end" x="0.00" y="120.00" incLanes="CN_0 CN_1" intLanes="" shape="0.00,120.00 5.20,120.00 0.00,120.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-120.00" incLanes="CS_0 CS_1" intLanes="" shape="0.00,-120.00 -5.20,-120.00 0.00,-120.00"/>
    <junction id="W" type="dead_end" x="-150.00" y="0.00" incLanes="CW_0 CW_1 CW_2" intLanes="" shape="-150.00,0.00 -150.00,8.40 -150.00,0.00"/>

    <junction id=":C_14_0" type="internal" x="-10.40" y="5.56" incLanes=":C_0_0" intLanes=":C_4_0 :C_4_1 :C_9_0 :C_c0_0 :C_c3_0"/>
    <junction id=":C_15_0" type="internal" x="-0.28" y="8.57" incLanes=":C_2_0 SC_1" intLanes=":C_4_0 :C_4_1 :C_6_0 :C_7_0 :C_8_0 :C_11_0 :C_11_1 :C_13_0 :C_c0_0 :C_c1_0"/>
    <junction id=":C_16_0" type="internal" x="2.36" y="13.60" incLanes=":C_3_0" intLanes=":C_8_0 :C_13_0 :C_c0_0 :C_c1_0"/>
    <junction id=":C_17_0" type="internal" x="8.20" y="0.54" incLanes=":C_6_0 WC_1 WC_2" intLanes=":C_1_0 :C_2_0 :C_8_0 :C_9_0 :C_10_0 :C_11_0 :C_11_1 :C_c1_0 :C_c2_0"/>
    <junction id=":C_18_0" type="internal" x="10.40" y="-5.56" incLanes=":C_7_0" intLanes=":C_2_0 :C_11_0 :C_11_1 :C_c1_0 :C_c2_0"/>
    <junction id=":C_19_0" type="internal" x="0.28" y="-8.57" incLanes=":C_9_0 NC_1" intLanes=":C_0_0 :C_1_0 :C_4_0 :C_4_1 :C_6_0 :C_11_0 :C_11_1 :C_13_0 :C_c2_0 :C_c3_0"/>
    <junction id=":C_20_0" type="internal" x="-2.36" y="-13.60" incLanes=":C_10_0" intLanes=":C_1_0 :C_6_0 :C_c2_0 :C_c3_0"/>
    <junction id=":C_21_0" type="internal" x="-8.20" y="-0.54" incLanes=":C_13_0 EC_1 EC_2" intLanes=":C_1_0 :C_2_0 :C_3_0 :C_4_0 :C_4_1 :C_8_0 :C_9_0 :C_c0_0 :C_c3_0"/>

    <connection from="EC" to="CN" fromLane="1" toLane="1" via=":C_3_0" tl="C" linkIndex="3" dir="r" state="o"/>
    <connection from="EC" to="CW" fromLane="1" toLane="1" via=":C_4_0" tl="C" linkIndex="4" dir="s" state="o"/>
    <connection from="EC" to="CW" fromLane="2" toLane="2" via=":C_4_1" tl="C" linkIndex="5" dir="s" state="o"/>
    <connection from="EC" to="CS" fromLane="3" toLane="1" via=":C_6_0" tl="C" linkIndex="6" dir="l" state="o"/>
    <connection from="NC" to="CW" fromLane="1" toLane="1" via=":C_0_0" tl="C" linkIndex="0" dir="r" state="o"/>
    <connection from="NC" to="CS" fromLane="1" toLane="1" via=":C_1_0" tl="C" linkIndex="1" dir="s" state="o"/>
    <connection from="NC" to="CE" fromLane="2" toLane="2" via=":C_2_0" tl="C" linkIndex="2" dir="l" state="o"/>
    <connection from="SC" to="CE" fromLane="1" toLane="1" via=":C_7_0" tl="C" linkIndex="7" dir="r" state="o"/>
    <connection from="SC" to="CN" fromLane="1" toLane="1" via=":C_8_0" tl="C" linkIndex="8" dir="s" state="o"/>
    <connection from="SC" to="CW" fromLane="2" toLane="2" via=":C_9_0" tl="C" linkIndex="9" dir="l" state="o"/>
    <connection from="WC" to="CS" fromLane="1" toLane="1" via=":C_10_0" tl="C" linkIndex="10" dir="r" state="o"/>
    <connection from="WC" to="CE" fromLane="1" toLane="1" via=":C_11_0" tl="C" linkIndex="11" dir="s" state="o"/>
    <connection from="WC" to="CE" fromLane="2" toLane="2" via=":C_11_1" tl="C" linkIndex="12" dir="s" state="o"/>
    <connection from="WC" to="CN" fromLane="3" toLane="1" via=":C_13_0" tl="C" linkIndex="13" dir="l" state="o"/>

    <connection from=":C_0" to="CW" fromLane="0" toLane="1" via=":C_14_0" dir="r" state="m"/>
    <connection from=":C_14" to="CW" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_1" to="CS" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_2" to="CE" fromLane="0" toLane="2" via=":C_15_0" dir="l" state="m"/>
    <connection from=":C_15" to="CE" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C_3" to="CN" fromLane="0" toLane="1" via=":C_16_0" dir="r" state="m"/>
    <connection from=":C_16" to="CN" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_4" to="CW" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_4" to="CW" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C_6" to="CS" fromLane="0" toLane="1" via=":C_17_0" dir="l" state="m"/>
    <connection from=":C_17" to="CS" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C_7" to="CE" fromLane="0" toLane="1" via=":C_18_0" dir="r" state="m"/>
    <connection from=":C_18" to="CE" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_8" to="CN" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_9" to="CW" fromLane="0" toLane="2" via=":C_19_0" dir="l" state="m"/>
    <connection from=":C_19" to="CW" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C_10" to="CS" fromLane="0" toLane="1" via=":C_20_0" dir="r" state="m"/>
    <connection from=":C_20" to="CS" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_11" to="CE" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_11" to="CE" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C_13" to="CN" fromLane="0" toLane="1" via=":C_21_0" dir="l" state="m"/>
    <connection from=":C_21" to="CN" fromLane="0" toLane="1" dir="l" state="m"/>

    <connection from=":C_c0" to=":C_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c1" to=":C_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c2" to=":C_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c3" to=":C_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w0" to=":C_c3" fromLane="0" toLane="0" tl="C" linkIndex="17" dir="s" state="M"/>
    <connection from=":C_w0" to="CW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="NC" to=":C_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w1" to=":C_c0" fromLane="0" toLane="0" tl="C" linkIndex="14" dir="s" state="M"/>
    <connection from=":C_w1" to="CN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="EC" to=":C_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w2" to=":C_c1" fromLane="0" toLane="0" tl="C" linkIndex="15" dir="s" state="M"/>
    <connection from=":C_w2" to="CE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="SC" to=":C_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w3" to=":C_c2" fromLane="0" toLane="0" tl="C" linkIndex="16" dir="s" state="M"/>
    <connection from=":C_w3" to="CS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="WC" to=":C_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_w0" to="EC" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="CE" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_w0" to="NC" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="CN" to=":N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_w0" to="SC" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="CS" to=":S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="WC" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="CW" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
