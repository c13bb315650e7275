#!/usr/bin/env python3
"""Writes the example block B21P (examples/blocks/B21P.weld and B21P.csv) and the robot
systems cart02..cart06 it uses. Example data, not measurements: run it again and the files
come out the same (a fixed seed).

B21P is a VLCC double-bottom block, frames 45 to 52: eight floors crossed by a centre
girder and six bottom longitudinals. Every floor face is a row of cart placements: where a
longitudinal passes, the combined section on the fore face and the boxing on the aft face;
between longitudinals, the horizontal fillet; at the girder, the vertical fillet on each of
its sides and the fillet along its foot; between the girder and the first longitudinal, the
toe of a bracket at the floor's foot; on the fore face, a collar closing the first
longitudinal's slot. The dimensions vary as they do in a block: the datum bars sit lower toward
the bilge, the longitudinals shrink toward the sides, plate thicknesses follow the scantlings.
"""
import csv
import random

rng = random.Random(21)
# The section types added later draw from a generator of their own, so that the sections
# of the first four types keep their values.
rng_added = random.Random(13)

# cart02..cart06: plausible calibrations of other mini6 units (cart01 is the paper's).
CART01 = {
    'links': {1: {'alpha': -90.494}, 2: {'dtheta': 0.482, 'a': 349.515, 'beta': 0.737},
              3: {'dtheta': -0.248, 'alpha': -88.474},
              4: {'dtheta': -0.341, 'a': 2.549, 'd': 350.911, 'alpha': 89.474}, 5: {'dtheta': 0.075, 'alpha': -89.951}},
    'base': (428.174, 814.422, 343.116, -90.369, -1.256, 0.279),
    'tool': (0.287, 2.941, 428.771, 0, -18, 0),
}
NOMINAL = {'dtheta': 0.0, 'a': {2: 350.0, 4: 0.0}, 'd': {3: 80.0, 4: 350.0, 5: -80.0}, 'alpha': {1: -90, 3: -90, 4: 90, 5: -90}, 'beta': 0.0}
UNITS = {'dtheta': 'deg', 'a': 'mm', 'd': 'mm', 'alpha': 'deg', 'beta': 'deg'}


def system(n):
    name = 'cart%02d' % n
    lines = ['// %s: a calibrated mini6 on its cart. EXAMPLE DATA for examples/blocks, made up by' % name,
             '// examples/blocks/generate.py as a plausible calibration of another unit: not a measurement.',
             '', 'import robots/mini6', '',
             'system %s : mini6 calibrated 2026-11-%02d from "example data (generate.py)" {' % (name, 2 + n)]
    for link in range(1, 6):
        fields = []
        for key, spread in (('dtheta', 0.4), ('a', 1.5), ('d', 1.0), ('alpha', 0.5), ('beta', 0.6)):
            nominal = NOMINAL[key] if not isinstance(NOMINAL[key], dict) else NOMINAL[key].get(link, 0.0)
            if key == 'beta' and link != 2:
                continue  # beta only between the parallel axes 2 and 3
            if key == 'a' and link not in (2, 4) or key == 'd' and link not in (3, 4, 5):
                continue
            value = nominal + rng.uniform(-spread, spread)
            fields.append('%s = %.3f %s' % (key, value, UNITS[key]))
        lines.append('  link %d { %s }' % (link, ', '.join(fields)))
    b = [v + rng.uniform(-3, 3) for v in CART01['base'][:3]] + [CART01['base'][3] + rng.uniform(-0.6, 0.6),
                                                                rng.uniform(-1.5, 1.5), rng.uniform(-0.5, 0.5)]
    t = (rng.uniform(-0.5, 0.5), rng.uniform(-3, 3), 410 + rng.uniform(10, 20), 0, -18, 0)
    lines += ['', '  base = pose(%.3f mm, %.3f mm, %.3f mm, %.3f deg, %.3f deg, %.3f deg)' % tuple(b),
              '  tool = pose(%.3f mm, %.3f mm, %.3f mm, %g deg, %g deg, %g deg)' % tuple(t), '}']
    with open('systems/%s.weld' % name, 'w') as f:
        f.write('\n'.join(lines) + '\n')


for n in range(2, 7):
    system(n)

FRAMES = range(45, 53)
LONGITUDINALS = ['L1', 'L2', 'L3', 'L4', 'L5', 'L6']  # from the centre girder outboard
rows = []  # (id, type, robot, {param: mm})


def mm(lo, hi, step=1):
    return round(rng.uniform(lo, hi) / step) * step


