<?xml version="1.0" encoding="UTF-8"?>
<witsml:tubulars xmlns:witsml="http://www.witsml.org/schemas/1series" version="1.4.1.1">
  <witsml:tubular uidWell="W1" uidWellbore="B1" uid="TB1">
    <witsml:name>8 1/2 in rotary BHA</witsml:name>
    <witsml:tubularComponent uid="c1"><witsml:typeTubularComp>bit</witsml:typeTubularComp><witsml:sequence>1</witsml:sequence><witsml:od uom="in">8.5</witsml:od><witsml:id uom="in">2.25</witsml:id><witsml:len uom="ft">1</witsml:len></witsml:tubularComponent>
    <witsml:tubularComponent uid="c2"><witsml:typeTubularComp>stabilizer</witsml:typeTubularComp><witsml:sequence>2</witsml:sequence><witsml:od uom="mm">171.45</witsml:od><witsml:id uom="in">2.8125</witsml:id><witsml:len uom="ft">5.5</witsml:len><witsml:stabilizer><witsml:lenBlade uom="ft">1.5</witsml:lenBlade><witsml:odBladeMx uom="in">8.4375</witsml:odBladeMx><witsml:distBladeBot uom="ft">2</witsml:distBladeBot><witsml:typeBlade>integral</witsml:typeBlade></witsml:stabilizer></witsml:tubularComponent>
    <witsml:tubularComponent uid="c3"><witsml:typeTubularComp>drill collar</witsml:typeTubularComp><witsml:sequence>3</witsml:sequence><witsml:od uom="in">6.75</witsml:od><witsml:id uom="in">2.8125</witsml:id><witsml:len uom="m">56.69</witsml:len><witsml:wtPerLen uom="lbm/ft">100</witsml:wtPerLen><witsml:grade>4145H</witsml:grade><witsml:connection uid="k3"><witsml:typeThread>NC50</witsml:typeThread></witsml:connection></witsml:tubularComponent>
    <witsml:tubularComponent uid="c4"><witsml:typeTubularComp>heavy weight drill pipe</witsml:typeTubularComp><witsml:sequence>4</witsml:sequence><witsml:od uom="in">5</witsml:od><witsml:id uom="in">3</witsml:id><witsml:len uom="ft">305</witsml:len><witsml:wtPerLen uom="kg/m">73.4</witsml:wtPerLen></witsml:tubularComponent>
    <witsml:tubularComponent uid="c5"><witsml:typeTubularComp>drill pipe</witsml:typeTubularComp><witsml:sequence>5</witsml:sequence><witsml:od uom="in">5</witsml:od><witsml:id uom="in">4.276</witsml:id><witsml:len uom="ft">2500</witsml:len></witsml:tubularComponent>
  </witsml:tubular>
</witsml:tubulars>
