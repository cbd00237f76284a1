#pragma once
// WITSML 1.4.1.1 documents written by the tests themselves, following the schema's element names
// (trajectorys/trajectory/trajectoryStation, tubulars/tubular/tubularComponent, wbGeometrys,
// bhaRuns): a realistic well of a few hundred stations, a 20-component rotary BHA in mixed units.

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace bhadyn::witsml::testing {

inline std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline std::string measure(const std::string& tag, double v, const std::string& uom) {
  return "<" + tag + " uom=\"" + uom + "\">" + num(v) + "</" + tag + ">";
}

// A station as the tests build it, in feet and degrees (the CSV path gets the same numbers).
struct Station {
  double md_ft = 0.0;
  double inc_deg = 0.0;
  double azi_deg = 0.0;
};

// Vertical to 1500 ft, build 3 deg/100ft with a slow right turn to 60 deg, then hold: a station
// every 30 ft to 9000 ft (301 stations).
inline std::vector<Station> reference_stations() {
  std::vector<Station> out;
  for (int i = 0; i <= 300; ++i) {
    Station s;
    s.md_ft = 30.0 * i;
    s.inc_deg = s.md_ft <= 1500.0 ? 0.0 : std::min(60.0, 0.03 * (s.md_ft - 1500.0));
    s.azi_deg = s.md_ft <= 1500.0 ? 0.0 : 35.0 + 0.004 * (s.md_ft - 1500.0);
    out.push_back(s);
  }
  return out;
}

constexpr double kFootInMeters = 0.3048;  // exact (NIST SP 811)
constexpr double kDegreeInRadians = 3.14159265358979323846 / 180.0;

// Mixed units: MD in ft on even stations and m on odd ones, inclination in dega, rad on every
// third, azimuth in dega. Station 0 is the tie-on. `extra` goes into station 5 (vendor data).
inline std::string trajectory_xml(const std::vector<Station>& stations, const std::string& ns = "",
                                  const std::string& extra = "") {
  const auto tag = [&](const std::string& t) { return ns + t; };
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<" + tag("trajectorys") +
                  (ns.empty() ? " xmlns=\"http://www.witsml.org/schemas/1series\""
                              : " xmlns:" + ns.substr(0, ns.size() - 1) +
                                    "=\"http://www.witsml.org/schemas/1series\"") +
                  " version=\"1.4.1.1\">\n<" + tag("trajectory") +
                  " uidWell=\"W1\" uidWellbore=\"B1\" uid=\"T1\">\n<" + tag("nameWell") +
                  ">Test Well 1</" + tag("nameWell") + ">\n<" + tag("name") + ">MWD survey</" +
                  tag("name") + ">\n";
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const Station& s = stations[i];
    x += "<" + tag("trajectoryStation") + " uid=\"s" + std::to_string(i) + "\">";
    x += "<" + tag("typeTrajStation") + ">" + (i == 0 ? "tie in point" : "magnetic MWD") + "</" +
         tag("typeTrajStation") + ">";
    x += i % 2 == 0 ? measure(tag("md"), s.md_ft, "ft")
                    : measure(tag("md"), s.md_ft * kFootInMeters, "m");
    x += i % 3 == 0 ? measure(tag("incl"), s.inc_deg * kDegreeInRadians, "rad")
                    : measure(tag("incl"), s.inc_deg, "dega");
    x += measure(tag("azi"), s.azi_deg, "dega");
    if (i == 5) x += extra;
    x += "</" + tag("trajectoryStation") + ">\n";
  }
  x += "</" + tag("trajectory") + ">\n</" + tag("trajectorys") + ">\n";
  return x;
}

struct Tubular {
  std::string type;
  double od_in, id_in, len_ft;
  double blade_od_in = 0.0;  // stabilizer blades when > 0
  double blade_len_ft = 0.0;
  bool metric = false;  // od/id in mm, len in m, weight in kg/m
  double weight_lbft = 0.0;
};

// The 20-component rotary BHA of an 8 1/2 in hole, bit first, 5 in drill pipe on top.
inline std::vector<Tubular> reference_bha() {
  std::vector<Tubular> b = {
      {"bit", 8.5, 2.25, 1.0},
      {"stabilizer", 6.75, 2.8125, 5.5, 8.4375, 1.5},
      {"sub-float", 6.75, 2.8125, 3.0, 0, 0, true},
      {"non-magnetic collar", 6.75, 2.8125, 31.0, 0, 0, false, 101.0},
      {"mwd tool", 6.75, 3.25, 31.0, 0, 0, true, 95.0},
      {"stabilizer", 6.75, 2.8125, 6.0, 8.4375, 1.5},
  };
  for (int i = 0; i < 8; ++i)
    b.push_back({"drill collar", 6.75, 2.8125, 31.0, 0, 0, i % 2 == 1});
  b.push_back({"jar", 6.5, 2.75, 32.0});
  b.push_back({"drill collar", 6.75, 2.8125, 31.0});
  b.push_back({"drill collar", 6.75, 2.8125, 31.0});
  b.push_back({"sub-crossover", 6.75, 2.25, 3.0});
  b.push_back({"heavy weight drill pipe", 5.0, 3.0, 305.0, 0, 0, false, 49.3});
  b.push_back({"drill pipe", 5.0, 4.276, 7000.0, 0, 0, false, 22.6});
  return b;
}

