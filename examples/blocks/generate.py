#!/usr/bin/env python3
"""Writes the example block B21P (examples/blocks/B21P.weld and B21P.csv) and the robot
systems cart02..cart06 it uses, and the second example block B22P (frames 53-62 of the same
double bottom) welded by a cell of vendor arms, with their systems m10ia01 (a FANUC M-10iA),
ur10e01 (a Universal Robots UR10e), ma1440_01 (a Yaskawa MA1440), kr5arc01 (a KUKA KR 5 arc) and
irb1600_01 (an ABB IRB 1600). Example data, not measurements: run it again and the files
come out the same (fixed seeds).

B21P is a VLCC double-bottom block, frames 45 to 52: eight floors crossed by a centre
girder and six bottom longitudinals. Every floor face is a row of cart placements: where a
longitudinal passes, the combined section (the boxing and the floor's foot to the drain
holes either side); between the drain holes, the horizontal fillet; at the girder, the vertical
fillet on each of its sides (the vertical_fillet where the girder is on the cart's +x: the port
side from the fore face, the starboard side from the aft face) and the fillet along its foot on
that side; between the girder and the first longitudinal, the toe of a bracket at the floor's
foot; on the fore face, a collar closing the first longitudinal's slot. The sections are those
of one physical structure (block_rows says how), so that the OCX model of it gives them back. The dimensions vary as they do in a block: the datum bars sit lower toward
the bilge, the longitudinals shrink toward the sides, plate thicknesses follow the scantlings.
"""
import csv
import os
import random
import sys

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


# generate.py --distinct-ship N FILE writes that ship alone (below).
DISTINCT_SHIP = len(sys.argv) == 4 and sys.argv[1] == '--distinct-ship'
if not DISTINCT_SHIP:
    for n in range(2, 7):
        system(n)

LONGITUDINALS = ['L1', 'L2', 'L3', 'L4', 'L5', 'L6']  # from the centre girder outboard


FRAME_SPACING_MM = 850
LONGITUDINAL_SPACING_MM = 900
SCALLOP_MM = 35
DRAIN_MM = 30           # the drain holes in a floor's foot
CART_FROM_GIRDER_MM = 270  # where a girder section's datum bars rest: the types' girder_x - 430


