#!/usr/bin/env python3
"""docs/ARCHITECTURE.md's layer table against the code: what every folder of
core/, native/ and wasm/ includes, and what every module of web/src imports.

The table (between the markers <!-- layers begin --> and <!-- layers end -->)
lists, lowest layer first, each unit and the units it uses. The test fails
when the code uses a unit the table does not list (an upward or new
dependency: change the code, or the table on purpose), when the table lists
one the code does not use (the table would no longer be true), or when a row
uses a unit of a later row (the layers would not be a layering).

Usage: architecture_test.py [ROOT]   (default: the checkout this file is in)
"""
import os
import re
import sys

ROOT = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), '..', '..'))
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/', re.M)
IMPORT = re.compile(r'''(?:^|\s)(?:import|export)\s[^'"]*?from\s+['"]([^'"]+)['"]|import\(\s*['"]([^'"]+)['"]\s*\)|^import\s+['"]([^'"]+)['"]''', re.M)
# Modules a web page loads that are not in web/src: the wasm module (copied
# into web/dist/wasm) and uPlot (copied from npm into web/dist/vendor).
WEB_OUTSIDE = {'wasm': 'wasm (the module)', 'vendor': 'vendor (uPlot)'}


def cpp_unit(path):
    # A folder of core/ or native/, or a file directly in one (the umbrella header, the program's main), or wasm/.
    rel = os.path.relpath(path, ROOT).split(os.sep)
    if rel[0] in ('core', 'native'):
        return '/'.join(rel[:2])
    if rel[0] == 'wasm':
        return 'wasm'
    return None


def cpp_target(name):
    # An include "x/..." names core/x, or native/x for the native folders.
    if os.path.isdir(os.path.join(ROOT, 'native', name)):
        return f'native/{name}'
    return f'core/{name}'


def web_unit(path):
    rel = os.path.relpath(path, os.path.join(ROOT, 'web', 'src')).replace(os.sep, '/')
    return 'web/src/lib/plots' if rel.startswith('lib/plots/') else f'web/src/{rel}'


def web_target(path, spec):
    if not spec.startswith('.'):
        return None  # a bare specifier would be an npm package at run time: none are used
    full = os.path.normpath(os.path.join(os.path.dirname(path), spec))
    rel = os.path.relpath(full, os.path.join(ROOT, 'web', 'src')).replace(os.sep, '/')
    first = rel.split('/')[0]
    if first in WEB_OUTSIDE and not os.path.exists(full):
        return WEB_OUTSIDE[first]
    if not os.path.exists(full):
        raise SystemExit(f'{os.path.relpath(path, ROOT)} imports {spec}, which does not exist')
    return web_unit(full)


def actual_uses():
    uses = {}
    for top in ('core', 'native', 'wasm'):
        for base, _, files in os.walk(os.path.join(ROOT, top)):
            for f in files:
                if not f.endswith(('.h', '.cpp', '.inc')):
                    continue
                path = os.path.join(base, f)
                unit = cpp_unit(path)
                if not unit:
                    continue
                with open(path, encoding='utf-8') as fh:
                    for name in INCLUDE.findall(fh.read()):
                        target = cpp_target(name)
                        if target != unit:
                            uses.setdefault(unit, set()).add(target)
                uses.setdefault(unit, set())
    for base, _, files in os.walk(os.path.join(ROOT, 'web', 'src')):
        for f in files:
            if not f.endswith(('.js', '.mjs')):
                continue
            path = os.path.join(base, f)
            unit = web_unit(path)
            with open(path, encoding='utf-8') as fh:
                text = fh.read()
            for groups in IMPORT.findall(text):
                spec = next(g for g in groups if g)
                target = web_target(path, spec)
                if target and target != unit:
                    uses.setdefault(unit, set()).add(target)
            uses.setdefault(unit, set())
    return uses


def table():
    with open(os.path.join(ROOT, 'docs', 'ARCHITECTURE.md'), encoding='utf-8') as fh:
        text = fh.read()
    try:
        block = text.split('<!-- layers begin -->', 1)[1].split('<!-- layers end -->', 1)[0]
    except IndexError:
        raise SystemExit('docs/ARCHITECTURE.md: no <!-- layers begin --> ... <!-- layers end --> table')
    rows = []
    for line in block.splitlines():
        cells = [c.strip().strip('`') for c in line.strip().strip('|').split('|')]
        if len(cells) < 2 or not line.strip().startswith('|') or cells[0] in ('unit', '') or set(cells[0]) <= set('-: '):
            continue
        used = [u.strip().strip('`') for u in cells[1].split(',') if u.strip() and u.strip() not in ('-', '—', '(nothing)')]
        rows.append((cells[0], used))
    return rows


def main():
    rows = table()
    declared = {unit: set(used) for unit, used in rows}
    order = {unit: i for i, (unit, _) in enumerate(rows)}
    actual = actual_uses()
    problems = []
    for unit in sorted(set(actual) | set(declared)):
        if unit not in declared:
            problems.append(f'{unit}: in the code, missing from the table')
            continue
        if unit not in actual and not unit.startswith(tuple(WEB_OUTSIDE.values())):
            problems.append(f'{unit}: in the table, not in the code')
            continue
        have, want = actual.get(unit, set()), declared[unit]
        for extra in sorted(have - want):
            problems.append(f'{unit} uses {extra}, which the table does not list')
        for missing in sorted(want - have):
            problems.append(f'{unit}: the table lists {missing}, which it does not use')
        for used in sorted(want):
            if used in order and order[used] >= order[unit]:
                problems.append(f'{unit} uses {used}, a unit of a later row: the table is not a layering')
            if used not in order:
                problems.append(f'{unit} uses {used}, which has no row of its own')
    for p in problems:
        print('architecture:', p)
    print(f'architecture: {len(rows)} units checked, {len(problems)} problems')
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
