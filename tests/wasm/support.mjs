// Shared by the module's node tests: where the built module and the native
// CLI are (HUBLAB_WASM_DIR, HUBLAB_CLI; defaults: the build/ folders that
// scripts/build.sh makes), and how to run the CLI.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { spawnSync } from 'node:child_process';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const wasmDir = process.env.HUBLAB_WASM_DIR ?? path.join(root, 'build/wasm/wasm');
export const cli = process.env.HUBLAB_CLI ?? path.join(root, 'build/native/native/hublab');
export const fixture = (name) => path.join(root, 'tests/wasm/fixtures', name);

// A fresh module instance.
export async function load() {
  const { loadHublab } = await import(pathToFileURL(path.join(wasmDir, 'hublab.mjs')).href);
  return loadHublab({ wasmBinary: fs.readFileSync(path.join(wasmDir, 'hublab-core.wasm')) });
}

export const wrapper = () => import(pathToFileURL(path.join(wasmDir, 'hublab.mjs')).href);

// Runs the native CLI: {status, stdout, stderr}.
export function runCli(args) {
  const r = spawnSync(cli, args, { encoding: 'utf8', maxBuffer: 1 << 28 });
  if (r.error) throw r.error;
  return r;
}
