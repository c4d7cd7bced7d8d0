<?xml version="1.0" encoding="UTF-8"?>

<!-- Built by `python -m lexsumo.sumo.netbuild rural` from rural.netccfg with netconvert 1.28.0. Do not edit: edit the plain-XML sources and rebuild. -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,972.30,268.49" origBoundary="0.00,0.00,972.30,268.49" projParameter="!"/>

    <type id="rural" priority="3" numLanes="1" speed="22.22" width="3.50" sidewalkWidth="1.50"/>

    <edge id=":r0_w0" function="walkingarea">
        <lane id=":r0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.50" width="1.50" shape="0.00,-3.50 0.00,-5.00 0.00,5.00 0.00,3.50"/>
    </edge>
    <edge id=":r1_0" function="internal">
        <lane id=":r1_0_0" index="0" disallow="pedestrian" speed="22.22" length="0.29" width="3.50" shape="440.26,90.53 440.09,90.34">
            <neigh lane=":r1_1_0"/>
        </lane>
    </edge>
    <edge id=":r1_1" function="internal">
        <lane id=":r1_1_0" index="0" disallow="pedestrian" speed="22.22" length="0.29" width="3.50" shape="442.74,88.05 442.94,88.28">
            <neigh lane=":r1_0_0"/>
        </lane>
    </edge>
    <edge id=":r1_w0" function="walkingarea">
        <lane id=":r1_w0_0" index="0" allow="pedestrian" speed="2.78" length="0.22" width="1.50" shape="438.77,91.48 437.64,92.47 437.77,92.62 438.92,91.66"/>
    </edge>
    <edge id=":r1_w1" function="walkingarea">
        <lane id=":r1_w1_0" index="0" allow="pedestrian" speed="2.78" length="0.36" width="1.50" shape="444.28,87.16 445.43,86.20 445.19,85.92 444.06,86.90"/>
    </edge>
    <edge id=":r2_0" function="internal">
        <lane id=":r2_0_0" index="0" disallow="pedestrian" speed="22.22" length="0.27" width="3.50" shape="738.11,259.25 737.81,259.35">
            <neigh lane=":r2_1_0"/>
        </lane>
    </edge>
    <edge id=":r2_1" function="internal">
        <lane id=":r2_1_0" index="0" disallow="pedestrian" speed="22.22" length="0.27" width="3.50" shape="736.69,256.04 736.91,255.96">
            <neigh lane=":r2_0_0"/>
        </lane>
    </edge>
    <edge id=":r2_w0" function="walkingarea">
        <lane id=":r2_w0_0" index="0" allow="pedestrian" speed="2.78" length="0.37" width="1.50" shape="738.37,261.01 738.85,262.43 739.22,262.30 738.71,260.89"/>
    </edge>
    <edge id=":r2_w1" function="walkingarea">
        <lane id=":r2_w1_0" index="0" allow="pedestrian" speed="2.78" length="0.18" width="1.50" shape="736.31,254.31 735.80,252.90 735.65,252.96 736.13,254.38"/>
    </edge>
    <edge id=":r3_w0" function="walkingarea">
        <lane id=":r3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.50" width="1.50" shape="973.50,175.44 974.01,176.85 970.59,167.45 971.10,168.86"/>
    </edge>

    <edge id="-R0" from="r1" to="r0" priority="3" type="rural" shape="441.51,89.30 436.22,83.20 430.73,77.27 425.05,71.52 419.20,65.95 413.16,60.58 406.95,55.41 400.58,50.44 394.06,45.68 387.38,41.13 380.56,36.80 373.60,32.69 366.51,28.81 359.30,25.16 351.98,21.75 344.55,18.57 337.02,15.63 329.40,12.94 321.70,10.50 313.92,8.31 306.08,6.37 298.18,4.69 290.23,3.26 282.23,2.09 274.20,1.17 266.15,0.52 258.08,0.13 250.00,0.00 0.00,0.00">
        <lane id="-R0_0" index="0" allow="pedestrian" speed="22.22" length="468.01" width="1.50" shape="438.21,91.98 433.05,86.04 427.66,80.21 422.07,74.55 416.32,69.08 410.39,63.80 404.28,58.72 398.02,53.83 391.61,49.15 385.04,44.68 378.34,40.42 371.50,36.38 364.53,32.57 357.44,28.98 350.25,25.63 342.94,22.50 335.54,19.61 328.05,16.97 320.48,14.57 312.83,12.42 305.13,10.51 297.36,8.86 289.55,7.46 281.68,6.30 273.79,5.40 265.88,4.76 257.94,4.38 249.97,4.25 0.00,4.25"/>
        <lane id="-R0_1" index="1" disallow="pedestrian" speed="22.22" length="468.01" width="3.50" shape="440.09,90.34 434.92,84.37 429.47,78.48 423.82,72.77 418.01,67.24 412.02,61.91 405.85,56.77 399.53,51.84 393.05,47.11 386.42,42.59 379.65,38.29 372.73,34.21 365.69,30.36 358.54,26.73 351.27,23.35 343.89,20.19 336.41,17.27 328.84,14.60 321.20,12.18 313.47,10.00 305.69,8.08 297.84,6.41 289.95,4.99 282.00,3.83 274.03,2.91 266.04,2.27 258.02,1.88 249.99,1.75 0.00,1.75">
            <neigh lane="R0_1"/>
        </lane>
    </edge>
    <edge id="-R1" from="r2" to="r1" priority="3" type="rural" shape="737.38,257.65 729.67,260.26 721.84,262.52 713.92,264.43 705.93,265.97 697.87,267.15 689.77,267.97 681.63,268.41 673.49,268.49 665.35,268.20 657.23,267.55 649.15,266.52 641.13,265.13 633.18,263.38 625.31,261.28 617.55,258.81 609.90,256.00 602.39,252.85 595.03,249.36 587.84,245.54 580.83,241.40 574.01,236.95 567.40,232.19 561.01,227.14 554.86,221.81 548.95,216.20 543.30,210.33 537.93,204.21 441.51,89.30">
        <lane id="-R1_0" index="0" allow="pedestrian" speed="22.22" length="369.61" width="1.50" shape="738.61,261.72 730.94,264.32 722.93,266.63 714.82,268.58 706.64,270.16 698.39,271.37 690.10,272.21 681.77,272.66 673.44,272.74 665.10,272.44 656.79,271.78 648.52,270.72 640.31,269.30 632.17,267.51 624.12,265.36 616.17,262.83 608.34,259.96 600.66,256.73 593.12,253.16 585.76,249.25 578.59,245.01 571.61,240.46 564.84,235.58 558.30,230.41 552.00,224.96 545.95,219.22 540.17,213.21 534.70,206.98 438.35,92.14"/>
        <lane id="-R1_1" index="1" disallow="pedestrian" speed="22.22" length="369.61" width="3.50" shape="737.81,259.35 730.19,261.93 722.29,264.21 714.29,266.14 706.22,267.70 698.08,268.89 689.91,269.72 681.69,270.16 673.47,270.24 665.25,269.95 657.05,269.29 648.89,268.25 640.79,266.85 632.77,265.08 624.82,262.96 616.98,260.47 609.26,257.63 601.68,254.45 594.24,250.92 586.98,247.07 579.91,242.89 573.02,238.39 566.35,233.59 559.89,228.49 553.68,223.11 547.72,217.44 542.01,211.51 536.60,205.35 440.26,90.53">
            <neigh lane="R1_1"/>
        </lane>
    </edge>
    <edge id="-R2" from="r3" to="r2" priority="3" type="rural">
        <lane id="-R2_0" index="0" allow="pedestrian" speed="22.22" length="249.86" width="1.50" shape="973.75,176.14 738.96,261.60"/>
        <lane id="-R2_1" index="1" disallow="pedestrian" speed="22.22" length="249.86" width="3.50" shape="972.90,173.79 738.11,259.25">
            <neigh lane="R2_1"/>
        </lane>
    </edge>
    <edge id="R0" from="r0" to="r1" priority="3" type="rural" shape="0.00,0.00 250.00,0.00 258.08,0.13 266.15,0.52 274.20,1.17 282.23,2.09 290.23,3.26 298.18,4.69 306.08,6.37 313.92,8.31 321.70,10.50 329.40,12.94 337.02,15.63 344.55,18.57 351.98,21.75 359.30,25.16 366.51,28.81 373.60,32.69 380.56,36.80 387.38,41.13 394.06,45.68 400.58,50.44 406.95,55.41 413.16,60.58 419.20,65.95 425.05,71.52 430.73,77.27 436.22,83.20 441.51,89.30">
        <lane id="R0_0" index="0" allow="pedestrian" speed="22.22" length="468.01" width="1.50" shape="0.00,-4.25 250.03,-4.25 258.22,-4.12 266.42,-3.72 274.61,-3.06 282.78,-2.12 290.91,-0.94 299.00,0.52 307.03,2.23 315.01,4.20 322.92,6.43 330.75,8.91 338.50,11.65 346.16,14.64 353.71,17.87 361.16,21.34 368.49,25.05 375.70,29.00 382.78,33.18 389.72,37.58 396.51,42.21 403.14,47.05 409.62,52.10 415.93,57.36 422.08,62.82 428.03,68.49 433.80,74.33 439.39,80.36 444.63,86.41"/>
        <lane id="R0_1" index="1" disallow="pedestrian" speed="22.22" length="468.01" width="3.50" shape="0.00,-1.75 250.01,-1.75 258.14,-1.62 266.26,-1.23 274.37,-0.57 282.46,0.35 290.51,1.53 298.52,2.97 306.47,4.66 314.37,6.62 322.20,8.82 329.96,11.28 337.63,13.99 345.21,16.95 352.69,20.15 360.06,23.59 367.33,27.26 374.47,31.17 381.47,35.31 388.34,39.67 395.07,44.25 401.63,49.04 408.05,54.05 414.30,59.25 420.39,64.66 426.28,70.27 431.99,76.06 437.52,82.03 442.74,88.05">
            <neigh lane="-R0_1"/>
        </lane>
    </edge>
    <edge id="R1" from="r1" to="r2" priority="3" type="rural" shape="441.51,89.30 537.93,204.21 543.30,210.33 548.95,216.20 554.86,221.81 561.01,227.14 567.40,232.19 574.01,236.95 580.83,241.40 587.84,245.54 595.03,249.36 602.39,252.85 609.90,256.00 617.55,258.81 625.31,261.28 633.18,263.38 641.13,265.13 649.15,266.52 657.23,267.55 665.35,268.20 673.49,268.49 681.63,268.41 689.77,267.97 697.87,267.15 705.93,265.97 713.92,264.43 721.84,262.52 729.67,260.26 737.38,257.65">
        <lane id="R1_0" index="0" allow="pedestrian" speed="22.22" length="369.61" width="1.50" shape="444.86,86.68 541.16,201.44 546.43,207.45 551.95,213.18 557.72,218.66 563.72,223.87 569.96,228.80 576.41,233.44 583.07,237.79 589.92,241.83 596.94,245.56 604.12,248.97 611.46,252.04 618.93,254.79 626.50,257.20 634.19,259.25 641.95,260.96 649.78,262.32 657.67,263.32 665.60,263.96 673.54,264.24 681.49,264.16 689.44,263.73 697.35,262.93 705.22,261.78 713.02,260.28 720.75,258.41 728.40,256.20 735.89,253.67"/>
        <lane id="R1_1" index="1" disallow="pedestrian" speed="22.22" length="369.61" width="3.50" shape="442.94,88.28 539.26,203.07 544.59,209.15 550.18,214.96 556.04,220.51 562.13,225.79 568.45,230.79 575.00,235.51 581.75,239.91 588.70,244.01 595.82,247.80 603.10,251.25 610.54,254.37 618.12,257.15 625.80,259.60 633.59,261.68 641.47,263.41 649.41,264.79 657.41,265.81 665.45,266.45 673.51,266.74 681.57,266.66 689.63,266.22 697.66,265.41 705.64,264.24 713.55,262.72 721.39,260.83 729.15,258.59 736.69,256.04">
            <neigh lane="-R1_1"/>
        </lane>
    </edge>
    <edge id="R2" from="r2" to="r3" priority="3" type="rural">
        <lane id="R2_0" index="0" allow="pedestrian" speed="22.22" length="249.86" width="1.50" shape="736.06,253.61 970.85,168.16"/>
        <lane id="R2_1" index="1" disallow="pedestrian" speed="22.22" length="249.86" width="3.50" shape="736.91,255.96 971.70,170.51">
            <neigh lane="-R2_1"/>
        </lane>
    </edge>

    <junction id="r0" type="dead_end" x="0.00" y="0.00" incLanes="-R0_0 -R0_1" intLanes="" shape="0.00,0.00 0.00,5.00 -0.00,0.00"/>
    <junction id="r1" type="priority" x="441.51" y="89.30" incLanes="-R1_0 -R1_1 R0_0 R0_1" intLanes=":r1_0_0 :r1_1_0" shape="437.77,92.62 445.43,86.20 445.19,85.92 437.64,92.47">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2" type="priority" x="737.38" y="257.65" incLanes="-R2_0 -R2_1 R1_0 R1_1" intLanes=":r2_0_0 :r2_1_0" shape="739.22,262.30 735.80,252.90 735.65,252.96 738.85,262.43">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3" type="dead_end" x="972.30" y="172.15" incLanes="R2_0 R2_1" intLanes="" shape="972.30,172.15 970.59,167.45 972.30,172.15"/>

    <connection from="-R1" to="-R0" fromLane="1" toLane="1" via=":r1_0_0" dir="s" state="M"/>
    <connection from="-R2" to="-R1" fromLane="1" toLane="1" via=":r2_0_0" dir="s" state="M"/>
    <connection from="R0" to="R1" fromLane="1" toLane="1" via=":r1_1_0" dir="s" state="M"/>
    <connection from="R1" to="R2" fromLane="1" toLane="1" via=":r2_1_0" dir="s" state="M"/>

    <connection from=":r1_0" to="-R0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r1_1" to="R1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r2_0" to="-R1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":r2_1" to="R2" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":r0_w0" to="R0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-R0" to=":r0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1_w0" to="-R0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-R1" to=":r1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1_w1" to="R1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="R0" to=":r1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2_w0" to="-R1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-R2" to=":r2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2_w1" to="R2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="R1" to=":r2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3_w0" to="-R2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="R2" to=":r3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
