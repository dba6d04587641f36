'use strict';
// Whole processes, as a user starts them: `evobot run` on a maze and Table 5.2's first and last
// rows through `evobot evolve`, from Node's own start to the process's end (loading, JIT
// warm-up, the search and exit included), and the evolve command's start alone (`--help`: Node's
// start and the command's bundle, no search), which splits row 1's time into start and search.
// Each command runs as its own process; its wall time and its CPU time (user + system, all
// threads, from the shell's `times`) are taken per run, and each target is judged on the median
// wall time, the time the user waits. Baseline in the same run, taking turns with every command:
// a bare `node -e 0`, the floor no Node program goes below (and, where this environment sets
// NODE_EXTRA_CA_CERTS, which every Node start here reads, the same without it). Each command
// runs once untimed first, as a user's first start after installing or editing builds its bundle
// and code cache (cli/command-bundles.js); the timed runs are the starts that follow.
const path = require('path');
const os = require('os');
const { timeProcess } = require('../measure');

const ROOT = path.join(__dirname, '..', '..');
const EVOBOT = path.join(ROOT, 'bin', 'evobot.js');
const colourJob = (runs, generations, population) => ['evolve', '--grammar', 'colours-example1', '--arena', 'colour', '--fitness', 'codelength',
  '--runs', String(runs), '--generations', String(generations), '--population', String(population), '--seed', '1', '--json'];
const ROWS = [
  { name: 'evobot run (Maze I solution, 300 steps)', args: ['run', '--arena', 'maze1', '--program', path.join(ROOT, 'examples', 'maze1-solution.txt')], targetSeconds: 0.15, rounds: 5 },
  { name: 'evobot evolve --help (its start alone: Node, the bundle, no search)', args: ['evolve', '--help'], rounds: 5 },
  { name: 'Table 5.2 row 1 (5 × 10 × 100)', args: colourJob(5, 10, 100), thesisSeconds: 24.63, targetRatio: 100, rounds: 5 },
  { name: 'Table 5.2 row 5 (15 × 25 × 250)', args: colourJob(15, 25, 250), thesisSeconds: 516.74, targetRatio: 500, rounds: 3 },
];
const BARE = [process.execPath, '-e', '0'];
const WITHOUT_CA_CERTS = (() => { const env = { ...process.env }; delete env.NODE_EXTRA_CA_CERTS; return env; })();

const median = (list) => { const s = [...list].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const seconds = (x) => Number(x.toFixed(3));
const fmt = (x) => `${x.toFixed(3)} s`;

/** Median wall and CPU seconds of a list of timeProcess results. */
function medians(runs) {
  return { wall: median(runs.map((r) => r.wall)), cpu: median(runs.map((r) => r.cpu)) };
}

async function run({ quick, log }) {
  const caCerts = Boolean(process.env.NODE_EXTRA_CA_CERTS);
  const loadBefore = os.loadavg()[0];
  log(`machine: ${os.cpus().length} CPUs reported (these shared machines give about one core of throughput), load average ${loadBefore.toFixed(1)}; `
    + 'targets are judged on the median wall time of the whole process, which grows with the load; the CPU time (all threads) less so');
  const samples = ROWS.map(() => ({ runs: [], bare: [], bareClean: [], evaluations: null }));
  for (const row of ROWS) timeProcess([process.execPath, EVOBOT, ...row.args]);
  const rounds = Math.max(...ROWS.map((row) => row.rounds));
  for (let round = 0; round < (quick ? 1 : rounds); round += 1) {
    ROWS.forEach((row, i) => {
      if (round >= row.rounds) return;
      samples[i].bare.push(timeProcess(BARE));
      if (caCerts) samples[i].bareClean.push(timeProcess(BARE, WITHOUT_CA_CERTS));
      const done = timeProcess([process.execPath, EVOBOT, ...row.args]);
      samples[i].runs.push(done);
      if (row.thesisSeconds) samples[i].evaluations = JSON.parse(done.stdout).evaluations;
    });
  }
  const entries = ROWS.map((row, i) => {
    const { wall, cpu } = medians(samples[i].runs);
    const bare = medians(samples[i].bare);
    const n = samples[i].runs.length;
    const entry = {
      name: row.name, rounds: n, wallSeconds: seconds(wall), cpuSeconds: seconds(cpu),
      baseline: { name: 'bare node -e 0', wallSeconds: seconds(bare.wall), cpuSeconds: seconds(bare.cpu) },
      ratioToBaseline: Number((cpu / bare.cpu).toFixed(2)), wallRatioToBaseline: Number((wall / bare.wall).toFixed(2)),
    };
    let line = `${row.name}, whole process: wall ${fmt(wall)}, CPU ${fmt(cpu)} (median of ${n}); a bare node -e 0 in the same rounds: wall ${fmt(bare.wall)}, CPU ${fmt(bare.cpu)}`;
    if (caCerts) {
      const clean = medians(samples[i].bareClean);
      entry.baseline.withoutExtraCaCerts = { wallSeconds: seconds(clean.wall), cpuSeconds: seconds(clean.cpu) };
      line += ` (without NODE_EXTRA_CA_CERTS: wall ${fmt(clean.wall)}, CPU ${fmt(clean.cpu)})`;
    }
    if (row.thesisSeconds) {
      const limit = row.thesisSeconds / row.targetRatio;
      Object.assign(entry, {
        evaluations: samples[i].evaluations,
        wallRatioToThesis: Number((row.thesisSeconds / wall).toFixed(1)),
        ratioToThesis: Number((row.thesisSeconds / cpu).toFixed(1)),
        targetMet: wall <= limit,
      });
      line += `; thesis ${row.thesisSeconds} s = ${entry.wallRatioToThesis}× on wall time (${entry.ratioToThesis}× on CPU time), `
        + `${entry.evaluations} behaviours simulated; target ≥ ${row.targetRatio}×, i.e. ≤ ${limit.toFixed(2)} s wall: ${entry.targetMet ? 'met' : 'not met'}`;
    } else if (row.targetSeconds) {
      entry.targetMet = wall <= row.targetSeconds;
      line += `; target ≤ ${row.targetSeconds * 1000} ms wall: ${entry.targetMet ? 'met' : 'not met'}`;
    }
    log(line);
    return entry;
  });
  if (caCerts) {
    log('NODE_EXTRA_CA_CERTS is set in this environment: every Node start here reads and parses that certificate file before any code runs '
      + '(the difference between the two bare starts); a default Node install does not.');
  }
  log(`load average ${os.loadavg()[0].toFixed(1)} at the end (${loadBefore.toFixed(1)} at the start)`);
  return entries;
}

module.exports = { key: 'cliProcess', title: 'Whole processes: evobot run and Table 5.2 through the CLI', run };
