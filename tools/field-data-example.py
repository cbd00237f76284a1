#!/usr/bin/env python3
"""Writes examples/field-data/rotary-pendulum-bending-moment.csv: a SYNTHETIC downhole record
(no field measurement) for `bhadyn spectrum`, docs/theory/signal.md and the JsonKeys test.

  tools/field-data-example.py [BHADYN]   (default build/bhadyn)

The tones are placed from the case itself: `bhadyn critical-speeds
examples/rotary-pendulum-12in.json --json -` gives the first lateral natural frequency f1 and the
operating speed N. The bending moment of a collar sensor is a static 15000 ft.lbf, a whirl in the
first lateral mode (4000 ft.lbf at 1.04 f1, a field frequency a few per cent off the model's, as
usual), the once-per-revolution bending of the rotating collar (2500 ft.lbf at N/60) and its
second harmonic (600 ft.lbf at 2N/60), plus Gaussian noise of 300 ft.lbf (seed 19). The
acceleration carries the whirl (0.3 g) and noise (0.05 g); rpm is N with 1 rpm of noise.
Sampled at 50 Hz for 120 s, time stamps to 1 ms.
"""
import json
import math
import pathlib
import random
import subprocess
import sys

root = pathlib.Path(__file__).resolve().parent.parent
bhadyn = sys.argv[1] if len(sys.argv) > 1 else str(root / "build" / "bhadyn")
case = root / "examples" / "rotary-pendulum-12in.json"
result = json.loads(
    subprocess.run([bhadyn, "critical-speeds", str(case), "--json", "-"], check=True,
                   capture_output=True, text=True).stdout)
f1 = next(m["frequency_hz"] for m in result["modes"] if m["kind"] == "lateral")
rpm = result["operating_rpm"]
fs, duration = 50.0, 120.0
whirl, once = 1.04 * f1, rpm / 60.0
rng = random.Random(19)
out = root / "examples" / "field-data" / "rotary-pendulum-bending-moment.csv"
out.parent.mkdir(exist_ok=True)
with open(out, "w") as f:
    f.write("# SYNTHETIC record, not field data: written by tools/field-data-example.py from the\n")
    f.write(f"# case examples/rotary-pendulum-12in.json (first lateral mode {f1:.4f} Hz, "
            f"operating {rpm:g} rpm).\n")
    f.write(f"# Whirl tone at 1.04 x f1 = {whirl:.4f} Hz, 1x = {once:.4f} Hz, 2x; Gaussian noise.\n")
    f.write("time [s], bending_moment [ft.lbf], accel_lateral [g], rpm [rpm]\n")
    for i in range(int(fs * duration)):
        t = i / fs
        m = (15000.0 + 4000.0 * math.sin(2 * math.pi * whirl * t)
             + 2500.0 * math.sin(2 * math.pi * once * t + 0.4)
             + 600.0 * math.sin(2 * math.pi * 2 * once * t + 1.1) + rng.gauss(0.0, 300.0))
        a = 0.3 * math.sin(2 * math.pi * whirl * t + 0.9) + rng.gauss(0.0, 0.05)
        r = rpm + rng.gauss(0.0, 1.0)
        f.write(f"{t:.3f}, {m:.1f}, {a:.4f}, {r:.2f}\n")
print(f"wrote {out.relative_to(root)}: f1 {f1:.4f} Hz, whirl {whirl:.4f} Hz, 1x {once:.4f} Hz")
