<?xml version="1.0" encoding="UTF-8"?>
<!-- priority_junction demand, 0-3600 s, Poisson arrivals (period="exp(rate)", rate [veh/s]).
     Major road: 0.05 veh/s through per direction (180 veh/h) plus 0.02 veh/s turning each way;
     minor road: 0.008 veh/s per movement and approach (through, left, right: 86 veh/h per
     approach), which must find gaps in the major stream. Vehicle types: "nmp_mix".
     The major rate sets the minor road's delay under SUMO's own junction model (8 seeds, step
     0.1 s, minor vehicles departing 60-300 s; sumo_nets/README.md): the south approach's left
     turn (the ego's movement) loses 31 s on average at 0.05 veh/s, HCM level of service D for a
     two-way-stop approach; at 0.10 veh/s it lost 123 s and the minor queues grew without end
     (level of service F), so a closed-loop episode measured the queue, not the yield. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <flow id="WC_CE" from="WC" to="CE" type="nmp_mix" begin="0" end="3600" period="exp(0.05)" departLane="best" departSpeed="max"/>
    <flow id="EC_CW" from="EC" to="CW" type="nmp_mix" begin="0" end="3600" period="exp(0.05)" departLane="best" departSpeed="max"/>
    <flow id="WC_CN" from="WC" to="CN" type="nmp_mix" begin="0" end="3600" period="exp(0.02)" departLane="best" departSpeed="max"/>
    <flow id="WC_CS" from="WC" to="CS" type="nmp_mix" begin="0" end="3600" period="exp(0.02)" departLane="best" departSpeed="max"/>
    <flow id="EC_CN" from="EC" to="CN" type="nmp_mix" begin="0" end="3600" period="exp(0.02)" departLane="best" departSpeed="max"/>
    <flow id="EC_CS" from="EC" to="CS" type="nmp_mix" begin="0" end="3600" period="exp(0.02)" departLane="best" departSpeed="max"/>
    <flow id="SC_CN" from="SC" to="CN" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="SC_CW" from="SC" to="CW" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="SC_CE" from="SC" to="CE" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="NC_CS" from="NC" to="CS" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="NC_CE" from="NC" to="CE" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
    <flow id="NC_CW" from="NC" to="CW" type="nmp_mix" begin="0" end="3600" period="exp(0.008)" departLane="best" departSpeed="max"/>
</routes>
