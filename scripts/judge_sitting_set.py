#!/usr/bin/env python3
"""Judge every seat of the sitting set (docs/template.md, "Every real frame").

Runs `seat bench-generate --sitting-set DATA`, then `seat generate --json` for each body it
seated, and prints one line a body (fit step, whether the library's elastic bed held it, its
peak and weight share, the worst supporting face's planarity, the supported share) and a
summary: held bodies, the median peak of the seats the template gave, the rescued seats over
it, the supporting faces within 1 % (of the smooth surface handed out, and of its control mesh:
the seat before the weighted fitting, as the same run reports it; a run with
`--no-weighted-fitting` may take another ladder step, docs/template.md), and the weighted
fitting's targets (docs/subdivide.md: sink, mean and peak pressure, the load on the feet and on
the seat pan and back). With --tools (the folder of seat_check.py and bed_check.py) each seat is
also written and judged by both independent checks.

usage: judge_sitting_set.py --seat BUILD/apps/seat/seat --data ../shared/data
                            [--tools ../shared/tools] [--out DIR]
"""
import argparse, json, os, re, statistics, subprocess, sys, tempfile
from concurrent.futures import ThreadPoolExecutor


def bodies_of(seat, data):
    bench = subprocess.run([seat, 'bench-generate', '--sitting-set', data, '--repeat', '1'],
                           capture_output=True, text=True, check=True).stdout
    for line in bench.splitlines():
        # a clip's calibration T-pose is "skipped"; the seated bodies have rows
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
    load = m['contact_load_share']
    row = {'body': label(body), 'step': d['fit']['step'], 'held': bool(m['contact_held']),
           'peak': m['contact_peak_pressure_kpa'], 'bed_share': m['contact_weight_share'],
           'planarity': v['max_support_planarity'], 'share': m['supported_weight_share'],
           'valid': v['valid'], 'sink': m['contact_sink_mm'],
           'mean': m['contact_mean_pressure_kpa'], 'feet': load['feet'],
           'pan_back': load['seat_pan'] + load['back'],
           'control_planarity': d['weighted_fitting']['control_mesh']['max_support_planarity'],
           'surface': d['weighted_fitting']['status']}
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
            'bed_carried': bool(bc.get('carried')), 'bed_peak': bc.get('peak_kpa') or float('nan'),
            'bed_sink': bc.get('sink_mm') or float('nan'),
            'bed_mean': bc.get('mean_kpa') or float('nan'),
            # a part that carries nothing is left out of bed_check.py's shares
            'bed_feet': bc.get('load_share', {}).get('feet', 0.0),
            'bed_pan_back': bc.get('load_share', {}).get('seat_pan', 0.0)
            + bc.get('load_share', {}).get('back', 0.0),
            'vertical_share': sc['support']['supported_vertical_share_of_weight']}


def targets(rows, prefix, name):
    """The weighted fitting's targets (docs/subdivide.md) over rows, by one bed."""
    sink = [r[prefix + 'sink'] for r in rows]
    print('%s: sink median %.1f mm (target 15), worst %.1f (25); peak at most 6.7 kPa on %d of %d '
          '(worst %.2f); mean median %.2f kPa (2.4); feet at most 25 %% on %d; seat pan + back at '
          'least 70 %% on %d'
          % (name, statistics.median(sink), max(sink),
             sum(r[prefix + 'peak'] <= 6.7 for r in rows), len(rows),
             max(r[prefix + 'peak'] for r in rows),
             statistics.median(r[prefix + 'mean'] for r in rows),
             sum(r[prefix + 'feet'] <= 0.25 for r in rows),
             sum(r[prefix + 'pan_back'] >= 0.70 for r in rows)))


def summary(rows, tools):
    template = [r for r in rows if r['step'] == 'template']
    median = statistics.median(r['peak'] for r in template)
    print('\n%d seats, %d valid, %d held by the library\'s bed; supporting faces within 1 %%: '
          '%d of the surfaces handed out, %d of their control meshes'
          % (len(rows), sum(r['valid'] for r in rows), sum(r['held'] for r in rows),
             sum(r['planarity'] <= 0.01 for r in rows),
             sum(r['control_planarity'] <= 0.01 for r in rows)))
    statuses = sorted(set(r['surface'] for r in rows))
    print('weighted fitting: ' + ', '.join('%s %d' % (k, sum(r['surface'] == k for r in rows))
                                           for k in statuses))
    targets(rows, '', 'library bed')
    if tools:
        targets(rows, 'bed_', 'bed_check.py')
        print('seat_check.py supported vertical share of weight: median %.3f (target 0.60)'
              % statistics.median(r['vertical_share'] for r in rows))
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
        print('  %-28s %-13s %-12s held %d  library %6.2f  %.2f x%s'
              % (r['body'], r['step'], r['surface'], r['held'], r['peak'], r['peak'] / median,
                 extra))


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
    tools = bool(a.tools)
    for r in rows:
        print('%-28s %-13s %-12s held %d  peak %6.2f kPa  mean %5.2f  sink %5.1f mm  feet %.2f  '
              'pan+back %.2f  bed share %.3f  planarity %.4f (control %.4f)  share %.3f%s'
              % (r['body'], r['step'], r['surface'], r['held'], r['peak'], r['mean'], r['sink'],
                 r['feet'],
                 r['pan_back'], r['bed_share'], r['planarity'], r['control_planarity'],
                 r['share'], '' if r['valid'] else '  INVALID'))
        if tools:
            print('    bed_check: peak %6.2f kPa  mean %5.2f  sink %5.1f mm  feet %.2f  pan+back %.2f; '
                  'seat_check: valid %d  pairs %d  penetrating %d  vertical share %.3f'
                  % (r['bed_peak'], r['bed_mean'], r['bed_sink'], r['bed_feet'],
                     r['bed_pan_back'], r['check_valid'], r['check_pairs'],
                     r['check_penetrating'], r['vertical_share']))
    summary(rows, a.tools)


if __name__ == '__main__':
    main()
