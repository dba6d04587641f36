'use strict';
// What the benchmark parts measure with: this process's CPU time (on a shared machine other
// work inflates wall time, not this) and the standard jobs they share.

/** CPU seconds (user + system) this process has used, or used since `since` (a process.cpuUsage()). */
function cpuSeconds(since) {
  const used = process.cpuUsage(since);
  return (used.user + used.system) / 1e6;
}

// The Santa Fe standard job of issue 16: O'Neill & Ryan's grammar, population 500, 50
// generations, 615 steps (the libGE / GE papers' budget), seed 1; GA settings the defaults.
const SANTA_FE_JOB = { grammar: 'santa-fe', population: 500, generations: 50, steps: 615, seed: 1 };

module.exports = { cpuSeconds, SANTA_FE_JOB };
