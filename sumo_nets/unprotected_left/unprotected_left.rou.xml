<?xml version="1.0" encoding="UTF-8"?>
<!-- unprotected_left demand, 0-3600 s, Poisson arrivals (period="exp(rate)", rate [veh/s]) so that
     sumo's seed changes the demand. Per approach: through 0.11 veh/s (396 veh/h, the oncoming
     stream a left-turner must yield to), left 0.03 veh/s (108 veh/h), right 0.03 veh/s.
     Total 0.68 veh/s = 2448 veh/h. Vehicle types: "nmp_mix" from ../vtypes.add.xml. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <route id="S_N" edges="SC SC.bay CN"/>
    <route id="S_W" edges="SC SC.bay CW"/>
    <route id="S_E" edges="SC SC.bay CE"/>
    <route id="N_S" edges="NC NC.bay CS"/>
    <route id="N_E" edges="NC NC.bay CE"/>
    <route id="N_W" edges="NC NC.bay CW"/>
    <route id="E_W" edges="EC EC.bay CW"/>
    <route id="E_S" edges="EC EC.bay CS"/>
    <route id="E_N" edges="EC EC.bay CN"/>
    <route id="W_E" edges="WC WC.bay CE"/>
    <route id="W_N" edges="WC WC.bay CN"/>
    <route id="W_S" edges="WC WC.bay CS"/>
    <flow id="S_N" route="S_N" type="nmp_mix" begin="0" end="3600" period="exp(0.11)" departLane="best" departSpeed="max"/>
    <flow id="S_W" route="S_W" type="nmp_mix" begin="0" end="3600" period="exp(0.03)" departLane="best" departSpeed="max"/>
    <flow id="S_E" route="S_E" type="nmp_mix" begin="0" end="3600" period="exp(0.03)" departLane="best" departSpeed="max"/>
    <flow id="N_S" route="N_S" type="nmp_mix" begin="0" end="3600" period="exp(0.11)" departLane="best" departSpeed="max"/>
    <flow id="N_E" route="N_E" type="nmp_mix" begin="0" end="3600" period="exp(0.03)" departLane="best" departSpeed="max"/>
    <flow id="N_W" route="N_W" type="nmp_mix" begin="0" end="3600" period="exp(0.03)" departLane="best" departSpeed="max"/>
    <flow id="E_W" route="E_W" type="nmp_mix" begin="0" end="3600" period="exp(0.11)" departLane="best" departSpeed="max"/>
    <flow id="E_S" route="E_S" type="nmp_mix" begin="0" end="3600" period="exp(0.03)" departLane="best" departSpeed="max"/>
    <flow id="E_N" route="E_N" type="nmp_mix" begin="0" end="3600" period="exp(0.03)" departLane="best" departSpeed="max"/>
    <flow id="W_E" route="W_E" type="nmp_mix" begin="0" end="3600" period="exp(0.11)" departLane="best" departSpeed="max"/>
    <flow id="W_N" route="W_N" type="nmp_mix" begin="0" end="3600" period="exp(0.03)" departLane="best" departSpeed="max"/>
    <flow id="W_S" route="W_S" type="nmp_mix" begin="0" end="3600" period="exp(0.03)" departLane="best" departSpeed="max"/>
</routes>