def block_rows(frames, rng, rng_added, resolution=1):
    """The sections of the floors of `frames`, as one real double bottom has them: (id, type,
    {param: value}); the datum bars' heights (the sections' depths) to `resolution` mm.

    Each floor is one plate either side of the centre girder (y = 0): its top edge (the datum
    bars) a line through its heights at the girder and at each longitudinal (L1 .. L6 at y = 900,
    1800, ...), lower toward the bilge; its foot on the bottom interrupted by the slots (scallops
    of 35 mm round each web) and by drain holes 30 mm wide, `fillet` mm either side of each slot;
    its joint with the girder scalloped at the foot and cut out above `seam`. Its two faces see
    the same plate: the same thickness, heights, slots and drain holes. A section's depth is the
    top edge's height above the foot where its cart's datum bars rest: 270 mm from the girder's
    face, at a web, at a bracket's or a horizontal fillet's middle. The girder plates, the
    longitudinals and the bottom plates are split halfway between floors, so each floor's
    sections see one girder thickness, one section per longitudinal and one bottom thickness.
    tests/ocx builds the OCX model of B21P from these rules and recovers B21P from it."""
    rows = []

    def mm(lo, hi, step=1):
        return round(round(rng.uniform(lo, hi) / step) * step, 2)

    for frame in frames:
        floor_t = rng.choice([11, 12, 12, 12])
        girder_t = rng.choice([14, 15, 16])
        bottom_t = rng.choice([18, 19, 20])
        base = mm(300, 330, resolution)
        tops = [base] + [round(base + 8 * i + mm(-4, 4, resolution), 2) for i in range(1, 7)]  # y = 0, 900, ... 5400

        def depth_at(y):
            if y <= 0:
                return base
            k = min(int(y // LONGITUDINAL_SPACING_MM), 5)
            t = (y - k * LONGITUDINAL_SPACING_MM) / LONGITUDINAL_SPACING_MM
            return round(tops[k] + t * (tops[k + 1] - tops[k]), 2)

        webs = [(12 if i < 3 else 11, mm(150, 170) + 12 * (5 - i)) for i in range(6)]  # bigger longitudinals inboard
        fillets = [mm(150, 200, 5) for _ in range(6)]
        port, starboard = depth_at(girder_t / 2 + CART_FROM_GIRDER_MM), base
        seams = {'port': mm(200, port - 40, 5), 'starboard': mm(200, starboard - 40, 5)}
        for face in ('F', 'A'):  # the floor's fore and aft faces
            # The girder on the cart's +x: the port piece's corner from the fore face, the
            # starboard piece's from the aft face; its foot on that side.
            plus, minus = ('port', 'starboard') if face == 'F' else ('starboard', 'port')
            depth = {'port': port, 'starboard': starboard}
            corner = lambda side: {'depth': depth[side], 'floor_t': floor_t, 'girder_t': girder_t, 'scallop': SCALLOP_MM,
                                   'seam': seams[side]}
            rows.append(('%d%sG' % (frame, face), 'vertical_fillet', corner(plus)))
            rows.append(('%d%sGM' % (frame, face), 'vertical_fillet_mirrored', corner(minus)))
            rows.append(('%d%sGF' % (frame, face), 'girder_foot',
                         {'depth': depth[plus], 'floor_t': floor_t, 'girder_t': girder_t, 'scallop': SCALLOP_MM,
                          'length': round(rng_added.uniform(140, 200) / 5) * 5, 'leg': 6}))
            rows.append(('%d%sB' % (frame, face), 'bracket_toe',
                         {'depth': depth_at(LONGITUDINAL_SPACING_MM / 2), 'floor_t': floor_t, 'bracket_t': 10,
                          'height': round(rng_added.uniform(140, 180) / 5) * 5,
                          'incline': rng_added.choice([22, 25, 28]), 'width': round(rng_added.uniform(250, 350) / 10) * 10}))
            for i, lng in enumerate(LONGITUDINALS):
                web_t, web_h = webs[i]
                rows.append(('%d%s%s' % (frame, face, lng), 'combined',
                             {'depth': tops[i + 1], 'floor_t': floor_t, 'web_t': web_t, 'web_h': web_h, 'scallop': SCALLOP_MM,
                              'fillet': fillets[i]}))
                if face == 'F' and i == 0:
                    rows.append(('%d%s%sC' % (frame, face, lng), 'collar_plate',
                                 {'depth': tops[i + 1], 'floor_t': floor_t, 'web_t': web_t, 'web_h': web_h, 'collar_t': 10,
                                  'collar_w': round(rng_added.uniform(90, 130) / 5) * 5}))
                if i < len(LONGITUDINALS) - 1:
                    # The floor's foot between this longitudinal's drain hole and the next one's.
                    y0 = (i + 1) * LONGITUDINAL_SPACING_MM + web_t / 2 + SCALLOP_MM + fillets[i] + DRAIN_MM
                    y1 = (i + 2) * LONGITUDINAL_SPACING_MM - webs[i + 1][0] / 2 - SCALLOP_MM - fillets[i + 1] - DRAIN_MM
                    rows.append(('%d%s%sH' % (frame, face, lng), 'horizontal_fillet',
                                 {'depth': depth_at((y0 + y1) / 2), 'floor_t': floor_t, 'bottom_t': bottom_t,
                                  'length': round(y1 - y0, 2), 'leg': 6}))
    return rows


rows = block_rows(range(45, 53), rng, rng_added)

TYPES = ('vertical_fillet', 'horizontal_fillet', 'boxing', 'combined', 'vertical_fillet_mirrored', 'girder_foot',
         'bracket_toe', 'collar_plate')
UNIT = {'incline': 'deg'}  # every other parameter is a length in mm

# Six robots, each a run of consecutive placements (what one robot welds in one shift).
per_robot = -(-len(rows) // 6)
robot_of = lambda k: 'cart%02d' % (k // per_robot + 1)



# The cells a cart is set down in (weldc plan): the bay between two floors, and across it between
# the centre girder and L1 (G), two longitudinals (L1 .. L5: outboard of the one named) or
# outboard of L6 (L6); the girder's other side is the bay across it (C). A floor's fore face
# (F) looks into the bay toward the next floor, its aft face (A) into the one before. A
# section at a longitudinal is welded from the bay inboard of it, a horizontal fillet from the
# bay it lies in. Frames are 850 mm apart, longitudinals 900 mm, from the girder at y = 0.


def cell_of(sid):
    """The cell of section `sid` ('45FL2H'), its name and its centre (x, y) in mm."""
    frame, face, place = int(sid[:2]), sid[2], sid[3:]
    bay = frame if face == 'F' else frame - 1
    if place in ('G', 'GM', 'GF'):
        # The port side's corner is the fore face's vertical fillet and the aft face's mirrored
        # one; the girder's foot is welded on the side where the girder is on the cart's +x.
        port = (face == 'F') != (place == 'GM')
        across, centre = ('G', 0.5) if port else ('C', -0.5)
    elif place == 'B':
        across, centre = 'G', 0.5
    else:
        k = int(place[1])
        if place.endswith('H'):
            across, centre = 'L%d' % k, k + 0.5
        elif k == 1:
            across, centre = 'G', 0.5
        else:
            across, centre = 'L%d' % (k - 1), k - 0.5
    x = (bay - 45 + 0.5) * FRAME_SPACING_MM
    return 'B%d%s' % (bay, across), (round(x), round(centre * LONGITUDINAL_SPACING_MM))


def block_text(name, title, rows, robot_of):
    """A block: its cells, a line a section."""
    text = 'block %s "%s" {\n' % (name, title)
    cells = {}
    for sid, _, _ in rows:
        cell, place = cell_of(sid)
        cells.setdefault(cell, place)
    # The rows lined up, as weldc fmt lines them up.
    width = max(len(cell) for cell in cells)
    x_width = max(len('x = %d mm,' % x) for x, _ in cells.values())
    for cell, (x, y) in sorted(cells.items(), key=lambda c: (c[1][0], c[1][1])):
        text += '  cell %-*s { %-*s y = %d mm }\n' % (width, cell, x_width, 'x = %d mm,' % x, y)
    for k, (sid, type_, values) in enumerate(rows):
        fields = ', '.join('%s = %g %s' % (p, v, UNIT.get(p, 'mm')) for p, v in values.items())
        text += '  section S%s : %s { %s } robot %s cell %s\n' % (sid, type_, fields, robot_of(k), cell_of(sid)[0])
    return text + '}\n'


def write_block(name, title, comment, robot_imports, rows, robot_of):
    """A block manifest: its comment, the programs' and robots' imports, the block."""
    with open(name + '.weld', 'w') as f:
        f.write(comment)
        for t in TYPES:
            f.write('import programs/%s\n' % t)
        for line in robot_imports:
            f.write(line + '\n')
        f.write('\n' + block_text(name, title, rows, robot_of))


# generate.py --distinct-ship N FILE: a ship of N blocks of B21P's frames and design, each drawn
# from seeds of its own and its datum bars' heights to 0.01 mm (as a CAD model gives them), so
# that sections repeat only by chance (tests/bench/ship's distinct ship); its robot systems
# imported from this folder by absolute path. Nothing else is written.
if DISTINCT_SHIP:
    here = os.path.dirname(os.path.abspath(__file__))
    count = int(sys.argv[2])
    with open(sys.argv[3], 'w') as f:
        f.write('// A ship of %d distinct blocks like B21P, written by examples/blocks/generate.py --distinct-ship.\n\n' % count)
        for t in TYPES:
            f.write('import programs/%s\n' % t)
        f.write('import robots/cart01\n')
        for n in range(2, 7):
            f.write('import "%s/systems/cart%02d.weld"\n' % (here, n))
        for b in range(count):
            block = block_rows(range(45, 53), random.Random(1000 + b), random.Random(5000 + b), 0.01)
            f.write('\n' + block_text('D%03d' % b, 'distinct block %d' % b, block, robot_of))
    sys.exit(0)


write_block('B21P', 'VLCC double bottom, frames 45-52',
            '// B21P: a VLCC double-bottom block, frames 45-52, as a block manifest. EXAMPLE DATA,\n'
            '// written by examples/blocks/generate.py (B21P.csv is the same block as a table).\n\n',
            ['import robots/cart01'] + ['import "systems/cart%02d.weld"' % n for n in range(2, 7)], rows, robot_of)

params = ['depth', 'floor_t', 'girder_t', 'bottom_t', 'web_t', 'web_h', 'scallop', 'seam', 'length', 'leg', 'fillet',
          'bracket_t', 'height', 'incline', 'width', 'collar_t', 'collar_w']
with open('B21P.csv', 'w', newline='') as f:
    w = csv.writer(f, lineterminator='\n')
    w.writerow(['section', 'type', 'robot', 'cell', 'cell_x [mm]', 'cell_y [mm]'] +
               ['%s [%s]' % (p, UNIT.get(p, 'mm')) for p in params])
    for k, (sid, type_, values) in enumerate(rows):
        cell, (x, y) = cell_of(sid)
        w.writerow(['S' + sid, type_, robot_of(k), cell, x, y] + [values.get(p, '') for p in params])
print(len(rows), 'sections')

# B22P: the next ten floors, welded by a cell of vendor arms: a FANUC ARC Mate 100iC / M-10iA on
# frames 53 and 54, a UR10e on 55 and 56, a Yaskawa MA1440 on 57 and 58, a KUKA KR 5 arc on 59 and
# 60, an ABB IRB 1600 on 61 and 62. Generators of their own: B21P stays as it is.
rng_vendor = random.Random(22)
VENDOR = {
    # name: (model, calibrated on, nominal links {link: {field: value}}, base, tool, settings)
    'm10ia01': ('fanuc_m10ia', '2026-12-01',
                {1: {'a': 150.0, 'd': 450.0, 'alpha': -90.0}, 2: {'dtheta': -90.0, 'a': 600.0, 'beta': 0.0},
                 3: {'a': 200.0, 'alpha': -90.0}, 4: {'d': 640.0, 'alpha': -90.0}, 5: {'alpha': 90.0}},
                (430, 1300, 200, -90, 0, 0), (0, 0, 410, 0, -18, 0),
                ['tool_frame = 2', 'user_frame = 3']),
    'ur10e01': ('ur10e', '2026-12-02',
                {1: {'d': 180.7, 'alpha': 90.0}, 2: {'a': -612.7, 'beta': 0.0}, 3: {'a': -571.55, 'beta': 0.0},
                 4: {'d': 174.15, 'alpha': 90.0}, 5: {'d': 119.85, 'alpha': -90.0}},
                (430, 1650, 160, 90, 0, 0), (0, 0, 410, 0, -18, 0),
                ['weave_call = "weld_weave"', 'arc_output = 0', 'touch_input = 1']),
    'ma1440_01': ('yaskawa_ma1440', '2026-12-03',
                  {1: {'a': 155.0, 'd': 450.0, 'alpha': -90.0}, 2: {'dtheta': -90.0, 'a': 614.0, 'beta': 0.0},
                   3: {'a': 200.0, 'alpha': -90.0}, 4: {'d': 640.0, 'alpha': 90.0}, 5: {'dtheta': 180.0, 'alpha': 90.0}},
                  (430, 1300, 200, -90, 0, 0), (0, 0, 410, 180, 18, 0),
                  # The unit's encoders, as its controller's parameters give them: U's counts down,
                  # every axis from its own zero.
                  ['joint 1 { pulses_per_degree = 1341.54,  zero_pulse = 0 }',
                   'joint 2 { pulses_per_degree = 1341.54,  zero_pulse = 1024 }',
                   'joint 3 { pulses_per_degree = -1341.54, zero_pulse = -2048 }',
                   'joint 4 { pulses_per_degree = 728.18,   zero_pulse = 0 }',
                   'joint 5 { pulses_per_degree = 728.18,   zero_pulse = 512 }',
                   'joint 6 { pulses_per_degree = 365.79,   zero_pulse = 0 }']),
    'kr5arc01': ('kuka_kr5_arc', '2026-12-04',
                 {1: {'a': 180.0, 'd': 400.0, 'alpha': -90.0}, 2: {'dtheta': -90.0, 'a': 600.0, 'beta': 0.0},
                  3: {'a': 120.0, 'alpha': -90.0}, 4: {'d': 620.0, 'alpha': -90.0}, 5: {'alpha': 90.0}},
                 (430, 1300, 200, -90, 0, 0), (0, 0, 410, -90, -18, 0),
                 ['tool_frame = 4', 'user_frame = 5']),
    'irb1600_01': ('abb_irb1600', '2026-12-05',
                   {1: {'a': 150.0, 'd': 486.5, 'alpha': -90.0}, 2: {'dtheta': -90.0, 'a': 700.0, 'beta': 0.0},
                    3: {'alpha': -90.0}, 4: {'d': 600.0, 'alpha': -90.0}, 5: {'alpha': 90.0}},
                   (430, 1300, 200, -90, 0, 0), (0, 0, 410, 180, -18, 0), []),
}
SPREAD = {'dtheta': 0.2, 'a': 0.8, 'd': 0.6, 'alpha': 0.2, 'beta': 0.2}


def vendor_system(name):
    model, date, links, base, tool, settings = VENDOR[name]
    lines = ['// %s: a calibrated %s on its cart. EXAMPLE DATA for examples/blocks, made up by' % (name, model),
             '// examples/blocks/generate.py as a plausible calibration of one unit: not a measurement.', '',
             'import robots/%s' % model, '',
             'system %s : %s calibrated %s from "example data (generate.py)" {' % (name, model, date)]
    rows_of_links = []
    for link, fields in sorted(links.items()):
        values = [('dtheta', 'dtheta = %.3f deg' % (fields.get('dtheta', 0.0) + rng_vendor.uniform(-SPREAD['dtheta'], SPREAD['dtheta'])))]
        for key in ('a', 'd', 'alpha', 'beta'):
            if key in fields:
                values.append((key, '%s = %.3f %s' % (key, fields[key] + rng_vendor.uniform(-SPREAD[key], SPREAD[key]), UNITS[key])))
        rows_of_links.append((link, values))
    # As weldc fmt lays them out: consecutive links with the same fields in columns.
    for k, (link, values) in enumerate(rows_of_links):
        keys = [key for key, _ in values]
        near = []
        for j in range(k, -1, -1):
            if [key for key, _ in rows_of_links[j][1]] != keys:
                break
            near.append(rows_of_links[j][1])
        for j in range(k + 1, len(rows_of_links)):
            if [key for key, _ in rows_of_links[j][1]] != keys:
                break
            near.append(rows_of_links[j][1])
        cells = []
        for c, (_, text) in enumerate(values):
            last = c == len(values) - 1
            width = max(len(v[c][1]) for v in near)
            cells.append(text if last else (text + ',').ljust(width + 1))
        lines.append('  link %d { %s }' % (link, ' '.join(cells)))
    b = [v + rng_vendor.uniform(-3, 3) for v in base[:3]] + [base[3] + rng_vendor.uniform(-0.5, 0.5),
                                                            rng_vendor.uniform(-0.8, 0.8), rng_vendor.uniform(-0.5, 0.5)]
    t = (rng_vendor.uniform(-0.5, 0.5), rng_vendor.uniform(-2, 2), tool[2] + rng_vendor.uniform(-3, 3)) + tuple(tool[3:])
    lines += ['', '  base = pose(%.3f mm, %.3f mm, %.3f mm, %.3f deg, %.3f deg, %.3f deg)' % tuple(b),
              '  tool = pose(%.3f mm, %.3f mm, %.3f mm, %g deg, %g deg, %g deg)' % tuple(t)]
    lines += ['  ' + setting for setting in settings] + ['}']
    with open('systems/%s.weld' % name, 'w') as f:
        f.write('\n'.join(lines) + '\n')


for name in VENDOR:
    vendor_system(name)

rows22 = (block_rows(range(53, 57), random.Random(53), random.Random(54)) +
          block_rows(range(57, 59), random.Random(57), random.Random(58)) +
          block_rows(range(59, 63), random.Random(59), random.Random(60)))
# Two frames a robot, in the order of VENDOR.
robot22 = lambda k: list(VENDOR)[(int(rows22[k][0][:2]) - 53) // 2]
write_block('B22P', 'VLCC double bottom, frames 53-62, a cell of vendor arms',
            '// B22P: the same VLCC double bottom, frames 53-62, welded by a cell of vendor arms: a FANUC\n'
            '// M-10iA (m10ia01) on frames 53-54, a UR10e (ur10e01) on 55-56, a Yaskawa MA1440 (ma1440_01) on\n'
            '// 57-58, a KUKA KR 5 arc (kr5arc01) on 59-60, an ABB IRB 1600 (irb1600_01) on 61-62. EXAMPLE\n'
            '// DATA, written by examples/blocks/generate.py. The standard programs, taught on mini6, are\n'
            '// carried to each arm.\n\n',
            ['import "systems/%s.weld"' % name for name in VENDOR], rows22, robot22)
print(len(rows22), 'sections in B22P')

# B21M: B21P's sections on a mixed cell, for weldc plan (docs/plan.md): cart01; two mini6 units
# at half their joints' speeds (slow02 and slow03: cart02's and cart03's calibrations, their
# drives derated); the FANUC M-10iA m10ia01 and the UR10e ur10e01; and high01, cart01 on a
# taller cart (its base 110 mm higher), which cannot reach the deepest cells. The manifest gives
# them B21P's runs of placements, cart02's to slow02 and so on.
MINI6_SPEEDS = (180, 180, 180, 360, 360, 360)  # deg/s, as robots/mini6 assumes them
MIXED = {'cart01': 'cart01', 'cart02': 'slow02', 'cart03': 'slow03', 'cart04': 'm10ia01', 'cart05': 'ur10e01',
         'cart06': 'high01'}


def derated(name, source):
    with open('systems/%s.weld' % source) as f:
        lines = f.read().rstrip('\n').split('\n')
    out = ['// %s: %s\'s mini6 with its drives derated to half their speeds. EXAMPLE DATA for' % (name, source),
           '// examples/blocks (B21M), written by examples/blocks/generate.py: not a measurement.']
    for line in lines[2:]:
        if line.startswith('system '):
            line = line.replace('system %s ' % source, 'system %s ' % name)
        if line == '}':
            out.append('')
            out += ['  joint %d { speed = %d deg/s }' % (j + 1, s // 2) for j, s in enumerate(MINI6_SPEEDS)]
        out.append(line)
    with open('mixed/%s.weld' % name, 'w') as f:
        f.write('\n'.join(out) + '\n')


def taller(name):
    x, y, z, rz, ry, rx = CART01['base']
    t = CART01['tool']
    lines = ['// %s: cart01\'s mini6 on a taller cart, its base 110 mm higher: it cannot reach the deepest' % name,
             '// cells. EXAMPLE DATA for examples/blocks (B21M), written by examples/blocks/generate.py.', '',
             'import robots/mini6', '',
             'system %s : mini6 calibrated 2026-11-02 from "seed paper, Table 1, on a taller cart" {' % name]
    for link, fields in sorted(CART01['links'].items()):
        lines.append('  link %d { %s }' % (link, ', '.join('%s = %.3f %s' % (k, v, UNITS[k]) for k, v in fields.items())))
    lines += ['', '  base = pose(%.3f mm, %.3f mm, %.3f mm, %.3f deg, %.3f deg, %.3f deg)' % (x, y, z + 110, rz, ry, rx),
              '  tool = pose(%.3f mm, %.3f mm, %.3f mm, %g deg, %g deg, %g deg)' % t, '}']
    with open('mixed/%s.weld' % name, 'w') as f:
        f.write('\n'.join(lines) + '\n')


derated('slow02', 'cart02')
derated('slow03', 'cart03')
taller('high01')
write_block('B21M', 'VLCC double bottom, frames 45-52, on a mixed cell',
            '// B21M: B21P\'s sections on a mixed cell: cart01, two mini6 at half speed (slow02, slow03), a\n'
            '// FANUC M-10iA (m10ia01), a UR10e (ur10e01) and a mini6 on a taller cart that cannot reach the\n'
            '// deepest cells (high01). EXAMPLE DATA, written by examples/blocks/generate.py, for weldc plan.\n\n',
            ['import robots/cart01', 'import "mixed/slow02.weld"', 'import "mixed/slow03.weld"',
             'import "systems/m10ia01.weld"', 'import "systems/ur10e01.weld"', 'import "mixed/high01.weld"'],
            rows, lambda k: MIXED[robot_of(k)])