// `extra` goes into the first component (vendor data); sequence numbers are 1 = bit.
inline std::string tubular_xml(const std::vector<Tubular>& comps, const std::string& extra = "") {
  std::string x =
      "<?xml version=\"1.0\"?>\n<tubulars xmlns=\"http://www.witsml.org/schemas/1series\" "
      "version=\"1.4.1.1\">\n<tubular uidWell=\"W1\" uidWellbore=\"B1\" uid=\"TB1\">"
      "<nameWell>Test Well 1</nameWell><name>8 1/2 in rotary BHA</name>"
      "<typeTubularAssy>drilling</typeTubularAssy>\n";
  for (std::size_t i = 0; i < comps.size(); ++i) {
    const Tubular& c = comps[i];
    x += "<tubularComponent uid=\"c" + std::to_string(i + 1) + "\"><typeTubularComp>" + c.type +
         "</typeTubularComp><sequence>" + std::to_string(i + 1) + "</sequence>";
    x += c.metric ? measure("od", c.od_in * 25.4, "mm") + measure("id", c.id_in * 25.4, "mm") +
                        measure("len", c.len_ft * kFootInMeters, "m")
                  : measure("od", c.od_in, "in") + measure("id", c.id_in, "in") +
                        measure("len", c.len_ft, "ft");
    if (c.weight_lbft > 0.0) {
      x += c.metric ? measure("wtPerLen", c.weight_lbft * 0.45359237 / kFootInMeters, "kg/m")
                    : measure("wtPerLen", c.weight_lbft, "lbm/ft");
    }
    x += "<grade>4145H</grade>";
    x +=
        "<connection uid=\"k" + std::to_string(i) + "\"><typeThread>NC50</typeThread></connection>";
    if (c.blade_od_in > 0.0) {
      x += "<stabilizer><lenBlade uom=\"ft\">" + num(c.blade_len_ft) +
           "</lenBlade><odBladeMx uom=\"in\">" + num(c.blade_od_in) +
           "</odBladeMx><typeBlade>integral</typeBlade></stabilizer>";
    }
    if (i == 0) x += extra;
    x += "</tubularComponent>\n";
  }
  x += "</tubular>\n</tubulars>\n";
  return x;
}

inline std::string wb_geometry_xml() {
  return "<?xml version=\"1.0\"?>\n<wbGeometrys xmlns=\"http://www.witsml.org/schemas/1series\" "
         "version=\"1.4.1.1\"><wbGeometry uidWell=\"W1\" uidWellbore=\"B1\" uid=\"G1\">"
         "<nameWell>Test Well 1</nameWell><name>geometry</name>"
         "<wbGeometrySection uid=\"g1\"><typeHoleCasing>casing</typeHoleCasing>"
         "<mdTop uom=\"ft\">0</mdTop><mdBottom uom=\"ft\">3000</mdBottom>"
         "<idSection uom=\"in\">8.835</idSection><odSection uom=\"in\">9.625</odSection>"
         "</wbGeometrySection><wbGeometrySection uid=\"g2\"><typeHoleCasing>open hole"
         "</typeHoleCasing><mdTop uom=\"m\">914.4</mdTop><mdBottom uom=\"ft\">9000</mdBottom>"
         "<idSection uom=\"mm\">215.9</idSection></wbGeometrySection></wbGeometry></wbGeometrys>\n";
}

inline std::string bha_run_xml() {
  return "<?xml version=\"1.0\"?>\n<bhaRuns xmlns=\"http://www.witsml.org/schemas/1series\" "
         "version=\"1.4.1.1\"><bhaRun uidWell=\"W1\" uidWellbore=\"B1\" uid=\"R1\">"
         "<nameWell>Test Well 1</nameWell><name>Run 1</name><tubular uidRef=\"TB1\">BHA</tubular>"
         "<dTimStart>2026-12-01T06:00:00Z</dTimStart><numBitRun>1</numBitRun>"
         "<drillingParams uid=\"p1\"><rpmMn uom=\"rpm\">60</rpmMn><rpmMx uom=\"rpm\">160</rpmMx>"
         "<wobMn uom=\"klbf\">10</wobMn><wobMx uom=\"klbf\">30</wobMx>"
         "<flowrateMn uom=\"galUS/min\">400</flowrateMn><flowrateMx uom=\"galUS/min\">500"
         "</flowrateMx></drillingParams></bhaRun></bhaRuns>\n";
}

}  // namespace bhadyn::witsml::testing
