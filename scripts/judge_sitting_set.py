#!/usr/bin/env python3
"""Judge every seat of the sitting set (docs/template.md, "Every real frame").

Runs `seat bench-generate --sitting-set DATA`, then `seat generate --json` for each body it
seated, and prints one line a body (fit step, whether the library's elastic bed held it, its
peak and weight share, the worst supporting face's planarity, the supported share) and a
summary: held bodies, the median peak of the seats the template gave, the rescued seats over
it, and the supporting faces within 1 %. With --tools (the folder of seat_check.py and
bed_check.py) each seat is also written and judged by both independent checks.

usage: judge_sitting_set.py --seat BUILD/apps/seat/seat --data ../shared/data
                            [--tools ../shared/tools] [--out DIR]
"""
import argparse, json, os, re, statistics, subprocess, sys, tempfile
from concurrent.futures import ThreadPoolExecutor


def bodies_of(seat, data):
    bench = subprocess.run([seat, 'bench-generate', '--sitting-set', data, '--repeat', '1'],
                           capture_output=True, text=True, check=True).stdout
    for line in bench.splitlines():
        # "ok" with 0 rows: a clip's calibration T-pose, skipped by the set
        m = re.match(r'^(\S+)(?: ([mf])(\d\.\d\d)/(\d+))?\s+ok\s+(\d+)\s', line)
        if m and int(m.group(5)) > 0:
            yield m.groups()[:4]


def generate_args(body, data):
    name, sex, stature, mass = body
    if not sex:
        return [os.path.join(data, 'fixtures', name)]
    shape = ['--sex', 'male' if sex == 'm' else 'female', '--stature', stature, '--mass', mass]
    if '.bvh:' in name:
        clip, frame = name.split(':')
        return shape + ['--bvh', os.path.join(data, 'cmu_bvh', clip), '--frame', frame]
    return shape + ['--pose', name]


def label(body):
    name, sex, stature, mass = body
    return name if not sex else '%s %s%s/%s' % (name, sex, stature, mass)


def judge(body, a):
    tag = re.sub(r'[^A-Za-z0-9_.-]', '_', label(body))
    out = ['-o', '']
    if a.tools:
        out = ['-o', os.path.join(a.out, tag + '.obj'), '--body-out', os.path.join(a.out, tag + '_body')]
    r = subprocess.run([a.seat, 'generate', '--json'] + generate_args(body, a.data) + out,
                       capture_output=True, text=True)
    d = json.loads(r.stdout)
    m, v = d['metrics'], d['validity']
    row = {'body': label(body), 'step': d['fit']['step'], 'held': bool(m['contact_held']),
           'peak': m['contact_peak_pressure_kpa'], 'bed_share': m['contact_weight_share'],
           'planarity': v['max_support_planarity'], 'share': m['supported_weight_share'],
           'valid': v['valid']}
    if a.tools:
        row.update(independent_checks(a, tag))
    return row


def independent_checks(a, tag):
    body = os.path.join(a.out, tag + '_body')
    common = ['--body', body + '.obj', '--skel', body + '.skel.json',
              '--seat', os.path.join(a.out, tag + '.obj'), '--json']
    sc = json.loads(subprocess.run([sys.executable, os.path.join(a.tools, 'seat_check.py'),
                                    '--softness', '0.03'] + common,
                                   capture_output=True, text=True).stdout)
    bc = json.loads(subprocess.run([sys.executable, os.path.join(a.tools, 'bed_check.py')] + common,
                                   capture_output=True, text=True).stdout)
    return {'check_valid': sc['seat_mesh']['valid'],
            'check_pairs': sc['seat_mesh']['self_intersecting_triangle_pairs'],
            'check_penetrating': sc['penetration']['penetrating_vertices'],
            'bed_carried': bool(bc.get('carried')), 'bed_peak': bc.get('peak_kpa') or float('nan')}


def summary(rows, tools):
    template = [r for r in rows if r['step'] == 'template']
    median = statistics.median(r['peak'] for r in template)
    print('\n%d seats, %d valid, %d held by the library\'s bed; supporting faces within 1 %%: %d'
          % (len(rows), sum(r['valid'] for r in rows), sum(r['held'] for r in rows),
             sum(r['planarity'] <= 0.01 for r in rows)))
    line = 'median peak of the %d template seats: library %.2f kPa' % (len(template), median)
    check_median = None
    if tools:
        check_median = statistics.median(r['bed_peak'] for r in template)
        line += ', bed_check.py %.2f kPa' % check_median
        print('seat_check.py --softness 0.03: %d valid, %d self-intersecting triangle pairs, '
              '%d penetrating vertices; bed_check.py carried %d'
              % (sum(r['check_valid'] for r in rows), sum(r['check_pairs'] for r in rows),
                 sum(r['check_penetrating'] for r in rows), sum(r['bed_carried'] for r in rows)))
    print(line)
    print('rescued seats (peak over the median):')
    for r in sorted((r for r in rows if r['step'] != 'template'), key=lambda r: -r['peak']):
        extra = ('   bed_check %6.2f  %.2f x' % (r['bed_peak'], r['bed_peak'] / check_median)
                 if tools else '')
        print('  %-28s %-13s held %d  library %6.2f  %.2f x%s'
              % (r['body'], r['step'], r['held'], r['peak'], r['peak'] / median, extra))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--seat', required=True)
    ap.add_argument('--data', required=True)
    ap.add_argument('--tools')
    ap.add_argument('--out')
    a = ap.parse_args()
    if a.tools and not a.out:
        a.out = tempfile.mkdtemp(prefix='seat_judge_')
    if a.out:
        os.makedirs(a.out, exist_ok=True)
    bodies = list(bodies_of(a.seat, a.data))
    with ThreadPoolExecutor(os.cpu_count() or 1) as pool:
        rows = list(pool.map(lambda b: judge(b, a), bodies))
    for r in rows:
        print('%-28s %-13s held %d  peak %6.2f kPa  bed share %.3f  planarity %.4f  share %.3f%s'
              % (r['body'], r['step'], r['held'], r['peak'], r['bed_share'], r['planarity'],
                 r['share'], '' if r['valid'] else '  INVALID'))
    summary(rows, a.tools)


if __name__ == '__main__':
    main()
