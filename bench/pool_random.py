#!/usr/bin/env python3
"""pool_random.py - compare groups of bench_random runs against one best-known J per cell.

    bench/pool_random.py NAME1 RUN.md ... [-- NAME2 RUN.md ...] ...

Each RUN.md is a bench_random -o output (any set seed, any --start-seed). Per (set seed, cell)
the best known J is the lowest of every run's J_ref (its stored reference) and J_default; each
group then counts its cells within 1.001x and 1.01x of it and those it called infeasible although
a deliverable point is known, per run and in all, with the median and worst wall time per cell.
Single runs judged against their own references can differ by which run improved what; pooled,
every variant is judged against the same points."""
import re
import sys

INF = float('inf')


def read_run(path):
    seed = start = None
    rows = {}
    for line in open(path):
        m = re.search(r'cells, seed (\d+)', line)
        if m:
            seed = int(m.group(1))
        m = re.search(r'start seed: task seed \+ (\d+)', line)
        if m:
            start = int(m.group(1))
        c = [a.strip() for a in line.split('|')]
        if len(c) > 9 and re.match(r'r\d\d-n\d+-', c[1]):
            num = lambda v: float(v) if re.match(r'^[0-9.eE+-]+$', v) else INF
            rows[c[1]] = (num(c[4]), num(c[5]), float(c[8]))
    return seed, (start or 0), rows


def main(argv):
    groups, cur = [], None
    for a in argv:
        if a == '--':
            cur = None
        elif cur is None:
            cur = (a, [])
            groups.append(cur)
        else:
            cur[1].append(read_run(a))
    best = {}
    for _, runs in groups:
        for seed, _, rows in runs:
            for cell, (jr, jd, _) in rows.items():
                k = (seed, cell)
                best[k] = min(best.get(k, INF), jr, jd)
    print('| group | runs | cells | within 1.001x | within 1.01x | false infeasible | '
          'wall median / worst [s] | per run (set.start-seed: 1.001x/1.01x/false inf) |')
    print('|---|---|---|---|---|---|---|---|')
    for name, runs in groups:
        tot = [0, 0, 0, 0]
        times, per = [], []
        for seed, start, rows in sorted(runs, key=lambda r: (r[0], r[1])):
            a = b = fi = 0
            for cell, (_, jd, tm) in rows.items():
                bj = best[(seed, cell)]
                a += jd <= 1.001 * bj
                b += jd <= 1.01 * bj
                fi += jd == INF and bj < INF
                times.append(tm)
            per.append('%d.%d: %d/%d/%d' % (seed, start, a, b, fi))
            for i, v in enumerate((a, b, fi, len(rows))):
                tot[i] += v
        times.sort()
        n = tot[3]
        print('| %s | %d | %d | %d (%.1f %%) | %d (%.1f %%) | %d | %.3f / %.3f | %s |' % (
            name, len(runs), n, tot[0], 100.0 * tot[0] / n, tot[1], 100.0 * tot[1] / n, tot[2],
            times[len(times) // 2], times[-1], ', '.join(per)))


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]) or 0)
