#!/usr/bin/env python3
"""report.py - figures for make mcu / mcu-test.
  report.py stack DIR ROOT...          worst-case stack from gcc -fcallgraph-info=su (*.ci in DIR)
  report.py compare TARGET QEMU HOST SCALAR TOL   compare qemu and host image output, print
                                       instructions per tick (SysTick under qemu -icount)
  report.py flash MAP                  runtime flash in the linked image: the input sections kept
                                       from the runtime objects (rt/*.o) plus the libgcc members
                                       they pull in (the image's own code and data excluded)"""
import glob, re, struct, sys

def stack(d, roots):
    size, edges = {}, {}
    for f in glob.glob(d + "/*.ci"):
        txt = open(f).read()
        for m in re.finditer(r'node: \{ title: "([^"]+)" label: "([^"]*)"', txt):
            s = re.search(r'(\d+) bytes \((static|dynamic[^)]*)\)', m.group(2))
            if s:
                size[m.group(1)] = int(s.group(1))
                if not s.group(2).startswith('static'):
                    print("   WARNING: %s has %s stack" % (m.group(1), s.group(2)))
            else:
                size.setdefault(m.group(1), None)
        for m in re.finditer(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"', txt):
            edges.setdefault(m.group(1), set()).add(m.group(2))
    ext = set()
    def depth(fn, seen):
        if fn in seen:
            raise SystemExit("recursion through " + fn)
        own = size.get(fn)
        if own is None:
            ext.add(fn)
            own = 0
        return own + max([depth(c, seen | {fn}) for c in edges.get(fn, ())] or [0])
    for r in roots:
        print("   worst-case stack from %s: %d bytes (runtime frames)" % (r, depth(r, set())))
    if ext:
        print("   outside the runtime (libgcc helpers, leaf routines with small frames): " + ", ".join(sorted(ext)))

def parse(path):
    rows = {}
    for line in open(path):
        p = line.split()
        if len(p) == 5 and len(p[0]) == 1:
            rows.setdefault(p[0], []).append([int(x, 16) for x in p[1:]])
    return rows

def f32(u):
    return struct.unpack('<f', struct.pack('<I', u))[0]

def compare(target, qf, hf, scalar, tol):
    q, h = parse(qf), parse(hf)
    if 'I' not in q or q['I'][0][0] != 0:
        raise SystemExit("FAIL %s: init status %s" % (target, q.get('I')))
    ok = True
    if scalar == 'q16':
        same = q['T'] == h['T'] and q['C'] == h['C'] and q['S'] == h['S']
        print("%s q16: %d sampled commands and checksum %08x over %d ticks %s the host q16 build"
              % (target, len(q['T']), q['C'][0][0], q['C'][0][1],
                 "bit-identical to" if same else "DIFFER from"))
        ok = same
    else:
        worst = 0.0
        for a, b in zip(q['T'], h['T']):
            for i in (1, 2):
                worst = max(worst, abs(f32(a[i]) - f32(b[i])))
        same = q['C'] == h['C']
        print("%s float: max |tau_qemu - tau_host| over %d sampled commands = %.3g N m (tol %g); "
              "checksum %s (%08x vs %08x)" % (target, len(q['T']), worst, tol,
                                               "identical" if same else "differs", q['C'][0][0], h['C'][0][0]))
        ok = worst <= tol and q['S'] == h['S']
    sat, fixov, faults, ftick = q['S'][0]
    print("   saturated ticks %d, fixed-point saturations %d, faults 0x%x latched at tick %d" % (sat, fixov, faults, ftick))
    tot, worst, cpk = q['N'][0][0], q['N'][0][1], q['N'][0][2]
    ticks = q['C'][0][1]
    if cpk:
        print("   instructions per tick (qemu -icount, SysTick): mean %.0f, worst %.0f; sizeof(swing_ctrl) = %d B"
              % (tot * 1000.0 / cpk / ticks, worst * 1000.0 / cpk, q['I'][0][1]))
    if not ok:
        raise SystemExit("FAIL: %s output differs from the host build" % target)

def flash(mapfile):
    txt = open(mapfile).read()
    txt = txt[txt.index('Linker script and memory map'):]
    rt, lib, libnames = 0, 0, []
    # an input section: name (possibly on its own line), address, size, object
    for m in re.finditer(r'^ (\.(?:text|rodata|data)[^\s]*)\s+0x([0-9a-f]+)\s+0x([0-9a-f]+) (\S+)$',
                         txt, re.M):
        size, obj = int(m.group(3), 16), m.group(4)
        if size == 0:
            continue
        if '/rt/' in obj:
            rt += size
        elif 'libgcc.a' in obj:
            lib += size
            libnames.append(obj.split('(')[-1].rstrip(')'))
    print("   runtime flash in the linked image: %d B runtime + %d B libgcc (%s) = %d B"
          % (rt, lib, ", ".join(libnames) or "none", rt + lib))

if __name__ == '__main__':
    if sys.argv[1] == 'flash':
        flash(sys.argv[2])
    elif sys.argv[1] == 'stack':
        stack(sys.argv[2], sys.argv[3:])
    else:
        compare(sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5], float(sys.argv[6]))
