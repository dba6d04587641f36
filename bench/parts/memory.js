'use strict';
// Memory of a large search: Santa Fe (615 steps), population 1,000 × 100 generations, in a
// process of its own so nothing else this bench did is counted. Peak RSS and heap, sampled
// every generation. Baseline in the same run: the RSS of a bare Node process.
const path = require('path');
const { execFileSync } = require('child_process');

const TARGET_MB = 300;

async function run({ quick, log }) {
  const job = { population: 1000, generations: quick ? 10 : 100, steps: 615, seed: 1 };
  const bare = Number(execFileSync(process.execPath, ['-e', 'process.stdout.write(String(process.memoryUsage().rss / 2 ** 20))'], { encoding: 'utf8' }));
  const out = execFileSync(process.execPath, [path.join(__dirname, '..', 'memory-job.js'), JSON.stringify(job)], { encoding: 'utf8' });
  const m = JSON.parse(out.trim().split('\n').pop());
  const report = {
    ...job, peakRssMB: Math.round(m.peakRssMB), peakHeapMB: Math.round(m.peakHeapMB), evaluations: m.evaluations,
    baseline: { name: 'bare node process RSS', rssMB: Math.round(bare) }, ratioToBaseline: Number((m.peakRssMB / bare).toFixed(1)), targetMB: TARGET_MB,
  };
  log(`memory: santa fe population ${job.population} × ${job.generations} generations (${m.evaluations} simulated), own process: peak RSS ${report.peakRssMB} MB, peak heap ${report.peakHeapMB} MB (target < ${TARGET_MB} MB RSS); a bare node process ${report.baseline.rssMB} MB = ${report.ratioToBaseline}×`);
  return report;
}

module.exports = { key: 'memory', title: 'Memory: population 1,000 × 100 generations (peak RSS)', run };
