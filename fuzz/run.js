'use strict';
// `npm run fuzz -- [--seed S] [--count N] [--only a,b] [--hang-ms M] [--json]`: feeds N inputs
// to each target (fuzz/targets/), each target in a worker thread watched for hangs (an input that
// runs longer than --hang-ms is stopped and counted as a hang; the run goes on after it), and
// reports inputs, accepted, rejected, crashes, hangs, slow inputs and the rate per target.
// A crash names its input index: `inputOf(target, seed, index)` makes it again.
const os = require('os');
const path = require('path');
const { Worker } = require('worker_threads');
const { parseArgs } = require('../cli/args');
const { loadTargets } = require('./index');

function runSlice(target, seed, from, to, hangMs) {
  return new Promise((resolve, reject) => {
    const progress = new SharedArrayBuffer(4);
    const cell = new Int32Array(progress);
    Atomics.store(cell, 0, from);
    const worker = new Worker(path.join(__dirname, 'worker.js'), { workerData: { targetName: target.name, seed, from, to, progress } });
    let last = -1;
    let since = Date.now();
    const watchdog = setInterval(() => {
      const at = Atomics.load(cell, 0);
      if (at !== last) { last = at; since = Date.now(); return; }
      if (Date.now() - since > hangMs) {
        clearInterval(watchdog);
        worker.terminate();
        resolve({ hungAt: at });
      }
    }, Math.min(1000, hangMs / 4));
    worker.once('message', (result) => { clearInterval(watchdog); resolve({ result }); });
    worker.once('error', (err) => { clearInterval(watchdog); reject(err); });
  });
}

async function fuzzOne(target, { seed, count, hangMs }) {
  const total = { target: target.name, inputs: 0, accepted: 0, rejected: 0, crashes: 0, hangs: 0, slow: 0, examples: [], hangsAt: [] };
  const started = process.cpuUsage();
  const wallStart = Date.now();
  let from = 0;
  while (from < count) {
    const { result, hungAt } = await runSlice(target, seed, from, count, hangMs);
    if (result) {
      for (const key of ['inputs', 'accepted', 'rejected']) total[key] += result[key];
      total.crashes += result.crashes.length;
      total.slow += result.slow.length;
      for (const c of result.crashes) if (total.examples.length < 5 && !total.examples.some((e) => e.message === c.message)) total.examples.push(c);
      break;
    }
    // Inputs before the hung one ran; their counts are lost with the worker, so they are counted as run.
    total.inputs += hungAt - from + 1;
    total.hangs += 1;
    total.hangsAt.push(hungAt);
    from = hungAt + 1;
  }
  const cpu = process.cpuUsage(started);
  total.seconds = +((Date.now() - wallStart) / 1000).toFixed(1);
  total.cpuSeconds = +((cpu.user + cpu.system) / 1e6).toFixed(1);
  total.perSecond = Math.round(total.inputs / Math.max(total.seconds, 0.001));
  return total;
}

async function main(argv) {
  const { options } = parseArgs(argv, {
    seed: { type: 'integer', default: 1 },
    count: { type: 'integer', default: 10000, min: 1 },
    only: { type: 'string' },
    'hang-ms': { type: 'integer', default: 20000, min: 100 },
    json: { type: 'boolean', default: false },
  });
  const only = options.only ? options.only.split(',') : null;
  const targets = loadTargets().filter((t) => !only || only.includes(t.name));
  const report = { seed: options.seed, count: options.count, host: `${os.cpus().length} cpu(s), node ${process.version}`, targets: [] };
  for (const target of targets) {
    if (!options.json) process.stdout.write(`${target.name.padEnd(15)} `);
    const r = await fuzzOne(target, { seed: options.seed, count: options.count, hangMs: options['hang-ms'] });
    report.targets.push(r);
    if (!options.json) {
      process.stdout.write(`${r.inputs} inputs (${r.accepted} accepted, ${r.rejected} rejected): ${r.crashes} crashes, ${r.hangs} hangs, ${r.slow} slow; ${r.perSecond}/s\n`);
      for (const e of r.examples) process.stdout.write(`    crash at input ${e.index}: ${e.message}\n      ${e.stack}\n`);
      for (const at of r.hangsAt) process.stdout.write(`    hang at input ${at}\n`);
    }
  }
  if (options.json) process.stdout.write(JSON.stringify(report) + '\n');
  return report.targets.some((t) => t.crashes || t.hangs) ? 1 : 0;
}

if (require.main === module) {
  main(process.argv.slice(2)).then((code) => { process.exitCode = code; }, (err) => {
    process.stderr.write(`npm run fuzz: ${err && err.message}\n`);
    process.exitCode = 2;
  });
}

module.exports = { main, fuzzOne };
