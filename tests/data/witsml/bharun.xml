<?xml version="1.0" encoding="UTF-8"?>
<bhaRuns xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">
  <bhaRun uidWell="W1" uidWellbore="B1" uid="R1"><name>Run 1</name><tubular uidRef="TB1">BHA</tubular><dTimStart>2026-12-01T06:00:00Z</dTimStart>
    <drillingParams uid="p1"><rpmMn uom="rpm">60</rpmMn><rpmMx uom="rpm">160</rpmMx><wobMn uom="kN">50</wobMn><wobMx uom="klbf">30</wobMx><flowrateMn uom="galUS/min">400</flowrateMn><flowrateMx uom="L/min">1900</flowrateMx></drillingParams>
  </bhaRun>
</bhaRuns>