for frame in FRAMES:
    floor_t = rng.choice([11, 12, 12, 13])
    for face in ('F', 'A'):  # the floor's fore and aft faces
        # Datum bars sit lower toward the bilge: depth grows outboard.
        base_depth = mm(300, 330)
        girder = {'depth': base_depth, 'floor_t': floor_t, 'girder_t': rng.choice([14, 15, 16]),
                  'scallop': 35, 'seam': mm(200, base_depth - 40, 5)}
        rows.append(('%d%sG' % (frame, face), 'vertical_fillet', girder))
        rows.append(('%d%sGM' % (frame, face), 'vertical_fillet_mirrored', girder))  # the girder's other side
        rows.append(('%d%sGF' % (frame, face), 'girder_foot',
                     {'depth': base_depth, 'floor_t': floor_t, 'girder_t': girder['girder_t'], 'scallop': 35,
                      'length': round(rng_added.uniform(140, 200) / 5) * 5, 'leg': 6}))
        rows.append(('%d%sB' % (frame, face), 'bracket_toe',
                     {'depth': base_depth, 'floor_t': floor_t, 'bracket_t': 10,
                      'height': round(rng_added.uniform(140, 180) / 5) * 5,
                      'incline': rng_added.choice([22, 25, 28]), 'width': round(rng_added.uniform(250, 350) / 10) * 10}))
        for i, lng in enumerate(LONGITUDINALS):
            depth = base_depth + 8 * i + mm(-4, 4)
            web_h = mm(150, 170) + 12 * (5 - i)  # bigger longitudinals inboard
            web_t = 12 if i < 3 else 11
            if face == 'F':
                rows.append(('%d%s%s' % (frame, face, lng), 'combined',
                             {'depth': depth, 'floor_t': floor_t, 'web_t': web_t, 'web_h': web_h, 'scallop': 35,
                              'fillet': mm(150, 250, 5)}))
                if i == 0:
                    rows.append(('%d%s%sC' % (frame, face, lng), 'collar_plate',
                                 {'depth': depth, 'floor_t': floor_t, 'web_t': web_t, 'web_h': web_h, 'collar_t': 10,
                                  'collar_w': round(rng_added.uniform(90, 130) / 5) * 5}))
            else:
                rows.append(('%d%s%s' % (frame, face, lng), 'boxing',
                             {'depth': depth, 'floor_t': floor_t, 'web_t': web_t, 'web_h': web_h, 'scallop': 35}))
            if i < len(LONGITUDINALS) - 1:
                rows.append(('%d%s%sH' % (frame, face, lng), 'horizontal_fillet',
                             {'depth': depth + 4, 'floor_t': min(floor_t, 12), 'bottom_t': rng.choice([18, 19, 20]),
                              'length': mm(420, 560, 10), 'leg': 6}))

TYPES = ('vertical_fillet', 'horizontal_fillet', 'boxing', 'combined', 'vertical_fillet_mirrored', 'girder_foot',
         'bracket_toe', 'collar_plate')
UNIT = {'incline': 'deg'}  # every other parameter is a length in mm

# Six robots, each a run of consecutive placements (what one robot welds in one shift).
per_robot = -(-len(rows) // 6)
robot_of = lambda k: 'cart%02d' % (k // per_robot + 1)

with open('B21P.weld', 'w') as f:
    f.write('// B21P: a VLCC double-bottom block, frames 45-52, as a block manifest. EXAMPLE DATA,\n')
    f.write('// written by examples/blocks/generate.py (B21P.csv is the same block as a table).\n\n')
    for t in TYPES:
        f.write('import programs/%s\n' % t)
    f.write('import robots/cart01\n')
    for n in range(2, 7):
        f.write('import "systems/cart%02d.weld"\n' % n)
    f.write('\nblock B21P "VLCC double bottom, frames 45-52" {\n')
    for k, (sid, type_, values) in enumerate(rows):
        fields = ', '.join('%s = %d %s' % (p, v, UNIT.get(p, 'mm')) for p, v in values.items())
        f.write('  section S%s : %s { %s } robot %s\n' % (sid, type_, fields, robot_of(k)))
    f.write('}\n')

params = ['depth', 'floor_t', 'girder_t', 'bottom_t', 'web_t', 'web_h', 'scallop', 'seam', 'length', 'leg', 'fillet',
          'bracket_t', 'height', 'incline', 'width', 'collar_t', 'collar_w']
with open('B21P.csv', 'w', newline='') as f:
    w = csv.writer(f, lineterminator='\n')
    w.writerow(['section', 'type', 'robot'] + ['%s [%s]' % (p, UNIT.get(p, 'mm')) for p in params])
    for k, (sid, type_, values) in enumerate(rows):
        w.writerow(['S' + sid, type_, robot_of(k)] + [values.get(p, '') for p in params])
print(len(rows), 'sections')
