#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""0.2 % offset yield of demcp runs, measured against a purely elastic run of the same specimen.

    offset_yield.py ELASTIC_DIR RUN_DIR...

ELASTIC_DIR is the same run with a slip resistance no stress reaches (e.g. --set plasticity.crss=1e12).
The plastic strain of a run is its strain less the elastic run's strain at the same stress, so the
start-up ramp, where the stress leads the extensometer, counts as elastic in both; the yield is the
stress where that plastic strain reaches the offset (--offset, default 0.002).
"""
import argparse
import csv

import numpy as np


def curve(folder):
    rows = list(csv.DictReader(open(folder + "/stress_strain.csv")))
    return (np.array([float(r["strain"]) for r in rows]), np.array([float(r["stress_Pa"]) for r in rows]))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("elastic")
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--offset", type=float, default=0.002)
    args = parser.parse_args()
    strain_el, stress_el = curve(args.elastic)
    first = int(np.argmax(stress_el > 0.05 * stress_el.max()))  # past the first few records of rest
    strain_el, stress_el = strain_el[first:], stress_el[first:]
    for run in args.runs:
        strain, stress = curve(run)
        plastic = strain - np.interp(stress, stress_el, strain_el, right=np.nan)
        k = int(np.argmax(plastic > args.offset))
        if k == 0:
            print(f"{run}: no offset yield")
            continue
        y = stress[k - 1] + (stress[k] - stress[k - 1]) * (args.offset - plastic[k - 1]) / (plastic[k] - plastic[k - 1])
        print(f"{run}: yield {y / 1e6:.2f} MPa")


if __name__ == "__main__":
    main()
