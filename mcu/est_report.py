#!/usr/bin/env python3
"""est_report.py - compare the estimator image's qemu output with the host build's (every
output bit, by checksum) and print instructions per tick (mk/runtime.mk mcu-test-est).
usage: est_report.py <target> <qemu.out> <host.out>"""
import sys


def lines(path):
    out = {}
    for l in open(path):
        f = l.split()
        if len(f) == 5 and len(f[0]) == 1:
            out[f[0]] = [int(x, 16) for x in f[1:]]
    return out


def main():
    t, q, h = sys.argv[1], lines(sys.argv[2]), lines(sys.argv[3])
    for k in "ICMHX":
        if k not in q or k not in h:
            print("FAIL: %s: line %s missing (qemu %s, host %s)" % (t, k, k in q, k in h))
            return 1
    if q["I"][0] != 0:
        print("FAIL: %s: swing_est_init returned %d" % (t, q["I"][0]))
        return 1
    if q["C"] != h["C"]:
        print("FAIL: %s: estimator outputs differ: qemu checksum %08x, host %08x"
              % (t, q["C"][0], h["C"][0]))
        return 1
    k = q["I"][2] / 1000.0  # counter counts per instruction
    m, hd, x = q["M"], q["H"], q["X"]
    print("%s swing_est_tick: checksum %08x over %d + %d + %d ticks bit-identical to the host "
          "build; sizeof(swing_est) = %d B" % (t, q["C"][0], m[1], hd[1], x[1], q["I"][1]))
    print("   instructions per tick (qemu -icount, SysTick): motion %.0f (worst %.0f), hold %.0f "
          "(worst %.0f), clipped command %.0f (worst %.0f)"
          % (m[0] / m[1] / k, m[2] / k, hd[0] / hd[1] / k, hd[2] / k, x[0] / x[1] / k, x[2] / k))
    return 0


if __name__ == "__main__":
    sys.exit(main())
