// What an explorer view reports of its own main-thread work, for the browser
// tests and scripts/bench-web.mjs: injected into the view (mountExplorer's
// `probe` option), so that the view itself carries no test code. A page that
// passes none gets NO_PROBE, which records nothing.
//
// Counted, not only timed, so that tests can hold the page to it on a loaded
// machine: the most drawing steps run in one task while playing or finishing a
// run, and how many such tasks there were; and the longest progress handler
// and drawing task, in ms.
export const NO_PROBE = { progressHandled() {}, drawTask() {} };

export function createWorkProbe(drawChunk) {
  return {
    timings: { progress: 0, draw: 0 },
    work: { drawChunk, mostStepsPerTask: 0, tasksWhilePlaying: 0 },
    progressHandled(ms) { this.timings.progress = Math.max(this.timings.progress, ms); },
    // One drawing task of `steps` steps that took `ms`; `playing`: while playing or finishing a run.
    drawTask(steps, ms, playing) {
      this.timings.draw = Math.max(this.timings.draw, ms);
      if (!playing) return;
      ++this.work.tasksWhilePlaying;
      this.work.mostStepsPerTask = Math.max(this.work.mostStepsPerTask, steps);
    },
  };
}
