#!/usr/bin/python3
"""Recompute bearingsim's readouts from its CSV trace with numpy/scipy.

usage: spectra.py TRACE.csv RUN.json

The envelope follows MATLAB's envspectrum(x, fs, 'Method', 'demod') as
MODEL.md describes it, written here independently of the C code.  Exits
non-zero, naming the metric, when any value differs by more than 1e-6.
"""
import json
import sys

import numpy as np
from scipy import signal, stats

trace = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1)
run = json.load(open(sys.argv[2]))
t, y, ay = trace[:, 0], trace[:, 2], trace[:, 6]
n = len(t)
fs = run["window"]["sample_rate"]
vcf = run["derived"]["freq"]["vcf"]
k = int(round(vcf / (fs / n)))

disp = 2 * np.abs(np.fft.rfft(y)) / n
if run["scenario"]["analysis"]["spectrum_scaling"] == "paper":
    disp /= 2

f1, f2 = fs / 4, 3 * fs / 8
x = ay - ay.mean()
z = x * np.exp(-2j * np.pi * (f1 + f2) / 2 * np.arange(n) / fs)
h = signal.firwin(51, (f2 - f1) / 2 / (fs / 2), window="hamming")
env = 2 * np.abs(np.convolve(z, h, mode="same"))
env -= env.mean()
envspec = 2 * np.abs(np.fft.rfft(env)) / n

m = run["metrics"]
checks = {
    "y_min": y.min(), "y_max": y.max(), "acc_ptp": np.ptp(ay),
    "acc_rms": np.sqrt(np.mean(ay ** 2)),
    "crest_factor": np.max(np.abs(ay)) / np.sqrt(np.mean(ay ** 2)),
    "kurtosis": stats.kurtosis(ay, fisher=False),
    "disp_line": disp[k], "env_line": envspec[k],
}
bad = 0
for key, want in checks.items():
    got = m[key]
    rel = abs(got - want) / abs(want)
    # The CSV carries 10 significant digits, so allow a little more than that.
    ok = rel < 1e-6
    print(f"{key:14s} bearingsim {got:.9g}  numpy/scipy {want:.9g}  rel {rel:.1e} {'ok' if ok else 'DIFFERS'}")
    bad += not ok
sys.exit(1 if bad else 0)
