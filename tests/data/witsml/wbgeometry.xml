<?xml version="1.0" encoding="UTF-8"?>
<wbGeometrys xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">
  <wbGeometry uidWell="W1" uidWellbore="B1" uid="G1">
    <wbGeometrySection uid="g1"><typeHoleCasing>casing</typeHoleCasing><mdTop uom="ft">0</mdTop><mdBottom uom="ft">1000</mdBottom><idSection uom="in">8.835</idSection><odSection uom="in">9.625</odSection></wbGeometrySection>
    <wbGeometrySection uid="g2"><typeHoleCasing>open hole</typeHoleCasing><mdTop uom="ft">1000</mdTop><mdBottom uom="ft">3000</mdBottom><idSection uom="in">8.5</idSection></wbGeometrySection>
  </wbGeometry>
</wbGeometrys>
