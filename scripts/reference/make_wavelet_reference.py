#!/usr/bin/python3
"""Reference values for tests/wavelet_packet_test.cpp, made by PyWavelets
(Debian python3-pywt): pywt.WaveletPacket(x, 'db4', mode='periodization')
at levels 1-3 of a fixed test signal (length 100, so that level 3 meets an
odd length, 25), every node in natural order, 17 significant digits.

    /usr/bin/python3 scripts/reference/make_wavelet_reference.py > tests/data/wavelet_packet_db4.csv
    /usr/bin/python3 scripts/reference/make_wavelet_reference.py --compare-phase
        # how far the previous phase, x[(2k + i) mod N], was from PyWavelets':
        # level-3 band RMS on a 1 s road-like frame at 200 Hz (seeded)
"""
import math
import sys

import pywt

if len(sys.argv) > 1 and sys.argv[1] == "--compare-phase":
    import numpy as np
    lo = np.array(pywt.Wavelet('db4').dec_lo)[::-1]
    L = len(lo)
    hi = np.array([(-1) ** i * lo[L - 1 - i] for i in range(L)])

    def step(x, s):
        x = list(x) + ([x[-1]] if len(x) % 2 else [])
        n = len(x)
        return ([sum(lo[i] * x[(2 * k + s + i) % n] for i in range(L)) for k in range(n // 2)],
                [sum(hi[i] * x[(2 * k + s + i) % n] for i in range(L)) for k in range(n // 2)])

    def level(x, s, depth):
        nodes = {'': x}
        for _ in range(depth):
            nodes = {p + c: v for p, y in nodes.items() for c, v in zip('ad', step(y, s))}
        return nodes

    rng = np.random.RandomState(3)
    frame = np.cumsum(rng.randn(200)) * 0.1 + rng.randn(200)
    old, new = level(frame, 0, 3), level(frame, 1 - L // 2, 3)
    ref = pywt.WaveletPacket(frame, 'db4', mode='periodization', maxlevel=3)
    assert all(np.allclose(new[p], ref[p].data) for p in new)
    r = [abs(np.sqrt(np.mean(np.square(old[p]))) / np.sqrt(np.mean(np.square(new[p]))) - 1) for p in old]
    print("level-3 band RMS, previous phase against PyWavelets': min %.3f, median %.3f, max %.3f" %
          (min(r), float(np.median(r)), max(r)))
    sys.exit(0)

N = 100
x = [math.sin(0.3 * n) + 0.5 * math.cos(1.7 * n + 0.2) + 0.01 * n - 0.2 * (n % 7 == 3) for n in range(N)]
wp = pywt.WaveletPacket(data=x, wavelet='db4', mode='periodization', maxlevel=3)
out = sys.stdout
out.write("# pywt %s WaveletPacket(db4, periodization); signal: sin(0.3 n) + 0.5 cos(1.7 n + 0.2) + 0.01 n"
          " - 0.2 [n mod 7 == 3], n = 0..99\n" % pywt.__version__)
out.write("path,index,value\n")
for level in (1, 2, 3):
    for node in wp.get_level(level, order='natural'):
        for i, v in enumerate(node.data):
            out.write("%s,%d,%.17g\n" % (node.path, i, v))
