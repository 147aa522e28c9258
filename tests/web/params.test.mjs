// The explorer's parameter schema, under node (no browser):
// URL and attribute values are clamped or defaulted with a reason, a written
// query reads back to the same configuration, and every parameter is documented.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { PARAMS, readQuery, readParams, toQuery, toAttributes } from '../../web/src/lib/params.js';
import { root } from './support.mjs';

test('defaults, clamping and fallbacks, each with its reason', () => {
  const { config, problems } = readQuery('');
  assert.deepEqual(problems, []);
  assert.equal(config.seed, 1);
  assert.deepEqual(config.policies, ['ats-posterior', 'naive:T=50,teacher=2']);
  const bad = readQuery('?steps=0&seed=2.5&seeds=9999&speed=fast&turbo=maybe&plots=reward,nope&policies=oracle&hide=log');
  assert.equal(bad.config.steps, 1);
  assert.equal(bad.config.seed, 3);
  assert.equal(bad.config.seeds, 500);
  assert.equal(bad.config.speed, 'max');
  assert.equal(bad.config.turbo, false);
  assert.deepEqual(bad.config.plots, ['reward']);
  assert.deepEqual(bad.config.policies, ['ats-posterior', 'naive:T=50,teacher=2']);
  assert.deepEqual(bad.config.hide, ['log']);
  assert.deepEqual(bad.problems, [
    'policies: names no policy; using ats-posterior;naive:T=50,teacher=2',
    'seed: must be a whole number; using 3',
    'steps: must be >= 1; using 1',
    'speed: must be one of 10, 50, 200, max; using max',
    'seeds: must be <= 500; using 500',
    'turbo: "maybe" is not on or off; using 0',
    'plots: ignoring nope (known: reward, regret, best, entropy, items, teachers, rationality)',
  ]);
  assert.deepEqual(readQuery('?policy=a&policy=b:x=1,y=2').config.policies, ['a', 'b:x=1,y=2']);
  assert.equal(readQuery('?policies=a;b;c;d;e').config.policies.length, 4);
});

test('a written query, or attributes, read back to the same configuration', () => {
  const { config } = readQuery('?scenario=fruit&policies=naive:T=20,teacher=3;myopic&seed=9007199254740992&steps=77&mode=seeds&seeds=7&turbo=1&plots=best,items&hide=log,editor&autoplay=1');
  assert.deepEqual(readQuery(`?${toQuery(config)}`).config, config);
  const attributes = new Map([...toAttributes(config).matchAll(/ ([a-z-]+)="([^"]*)"/g)].map((m) => [m[1], m[2].replace(/&amp;/g, '&')]));
  assert.deepEqual(readParams((name) => attributes.get(name) ?? null).config, config);
  assert.doesNotMatch(toQuery(readQuery('').config), /turbo|hide|plots|mode/, 'defaults are left out');
});

test('every parameter is documented in docs/EMBEDDING.md', () => {
  const doc = fs.readFileSync(path.join(root, 'docs/EMBEDDING.md'), 'utf8');
  for (const name of Object.keys(PARAMS)) assert.match(doc, new RegExp(`^\\| \`${name}\` \\|`, 'm'), name);
});
