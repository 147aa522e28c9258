// Types of hublab.mjs, the JavaScript API of the WebAssembly module (docs/WASM.md).
// The series' names and types come from the series table, generated beside this
// file when the module is built (hublab-series.d.ts).
import type { SeriesName, SeriesTypes } from './hublab-series';
export type { SeriesName, SeriesTypes };

export class HublabError extends Error {
  /** The field the message names ("policy naive.T", "config.seed", "teachers[1].beta"). */
  readonly field: string;
}

export interface OptionSchema {
  key: string;
  type: 'int' | 'double' | 'bool' | 'choice' | 'teacher';
  /** As the user writes it; '' when there is none or it depends on the scenario. */
  default: string;
  min?: number;
  max?: number;
  choices?: string[];
  help: string;
}

export interface PolicyInfo {
  name: string;
  summary: string;
  reads_truth: boolean;
  options: OptionSchema[];
}

export interface EpisodeConfig {
  /** A preset's name or a scenario object (docs/SCENARIO_FORMAT.md). */
  scenario: string | object;
  /** A task name or 1-based state index; default: the scenario's first task. */
  task?: string | number;
  /** A policy specification, e.g. "naive:T=50,teacher=2". */
  policy?: string;
  /** Master seed, an integer in [0, 2^53]. */
  seed?: number;
  run?: number;
  steps?: number;
  memory_limit_mib?: number;
}

export interface Insight {
  kind: 'planner' | 'lookahead' | 'sampling' | 'phase' | 'fixed';
  summary: string;
  actions: { action: number; action_name: string; value: number; visits?: number }[];
  best_path?: { action: number; action_name: string }[];
  tree_queries?: number;
  observation_nodes?: number;
  action_nodes?: number;
}

export interface StepEvent {
  t: number;
  action: number;
  action_name: string;
  observation: string;
  reward: number;
}

export class Episode {
  advance(n?: number): number;
  readonly t: number;
  readonly steps: number;
  readonly done: boolean;
  readonly info: any;
  series<N extends SeriesName>(name: N, from?: number, to?: number): SeriesTypes[N];
  seriesWidth(name: SeriesName): number;
  insight(t?: number): Insight;
  events(from?: number, to?: number): StepEvent[];
  step(t?: number): any;
  trace(format?: 'csv' | 'jsonl'): string;
  record(): any;
  readonly freed: boolean;
  free(): void;
}

export class Hublab {
  readonly version: string;
  presets(): { name: string; summary: string }[];
  presetScenario(name: string): any;
  checkScenario(scenario: string | object, options?: { memoryLimitMiB?: number }):
    { ok: true; facts: any; scenario: any } | { ok: false; field: string; reason: string; message: string };
  policies(scenario?: string | object): PolicyInfo[];
  suites(scenario?: string | object): { name: string; summary: string; policies: string[] }[];
  seriesNames(): SeriesName[];
  seriesInfo(): { name: SeriesName; type: 'integer' | 'real'; shape: 'scalar' | 'item' | 'item_level' | 'arm' | 'teacher';
    meaning: string; in_trace: boolean; trace_group: string | null }[];
  /** A policy specification by the core's grammar ("naive:T=50,teacher=2"); never throws for bad input. */
  parseSpec(text: string): { ok: true; name: string; options: { key: string; value: string }[]; text: string } |
    { ok: false; field: string; reason: string; message: string };
  /** The specification of a name and options (options with an empty value left out). */
  formatSpec(spec: { name: string; options: { key: string; value: string }[] }): { ok: true; text: string } |
    { ok: false; field: string; reason: string; message: string };
  /** Per column of a row-major rows x width table: the mean and its level-confidence (default 0.95) Student-t interval. */
  columnIntervals(values: Float64Array, rows: number, level?: number): { mean: Float64Array; lo: Float64Array; hi: Float64Array };
  heapBytesInUse(): number;
  openEpisode(config: EpisodeConfig): Episode;
  withEpisode<T>(config: EpisodeConfig, fn: (episode: Episode) => T): T;
}

/** Loads the module; in node pass {wasmBinary: <bytes of hublab-core.wasm>}. */
export function loadHublab(options?: { wasmBinary?: ArrayBuffer | Uint8Array; locateFile?: (path: string) => string }): Promise<Hublab>;
