"""Data of the reference ship's box hull, shared by make-box-mesh.py and tabulate.py.

SI units, frames: x forward (bow at +x), y to port, z up, z = 0 at the calm surface.
`python3 box.py zg|omegas` prints z_G or the wave frequencies (rad/s) for run-nemoh-box.sh.
"""
import math
import sys

L, B = 9.0, 2.0                 # length, beam
MASS = 3867.97                  # kg
RHO, G = 1025.0, 9.80665
T = MASS / (RHO * L * B)        # draft, 0.2096461 m
KG = 0.8                        # CG above the keel
ZG = KG - T                     # CG above the calm waterline, 0.590... m
R_ROLL, R_PITCH, R_YAW = 0.7, 2.25, 2.25   # radii of gyration about the CG
PERIODS = [2.5, 2.75, 3.0, 3.25, 3.5, 3.75, 4.0, 4.4, 4.8, 5.2, 5.6, 6.0,
           7.0, 8.0, 9.0, 10.0, 12.0]

if __name__ == "__main__":
    what = sys.argv[1]
    if what == "zg":
        print(repr(ZG))
    elif what == "omegas":
        print(" ".join(repr(2 * math.pi / p) for p in PERIODS))
    else:
        sys.exit("unknown: " + what)
