<?xml version="1.0" encoding="UTF-8"?>
<trajectorys xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">
  <trajectory uidWell="W1" uidWellbore="B1" uid="T1">
    <nameWell>Seed well</nameWell>
    <name>MWD survey</name>
    <trajectoryStation uid="s0"><typeTrajStation>tie in point</typeTrajStation><md uom="ft">0</md><tvd uom="ft">0</tvd><incl uom="dega">0</incl><azi uom="dega">0</azi></trajectoryStation>
    <trajectoryStation uid="s1"><typeTrajStation>magnetic MWD</typeTrajStation><md uom="ft">1000</md><tvd uom="ft">1000</tvd><incl uom="dega">0</incl><azi uom="dega">0</azi></trajectoryStation>
    <trajectoryStation uid="s2"><typeTrajStation>magnetic MWD</typeTrajStation><md uom="m">365.76</md><incl uom="dega">6</incl><azi uom="dega">40</azi><dls uom="dega/100ft">3</dls></trajectoryStation>
    <trajectoryStation uid="s3"><typeTrajStation>magnetic MWD</typeTrajStation><md uom="ft">1400</md><incl uom="rad">0.2094395102393195</incl><azi uom="rad">0.7</azi><dls uom="dega/30m">2.95</dls><corUsed><gravAxialAccelCor uom="m/s2">0</gravAxialAccelCor></corUsed></trajectoryStation>
    <trajectoryStation uid="s4"><statusTrajStation>rejected</statusTrajStation><md uom="ft">1450</md><incl uom="dega">90</incl><azi uom="dega">0</azi></trajectoryStation>
    <trajectoryStation uid="s5"><typeTrajStation>magnetic MWD</typeTrajStation><md uom="ft">3000</md><incl uom="dega">30</incl><azi uom="dega">45</azi></trajectoryStation>
  </trajectory>
</trajectorys>
