#!/usr/bin/env node
// WebAssembly against native, side by side in one run: the same episode's
// decisions (paper-recommendation, task 1217, seed 1: identical trees, so
// identical query counts) timed in this node process through the wasm module
// and by the native CLI's `hublab bench`, alternating, REPS times each. Prints
// tree queries/s (median of the repetitions) and the wasm/native ratio (the
// median of the ratios of each native/wasm pair, which keeps it meaningful when
// the machine's speed drifts); then issue 23's scale goal the same way,
// ats-posterior's time per step on 10^5 utility hypotheses
// (examples/scenarios/scale-100k.json); then the module's size raw and
// gzipped. Run by scripts/bench-wasm.sh.
//   node scripts/bench-wasm.mjs [--steps N] [--reps R] [--scale-steps N]
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { spawnSync } from 'node:child_process';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const wasmDir = process.env.HUBLAB_WASM_DIR ?? path.join(root, 'build/wasm/wasm');
const cli = process.env.HUBLAB_CLI ?? path.join(root, 'build/native/native/hublab');
const arg = (name, fallback) => {
  const i = process.argv.indexOf(name);
  return i > 0 ? Number(process.argv[i + 1]) : fallback;
};
const steps = arg('--steps', 200), reps = arg('--reps', 5), warmup = 5, scaleSteps = arg('--scale-steps', 20);
const policies = ['ats', 'ats-posterior', 'ats-posterior:reuse=0'];

const { loadHublab } = await import(pathToFileURL(path.join(wasmDir, 'hublab.mjs')).href);
const hub = await loadHublab({ wasmBinary: fs.readFileSync(path.join(wasmDir, 'hublab-core.wasm')) });

// V8 runs new wasm code in its baseline tier and swaps in optimized code only
// for calls that start after the optimizing compiler is done, so a long call
// made early runs slow throughout. Exercise the policy for a while first (a
// page does the same by planning in short slices).
function warmUp(policy, ms = 400) {
  hub.withEpisode({ scenario: 'paper-recommendation', task: '1245', policy, seed: 99, steps: 100000 }, (ep) => {
    const until = performance.now() + ms;
    while (performance.now() < until && !ep.done) ep.advance(1);
  });
}

// An episode of `c` (scenario: a preset name or a scenario's JSON; cli: the same for the CLI; task; steps
// timed after `warmup`), in wasm and natively.
const paper = { scenario: 'paper-recommendation', cli: 'paper-recommendation', task: '1217', steps, warmup };
function wasmRun(policy, c = paper) {
  return hub.withEpisode({ scenario: c.scenario, task: c.task, policy, seed: 1, steps: c.warmup + c.steps }, (ep) => {
    ep.advance(c.warmup);
    const start = performance.now();
    ep.advance(c.steps);
    const seconds = (performance.now() - start) / 1000;
    const queries = ep.series('tree_queries', c.warmup + 1).reduce((a, b) => a + b, 0);
    return { seconds, queries, qps: queries / seconds };
  });
}

// jobs: the native belief summary's threads (the module has one; the numbers are the same).
function nativeRun(policy, c = paper, jobs = 1) {
  const r = spawnSync(cli, ['bench', c.cli, '-p', policy, '-t', c.task, '-s', '1', '--warmup', String(c.warmup), '-n', String(c.steps), '-j', String(jobs)],
    { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`hublab bench failed: ${r.stderr}`);
  const j = JSON.parse(r.stdout);
  return { seconds: j.seconds, queries: j.tree_queries, qps: j.queries_per_second };
}

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const fmt = (x) => (x >= 1e6 ? `${(x / 1e6).toFixed(2)} M` : `${(x / 1e3).toFixed(0)} k`);

console.log(`| policy (paper-recommendation, task 1217, ${steps} steps after ${warmup}) | native queries/s | wasm queries/s | wasm / native |`);
console.log('|---|---|---|---|');
for (const policy of policies) {
  const native = [], wasm = [];
  warmUp(policy);
  for (let r = 0; r < reps; r++) {
    native.push(nativeRun(policy));
    wasm.push(wasmRun(policy));
  }
  if (native[0].queries !== wasm[0].queries) throw new Error(`${policy}: ${native[0].queries} native queries vs ${wasm[0].queries} in wasm`);
  const n = median(native.map((x) => x.qps)), w = median(wasm.map((x) => x.qps));
  const ratio = median(wasm.map((x, i) => x.qps / native[i].qps));
  console.log(`| ${policy} | ${fmt(n)} | ${fmt(w)} | ${ratio.toFixed(2)} |`);
}

// Issue 23: ats-posterior at <= 0.1 s a step natively and <= 0.3 s in the browser on 10^5 utility hypotheses.
const scaleFile = path.join(root, 'examples/scenarios/scale-100k.json');
const scale = { scenario: JSON.parse(fs.readFileSync(scaleFile, 'utf8')), cli: scaleFile, task: 'g0', steps: scaleSteps, warmup: 2 };
// A step includes its belief summary (the trace's numbers), as `hublab run` and the page pay for it.
const cores = os.availableParallelism();
console.log(`\n| policy (scale-100k: 10^5 utility hypotheses, task g0, ${scaleSteps} steps after 2; ms a step, summary included) | native, 1 thread | native, ${cores} threads | wasm | wasm / native (1 thread) speed |`);
console.log('|---|---|---|---|---|');
for (const policy of ['ats-posterior']) {
  const native = [], threaded = [], wasm = [];
  for (let r = 0; r < Math.min(reps, 3); r++) {
    native.push(nativeRun(policy, scale, 1));
    threaded.push(nativeRun(policy, scale, cores));
    wasm.push(wasmRun(policy, scale));
  }
  if (native[0].queries !== wasm[0].queries) throw new Error(`${policy}: ${native[0].queries} native queries vs ${wasm[0].queries} in wasm`);
  const ms = (x) => (1e3 * x.seconds) / scaleSteps;
  const ratio = median(wasm.map((x, i) => native[i].seconds / x.seconds));
  console.log(`| ${policy} | ${median(native.map(ms)).toFixed(1)} | ${median(threaded.map(ms)).toFixed(1)} | ${median(wasm.map(ms)).toFixed(1)} | ${ratio.toFixed(2)} |`);
}

const size = (file) => {
  const bytes = fs.readFileSync(path.join(wasmDir, file));
  return { raw: bytes.length, gzip: zlib.gzipSync(bytes, { level: 9 }).length };
};
const files = ['hublab-core.wasm', 'hublab-core.mjs', 'hublab.mjs'];
console.log('\n| file | bytes | gzipped |\n|---|---|---|');
let raw = 0, gz = 0;
for (const f of files) {
  const s = size(f);
  raw += s.raw;
  gz += s.gzip;
  console.log(`| ${f} | ${s.raw.toLocaleString('en')} | ${s.gzip.toLocaleString('en')} |`);
}
console.log(`| total | ${raw.toLocaleString('en')} | ${gz.toLocaleString('en')} |`);
