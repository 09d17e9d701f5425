#!/usr/bin/python3
"""Reference values for tests/wavelet_packet_test.cpp, made by PyWavelets
(Debian python3-pywt): pywt.WaveletPacket(x, 'db4', mode='periodization')
at levels 1-3 of a fixed test signal (length 100, so that level 3 meets an
odd length, 25), every node in natural order, 17 significant digits.

    /usr/bin/python3 scripts/reference/make_wavelet_reference.py > tests/data/wavelet_packet_db4.csv
"""
import math
import sys

import pywt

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
